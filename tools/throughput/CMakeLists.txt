# radbias-throughput: end-to-end throughput of radbias-service through DDS.
add_executable(radbias-throughput main.cpp)
target_link_libraries(radbias-throughput PRIVATE radbias_idl nlohmann_json::nlohmann_json
                                                 CLI11::CLI11)
# The service it starts by default: the one of this build.
target_compile_definitions(radbias-throughput PRIVATE
  RADBIAS_DEFAULT_SERVICE="$<TARGET_FILE:radbias-service>")
install(TARGETS radbias-throughput RUNTIME DESTINATION bin)
