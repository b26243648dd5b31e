# Flight controller tests: unit tests of the laws and closed-loop tests against a test-only
# ideal rigid-body plant (ideal allocation) with a simple wing.
vtol_gtest(vtol_control_tests
  SOURCES
    ideal_plant.cpp
    closed_loop.cpp
    test_hover.cpp
    test_lost_samples.cpp
    test_command_latency.cpp
    test_cruise.cpp
    test_mission.cpp
    test_attitude.cpp
    test_input_rejection.cpp
    test_mission_parse.cpp
    test_mission_progress.cpp
    test_controller_memory.cpp
    test_controller_config.cpp
    test_aero_estimate.cpp
    test_air_velocity.cpp
    test_control_laws.cpp
    test_attitude_filter.cpp
  DEPS vtol_control
  LABELS control
  TIMEOUT 120)

vtol_gtest(vtol_controller_node_tests
  SOURCES test_controller_node.cpp
  DEPS vtol_common_dds vtol_test_support
  LABELS control integration
  TIMEOUT 90)
add_dependencies(vtol_controller_node_tests vtol-controller)
