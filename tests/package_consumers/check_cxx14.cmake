# cmake -DCXX=<compiler> -DSRC=<cxx14.cpp> -DHEADER=<capillary/x.hpp> -DINCLUDES=<dir|dir> -P check_cxx14.cmake
# Compiles SRC including HEADER with -std=c++14 (syntax only). Must fail; the output must
# contain the library's "needs C++17" #error and no other error than the fatal stop after it.
cmake_minimum_required(VERSION 3.21)
set(_inc "")
string(REPLACE "|" ";" INCLUDES "${INCLUDES}")
foreach(_d IN LISTS INCLUDES)
  list(APPEND _inc "-I${_d}")
endforeach()
execute_process(COMMAND ${CXX} -std=c++14 -fsyntax-only ${_inc} "-DCAPILLARY_TEST_HEADER=<${HEADER}>" ${SRC}
                RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _out)
if(_rc EQUAL 0)
  message(FATAL_ERROR "${HEADER} compiled with -std=c++14")
endif()
string(REGEX MATCHALL "[^\n]*error:[^\n]*" _errors "${_out}")
list(LENGTH _errors _n)
if(NOT _out MATCHES "capillary needs C\\+\\+17 or later")
  message(FATAL_ERROR "${HEADER}: no 'capillary needs C++17' #error:\n${_out}")
endif()
if(_n GREATER 2)
  message(FATAL_ERROR "${HEADER}: ${_n} error lines (expected the #error and the stop after it):\n${_errors}\n${_out}")
endif()
message(STATUS "${HEADER}: stopped with the C++17 #error (${_n} error lines)")
