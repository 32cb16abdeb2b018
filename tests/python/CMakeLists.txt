# Tests of the Python module (python/): pytest through CTest, one entry per test file
# (python:<file>). Expected values come from the `capillary` CLI (run by the tests) or from
# the paper's worked numbers, never from the module itself. Skipped, with a message, without
# the module target, the CLI or pytest.
if(NOT TARGET capillary_python OR NOT TARGET capillary_cli)
  message(STATUS "capillary: Python module or CLI not built; tests/python skipped")
  return()
endif()
execute_process(COMMAND ${CAPILLARY_PYTHON_EXECUTABLE} -c "import pytest, numpy"
                RESULT_VARIABLE _capillary_pytest_rc OUTPUT_QUIET ERROR_QUIET)
if(NOT _capillary_pytest_rc EQUAL 0)
  message(STATUS "capillary: pytest or numpy not found for ${CAPILLARY_PYTHON_EXECUTABLE}; tests/python skipped")
  return()
endif()
file(GLOB _capillary_pytest_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(_f IN LISTS _capillary_pytest_files)
  get_filename_component(_name ${_f} NAME_WE)
  add_test(NAME python:${_name}
           COMMAND ${CAPILLARY_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_pytest.py ${_f})
  set_tests_properties(python:${_name} PROPERTIES TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;CAPILLARY_CLI=$<TARGET_FILE:capillary_cli>;PYTHONDONTWRITEBYTECODE=1")
endforeach()
