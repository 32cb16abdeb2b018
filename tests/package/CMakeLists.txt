# Packaging tests (fmt style): small consumer projects built by CTest against the build tree,
# the install tree and the source tree (add_subdirectory).
if(NOT TARGET capillary::units)
  return()
endif()
set(_pkg ${CMAKE_CURRENT_SOURCE_DIR})
set(_out ${CMAKE_CURRENT_BINARY_DIR})
set(_gen --build-generator ${CMAKE_GENERATOR})

add_test(NAME package:find_package_build_tree
  COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test ${_pkg}/find_package ${_out}/build_tree ${_gen}
          --build-options -Dcapillary_DIR=${PROJECT_BINARY_DIR} --test-command ${CMAKE_CTEST_COMMAND} --output-on-failure)

add_test(NAME package:install
  COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${_out}/prefix --component Unspecified)
set_tests_properties(package:install PROPERTIES FIXTURES_SETUP capillary_installed)
add_test(NAME package:find_package_install_tree
  COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test ${_pkg}/find_package ${_out}/install_tree ${_gen}
          --build-options -DCMAKE_PREFIX_PATH=${_out}/prefix -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
          --test-command ${CMAKE_CTEST_COMMAND} --output-on-failure)
set_tests_properties(package:find_package_install_tree PROPERTIES FIXTURES_REQUIRED capillary_installed)

add_test(NAME package:add_subdirectory
  COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test ${_pkg}/add_subdirectory ${_out}/subdir ${_gen}
          --build-options -DCAPILLARY_SOURCE_DIR=${PROJECT_SOURCE_DIR} -DCAPILLARY_BUILD_TESTS=OFF
                          -DCAPILLARY_BUILD_BENCH=OFF -DCAPILLARY_BUILD_EXAMPLES=OFF
          --test-command ${CMAKE_CTEST_COMMAND} --output-on-failure)

# The installed CLI with the installed renderer draws a real PNG (the build tree's copy and a
# fake renderer in a fake prefix are tested in tests/cli/conventions_test.py).
find_program(CAPILLARY_PYTHON3 NAMES python3 HINTS /usr/bin)
if(TARGET capillary_cli AND CAPILLARY_PYTHON3 AND CAPILLARY_INSTALL)
  add_test(NAME package:installed_cli_draws_a_deposit_png
    COMMAND ${CAPILLARY_PYTHON3} ${_pkg}/installed_renderer.py ${_out}/prefix)
  set_tests_properties(package:installed_cli_draws_a_deposit_png PROPERTIES
    FIXTURES_REQUIRED capillary_installed TIMEOUT 300 SKIP_RETURN_CODE 77 FAIL_REGULAR_EXPRESSION "FAIL ")
endif()
