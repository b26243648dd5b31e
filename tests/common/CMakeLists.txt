vtol_executable(vtol-bus-peer SOURCES bus_peer.cpp DEPS vtol_common_dds)

vtol_gtest(test_common_config
  SOURCES test_config.cpp
  DEPS vtol_common_dds
  LABELS common)

vtol_gtest(test_common_state_file
  SOURCES test_state_file.cpp
  DEPS vtol_common_util
  LABELS common)

vtol_gtest(test_common_bus
  SOURCES test_bus.cpp
  DEPS vtol_common_dds vtol_test_support
  LABELS common integration
  TIMEOUT 180)
add_dependencies(test_common_bus vtol-bus-peer)

vtol_gtest(test_common_topic_tool
  SOURCES test_topic_tool.cpp
  DEPS vtol_test_support
  LABELS common integration
  TIMEOUT 120)
add_dependencies(test_common_topic_tool vtol-bus-peer vtol-topic)

vtol_gtest(test_common_component_host
  SOURCES test_component_host.cpp
  DEPS vtol_common_dds vtol_test_support
  LABELS common)

vtol_gtest(test_common_control_setpoint_message
  SOURCES test_control_setpoint_message.cpp
  DEPS vtol_common_dds
  LABELS common)

vtol_gtest(test_common_actuator_command_check
  SOURCES test_actuator_command_check.cpp
  DEPS vtol_common_dds
  LABELS common)

vtol_gtest(test_common_command_in_force
  SOURCES test_command_in_force.cpp
  DEPS vtol_common_types
  LABELS common)
