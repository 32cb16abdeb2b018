# pkg-config files, installed to <datadir>/pkgconfig (header-only, so architecture
# independent; pkg-config searches /usr/share/pkgconfig and <prefix>/share/pkgconfig).
#   capillary.pc            the core: -I<includedir>, nothing to link
#   capillary-<c>.pc        one per component built here; Requires capillary and the
#                           component's dependencies by their own .pc names where they have
#                           one (eigen3, gsl, libxxhash), else the flags found at build time
#                           (Boost.Units: headers only, no .pc; OpenMP: the compiler flag)
# Relocatable: the prefix is computed from the .pc file's own location (${pcfiledir}).
set(_pcdir ${CMAKE_INSTALL_DATADIR}/pkgconfig)
file(RELATIVE_PATH CAPILLARY_PC_TO_PREFIX "/${_pcdir}" "/")
string(REGEX REPLACE "/$" "" CAPILLARY_PC_TO_PREFIX "${CAPILLARY_PC_TO_PREFIX}")
find_package(PkgConfig QUIET)

# _capillary_pc_include_flag(<dir> <out>): -I<dir> unless the compiler searches it anyway.
function(_capillary_pc_include_flag dir out)
  set(_flag "")
  if(dir AND NOT dir IN_LIST CMAKE_CXX_IMPLICIT_INCLUDE_DIRECTORIES)
    set(_flag "-I${dir}")
  endif()
  set(${out} "${_flag}" PARENT_SCOPE)
endfunction()

# _capillary_pc(<name> <description> REQUIRES .. REQUIRES_PRIVATE .. CFLAGS .. LIBS ..)
function(_capillary_pc name description)
  cmake_parse_arguments(ARG "" "" "REQUIRES;REQUIRES_PRIVATE;CFLAGS;LIBS" ${ARGN})
  set(CAPILLARY_PC_NAME ${name})
  set(CAPILLARY_PC_DESCRIPTION "${description}")
  list(JOIN ARG_REQUIRES ", " CAPILLARY_PC_REQUIRES)
  list(JOIN ARG_REQUIRES_PRIVATE ", " CAPILLARY_PC_REQUIRES_PRIVATE)
  list(JOIN ARG_CFLAGS " " CAPILLARY_PC_CFLAGS)
  list(JOIN ARG_LIBS " " CAPILLARY_PC_LIBS)
  configure_file(${PROJECT_SOURCE_DIR}/cmake/pkgconfig/capillary.pc.in
                 ${PROJECT_BINARY_DIR}/pkgconfig/${name}.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/pkgconfig/${name}.pc DESTINATION ${_pcdir})
endfunction()

set(_core "capillary = ${PROJECT_VERSION}")
_capillary_pc(capillary "Header-only, dimension-safe liquid-bridge force laws for DEM (core, C++17)"
  CFLAGS "-I\${includedir}")

if(TARGET capillary_units)
  _capillary_pc_include_flag("${Boost_INCLUDE_DIRS}" _boost)
  _capillary_pc(capillary-units "capillary with Boost.Units quantities (headers only)"
    REQUIRES ${_core} CFLAGS ${_boost})
endif()
if(TARGET capillary_simd)
  _capillary_pc(capillary-simd "capillary on Eigen batches (SIMD)" REQUIRES ${_core} "eigen3 >= 3.3")
endif()
if(TARGET capillary_dem)
  set(_dem_req "")
  set(_dem_cflags "")
  set(_dem_libs "")
  if(PKG_CONFIG_FOUND)
    pkg_check_modules(_capillary_pc_xxhash QUIET libxxhash)
  endif()
  if(_capillary_pc_xxhash_FOUND)
    # xxHash is compiled inline (XXH_INLINE_ALL): its Cflags are needed, its library is not
    set(_dem_req "libxxhash")
  else()
    _capillary_pc_include_flag("${CAPILLARY_XXHASH_INCLUDE_DIR}" _dem_cflags)
  endif()
  if(CAPILLARY_DEM_OPENMP)
    list(APPEND _dem_cflags ${OpenMP_CXX_FLAGS})
    list(APPEND _dem_libs ${OpenMP_CXX_FLAGS})
  endif()
  _capillary_pc(capillary-dem "capillary::dem, the small deterministic DEM and the hollow-cylinder test"
    REQUIRES ${_core} "eigen3 >= 3.3" REQUIRES_PRIVATE ${_dem_req} CFLAGS ${_dem_cflags} LIBS ${_dem_libs})
endif()
if(TARGET capillary_meniscus)
  _capillary_pc(capillary-meniscus "capillary::meniscus, the exact Young-Laplace bridge solver (GSL)"
    REQUIRES ${_core} gsl)
endif()
