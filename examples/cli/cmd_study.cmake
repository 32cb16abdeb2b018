# `capillary study` and `capillary repose` record the commit they were built from: a header
# regenerated at every build (cmake/write_commit.cmake), rewritten only when the commit changes.
set(_capillary_commit_header ${CMAKE_CURRENT_BINARY_DIR}/generated/capillary_commit.hpp)
add_custom_target(capillary_commit_stamp
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${_capillary_commit_header}
          -P ${PROJECT_SOURCE_DIR}/cmake/write_commit.cmake
  BYPRODUCTS ${_capillary_commit_header}
  COMMENT "capillary: commit stamp")
add_dependencies(capillary_cli capillary_commit_stamp)
target_include_directories(capillary_cli PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
