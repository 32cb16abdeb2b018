# cmake -DROOT=<source dir> -P check_citation.cmake: CITATION.cff names the version of
# include/capillary/version.hpp and declares CFF 1.2.0 and the MIT license.
cmake_minimum_required(VERSION 3.21)
file(READ ${ROOT}/include/capillary/version.hpp _v)
string(REGEX MATCH "CAPILLARY_VERSION_STRING \"([0-9]+\\.[0-9]+\\.[0-9]+)\"" _ "${_v}")
set(_version ${CMAKE_MATCH_1})
file(STRINGS ${ROOT}/CITATION.cff _lines)
foreach(_want "cff-version: 1.2.0" "version: ${_version}" "license: MIT")
  if(NOT _want IN_LIST _lines)
    message(FATAL_ERROR "CITATION.cff lacks the line '${_want}'")
  endif()
endforeach()
message(STATUS "CITATION.cff: version ${_version}")
