# Force-law benchmarks (Google Benchmark). Run them with bench/run.sh, which builds in
# Release, runs with repetitions and regenerates docs/performance.md via bench/report.py.
#
# capillary_bench       portable x86-64 build: the project's build-type flags only
#                       (Release: -O3 -DNDEBUG), no -march, so SSE2 is the vector ISA.
#                       Part of `all` (one small TU), so CI keeps it compiling.
# capillary_bench_avx2  the same sources with -mavx2 -mfma (x86-64 only, not in `all`),
#                       to show what the batch policy and the C loop gain from wider vectors.
# capillary_bench_native  the same sources with -march=native (not in `all`): the build users
#                       make of our headers on a cluster; bench/run.sh runs it beside the others.
# capillary_bench_x86_64_v4_compile  laws.bench.cpp compiled, not linked or run, with
#                       -march=x86-64-v4 (AVX-512) and Eigen on -I rather than -isystem, as a
#                       user without our CMake target has it: in `all` (x86-64 only), so that a
#                       warning from Eigen's AVX-512 packet math fails a -Werror build on any
#                       x86-64 machine, with or without AVX-512.
# c_reference.cpp (the vectorised C loop anchor) additionally gets -fno-math-errno
# -fno-trapping-math, without which GCC does not vectorise it (see that file).
if(NOT TARGET capillary::units OR NOT TARGET capillary::simd)
  message(STATUS "capillary: bench/ needs Boost (units) and Eigen (simd); skipped")
  return()
endif()

set(_capillary_bench_ref_flags -fno-math-errno -fno-trapping-math)
set_source_files_properties(c_reference.cpp PROPERTIES COMPILE_OPTIONS "${_capillary_bench_ref_flags}")

string(TOUPPER "${CMAKE_BUILD_TYPE}" _capillary_bt)
if(NOT _capillary_bt STREQUAL "RELEASE")
  message(STATUS "capillary: bench/ configured with CMAKE_BUILD_TYPE='${CMAKE_BUILD_TYPE}'; "
                 "figures are only meaningful in Release (bench/run.sh uses Release)")
endif()

# capillary_add_bench(<target> <variant> [extra compile options...])
function(capillary_add_bench target variant)
  add_executable(${target} laws.bench.cpp c_reference.cpp)
  target_link_libraries(${target} PRIVATE capillary::capillary capillary::units capillary::simd
                                          benchmark::benchmark capillary_project_flags)
  target_compile_features(${target} PRIVATE cxx_std_17)
  target_compile_options(${target} PRIVATE ${ARGN})
  string(STRIP "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_capillary_bt}} ${ARGN}" _flags)
  string(REPLACE ";" " " _flags "${_flags}")
  string(REPLACE ";" " " _ref "${_capillary_bench_ref_flags}")
  # Recorded in the JSON context; a generated header, since the strings contain spaces.
  set(_cfg_dir ${CMAKE_CURRENT_BINARY_DIR}/${target}_config)
  file(CONFIGURE OUTPUT ${_cfg_dir}/bench_config.hpp CONTENT
"#pragma once
#define CAPILLARY_BENCH_VARIANT \"${variant}\"
#define CAPILLARY_BENCH_FLAGS \"${_flags} (c_reference.cpp also: ${_ref})\"
")
  target_include_directories(${target} PRIVATE ${_cfg_dir})
endfunction()

include(CheckCXXCompilerFlag)
set(_capillary_x86 FALSE)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  set(_capillary_x86 TRUE)
endif()

capillary_add_bench(capillary_bench portable)

check_cxx_compiler_flag("-mavx2 -mfma" CAPILLARY_HAVE_MAVX2)
if(CAPILLARY_HAVE_MAVX2 AND _capillary_x86)
  capillary_add_bench(capillary_bench_avx2 avx2 -mavx2 -mfma)
  set_target_properties(capillary_bench_avx2 PROPERTIES EXCLUDE_FROM_ALL TRUE)
endif()
check_cxx_compiler_flag("-march=native" CAPILLARY_HAVE_MARCH_NATIVE)
if(CAPILLARY_HAVE_MARCH_NATIVE)
  capillary_add_bench(capillary_bench_native native -march=native)
  set_target_properties(capillary_bench_native PROPERTIES EXCLUDE_FROM_ALL TRUE)
endif()

check_cxx_compiler_flag("-march=x86-64-v4" CAPILLARY_HAVE_MARCH_X86_64_V4)
if(CAPILLARY_HAVE_MARCH_X86_64_V4 AND _capillary_x86)
  get_target_property(_capillary_eigen_inc Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
  add_library(capillary_bench_x86_64_v4_compile OBJECT laws.bench.cpp)
  # Not capillary::simd: that would bring Eigen as a system include, which hides its warnings.
  target_link_libraries(capillary_bench_x86_64_v4_compile PRIVATE capillary::capillary capillary::units
                        benchmark::benchmark capillary_project_flags)
  target_include_directories(capillary_bench_x86_64_v4_compile PRIVATE ${_capillary_eigen_inc}
                             ${CMAKE_CURRENT_BINARY_DIR}/capillary_bench_config)
  target_compile_features(capillary_bench_x86_64_v4_compile PRIVATE cxx_std_17)
  target_compile_options(capillary_bench_x86_64_v4_compile PRIVATE -march=x86-64-v4)
endif()
include(${CMAKE_CURRENT_SOURCE_DIR}/meniscus.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/python_force.cmake OPTIONAL)
