add_executable(radbias-replay main.cpp)
target_link_libraries(radbias-replay PRIVATE radbias_idl radbias_io CLI11::CLI11)
