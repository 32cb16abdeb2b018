# Example programs. The capillary CLI lives in cli/; further example programs register
# themselves from examples/*.cmake fragments (each one adds its own targets), so adding one
# needs no edit here.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
  add_subdirectory(cli)
endif()
add_subdirectory(liggghts)
add_subdirectory(coupling)

file(GLOB _capillary_example_fragments CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cmake")
foreach(_f IN LISTS _capillary_example_fragments)
  include(${_f})
endforeach()
