# Per-pair anomaly detection. vtol_detection is the DDS-free core (RLS, ARX, Z-score, pair
# detector, detector bank fed one SignalFrame at a time); vtol_detection_config turns
# config/detection/*.yaml into the core's plain structs; vtol_detection_node is the DDS shell
# (SignalFrame topic conversion, the node) and vtol-detector the process hosting it.
vtol_library(vtol_detection
  SOURCES
    src/recursive_least_squares.cpp
    src/arx_model.cpp
    src/zscore_monitor.cpp
    src/effectiveness_estimator.cpp
    src/pair_detector.cpp
    src/detector_bank.cpp
    src/rate_limited_bank.cpp
  DEPS vtol_common_types Eigen3::Eigen)

vtol_library(vtol_detection_config
  SOURCES src/detection_config.cpp src/detector_processes.cpp
  DEPS vtol_detection vtol_common_config)

add_subdirectory(node)

vtol_benchmark(detection_benchmark
  SOURCES bench/rls_benchmark.cpp bench/bank_benchmark.cpp
  DEPS vtol_detection vtol_detection_config)
