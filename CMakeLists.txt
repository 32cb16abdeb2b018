# 3.21: PROJECT_IS_TOP_LEVEL is the newest feature used; policies as of 3.25 where available.
cmake_minimum_required(VERSION 3.21...3.25)

# Single version source: include/capillary/version.hpp.
file(READ "${CMAKE_CURRENT_SOURCE_DIR}/include/capillary/version.hpp" _capillary_version_hpp)
string(REGEX MATCH "CAPILLARY_VERSION_STRING \"([0-9]+\\.[0-9]+\\.[0-9]+)\"" _ "${_capillary_version_hpp}")
project(capillary VERSION ${CMAKE_MATCH_1} LANGUAGES CXX
        DESCRIPTION "Header-only, dimension-safe liquid-bridge force laws for DEM")

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

option(CAPILLARY_INSTALL "Generate install rules" ${PROJECT_IS_TOP_LEVEL})
option(CAPILLARY_BUILD_TESTS "Build the tests" ${PROJECT_IS_TOP_LEVEL})
option(CAPILLARY_BUILD_BENCH "Build the benchmarks (Google Benchmark)" ${PROJECT_IS_TOP_LEVEL})
option(CAPILLARY_BUILD_EXAMPLES "Build the capillary CLI and examples" ${PROJECT_IS_TOP_LEVEL})
option(CAPILLARY_BUILD_PYTHON "Build the Python module (pybind11) when pybind11 and Python are found"
       ${PROJECT_IS_TOP_LEVEL})
option(CAPILLARY_WERROR "Treat warnings as errors in the project's own targets" OFF)
option(CAPILLARY_SANITIZE "Build tests and tools with ASan + UBSan" OFF)
# libFuzzer comes with Clang (not AppleClang, not GCC): the harnesses of tests/fuzz are built
# and get short CTest runs (fuzz:<name>) by default when the C++ compiler is Clang.
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  set(_capillary_fuzz_default ON)
else()
  set(_capillary_fuzz_default OFF)
endif()
option(CAPILLARY_FUZZ "Build the libFuzzer harnesses (tests/fuzz) and their short CTest runs"
       ${_capillary_fuzz_default})

if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# ---- core: standard library only ------------------------------------------------------
add_library(capillary INTERFACE)
add_library(capillary::capillary ALIAS capillary)
target_include_directories(capillary INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(capillary INTERFACE cxx_std_17)
set(_capillary_components "")

# ---- optional components: same headers, extra usage requirements ---------------------
find_package(Boost 1.74 QUIET CONFIG)
if(Boost_FOUND)
  add_library(capillary_units INTERFACE)
  target_link_libraries(capillary_units INTERFACE capillary Boost::headers)
  set_target_properties(capillary_units PROPERTIES EXPORT_NAME units)
  add_library(capillary::units ALIAS capillary_units)
  list(APPEND _capillary_components units)
endif()

find_package(Eigen3 3.3 QUIET CONFIG)
if(TARGET Eigen3::Eigen)
  add_library(capillary_simd INTERFACE)
  target_link_libraries(capillary_simd INTERFACE capillary Eigen3::Eigen)
  set_target_properties(capillary_simd PROPERTIES EXPORT_NAME simd)
  add_library(capillary::simd ALIAS capillary_simd)
  list(APPEND _capillary_components simd)
endif()

# Further components register themselves from cmake/components/*.cmake (meniscus, dem).
file(GLOB _capillary_component_files CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/cmake/components/*.cmake")
foreach(_f IN LISTS _capillary_component_files)
  include(${_f})
endforeach()

# ---- flags for the project's own executables -----------------------------------------
add_library(capillary_project_flags INTERFACE)
target_compile_options(capillary_project_flags INTERFACE -Wall -Wextra -Wpedantic
  $<$<BOOL:${CAPILLARY_WERROR}>:-Werror>)
if(CAPILLARY_SANITIZE)
  target_compile_options(capillary_project_flags INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
    # GCC 12 reports false -Wmaybe-uninitialized in libstdc++'s <regex> (used by Catch2)
    # when the sanitizers are on; the Release build keeps the warning. Clang has no such option.
    $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  target_link_options(capillary_project_flags INTERFACE -fsanitize=address,undefined)
endif()

# ---- the default engine's force pass, compiled once ------------------------------------
# The project's own targets that step a capillary::dem::system<double> link this and see the
# pass declared extern (src/dem_default_force_pass.cpp says why). Not installed: for users the
# library stays header-only (and a project that adds this one as a subdirectory builds nothing).
if(TARGET capillary::dem AND (CAPILLARY_BUILD_TESTS OR CAPILLARY_BUILD_EXAMPLES))
  add_library(capillary_dem_default STATIC src/dem_default_force_pass.cpp)
  set_target_properties(capillary_dem_default PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_features(capillary_dem_default PUBLIC cxx_std_17)
  target_link_libraries(capillary_dem_default PUBLIC capillary::dem PRIVATE capillary_project_flags)
  target_compile_definitions(capillary_dem_default PUBLIC CAPILLARY_DEM_DEFAULT_FORCE_PASS_COMPILED=1)
endif()

# ---- install and package config --------------------------------------------------------
if(CAPILLARY_INSTALL)
  set(_cfgdir ${CMAKE_INSTALL_DATADIR}/cmake/capillary)
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(TARGETS capillary EXPORT capillary-targets)
  install(EXPORT capillary-targets NAMESPACE capillary:: DESTINATION ${_cfgdir})
  export(EXPORT capillary-targets NAMESPACE capillary::
         FILE ${PROJECT_BINARY_DIR}/capillary-targets.cmake)
  foreach(_c IN LISTS _capillary_components)
    install(TARGETS capillary_${_c} EXPORT capillary-${_c}-targets)
    install(EXPORT capillary-${_c}-targets NAMESPACE capillary:: DESTINATION ${_cfgdir})
    export(EXPORT capillary-${_c}-targets NAMESPACE capillary::
           FILE ${PROJECT_BINARY_DIR}/capillary-${_c}-targets.cmake)
  endforeach()
  configure_package_config_file(cmake/capillaryConfig.cmake.in
    ${PROJECT_BINARY_DIR}/capillaryConfig.cmake INSTALL_DESTINATION ${_cfgdir})
  # 0.x: a new minor version may break the API, so only the same major.minor is compatible.
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/capillaryConfigVersion.cmake
    COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
  install(FILES ${PROJECT_BINARY_DIR}/capillaryConfig.cmake
                ${PROJECT_BINARY_DIR}/capillaryConfigVersion.cmake DESTINATION ${_cfgdir})
  include(cmake/pkgconfig.cmake)
endif()

# Before the subdirectories: examples/ registers tests of its own (the README examples);
# without this first, CMake writes no CTestTestfile there and those tests never run.
if(CAPILLARY_BUILD_TESTS)
  enable_testing()
endif()
if(CAPILLARY_BUILD_EXAMPLES AND EXISTS ${PROJECT_SOURCE_DIR}/examples/CMakeLists.txt)
  add_subdirectory(examples)
endif()
if(CAPILLARY_BUILD_PYTHON AND EXISTS ${PROJECT_SOURCE_DIR}/python/CMakeLists.txt)
  add_subdirectory(python)
endif()
if(CAPILLARY_BUILD_BENCH AND EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
  find_package(benchmark CONFIG)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "capillary: Google Benchmark not found, bench/ skipped")
  endif()
endif()
if(CAPILLARY_BUILD_TESTS)
  add_subdirectory(tests)
endif()
