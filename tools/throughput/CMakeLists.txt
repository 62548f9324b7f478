# radbias-throughput: end-to-end throughput of radbias-service through DDS.
add_executable(radbias-throughput main.cpp)
target_link_libraries(radbias-throughput PRIVATE radbias_idl nlohmann_json::nlohmann_json
                                                 CLI11::CLI11)
# The service it starts by default is found beside it (main.cpp): no path is
# compiled in; it must be built first for the build tree's layout.
add_dependencies(radbias-throughput radbias-service)
