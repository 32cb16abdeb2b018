# Packaging tests of a user's view (self-contained; CTest builds small consumer projects):
#  - install into a prefix of our own, then consume the core and EVERY component built here
#    through find_package, and through pkg-config (capillary.pc, capillary-<c>.pc);
#  - a misspelt and a missing find_package component fail with a message naming it;
#  - CITATION.cff carries the library's version;
#  - every public header compiled with -std=c++14 stops at one "needs C++17" #error.
set(_src ${CMAKE_CURRENT_SOURCE_DIR})
set(_out ${CMAKE_CURRENT_BINARY_DIR})
set(_prefix ${_out}/prefix)
set(_gen --build-generator ${CMAKE_GENERATOR})

set(_components "")
foreach(_c units simd dem meniscus)
  if(TARGET capillary::${_c})
    list(APPEND _components ${_c})
  else()
    message(STATUS "capillary: component ${_c} not built, its packaging consumer skipped")
  endif()
endforeach()

if(CAPILLARY_INSTALL)
  add_test(NAME package_consumers:install
           COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${_prefix} --component Unspecified)
  set_tests_properties(package_consumers:install PROPERTIES FIXTURES_SETUP capillary_consumers_prefix)

  string(REPLACE ";" "," _components_arg "${_components}")  # a list through ctest: commas
  add_test(NAME package_consumers:find_package_every_component
    COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test ${_src}/find_package_all ${_out}/find_package_all ${_gen}
            --build-options -DCMAKE_PREFIX_PATH=${_prefix} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
                            -DCAPILLARY_COMPONENTS=${_components_arg} -DCMAKE_BUILD_TYPE=Release
            --test-command ${CMAKE_CTEST_COMMAND} --output-on-failure)
  set_tests_properties(package_consumers:find_package_every_component PROPERTIES
                       FIXTURES_REQUIRED capillary_consumers_prefix TIMEOUT 900)

  add_test(NAME package_consumers:pkg_config_every_component
           COMMAND sh ${_src}/pkgconfig.sh ${CMAKE_CXX_COMPILER} ${_prefix} ${_src}/src ${_out}/pkgconfig ${_components})
  set_tests_properties(package_consumers:pkg_config_every_component PROPERTIES
                       FIXTURES_REQUIRED capillary_consumers_prefix TIMEOUT 900 FAIL_REGULAR_EXPRESSION "FAIL")

  # misspelt component: the message names it and lists the real ones
  add_test(NAME package_consumers:misspelt_component
           COMMAND ${CMAKE_COMMAND} -S ${_src}/find_package_component -B ${_out}/misspelt
                   -DCMAKE_PREFIX_PATH=${_prefix} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DWANT=dme)
  set_tests_properties(package_consumers:misspelt_component PROPERTIES FIXTURES_REQUIRED capillary_consumers_prefix
    PASS_REGULAR_EXPRESSION "unknown component 'dme' \\(the components are:")

  # missing component: a copy of the installed package without the meniscus targets, as an
  # installation built without GSL would be
  add_test(NAME package_consumers:missing_component_setup
           COMMAND ${CMAKE_COMMAND} -E copy_directory ${_prefix}/${CMAKE_INSTALL_DATADIR}/cmake/capillary
                   ${_out}/partial/${CMAKE_INSTALL_DATADIR}/cmake/capillary)
  set_tests_properties(package_consumers:missing_component_setup PROPERTIES
                       FIXTURES_REQUIRED capillary_consumers_prefix FIXTURES_SETUP capillary_partial_prefix)
  add_test(NAME package_consumers:missing_component_remove
           COMMAND ${CMAKE_COMMAND} -E remove -f
                   ${_out}/partial/${CMAKE_INSTALL_DATADIR}/cmake/capillary/capillary-meniscus-targets.cmake)
  set_tests_properties(package_consumers:missing_component_remove PROPERTIES
                       DEPENDS package_consumers:missing_component_setup FIXTURES_SETUP capillary_partial_prefix)
  add_test(NAME package_consumers:missing_component
           COMMAND ${CMAKE_COMMAND} -S ${_src}/find_package_component -B ${_out}/missing
                   -DCMAKE_PREFIX_PATH=${_out}/partial -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DWANT=units,meniscus)
  set_tests_properties(package_consumers:missing_component PROPERTIES FIXTURES_REQUIRED capillary_partial_prefix
    PASS_REGULAR_EXPRESSION "component 'meniscus' was not built")
endif()

# CITATION.cff's version is the library's (the single version source is version.hpp)
add_test(NAME package_consumers:citation_version
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${_src}/check_citation.cmake)

# -std=c++14: one #error naming C++17, for every public header (the dependencies' include
# directories so that the header would otherwise be found complete)
set(_inc ${PROJECT_SOURCE_DIR}/include)
foreach(_t Eigen3::Eigen GSL::gsl Boost::headers)
  if(TARGET ${_t})
    get_target_property(_d ${_t} INTERFACE_INCLUDE_DIRECTORIES)
    if(_d)
      list(APPEND _inc ${_d})
    endif()
  endif()
endforeach()
string(REPLACE ";" "|" _inc_arg "${_inc}")  # a list through add_test: bars
file(GLOB_RECURSE _headers RELATIVE ${PROJECT_SOURCE_DIR}/include CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/include/capillary/*.hpp)
foreach(_h IN LISTS _headers)
  add_test(NAME cxx17_required:${_h}
           COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} -DSRC=${_src}/src/cxx14.cpp -DHEADER=${_h}
                   -DINCLUDES=${_inc_arg} -P ${_src}/check_cxx14.cmake)
endforeach()
