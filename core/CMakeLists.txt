# radbias_core: the method, pure computation (Eigen, GeographicLib), no I/O.
add_library(radbias_core
  src/geodesy.cpp
  src/measurement.cpp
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
  src/online_estimator.cpp
  src/trajectory.cpp
  src/ml_estimator.cpp
  src/ml_window.cpp
  src/bound.cpp
  src/monte_carlo.cpp
  src/adsb.cpp
)
find_package(Threads REQUIRED)  # the offline estimator streams observations on two threads
target_include_directories(radbias_core PUBLIC include ${GEOGRAPHICLIB_INCLUDE_DIR})
target_link_libraries(radbias_core PUBLIC Eigen3::Eigen ${GEOGRAPHICLIB_LIBRARY}
                      PRIVATE Threads::Threads)

# radbias_io: readers and writers of the project's files; the math never includes it.
add_library(radbias_io
  io/src/plots_csv.cpp
  io/src/adsb_csv.cpp
  io/src/sites_yaml.cpp
  io/src/scenario_yaml.cpp
  io/src/json_output.cpp
  io/src/dataset.cpp
  io/src/estimate_json.cpp
  io/src/snapshot.cpp
)
target_include_directories(radbias_io PUBLIC io/include)
target_link_libraries(radbias_io PUBLIC radbias_core yaml-cpp nlohmann_json::nlohmann_json)
