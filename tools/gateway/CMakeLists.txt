find_package(Threads REQUIRED)
# The reading of gateway.yaml, apart so that its tests link it
# (tests/tools/gateway/gateway_config_test.cpp).
add_library(radbias_gateway_config STATIC gateway_config.cpp)
target_include_directories(radbias_gateway_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(radbias_gateway_config PUBLIC radbias_idl radbias_io radbias_asterix
                                                    CLI11::CLI11)
# The CAT063 output, apart so that its tests link it
# (tests/tools/gateway/cat063_pacing_test.cpp).
add_library(radbias_gateway_cat063 STATIC cat063_forwarder.cpp)
target_include_directories(radbias_gateway_cat063 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(radbias_gateway_cat063 PUBLIC radbias_idl radbias_io radbias_asterix
                                                    Threads::Threads)
# The filter of redundant copies, apart so that its tests link it
# (tests/tools/gateway/redundant_copies_test.cpp).
add_library(radbias_gateway_copies STATIC redundant_copies.cpp)
target_include_directories(radbias_gateway_copies PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
add_executable(radbias-gateway main.cpp)
target_link_libraries(radbias-gateway PRIVATE radbias_gateway_config radbias_gateway_cat063
                                              radbias_gateway_copies
                                              radbias_idl radbias_io
                                              radbias_asterix yaml-cpp radbias_command_line
                                              Threads::Threads)
