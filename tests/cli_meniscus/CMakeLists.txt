# Tests of `capillary meniscus` (the exact-bridge subcommand): cli_meniscus_test.py runs the
# built CLI; one ctest entry per case (cli_meniscus:<case>).
if(TARGET capillary::meniscus)
  capillary_add_cli_script_tests(cli_meniscus SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/cli_meniscus_test.py TIMEOUT 600)
endif()
