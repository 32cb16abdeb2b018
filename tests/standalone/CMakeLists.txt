# The repository stands on its own: no tracked file cites notes or paths outside it.
add_test(NAME standalone:no_outside_references
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_self_contained.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(standalone:no_outside_references PROPERTIES FAIL_REGULAR_EXPRESSION "FAIL")
