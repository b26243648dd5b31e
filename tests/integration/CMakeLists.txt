# Multi-process and multi-host tests that span components.
vtol_gtest(test_hil_partition
  SOURCES test_hil_partition.cpp
  DEPS vtol_test_support
  LABELS common integration
  TIMEOUT 120)
add_dependencies(test_hil_partition vtol-bus-peer)

vtol_gtest(test_allocator_node
  SOURCES test_allocator_node.cpp
  DEPS vtol_common_dds vtol_vehicle vtol_test_support
  LABELS allocation integration
  TIMEOUT 120)
add_dependencies(test_allocator_node vtol-allocator)
