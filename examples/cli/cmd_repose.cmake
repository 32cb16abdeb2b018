# `capillary repose` needs the DEM component (Eigen, OpenMP when found). Its PNG renderer,
# scripts/render_deposit.py, is found relative to the executable (deposit_renderer.hpp): copied
# next to it in the build tree, installed to <datadir>/capillary beside <bindir>.
# The scenario for every law is compiled once, into capillary_repose_run (repose_run.hpp), which
# the Python module links too; position-independent so that the module can.
if(TARGET capillary::dem)
  add_library(capillary_repose_run STATIC
    ${CMAKE_CURRENT_SOURCE_DIR}/repose_run.cpp ${CMAKE_CURRENT_SOURCE_DIR}/repose_run_part0.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/repose_run_part1.cpp ${CMAKE_CURRENT_SOURCE_DIR}/repose_run_part2.cpp)
  set_target_properties(capillary_repose_run PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_include_directories(capillary_repose_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_features(capillary_repose_run PUBLIC cxx_std_17)
  target_link_libraries(capillary_repose_run PUBLIC capillary_dem_default nlohmann_json::nlohmann_json fmt::fmt
                                             PRIVATE capillary_project_flags)
  target_link_libraries(capillary_cli PRIVATE capillary_dem_default capillary_repose_run)
  # The laws whose run is compiled (repose_run_parts.hpp): each law's DEM and scenario is a
  # large instantiation, and a build whose tests run `repose` with one law only (the sanitizer
  # build of scripts/test.sh) need not compile the others.
  set(CAPILLARY_REPOSE_LAWS "" CACHE STRING
      "Laws `capillary repose` and capillary.repose() can run, comma-separated (empty: every law)")
  if(CAPILLARY_REPOSE_LAWS)
    string(REPLACE ";" "," _repose_laws "${CAPILLARY_REPOSE_LAWS}")
    target_compile_definitions(capillary_repose_run PUBLIC "CAPILLARY_REPOSE_LAWS=\"${_repose_laws}\"")
    # the few laws in one file: parts 1 and 2 would hold none and still parse the DEM
    set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/repose_run_part1.cpp
                                ${CMAKE_CURRENT_SOURCE_DIR}/repose_run_part2.cpp PROPERTIES HEADER_FILE_ONLY ON)
    target_compile_definitions(capillary_repose_run PRIVATE CAPILLARY_REPOSE_RUN_PARTS=1)
    message(STATUS "capillary: repose compiled for the laws ${_repose_laws} only (CAPILLARY_REPOSE_LAWS)")
  endif()
  configure_file(${PROJECT_SOURCE_DIR}/scripts/render_deposit.py
                 ${CMAKE_CURRENT_BINARY_DIR}/render_deposit.py COPYONLY)  # re-copied when it changes
  if(CAPILLARY_INSTALL)
    install(PROGRAMS ${PROJECT_SOURCE_DIR}/scripts/render_deposit.py
            DESTINATION ${CMAKE_INSTALL_DATADIR}/capillary)
  endif()
else()
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/cmd_repose.cpp PROPERTIES HEADER_FILE_ONLY ON)
endif()
