# Tests: Catch2 v2 through CTest. Each subdirectory with a CMakeLists.txt registers its own
# test executables with capillary_add_catch_test() (*.test.cpp); tests/README.md maps the
# directories to what they test.
find_package(Catch2 2 REQUIRED)
include(Catch)

add_library(capillary_catch_main OBJECT support/catch_main.cpp)
target_link_libraries(capillary_catch_main PUBLIC Catch2::Catch2 capillary_project_flags)
# Catch2 v2's main holds the whole test runner (one unit, about 17,000 lines): it is not code
# under test, and at -O0 it compiles in well under half the time of -O3 or of -O1 with the
# sanitizers (docs/performance.md, "Build and test time"). The assertions themselves are
# expanded in the test files, at the build's own level. The last -O on the line wins.
target_compile_options(capillary_catch_main PRIVATE -O0)

# capillary_add_catch_test(<name> [LIGHT] [PER_CASE] SOURCES a.test.cpp ... LIBS target ...)
# One executable per call; every TEST_CASE becomes its own ctest entry <name>:<case>. In the
# sanitizer build (CAPILLARY_SANITIZE) the executable is one entry, <name>:all, that runs every
# case in one process: the same cases and assertions, a failure named in its output, without a
# sanitized process start per case, which costs more than most cases do (docs/performance.md,
# "Build and test time", session 18). PER_CASE keeps the entries per case there too, for
# executables of a few long cases that ctest -j runs side by side.
# LIGHT: tests that run in a second or so even unoptimised (no DEM runs). In the sanitizer
# build they compile at -O0, in about half the time of -O1; AddressSanitizer and UBSan
# instrument the same operations at every level, and at -O0 none is optimised away
# (docs/performance.md, "Build and test time").
option(CAPILLARY_TEST_UNITY "Compile each Catch2 test executable as one unit (OFF: file by file, for editing one test)" ON)

function(capillary_add_catch_test name)
  cmake_parse_arguments(ARG "LIGHT;PER_CASE" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES} $<TARGET_OBJECTS:capillary_catch_main>)
  if(ARG_LIGHT AND CAPILLARY_SANITIZE)
    target_compile_options(${name} PRIVATE -O0)  # the last -O on the line wins
  endif()
  target_link_libraries(${name} PRIVATE capillary::capillary Catch2::Catch2 capillary_project_flags ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_features(${name} PRIVATE cxx_std_17)
  # One translation unit per test executable (CAPILLARY_TEST_UNITY, default ON): the files of a
  # target parse Catch2 and the library once and instantiate what they share (the DEM system,
  # the laws over the unit policies) once (measured in docs/performance.md, "Build and test
  # time", session 11). Each file's body
  # lives in a namespace named after the file (tests/README.md), so their names cannot collide.
  if(CAPILLARY_TEST_UNITY)
    set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE BATCH UNITY_BUILD_BATCH_SIZE 0)
  endif()
  # OpenMP threads wait passively at barriers (as the CLI runs them, examples/cli/main.cpp):
  # ctest runs tests side by side, so a test's default team shares the cores with other
  # tests, and libgomp's spinning threads then hold a core that the thread they wait for needs
  # (a DEM test of 800 steps on a tiny heap: 0.9 s passive against 7.6 s spinning, with the
  # machine busy; docs/performance.md, "Build and test time"). Thread counts stay as they were.
  if(CAPILLARY_SANITIZE AND NOT ARG_PER_CASE)
    add_test(NAME ${name}:all COMMAND ${name})
    set_tests_properties(${name}:all PROPERTIES TIMEOUT 600 ENVIRONMENT OMP_WAIT_POLICY=passive)
  else()
    catch_discover_tests(${name} TEST_PREFIX "${name}:" PROPERTIES TIMEOUT 300 ENVIRONMENT OMP_WAIT_POLICY=passive)
  endif()
endfunction()

# capillary_add_fail_test(<name> SOURCE f.cpp LIBS ...): must-not-compile case. The file is
# built twice: without CAPILLARY_SHOULD_FAIL it must compile (so the failure is for the
# stated reason only), with it the build must fail (WILL_FAIL).
function(capillary_add_fail_test name)
  cmake_parse_arguments(ARG "" "SOURCE" "LIBS" ${ARGN})
  foreach(_mode ok fail)
    add_library(${name}_${_mode} OBJECT EXCLUDE_FROM_ALL ${ARG_SOURCE})
    target_link_libraries(${name}_${_mode} PRIVATE capillary::capillary ${ARG_LIBS})
    target_compile_features(${name}_${_mode} PRIVATE cxx_std_17)
    if(_mode STREQUAL "fail")
      target_compile_definitions(${name}_${_mode} PRIVATE CAPILLARY_SHOULD_FAIL)
    endif()
    add_test(NAME fail:${name}:${_mode}
             COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target ${name}_${_mode})
    if(_mode STREQUAL "fail")
      set_tests_properties(fail:${name}:${_mode} PROPERTIES WILL_FAIL TRUE)
    endif()
  endforeach()
endfunction()

# capillary_add_cli_script_tests(<prefix> SCRIPT s.py TIMEOUT sec): a Python 3 script
# (standard library only) that runs the built `capillary` CLI. `s.py --list` prints its case
# names; each case becomes the ctest entry <prefix>:<case>, run as `s.py <capillary> <case>`.
# Skipped (with a message) without the CLI target or python3.
function(capillary_add_cli_script_tests prefix)
  cmake_parse_arguments(ARG "" "SCRIPT;TIMEOUT" "" ${ARGN})
  if(NOT TARGET capillary_cli)
    return()
  endif()
  find_program(CAPILLARY_PYTHON3 NAMES python3 HINTS /usr/bin)
  if(NOT CAPILLARY_PYTHON3)
    message(STATUS "capillary: python3 not found, ${prefix} tests skipped")
    return()
  endif()
  # The case list comes from the script; editing it re-runs the configure step.
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${ARG_SCRIPT})
  execute_process(COMMAND ${CAPILLARY_PYTHON3} ${ARG_SCRIPT} --list
                  OUTPUT_VARIABLE _cases OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _rc)
  if(NOT _rc EQUAL 0 OR _cases STREQUAL "")
    message(FATAL_ERROR "capillary: ${ARG_SCRIPT} --list failed")
  endif()
  foreach(_case IN LISTS _cases)
    add_test(NAME ${prefix}:${_case} COMMAND ${CAPILLARY_PYTHON3} ${ARG_SCRIPT} $<TARGET_FILE:capillary_cli> ${_case})
    set_tests_properties(${prefix}:${_case} PROPERTIES TIMEOUT ${ARG_TIMEOUT} FAIL_REGULAR_EXPRESSION "FAIL ")
  endforeach()
endfunction()

# capillary_add_pytest_tests(<prefix> PYTHON exe MODULES m ... TIMEOUT sec [ENVIRONMENT v=x ...]):
# pytest through CTest, one entry <prefix>:<file> per test_*.py of the calling directory, run by
# tests/python/run_pytest.py. Skipped, with a message, when `exe` cannot import every module of
# MODULES.
function(capillary_add_pytest_tests prefix)
  cmake_parse_arguments(ARG "" "PYTHON;TIMEOUT" "MODULES;ENVIRONMENT" ${ARGN})
  list(JOIN ARG_MODULES ", " _modules)
  execute_process(COMMAND ${ARG_PYTHON} -c "import ${_modules}" RESULT_VARIABLE _rc OUTPUT_QUIET ERROR_QUIET)
  if(NOT _rc EQUAL 0)
    message(STATUS "capillary: ${ARG_PYTHON} cannot import ${_modules}; tests/${prefix} skipped")
    return()
  endif()
  file(GLOB _files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
  foreach(_f IN LISTS _files)
    get_filename_component(_name ${_f} NAME_WE)
    add_test(NAME ${prefix}:${_name} COMMAND ${ARG_PYTHON} ${PROJECT_SOURCE_DIR}/tests/python/run_pytest.py ${_f})
    set_tests_properties(${prefix}:${_name} PROPERTIES TIMEOUT ${ARG_TIMEOUT} ENVIRONMENT "${ARG_ENVIRONMENT}")
  endforeach()
endfunction()

file(GLOB _capillary_test_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*")
foreach(_d IN LISTS _capillary_test_dirs)
  if(IS_DIRECTORY ${_d} AND EXISTS ${_d}/CMakeLists.txt)
    add_subdirectory(${_d})
  endif()
endforeach()
