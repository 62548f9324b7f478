# A project outside radbias that uses the installed library, as any
# downstream project would (README.md, "Install, package and use as a
# library"); tests/packaging/downstream_test.cmake builds it against an
# install of this build.
cmake_minimum_required(VERSION 3.22)
project(radbias_downstream LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(radbias 0.1 REQUIRED)

add_executable(estimate_sample main.cpp)
target_link_libraries(estimate_sample PRIVATE radbias::io radbias::core)
