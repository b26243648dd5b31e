# Sensor models and commanded/measured pairing.
vtol_gtest(vtol_sensing_tests
  SOURCES
    sensor_model_test.cpp
    signal_pairing_test.cpp
    airspeed_filter_test.cpp
  DEPS vtol_sensing
  LABELS sensing
  TIMEOUT 60)

# vtol-sensing as a process, this test playing the plant and the controller.
vtol_gtest(vtol_sensing_node_tests
  SOURCES sensing_node_test.cpp
  DEPS vtol_plant_truth_messages vtol_common_dds vtol_test_support
  LABELS sensing integration
  TIMEOUT 60)
add_dependencies(vtol_sensing_node_tests vtol-sensing)
