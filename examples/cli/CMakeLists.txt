# The `capillary` command-line tool (target capillary_cli, installed as `capillary`).
#
# Subcommands are the files cmd_*.cpp in this directory: each registers itself (command.hpp),
# so a new subcommand is a new file, with no edit here or in main.cpp. A subcommand that needs
# more (sources, libraries such as GSL or OpenMP, definitions) adds a cmd_<name>.cmake
# fragment next to it, which is include()d after the target exists, e.g.
#   target_link_libraries(capillary_cli PRIVATE capillary::meniscus)
find_package(CLI11 CONFIG QUIET)
find_package(nlohmann_json 3 CONFIG QUIET)
find_package(fmt CONFIG QUIET)
if(NOT (CLI11_FOUND AND nlohmann_json_FOUND AND fmt_FOUND))
  message(STATUS "capillary: CLI11, nlohmann_json or fmt not found; the capillary CLI is skipped")
  return()
endif()

file(GLOB _capillary_cli_commands CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp")
add_executable(capillary_cli main.cpp ${_capillary_cli_commands})
set_target_properties(capillary_cli PROPERTIES OUTPUT_NAME capillary)
target_include_directories(capillary_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(capillary_cli PRIVATE cxx_std_17)
target_link_libraries(capillary_cli PRIVATE capillary::capillary CLI11::CLI11 nlohmann_json::nlohmann_json
                                            fmt::fmt capillary_project_flags)

# The subcommands are compiled as one unit. CLI11 2.1 (header only) costs about 7 s of compile
# per file that includes it (18 s in the sanitizer build): compiled together, it is paid once.
# The DEM scenario that `capillary repose` runs is compiled in capillary_repose_run
# (cmd_repose.cmake), whose files build beside this unit on the other cores
# (docs/performance.md, "Build and test time"). -DCAPILLARY_CLI_UNITY=OFF builds file by
# file (quicker when editing one subcommand).
option(CAPILLARY_CLI_UNITY "Compile the capillary CLI's sources as one unit" ON)
if(CAPILLARY_CLI_UNITY)
  set_source_files_properties(main.cpp ${_capillary_cli_commands} PROPERTIES UNITY_GROUP cli)
  set_target_properties(capillary_cli PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
endif()

file(GLOB _capillary_cli_fragments CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cmake")
foreach(_f IN LISTS _capillary_cli_fragments)
  include(${_f})
endforeach()

if(CAPILLARY_INSTALL)
  install(TARGETS capillary_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
