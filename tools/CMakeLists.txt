add_executable(radbias
  radbias/main.cpp
  radbias/simulate_command.cpp
  radbias/estimate_command.cpp
)
target_include_directories(radbias PRIVATE radbias)
target_link_libraries(radbias PRIVATE radbias_io CLI11::CLI11)
