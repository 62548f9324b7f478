# radbias-service: configuration, DDS entities, and the thread that drives the
# core's OnlineEstimator (architecture.md).
find_package(spdlog REQUIRED)
find_package(Threads REQUIRED)

add_library(radbias_service_lib
  src/service_config.cpp
  src/estimator_service.cpp)
target_include_directories(radbias_service_lib PUBLIC src)
target_link_libraries(radbias_service_lib PUBLIC radbias_idl radbias_io spdlog::spdlog
                                                 Threads::Threads)

add_executable(radbias-service src/main.cpp)
target_link_libraries(radbias-service PRIVATE radbias_service_lib CLI11::CLI11)
# Installed by cmake/install.cmake.
