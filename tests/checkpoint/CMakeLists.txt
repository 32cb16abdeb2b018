# Checkpoints refuse corruption: the checksum of the hollow-cylinder checkpoint (C++, every
# region of a real file) and `capillary repose --resume` on damaged copies (exit code 2).
if(TARGET capillary::dem)
  capillary_add_catch_test(checkpoint_tests SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/corruption.test.cpp
                                                   ${CMAKE_CURRENT_SOURCE_DIR}/loader.test.cpp
                           LIBS capillary_dem_default)
endif()
if(TARGET capillary_cli AND TARGET capillary::dem)
  find_program(CAPILLARY_PYTHON3 NAMES python3 HINTS /usr/bin)
  if(CAPILLARY_PYTHON3)
    add_test(NAME checkpoint:resume_refuses_corruption
             COMMAND ${CAPILLARY_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/resume_corrupt.py
                     $<TARGET_FILE:capillary_cli> ${CMAKE_CURRENT_BINARY_DIR}/resume_corrupt_work)
    set_tests_properties(checkpoint:resume_refuses_corruption PROPERTIES TIMEOUT 300)
  endif()
endif()
