# capillary-liggghts: the LIGGGHTS 3.8.0 engine (libliggghts, Debian: liggghts libliggghts-dev)
# with the fix style `capillary` added at start-up. Built only when LIGGGHTS, MPI and the CLI's
# law table (CLI11, nlohmann_json, fmt: the capillary CLI target) are found.
# capillary-measure-deposit (the repose-angle measurement of `capillary repose` for a deposit
# written by another engine) needs only the library and is always built.
add_executable(capillary_measure_deposit measure_deposit.cpp)
set_target_properties(capillary_measure_deposit PROPERTIES OUTPUT_NAME capillary-measure-deposit)
target_compile_features(capillary_measure_deposit PRIVATE cxx_std_17)
target_link_libraries(capillary_measure_deposit PRIVATE capillary::capillary capillary_project_flags)

find_package(MPI COMPONENTS CXX QUIET)
find_path(CAPILLARY_LIGGGHTS_INCLUDE_DIR liggghts/lammps.h)
find_library(CAPILLARY_LIGGGHTS_LIBRARY liggghts)
if(NOT (MPI_CXX_FOUND AND CAPILLARY_LIGGGHTS_INCLUDE_DIR AND CAPILLARY_LIGGGHTS_LIBRARY))
  message(STATUS "capillary: LIGGGHTS (liggghts/lammps.h, libliggghts) or MPI not found; "
                 "capillary-liggghts is skipped (Debian: apt-get install liggghts libliggghts-dev libopenmpi-dev)")
  return()
endif()
# The law table of the CLI (examples/cli/law_table.hpp) and what it includes.
find_package(CLI11 CONFIG QUIET)
find_package(nlohmann_json 3 CONFIG QUIET)
find_package(fmt CONFIG QUIET)
if(NOT (CLI11_FOUND AND nlohmann_json_FOUND AND fmt_FOUND))
  message(STATUS "capillary: CLI11, nlohmann_json or fmt not found; capillary-liggghts is skipped")
  return()
endif()

add_executable(capillary_liggghts main.cpp fix_capillary.cpp fix_capillary_conserved.cpp fix_group_above.cpp)
set_target_properties(capillary_liggghts PROPERTIES OUTPUT_NAME capillary-liggghts)
target_compile_features(capillary_liggghts PRIVATE cxx_std_17)
# LIGGGHTS's headers as system headers (their warnings are not ours; -Werror stays on for our
# sources), included as <liggghts/x.h>: the directory itself is not put on the path, as its
# error.h and memory.h would hide the C library's headers of the same names.
target_include_directories(capillary_liggghts SYSTEM PRIVATE ${CAPILLARY_LIGGGHTS_INCLUDE_DIR})
target_include_directories(capillary_liggghts PRIVATE ${PROJECT_SOURCE_DIR}/examples/cli)
target_link_libraries(capillary_liggghts PRIVATE capillary::capillary ${CAPILLARY_LIGGGHTS_LIBRARY} MPI::MPI_CXX
                                                 CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt
                                                 capillary_project_flags)
set(CAPILLARY_LIGGGHTS_EXE $<TARGET_FILE:capillary_liggghts> PARENT_SCOPE)
