# `capillary bench-dem` needs the DEM component (Eigen, OpenMP when found).
if(TARGET capillary::dem)
  target_link_libraries(capillary_cli PRIVATE capillary_dem_default)
  # Optional: a second executable with only bench-dem, compiled for the build machine's CPU
  # (-march=native; a separate program so that no other TU shares its inline functions).
  option(CAPILLARY_BENCH_NATIVE "Also build capillary-bench-dem-native (-march=native)" OFF)
  if(CAPILLARY_BENCH_NATIVE)
    add_executable(capillary_bench_dem_native ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp
                                              ${CMAKE_CURRENT_SOURCE_DIR}/cmd_bench_dem.cpp)
    set_target_properties(capillary_bench_dem_native PROPERTIES OUTPUT_NAME capillary-bench-dem-native)
    target_include_directories(capillary_bench_dem_native PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_options(capillary_bench_dem_native PRIVATE -march=native)
    target_link_libraries(capillary_bench_dem_native PRIVATE capillary::dem CLI11::CLI11
                          nlohmann_json::nlohmann_json fmt::fmt capillary_project_flags)
  endif()
else()
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/cmd_bench_dem.cpp PROPERTIES HEADER_FILE_ONLY ON)
endif()
