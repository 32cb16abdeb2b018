# libFuzzer harnesses of the parsers of user files (tests/README.md, "Fuzzing"): each
# tests/fuzz/<name>.fuzz.cpp is an executable fuzz_<name>, built with
# -fsanitize=fuzzer,address,undefined, and the CTest entry fuzz:<name> runs it for a fixed
# number of inputs from its seed corpus corpus/<name>/. Needs Clang (CAPILLARY_FUZZ, on by
# default with Clang); scripts/fuzz.sh runs them for longer.
if(NOT CAPILLARY_FUZZ)
  message(STATUS "capillary: fuzz harnesses OFF (CAPILLARY_FUZZ; libFuzzer needs Clang, the C++ compiler is "
                 "${CMAKE_CXX_COMPILER_ID})")
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "capillary: CAPILLARY_FUZZ=ON needs Clang (libFuzzer); the C++ compiler is "
                      "${CMAKE_CXX_COMPILER_ID}. Configure with -DCMAKE_CXX_COMPILER=clang++ or -DCAPILLARY_FUZZ=OFF")
endif()

# -O1 -g1: what libFuzzer's and ASan's documentation use; line tables for the reports, and a
# short compile (the harnesses build in the CI's sanitizer build too). The last -O wins.
set(_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -O1 -g1)

# Inputs per CTest run, chosen so that each takes about 10-20 s of one core (docs in
# README.md): a fixed count and seed (-runs, -seed) make the run the same on every machine,
# so the test passes or fails for the code, not for the machine's load.
set(_fuzz_runs_quantity 20000)
set(_fuzz_runs_csv 10000)
set(_fuzz_runs_lammps_data 20000)
set(_fuzz_runs_checkpoint 2000)

# capillary_add_fuzzer(<name> LIBS ... [SEEDS_FROM <target>])
function(capillary_add_fuzzer name)
  cmake_parse_arguments(ARG "" "SEEDS_FROM" "LIBS" ${ARGN})
  add_executable(fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.fuzz.cpp)
  target_link_libraries(fuzz_${name} PRIVATE capillary::capillary capillary_project_flags ${ARG_LIBS})
  target_compile_features(fuzz_${name} PRIVATE cxx_std_17)
  target_compile_options(fuzz_${name} PRIVATE ${_fuzz_flags})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  set(_seedgen "")
  if(ARG_SEEDS_FROM)
    set(_seedgen $<TARGET_FILE:${ARG_SEEDS_FROM}>)
  endif()
  add_test(NAME fuzz:${name}
           COMMAND ${CMAKE_COMMAND} -DHARNESS=$<TARGET_FILE:fuzz_${name}>
                   -DCORPUS=${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
                   -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/scratch_${name}
                   -DRUNS=${_fuzz_runs_${name}} -DSEEDGEN=${_seedgen}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
  set_tests_properties(fuzz:${name} PROPERTIES TIMEOUT 300 ENVIRONMENT "OMP_NUM_THREADS=1")
endfunction()

set(_cli ${PROJECT_SOURCE_DIR}/examples/cli)
capillary_add_fuzzer(quantity)
target_include_directories(fuzz_quantity PRIVATE ${_cli})
capillary_add_fuzzer(lammps_data)
target_include_directories(fuzz_lammps_data PRIVATE ${_cli})
if(TARGET capillary::dem)
  capillary_add_fuzzer(csv LIBS capillary::dem)
  target_include_directories(fuzz_csv PRIVATE ${_cli})

  # The checkpoint seeds are real checkpoints of this build (the format is native byte order
  # and layout): make_checkpoint_seeds writes fresh ones before each run, next to the committed
  # ones (written by the same program, kept for scripts/fuzz.sh and for a reader's example).
  add_executable(fuzz_make_checkpoint_seeds ${CMAKE_CURRENT_SOURCE_DIR}/make_checkpoint_seeds.cpp)
  target_link_libraries(fuzz_make_checkpoint_seeds PRIVATE capillary_dem_default capillary_project_flags)
  target_include_directories(fuzz_make_checkpoint_seeds PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_features(fuzz_make_checkpoint_seeds PRIVATE cxx_std_17)
  capillary_add_fuzzer(checkpoint LIBS capillary::dem SEEDS_FROM fuzz_make_checkpoint_seeds)
else()
  message(STATUS "capillary: component dem not available, fuzz harnesses csv and checkpoint skipped")
endif()
message(STATUS "capillary: fuzz harnesses ON (tests/fuzz, CTest fuzz:<name>; scripts/fuzz.sh for long runs)")
