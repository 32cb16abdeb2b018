# A consumer of every component through find_package, from an install prefix
# (CMAKE_PREFIX_PATH set by the test). CAPILLARY_COMPONENTS: the components to consume,
# comma-separated.
cmake_minimum_required(VERSION 3.21)
project(capillary_consumer_all LANGUAGES CXX)
string(REPLACE "," ";" CAPILLARY_COMPONENTS "${CAPILLARY_COMPONENTS}")
find_package(capillary 0.1 CONFIG REQUIRED COMPONENTS ${CAPILLARY_COMPONENTS})
enable_testing()
add_executable(core ${CMAKE_CURRENT_SOURCE_DIR}/../src/core.cpp)
target_link_libraries(core PRIVATE capillary::capillary)
add_test(NAME core COMMAND core)
foreach(_c IN LISTS CAPILLARY_COMPONENTS)
  add_executable(${_c} ${CMAKE_CURRENT_SOURCE_DIR}/../src/${_c}.cpp)
  target_link_libraries(${_c} PRIVATE capillary::${_c})
  add_test(NAME ${_c} COMMAND ${_c})
endforeach()
