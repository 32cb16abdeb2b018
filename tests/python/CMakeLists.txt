# Tests of the Python module (python/): pytest through CTest, one entry per test file
# (python:<file>). Expected values come from the `capillary` CLI (run by the tests) or from
# the paper's worked numbers, never from the module itself. Skipped, with a message, without
# the module target, the CLI or pytest.
if(NOT TARGET capillary_python OR NOT TARGET capillary_cli)
  message(STATUS "capillary: Python module or CLI not built; tests/python skipped")
  return()
endif()
capillary_add_pytest_tests(python PYTHON ${CAPILLARY_PYTHON_EXECUTABLE} MODULES pytest numpy TIMEOUT 300
  ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python" "CAPILLARY_CLI=$<TARGET_FILE:capillary_cli>"
              PYTHONDONTWRITEBYTECODE=1)
