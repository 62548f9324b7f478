# Google Benchmark of the core; built by the normal build, run by hand:
#   ./build/tests/bench/core_benchmark   (see docs/performance.md)
# Optional: without Google Benchmark (libbenchmark-dev) it is not built.
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "core_benchmark: off (Google Benchmark not found; deploy/install-deps.sh "
    "installs libbenchmark-dev)")
  return()
endif()
add_executable(core_benchmark core_benchmark.cpp)
target_link_libraries(core_benchmark PRIVATE radbias_core radbias_core_internal radbias_io
                      benchmark::benchmark)
# The national cases read scenarios/ from the source tree.
target_compile_definitions(core_benchmark PRIVATE RADBIAS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
