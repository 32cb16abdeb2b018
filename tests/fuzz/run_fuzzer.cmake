# One CTest run of a libFuzzer harness: cmake -DHARNESS=... -DCORPUS=... -DSCRATCH=... -DRUNS=N
# [-DSEEDGEN=prog] -P run_fuzzer.cmake. The committed corpus is read only: libFuzzer writes the
# inputs it finds into the first directory given, the scratch directory (emptied first), and a
# crashing input into SCRATCH/crash-* (its path is in the output). SEEDGEN, if given, writes
# extra seeds into the scratch directory first.
file(REMOVE_RECURSE ${SCRATCH})
file(MAKE_DIRECTORY ${SCRATCH}/corpus ${SCRATCH}/artifacts)
if(SEEDGEN)
  execute_process(COMMAND ${SEEDGEN} ${SCRATCH}/corpus RESULT_VARIABLE _rc)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "seed generator ${SEEDGEN} failed: ${_rc}")
  endif()
endif()
execute_process(COMMAND ${HARNESS} -runs=${RUNS} -seed=1 -max_total_time=240 -timeout=10 -rss_limit_mb=2048
                        -print_final_stats=1 -artifact_prefix=${SCRATCH}/artifacts/
                        ${SCRATCH}/corpus ${CORPUS}
                RESULT_VARIABLE _rc)
if(NOT _rc EQUAL 0)
  file(GLOB _found ${SCRATCH}/artifacts/*)
  message(FATAL_ERROR "fuzzer ${HARNESS} failed (exit ${_rc}); input(s): ${_found}")
endif()
