# Tests of the `capillary` CLI binary: cli_test.py runs the built executable; one ctest entry
# per case of the script (cli:<case>).
capillary_add_cli_script_tests(cli SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.py TIMEOUT 120)
capillary_add_cli_script_tests(cli_study SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/study_test.py TIMEOUT 180)
capillary_add_cli_script_tests(cli_conventions SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/conventions_test.py TIMEOUT 300)
capillary_add_cli_script_tests(cli_paraview SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/paraview_test.py TIMEOUT 300)

# A build configured with CAPILLARY_REPOSE_LAWS refuses the other laws in `repose` by name.
if(TARGET capillary_cli AND CAPILLARY_REPOSE_LAWS)
  set(_left_out lambert)
  if(CAPILLARY_REPOSE_LAWS MATCHES "lambert")
    set(_left_out willett_numeric)
  endif()
  add_test(NAME cli:repose_refuses_a_law_left_out_of_the_build
           COMMAND capillary_cli repose --w 1% --law ${_left_out} --no-render)
  set_tests_properties(cli:repose_refuses_a_law_left_out_of_the_build PROPERTIES
    PASS_REGULAR_EXPRESSION "invalid law = '${_left_out}': not compiled into this build's repose")
endif()
