# Runs one fuzz target for a bounded time (ctest's Fuzz.* tests, fuzz_tests.cmake):
#   cmake -DFUZZER=... -DCORPUS=... -DSCRATCH=... -DSECONDS=... [-DDICT=...] -P run_fuzz.cmake
# The repository's corpus is only read: libFuzzer writes new inputs to the
# first directory it is given, here a fresh scratch directory of the build.
foreach(variable FUZZER CORPUS SCRATCH SECONDS)
  if(NOT DEFINED ${variable})
    message(FATAL_ERROR "run_fuzz.cmake: -D${variable}=... is required")
  endif()
endforeach()
file(REMOVE_RECURSE ${SCRATCH})
file(MAKE_DIRECTORY ${SCRATCH}/corpus ${SCRATCH}/artifacts)
set(options -max_total_time=${SECONDS} -rss_limit_mb=2048 -timeout=10 -print_final_stats=1
  -artifact_prefix=${SCRATCH}/artifacts/)
if(DEFINED DICT AND EXISTS ${DICT})
  list(APPEND options -dict=${DICT})
endif()
execute_process(COMMAND ${FUZZER} ${options} ${SCRATCH}/corpus ${CORPUS} RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  file(GLOB found ${SCRATCH}/artifacts/*)
  message(FATAL_ERROR "${FUZZER} failed (${result}) on ${found}; reproduce with: ${FUZZER} <that file>")
endif()
