# Tests of the study's analysis scripts (scripts/study_analysis.py: the fit of Eq. 13's form and
# the regimes; scripts/study_size.py: the size table; scripts/study_bo_profiles.py: the core
# heights), on synthetic CSVs and run directories whose answer is known in
# closed form: pytest through CTest, one entry per test file (study_scripts:<file>). They need
# numpy, scipy and matplotlib (scripts/install-deps.sh installs them); without them they are
# skipped here with a message.
find_program(CAPILLARY_SCRIPTS_PYTHON NAMES python3 HINTS /usr/bin)
if(NOT CAPILLARY_SCRIPTS_PYTHON)
  message(STATUS "capillary: python3 not found; tests/study_scripts skipped")
  return()
endif()
capillary_add_pytest_tests(study_scripts PYTHON ${CAPILLARY_SCRIPTS_PYTHON} MODULES pytest numpy scipy matplotlib
  TIMEOUT 120 ENVIRONMENT "CAPILLARY_SOURCE_DIR=${PROJECT_SOURCE_DIR}" PYTHONDONTWRITEBYTECODE=1 MPLBACKEND=Agg)
