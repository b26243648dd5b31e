# Flight controller core (no DDS): cascaded position/velocity/attitude/rate control for the
# rotor-borne, transition and wing-borne phases, mission sequencing, airframe aero estimate.
vtol_library(vtol_control
  SOURCES
    src/air_velocity.cpp
    src/airframe_aero_estimate.cpp
    src/attitude_controller.cpp
    src/controller_config.cpp
    src/controller_io.cpp
    src/flight_controller.cpp
    src/wind_estimate.cpp
    src/l1_guidance.cpp
    src/mission.cpp
    src/mission_progress.cpp
    src/controller_memory.cpp
    src/mission_tracker.cpp
    src/navigation_filter.cpp
    src/attitude_filter.cpp
    src/latency_predictor.cpp
    src/rotation.cpp
    src/sensor_estimate.cpp
    src/rotor_borne_law.cpp
    src/sensor_check.cpp
    src/thrust_vector.cpp
    src/tilt_schedule.cpp
    src/total_energy_controller.cpp
    src/velocity_controller.cpp
    src/wing_borne_law.cpp
  DEPS vtol_vehicle vtol_sensing vtol_common_config Eigen3::Eigen)

# Per-step cost of the controller, beside the bare attitude loop (tools/bench.d/control.sh).
vtol_benchmark(vtol_control_bench
  SOURCES bench/bench_flight_controller.cpp
  DEPS vtol_control)

# DDS node and process.
add_library(vtol_control_node STATIC node/controller_node.cpp)
target_include_directories(vtol_control_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/node)
target_link_libraries(vtol_control_node PUBLIC vtol_control vtol_sensing_messages vtol_common_dds)
vtol_warnings(vtol_control_node)
vtol_executable(vtol-controller SOURCES node/main.cpp DEPS vtol_control_node vtol_common_util)
