# `capillary repose` needs the DEM component (Eigen, OpenMP when found). The PNG renderer is
# scripts/render_deposit.py, found through this path (or $CAPILLARY_RENDER_SCRIPT at run time).
# The scenario for every law is compiled once, into capillary_repose_run (repose_run.hpp), which
# the Python module links too; position-independent so that the module can.
if(TARGET capillary::dem)
  add_library(capillary_repose_run STATIC
    ${CMAKE_CURRENT_SOURCE_DIR}/repose_run.cpp ${CMAKE_CURRENT_SOURCE_DIR}/repose_run_part0.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/repose_run_part1.cpp ${CMAKE_CURRENT_SOURCE_DIR}/repose_run_part2.cpp)
  set_target_properties(capillary_repose_run PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_include_directories(capillary_repose_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_features(capillary_repose_run PUBLIC cxx_std_17)
  target_link_libraries(capillary_repose_run PUBLIC capillary::dem nlohmann_json::nlohmann_json fmt::fmt
                                             PRIVATE capillary_project_flags)
  target_link_libraries(capillary_cli PRIVATE capillary::dem capillary_repose_run)
  target_compile_definitions(capillary_cli PRIVATE
    CAPILLARY_RENDER_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/render_deposit.py")
else()
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/cmd_repose.cpp PROPERTIES HEADER_FILE_ONLY ON)
endif()
