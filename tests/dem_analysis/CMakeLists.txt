# Tests of the hollow-cylinder test side: repose-angle metrics and writers (standard library
# only), and the scenario with checkpoint/resume (needs capillary::dem).
capillary_add_catch_test(dem_analysis_tests
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/repose_angle.test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/io.test.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/packing.test.cpp)
target_compile_definitions(dem_analysis_tests PRIVATE CAPILLARY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(TARGET capillary::dem)
  # PER_CASE: its cases are DEM runs, long under the sanitizers, that ctest -j runs side by side
  capillary_add_catch_test(dem_scenario_tests PER_CASE
    SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/hollow_cylinder.test.cpp
            ${CMAKE_CURRENT_SOURCE_DIR}/packing_branch.test.cpp LIBS capillary_dem_default)
endif()
if(TARGET capillary_cli)
  add_test(NAME dem_analysis:repose_cli
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/repose_cli.sh $<TARGET_FILE:capillary_cli>
                   ${CMAKE_CURRENT_BINARY_DIR}/repose_cli_work)
  set_tests_properties(dem_analysis:repose_cli PROPERTIES TIMEOUT 300)
endif()
