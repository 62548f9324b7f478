find_package(Threads REQUIRED)
# The reading of gateway.yaml, apart so that its tests link it
# (tests/tools/gateway/gateway_config_test.cpp).
add_library(radbias_gateway_config STATIC gateway_config.cpp)
target_include_directories(radbias_gateway_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(radbias_gateway_config PUBLIC radbias_idl radbias_io CLI11::CLI11)
add_executable(radbias-gateway main.cpp)
target_link_libraries(radbias-gateway PRIVATE radbias_gateway_config radbias_idl radbias_io
                                              radbias_asterix yaml-cpp radbias_command_line
                                              Threads::Threads)
