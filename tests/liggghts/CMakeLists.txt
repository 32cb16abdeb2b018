# capillary-measure-deposit (no LIGGGHTS needed): on a `capillary repose` output it gives that
# run's angles and fit files.
find_program(CAPILLARY_PYTHON3_MD NAMES python3 HINTS /usr/bin)
if(TARGET capillary_cli AND TARGET capillary_measure_deposit AND CAPILLARY_PYTHON3_MD)
  add_test(NAME liggghts:measure_deposit
           COMMAND ${CAPILLARY_PYTHON3_MD} ${CMAKE_CURRENT_SOURCE_DIR}/measure_deposit.py $<TARGET_FILE:capillary_cli>
                   $<TARGET_FILE:capillary_measure_deposit> ${CMAKE_CURRENT_BINARY_DIR}/measure_deposit)
endif()
# capillary-liggghts (examples/liggghts) in LIGGGHTS runs, checked by check.cpp against the
# library's kernels called directly. Cases: run_cases.py --list. Without the executable
# (LIGGGHTS or MPI not found) one test reports the reason and is skipped.
if(NOT TARGET capillary_liggghts)
  add_test(NAME liggghts:skipped
           COMMAND ${CMAKE_COMMAND} -E echo "skipped: capillary-liggghts not built (LIGGGHTS or MPI not found at configure time; Debian: liggghts libliggghts-dev libopenmpi-dev)")
  set_tests_properties(liggghts:skipped PROPERTIES SKIP_REGULAR_EXPRESSION "skipped:")
  return()
endif()
find_program(CAPILLARY_PYTHON3 NAMES python3 HINTS /usr/bin)
if(NOT CAPILLARY_PYTHON3)
  message(STATUS "capillary: python3 not found, liggghts tests skipped")
  return()
endif()

add_executable(liggghts_check check.cpp)
target_link_libraries(liggghts_check PRIVATE capillary::capillary capillary_project_flags)
target_compile_features(liggghts_check PRIVATE cxx_std_17)
# not instrumented (no project flags): preloaded into an engine that may be
add_library(liggghts_tip_rand MODULE tip_of_the_day_rand.cpp)

set(_script ${CMAKE_CURRENT_SOURCE_DIR}/run_cases.py)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_script})
execute_process(COMMAND ${CAPILLARY_PYTHON3} ${_script} --list
                OUTPUT_VARIABLE _cases OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _rc)
if(NOT _rc EQUAL 0 OR _cases STREQUAL "")
  message(FATAL_ERROR "capillary: ${_script} --list failed")
endif()
foreach(_case IN LISTS _cases)
  add_test(NAME liggghts:${_case}
           COMMAND ${CAPILLARY_PYTHON3} ${_script} ${_case} $<TARGET_FILE:capillary_liggghts>
                   $<TARGET_FILE:liggghts_check> ${MPIEXEC_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/liggghts
                   ${CMAKE_CURRENT_BINARY_DIR}/${_case})
  # OpenMPI refuses root without these (CI containers run as root). Under ASan the leak check is
  # off for these runs: OpenMPI and libliggghts do not free everything at exit. The suppressions
  # cover a use-after-free inside LIGGGHTS's error exit (liggghts.asan.supp); the link-order
  # check is off for the preloaded rand() of error_law_tip_of_the_day (GCC's shared libasan).
  set(_env "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
           "CAPILLARY_TIP_RAND=$<TARGET_FILE:liggghts_tip_rand>")
  if(CAPILLARY_SANITIZE)
    list(APPEND _env "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:verify_asan_link_order=0:suppressions=${CMAKE_CURRENT_SOURCE_DIR}/liggghts.asan.supp")
  endif()
  set_tests_properties(liggghts:${_case} PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77 ENVIRONMENT "${_env}")
endforeach()
