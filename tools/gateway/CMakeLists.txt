find_package(Threads REQUIRED)
add_executable(radbias-gateway main.cpp)
target_link_libraries(radbias-gateway PRIVATE radbias_idl radbias_io radbias_asterix yaml-cpp
                                              radbias_command_line Threads::Threads)
