# The libFuzzer targets of tests/fuzz (README.md there): built with clang as
# an external project into <build>/fuzz as part of the normal build, and run
# by ctest for a bounded time each (tests Fuzz.<target>). Included by
# tests/CMakeLists.txt.
find_program(RADBIAS_FUZZ_CXX NAMES clang++ clang++-14 clang++-15 clang++-16
  DOC "clang++ that builds the libFuzzer targets of tests/fuzz")

# clang alone is not enough: -fsanitize=fuzzer needs the compiler-rt
# libraries (Debian: libclang-rt-14-dev). Probe once by linking a target.
# Only success is cached, so that installing the libraries later is seen.
if(RADBIAS_FUZZ_CXX AND NOT RADBIAS_FUZZ_CXX_WORKS)
  set(probe_dir ${CMAKE_BINARY_DIR}/fuzz-probe)
  file(WRITE ${probe_dir}/probe.cpp
    "#include <cstddef>\n#include <cstdint>\n"
    "extern \"C\" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }\n")
  execute_process(
    COMMAND ${RADBIAS_FUZZ_CXX} -fsanitize=fuzzer,address,undefined probe.cpp -o probe
    WORKING_DIRECTORY ${probe_dir} RESULT_VARIABLE probe_result
    OUTPUT_QUIET ERROR_QUIET)
  if(probe_result EQUAL 0)
    set(RADBIAS_FUZZ_CXX_WORKS ON CACHE INTERNAL "${RADBIAS_FUZZ_CXX} links -fsanitize=fuzzer")
  endif()
endif()
if(NOT RADBIAS_FUZZ_CXX_WORKS)
  set(RADBIAS_FUZZ_CXX_WORKS OFF)
endif()

option(RADBIAS_FUZZ "Build the libFuzzer targets (tests/fuzz) and run them in ctest"
  ${RADBIAS_FUZZ_CXX_WORKS})
if(RADBIAS_FUZZ AND NOT RADBIAS_FUZZ_CXX_WORKS)
  message(FATAL_ERROR "RADBIAS_FUZZ is ON but no clang++ links -fsanitize=fuzzer "
    "(found: '${RADBIAS_FUZZ_CXX}'); install clang and libclang-rt-14-dev "
    "(deploy/install-deps.sh) or configure with -DRADBIAS_FUZZ=OFF")
endif()
if(NOT RADBIAS_FUZZ)
  message(STATUS "Fuzz tests: off (RADBIAS_FUZZ=OFF, or no clang++ that links "
    "-fsanitize=fuzzer: deploy/install-deps.sh installs clang and libclang-rt-14-dev; "
    "then configure with -DRADBIAS_FUZZ=ON)")
  return()
endif()
message(STATUS "Fuzz tests: on, built with ${RADBIAS_FUZZ_CXX} into ${CMAKE_BINARY_DIR}/fuzz")

set(RADBIAS_FUZZ_SECONDS 15 CACHE STRING "Seconds each ctest Fuzz.* test fuzzes")

include(ExternalProject)
# BUILD_ALWAYS: the inner build tracks the core sources itself, so a change in
# core/ rebuilds the targets (a no-op build takes well under a second).
ExternalProject_Add(radbias_fuzz
  SOURCE_DIR ${PROJECT_SOURCE_DIR}/tests/fuzz
  BINARY_DIR ${CMAKE_BINARY_DIR}/fuzz
  CMAKE_ARGS -DCMAKE_CXX_COMPILER=${RADBIAS_FUZZ_CXX}
  BUILD_ALWAYS ON
  INSTALL_COMMAND "")

foreach(target plots_csv sites_yaml scenario_yaml online_estimator asterix)
  set(dict "")
  if(target STREQUAL "plots_csv")
    set(dict ${PROJECT_SOURCE_DIR}/tests/fuzz/dict/plots_csv.dict)
  elseif(target MATCHES "_yaml$")
    set(dict ${PROJECT_SOURCE_DIR}/tests/fuzz/dict/yaml.dict)
  endif()
  add_test(NAME Fuzz.${target}
    COMMAND ${CMAKE_COMMAND}
      -DFUZZER=${CMAKE_BINARY_DIR}/fuzz/fuzz_${target}
      -DCORPUS=${PROJECT_SOURCE_DIR}/tests/fuzz/corpus/${target}
      -DSCRATCH=${CMAKE_BINARY_DIR}/fuzz/run/${target}
      -DSECONDS=${RADBIAS_FUZZ_SECONDS} -DDICT=${dict}
      -P ${PROJECT_SOURCE_DIR}/tests/fuzz/run_fuzz.cmake
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  # The run is bounded by -max_total_time; the timeout only catches a hang
  # of libFuzzer itself (loading the corpus, a stuck exit).
  set_tests_properties(Fuzz.${target} PROPERTIES TIMEOUT 180 LABELS fuzz)
endforeach()
