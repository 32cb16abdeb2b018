# Tests of the `capillary` CLI binary: cli_test.py runs the built executable; one ctest entry
# per case of the script (cli:<case>).
capillary_add_cli_script_tests(cli SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.py TIMEOUT 120)
capillary_add_cli_script_tests(cli_study SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/study_test.py TIMEOUT 180)
capillary_add_cli_script_tests(cli_conventions SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/conventions_test.py TIMEOUT 300)
capillary_add_cli_script_tests(cli_paraview SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/paraview_test.py TIMEOUT 300)
