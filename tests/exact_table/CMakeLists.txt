# laws::exact_table (the tabulated exact bridge): against direct capillary::meniscus solves at
# points between the table's nodes, and its behaviour at and beyond the table's edges.
# Needs capillary::meniscus (GSL) for the reference solves.
if(NOT TARGET capillary::meniscus)
  return()
endif()
file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.test.cpp)
capillary_add_catch_test(exact_table_tests SOURCES ${_sources} LIBS capillary::meniscus)
