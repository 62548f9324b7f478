cmake_minimum_required(VERSION 3.22)
project(radbias VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(RADBIAS_BUILD_TESTS "Build the GoogleTest suite" ON)
# Without DDS: core, io, asterix and the radbias command (and their tests);
# no idl/, service/, DDS tools or DDS tests, and no Fast DDS needed.
option(RADBIAS_WITH_DDS "Build the DDS types, radbias-service and the DDS tools" ON)

add_compile_options(-Wall -Wextra -Wpedantic)

include(GNUInstallDirs)
# Find modules of the dependencies without a CMake package of their own
# (GeographicLib, libpcap); installed beside radbiasConfig.cmake.
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(GeographicLib REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

# Every program's --version and usage errors (tools/common/command_line.h),
# with the version above generated into radbias/version.h.
configure_file(cmake/version.h.in ${PROJECT_BINARY_DIR}/generated/radbias/version.h @ONLY)
add_library(radbias_command_line INTERFACE)
target_include_directories(radbias_command_line INTERFACE ${PROJECT_BINARY_DIR}/generated
                                                          ${PROJECT_SOURCE_DIR}/tools/common)
target_link_libraries(radbias_command_line INTERFACE CLI11::CLI11)

add_subdirectory(core)
add_subdirectory(asterix)
if(RADBIAS_WITH_DDS)
  add_subdirectory(idl)
  add_subdirectory(service)
endif()
add_subdirectory(tools)

include(cmake/install.cmake)
include(cmake/packaging.cmake)

if(RADBIAS_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
