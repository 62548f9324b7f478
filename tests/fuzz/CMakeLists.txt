# libFuzzer targets over the readers and the online estimator (README.md).
# A project of its own because it needs clang (-fsanitize=fuzzer) while the
# main build uses the default compiler; the main build adds it as an external
# project (fuzz_tests.cmake). It compiles the sources of radbias_core and
# radbias_io itself so that the code under test carries coverage
# instrumentation and the sanitizers.
cmake_minimum_required(VERSION 3.22)
project(radbias_fuzz LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

get_filename_component(RADBIAS_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_library(GEOGRAPHICLIB_LIBRARY NAMES GeographicLib REQUIRED)
find_path(GEOGRAPHICLIB_INCLUDE_DIR GeographicLib/Geocentric.hpp REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# -O1 and line tables only keep the build and each execution fast while
# stacks still name file and line; the UBSan checks abort (no
# recover) so that libFuzzer records the input as a crash.
set(sanitizers address,undefined)
add_compile_options(-O1 -gline-tables-only -fno-omit-frame-pointer -fno-sanitize-recover=undefined)

file(GLOB code_under_test CONFIGURE_DEPENDS
  ${RADBIAS_ROOT}/core/src/*.cpp ${RADBIAS_ROOT}/core/io/src/*.cpp)
add_library(radbias_fuzzed STATIC ${code_under_test})
target_compile_options(radbias_fuzzed PRIVATE -fsanitize=${sanitizers})
# The dense linear algebra (solves, eigenvalues, pruning) keeps its edge
# counters but not libFuzzer's comparison tracing: traced, Eigen's loops took
# over half of each execution of fuzz_online_estimator, and the numbers they
# compare are not what the inputs steer. Everything else is fully traced.
set(numeric_kernels bound.cpp ml_estimator.cpp normal_equations.cpp observability.cpp
  pruning.cpp solver.cpp trajectory.cpp)
foreach(source IN LISTS code_under_test)
  get_filename_component(name ${source} NAME)
  if(name IN_LIST numeric_kernels)
    set_source_files_properties(${source} PROPERTIES
      COMPILE_OPTIONS "-fsanitize-coverage=inline-8bit-counters,pc-table")
  else()
    set_source_files_properties(${source} PROPERTIES COMPILE_OPTIONS "-fsanitize=fuzzer-no-link")
  endif()
endforeach()
target_include_directories(radbias_fuzzed PUBLIC
  ${RADBIAS_ROOT}/core/include ${RADBIAS_ROOT}/core/internal ${RADBIAS_ROOT}/core/io/include
  ${GEOGRAPHICLIB_INCLUDE_DIR})
target_link_libraries(radbias_fuzzed PUBLIC
  Eigen3::Eigen ${GEOGRAPHICLIB_LIBRARY} yaml-cpp nlohmann_json::nlohmann_json)

# The ASTERIX decoder, frame parser, plot conversion and encoder (not the
# pcap writer or the UDP receiver, which take no untrusted bytes).
add_library(radbias_asterix_fuzzed STATIC
  ${RADBIAS_ROOT}/asterix/src/decoder.cpp ${RADBIAS_ROOT}/asterix/src/time_of_day.cpp
  ${RADBIAS_ROOT}/asterix/src/plots.cpp ${RADBIAS_ROOT}/asterix/src/capture.cpp
  ${RADBIAS_ROOT}/asterix/src/encoder.cpp ${RADBIAS_ROOT}/asterix/src/adsb_reports.cpp
  ${RADBIAS_ROOT}/asterix/src/pcap_library.cpp)
target_compile_options(radbias_asterix_fuzzed PRIVATE -fsanitize=fuzzer-no-link,${sanitizers})
target_include_directories(radbias_asterix_fuzzed PUBLIC ${RADBIAS_ROOT}/asterix/include)
target_link_libraries(radbias_asterix_fuzzed PUBLIC radbias_fuzzed ${CMAKE_DL_LIBS})

foreach(target fuzz_plots_csv fuzz_sites_yaml fuzz_scenario_yaml fuzz_online_estimator fuzz_asterix)
  add_executable(${target} ${target}.cpp)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer,${sanitizers})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,${sanitizers})
  target_link_libraries(${target} PRIVATE radbias_fuzzed)
endforeach()
target_link_libraries(fuzz_asterix PRIVATE radbias_asterix_fuzzed)
