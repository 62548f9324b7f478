add_executable(radbias-replay main.cpp)
target_link_libraries(radbias-replay PRIVATE radbias_idl radbias_io radbias_command_line)
