# montecarlo spreads its runs over std::thread workers.
find_package(Threads REQUIRED)
add_executable(radbias
  radbias/main.cpp
  radbias/simulate_command.cpp
  radbias/estimate_command.cpp
  radbias/montecarlo_command.cpp
  radbias/montecarlo_run.cpp
  radbias/montecarlo_report.cpp
  radbias/trace_command.cpp
  radbias/decode_command.cpp
  radbias/coldstart_command.cpp
)
target_include_directories(radbias PRIVATE radbias)
target_link_libraries(radbias PRIVATE radbias_io radbias_asterix radbias_command_line)
target_link_libraries(radbias PRIVATE Threads::Threads)
# The DDS tools (RADBIAS_WITH_DDS); the radbias command above needs no DDS.
if(RADBIAS_WITH_DDS)
  add_subdirectory(replay)
  add_subdirectory(gateway)
  add_subdirectory(echo)
  add_subdirectory(throughput)
endif()
