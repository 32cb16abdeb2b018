# DEM integrator tests (only with the dem component). Total runtime < 60 s in Release.
if(NOT TARGET capillary::dem)
  return()
endif()
file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.test.cpp)
capillary_add_catch_test(dem_tests SOURCES ${_sources} LIBS capillary_dem_default)
