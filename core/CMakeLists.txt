# radbias_core: the method, pure computation (Eigen, GeographicLib), no I/O.
add_library(radbias_core
  src/geodesy.cpp
  src/measurement.cpp
  src/channels.cpp
  src/observation.cpp
  src/normal_equations.cpp
  src/observability.cpp
  src/solver.cpp
  src/pruning.cpp
  src/track.cpp
  src/synchroniser.cpp
  src/estimator.cpp
  src/simulator.cpp
  src/plot_admission.cpp
  src/plausibility.cpp
  src/reorder_buffer.cpp
  src/solve_schedule.cpp
  src/status_rules.cpp
  src/solved_radars.cpp
  src/wls_window.cpp
  src/online_estimator.cpp
  src/trajectory.cpp
  src/ml_estimator.cpp
  src/ml_window.cpp
  src/bound.cpp
  src/monte_carlo.cpp
  src/adsb.cpp
)
find_package(Threads REQUIRED)  # the offline estimator streams observations on two threads
target_include_directories(radbias_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(radbias_core PUBLIC Eigen3::Eigen GeographicLib::GeographicLib
                      PRIVATE Threads::Threads)
# The internals (core/internal/radbias/: the online estimator's parts and the
# test oracles) keep the include spelling of the public headers but are not
# installed; radbias_core_internal lends them to the service and the tests.
target_include_directories(radbias_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/internal)
add_library(radbias_core_internal INTERFACE)
target_include_directories(radbias_core_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/internal)
target_link_libraries(radbias_core_internal INTERFACE radbias_core)
set_target_properties(radbias_core PROPERTIES EXPORT_NAME core)
add_library(radbias::core ALIAS radbias_core)

# radbias_io: readers and writers of the project's files; the math never includes it.
add_library(radbias_io
  io/src/plots_csv.cpp
  io/src/adsb_csv.cpp
  io/src/sites_yaml.cpp
  io/src/scenario_yaml.cpp
  io/src/truth_json.cpp
  io/src/text_file.cpp
  io/src/dataset.cpp
  io/src/estimate_json.cpp
  io/src/snapshot.cpp
  io/src/memory_advice.cpp
  io/src/yaml_reader.cpp
)
target_include_directories(radbias_io PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/io/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(radbias_io PUBLIC radbias_core yaml-cpp nlohmann_json::nlohmann_json)
# The snapshot writes the estimator's state through its field list (internal/radbias/online_state.h).
target_include_directories(radbias_io PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/internal)
set_target_properties(radbias_io PROPERTIES EXPORT_NAME io)
add_library(radbias::io ALIAS radbias_io)
