# Python bindings: the package `capillary` (python/capillary/, pure Python) around the
# extension `capillary._capillary` (python/src/, pybind11). Built into
# ${PROJECT_BINARY_DIR}/python/capillary/ (import with PYTHONPATH=build/python) and installed
# into the prefix's Python site directory (CAPILLARY_PYTHON_INSTALL_DIR, relative to the prefix).
#
# Needs pybind11 (Debian: pybind11-dev), the Python development files (python3-dev) and the
# CLI's header-only dependencies (CLI11, nlohmann_json, fmt): the bindings reuse the CLI's law
# table and its predict / meniscus helpers. NumPy is needed at run time for array arguments.
if(CAPILLARY_SANITIZE)
  # An ASan-instrumented extension needs libasan preloaded into the (uninstrumented) Python
  # interpreter, and CPython's own allocations then swamp LeakSanitizer; the module's C++ is the
  # library's and the CLI's, which the sanitizer build tests directly.
  message(STATUS "capillary: the Python module is not built with CAPILLARY_SANITIZE "
                 "(an ASan extension needs libasan preloaded into python3)")
  return()
endif()
if(NOT DEFINED Python3_EXECUTABLE)
  # Debian's interpreter first: its python3-numpy and python3-pytest are the ones installed
  # by scripts/install-deps.sh (a python3 earlier on PATH may lack them).
  find_program(_capillary_system_python3 NAMES python3 HINTS /usr/bin NO_CACHE)
  if(_capillary_system_python3)
    set(Python3_EXECUTABLE ${_capillary_system_python3})
  endif()
endif()
find_package(Python3 3.8 QUIET COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(NOT (Python3_FOUND AND pybind11_FOUND))
  message(STATUS "capillary: Python 3 development files or pybind11 not found; the Python module is skipped")
  return()
endif()
find_package(CLI11 CONFIG QUIET)
find_package(nlohmann_json 3 CONFIG QUIET)
find_package(fmt CONFIG QUIET)
if(NOT (CLI11_FOUND AND nlohmann_json_FOUND AND fmt_FOUND))
  message(STATUS "capillary: CLI11, nlohmann_json or fmt not found; the Python module is skipped")
  return()
endif()

set(CAPILLARY_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/capillary)
file(GLOB _capillary_py_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(capillary_python MODULE NO_EXTRAS ${_capillary_py_sources})
# One translation unit: the seven sources each parsed pybind11 and the library's headers
# (docs/performance.md, "Build and test time"); their file-local names are distinct for it.
set_target_properties(capillary_python PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE BATCH UNITY_BUILD_BATCH_SIZE 0)
set_target_properties(capillary_python PROPERTIES
  OUTPUT_NAME _capillary
  LIBRARY_OUTPUT_DIRECTORY ${CAPILLARY_PYTHON_PACKAGE_DIR})
target_include_directories(capillary_python PRIVATE ${PROJECT_SOURCE_DIR}/examples/cli
                                                    ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(capillary_python PRIVATE capillary::capillary CLI11::CLI11
                      nlohmann_json::nlohmann_json fmt::fmt capillary_project_flags)
if(TARGET capillary::simd)
  target_link_libraries(capillary_python PRIVATE capillary::simd)
  target_compile_definitions(capillary_python PRIVATE CAPILLARY_PY_SIMD=1)
endif()
if(TARGET capillary::meniscus)
  target_link_libraries(capillary_python PRIVATE capillary::meniscus)
  target_compile_definitions(capillary_python PRIVATE CAPILLARY_PY_MENISCUS=1)
endif()
if(TARGET capillary_repose_run)  # the scenario, compiled once for the CLI and the module
  target_link_libraries(capillary_python PRIVATE capillary::dem capillary_repose_run)
  target_compile_definitions(capillary_python PRIVATE CAPILLARY_PY_DEM=1)
endif()
# The commit stamp of the CLI (examples/cli/cmd_study.cmake), or one of our own without the CLI.
if(NOT TARGET capillary_commit_stamp)
  add_custom_target(capillary_commit_stamp
    COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR}
            -DOUT=${PROJECT_BINARY_DIR}/examples/cli/generated/capillary_commit.hpp
            -P ${PROJECT_SOURCE_DIR}/cmake/write_commit.cmake
    BYPRODUCTS ${PROJECT_BINARY_DIR}/examples/cli/generated/capillary_commit.hpp
    COMMENT "capillary: commit stamp")
endif()
add_dependencies(capillary_python capillary_commit_stamp)
target_include_directories(capillary_python PRIVATE ${PROJECT_BINARY_DIR}/examples/cli/generated)

# The pure-Python part, copied next to the extension on every build.
file(GLOB _capillary_py_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/capillary/*.py)
foreach(_f IN LISTS _capillary_py_files)
  get_filename_component(_n ${_f} NAME)
  add_custom_command(TARGET capillary_python POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${_f} ${CAPILLARY_PYTHON_PACKAGE_DIR}/${_n})
endforeach()
set(CAPILLARY_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} CACHE INTERNAL "Interpreter the module is built for")
message(STATUS "capillary: Python module for ${Python3_EXECUTABLE} (${Python3_VERSION}) in ${CAPILLARY_PYTHON_PACKAGE_DIR}")

if(CAPILLARY_INSTALL)
  # The interpreter's own relative site directory (posix_prefix scheme: lib/pythonX.Y/site-packages).
  if(NOT DEFINED CAPILLARY_PYTHON_INSTALL_DIR)
    execute_process(COMMAND ${Python3_EXECUTABLE} -c
      "import sysconfig; print(sysconfig.get_path('platlib', 'posix_prefix', vars={'base': '', 'platbase': ''}).lstrip('/'))"
      OUTPUT_VARIABLE _site OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _rc)
    if(NOT _rc EQUAL 0 OR _site STREQUAL "")
      set(_site lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages)
    endif()
    set(CAPILLARY_PYTHON_INSTALL_DIR ${_site} CACHE STRING "Python site directory, relative to the install prefix")
  endif()
  install(TARGETS capillary_python LIBRARY DESTINATION ${CAPILLARY_PYTHON_INSTALL_DIR}/capillary)
  install(FILES ${_capillary_py_files} DESTINATION ${CAPILLARY_PYTHON_INSTALL_DIR}/capillary)
endif()
