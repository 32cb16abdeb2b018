# Tests of the study's analysis scripts (scripts/study_analysis.py: the fit of Eq. 13's form and
# the regimes; scripts/study_size.py: the size table), on synthetic CSVs whose answer is known in
# closed form: pytest through CTest, one entry per test file (study_scripts:<file>). They need
# numpy, scipy and matplotlib (scripts/install-deps.sh installs them); without them they are
# skipped here with a message.
find_program(CAPILLARY_SCRIPTS_PYTHON NAMES python3 HINTS /usr/bin)
if(NOT CAPILLARY_SCRIPTS_PYTHON)
  message(STATUS "capillary: python3 not found; tests/study_scripts skipped")
  return()
endif()
execute_process(COMMAND ${CAPILLARY_SCRIPTS_PYTHON} -c "import pytest, numpy, scipy, matplotlib"
                RESULT_VARIABLE _capillary_scripts_rc OUTPUT_QUIET ERROR_QUIET)
if(NOT _capillary_scripts_rc EQUAL 0)
  message(STATUS "capillary: pytest, numpy, scipy or matplotlib not found for ${CAPILLARY_SCRIPTS_PYTHON}; tests/study_scripts skipped")
  return()
endif()
file(GLOB _capillary_script_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(_f IN LISTS _capillary_script_tests)
  get_filename_component(_name ${_f} NAME_WE)
  add_test(NAME study_scripts:${_name}
           COMMAND ${CAPILLARY_SCRIPTS_PYTHON} ${PROJECT_SOURCE_DIR}/tests/python/run_pytest.py ${_f})
  set_tests_properties(study_scripts:${_name} PROPERTIES TIMEOUT 120
    ENVIRONMENT "CAPILLARY_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg")
endforeach()
