# radbias-throughput: end-to-end throughput of radbias-service through DDS.
add_executable(radbias-throughput main.cpp args.cpp bench.cpp listeners.cpp process_usage.cpp
                                  report.cpp steps.cpp traffic.cpp metrics_scraper.cpp)
# cpp-httplib (found by service/) reads the service's /metrics (--http-port).
target_link_libraries(radbias-throughput PRIVATE radbias_idl radbias_io nlohmann_json::nlohmann_json
                                                 radbias_command_line PkgConfig::HTTPLIB)
# The service it starts by default is found beside it (args.cpp): no path is
# compiled in; it must be built first for the build tree's layout.
add_dependencies(radbias-throughput radbias-service)
