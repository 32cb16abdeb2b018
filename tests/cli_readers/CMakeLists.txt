# The CLI's readers of user files (examples/cli/lammps_data.hpp, csv.hpp), standard library
# only: tested without CLI11, as their fuzz harnesses (tests/fuzz) build them.
file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.test.cpp)
capillary_add_catch_test(cli_reader_tests SOURCES ${_sources})
target_include_directories(cli_reader_tests PRIVATE ${PROJECT_SOURCE_DIR}/examples/cli)
