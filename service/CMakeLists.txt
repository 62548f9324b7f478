# radbias-service: configuration, DDS entities, and the thread that drives the
# core's OnlineEstimator (architecture.md).
find_package(spdlog REQUIRED)
find_package(Threads REQUIRED)
# /metrics and /healthz: Debian's cpp-httplib (libcpp-httplib-dev).
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)

add_library(radbias_service_lib
  src/service_config.cpp
  src/estimator_service.cpp
  src/live_view.cpp
  src/metrics.cpp)
target_include_directories(radbias_service_lib PUBLIC src)
# tinyxml2 (Fast DDS's own XML parser): the configuration checks its participant profile.
target_link_libraries(radbias_service_lib PUBLIC radbias_idl radbias_io spdlog::spdlog
                                                 Threads::Threads tinyxml2
                                                 nlohmann_json::nlohmann_json
                                          PRIVATE PkgConfig::HTTPLIB)
# Its snapshot part (src/feed_state.h) uses the estimator's field list, an
# internal of the core (core/internal/radbias/online_state.h).
target_link_libraries(radbias_service_lib PUBLIC radbias_core_internal)

add_executable(radbias-service src/main.cpp)
target_link_libraries(radbias-service PRIVATE radbias_service_lib radbias_command_line)
# Installed by cmake/install.cmake.

# The live view's page (service/web/), found as the QoS profiles are: in the
# nearest share/radbias above the executable (bus.h, share_path). Installed
# to <prefix>/share/radbias/web by cmake/install.cmake; in this build tree
# this link makes <build>/share/radbias/web the source's files, so that an
# edited page shows at the next reload.
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/share/radbias)
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/web ${PROJECT_BINARY_DIR}/share/radbias/web
  COPY_ON_ERROR SYMBOLIC)
