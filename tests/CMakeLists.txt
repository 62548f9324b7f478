include(GoogleTest)

# A test's own code is built at -O1 in a Release build: a quarter less
# compile time than -O3 for drivers whose work is in the libraries they
# test, which keep the build's flags (the benchmarks keep them too).
function(radbias_test_optimisation name)
  target_compile_options(${name} PRIVATE $<$<CONFIG:Release>:-O1>)
endfunction()

# One executable per test file; tests run from the source root so that they
# find scenarios/ and samples/ by relative path.
function(radbias_test name)
  add_executable(${name} ${ARGN})
  radbias_test_optimisation(${name})
  target_link_libraries(${name} PRIVATE radbias_io radbias_core_internal GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    RADBIAS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    RADBIAS_CLI="$<TARGET_FILE:radbias>")
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

file(GLOB core_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*_test.cpp)
file(GLOB io_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/io/*_test.cpp)
file(GLOB tools_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tools/*_test.cpp)
file(GLOB asterix_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/asterix/*_test.cpp)
foreach(src IN LISTS core_tests io_tests tools_tests asterix_tests)
  get_filename_component(name ${src} NAME_WE)
  radbias_test(${name} ${src})
endforeach()
foreach(src IN LISTS tools_tests)
  get_filename_component(name ${src} NAME_WE)
  add_dependencies(${name} radbias)
endforeach()
foreach(src IN LISTS asterix_tests)
  get_filename_component(name ${src} NAME_WE)
  target_link_libraries(${name} PRIVATE radbias_asterix)
endforeach()
# command_line_cli_test checks --version against the project's version.
target_compile_definitions(command_line_cli_test PRIVATE RADBIAS_VERSION="${PROJECT_VERSION}")
# lint_test runs clang-tidy on the build's compile_commands.json.
target_compile_definitions(lint_test PRIVATE RADBIAS_BUILD_DIR="${PROJECT_BINARY_DIR}")
# decode_adsb_cli_test writes its capture with the asterix library.
target_link_libraries(decode_adsb_cli_test PRIVATE radbias_asterix)
# decode_cat063_cli_test writes its capture of CAT063 with the asterix library.
target_link_libraries(decode_cat063_cli_test PRIVATE radbias_asterix)
# simulate_adsb_cli_test reads the capture back with it.
target_link_libraries(simulate_adsb_cli_test PRIVATE radbias_asterix)
# ml_segment_test and banded_cholesky_test check the ml internals of
# core/src/ml_segment.h and core/src/banded_cholesky.h.
target_include_directories(ml_segment_test PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
target_include_directories(banded_cholesky_test PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
add_subdirectory(bench)
if(RADBIAS_WITH_DDS)
  # idl/: the wire conversions of the DDS types, without DDS traffic.
  file(GLOB idl_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/idl/*_test.cpp)
  foreach(src IN LISTS idl_tests)
    get_filename_component(name ${src} NAME_WE)
    radbias_test(${name} ${src})
    target_link_libraries(${name} PRIVATE radbias_idl)
  endforeach()
  # tools/gateway/: the reading of gateway.yaml.
  radbias_test(gateway_config_test ${CMAKE_CURRENT_SOURCE_DIR}/tools/gateway/gateway_config_test.cpp)
  target_link_libraries(gateway_config_test PRIVATE radbias_gateway_config)
  # tools/gateway/: when and what the CAT063 output sends.
  radbias_test(cat063_pacing_test ${CMAKE_CURRENT_SOURCE_DIR}/tools/gateway/cat063_pacing_test.cpp)
  target_link_libraries(cat063_pacing_test PRIVATE radbias_gateway_cat063)
  # tools/gateway/: the redundant copies dropped.
  radbias_test(redundant_copies_test
               ${CMAKE_CURRENT_SOURCE_DIR}/tools/gateway/redundant_copies_test.cpp)
  target_link_libraries(redundant_copies_test PRIVATE radbias_gateway_copies)
  add_subdirectory(interop)
  add_subdirectory(service)
endif()
add_subdirectory(packaging)
include(${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_tests.cmake)
