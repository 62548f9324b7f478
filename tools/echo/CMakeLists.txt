add_executable(radbias-echo main.cpp)
target_link_libraries(radbias-echo PRIVATE radbias_idl radbias_io nlohmann_json::nlohmann_json
                                           radbias_command_line)
