# Multi-process and multi-host tests that span components.
vtol_gtest(test_hil_partition
  SOURCES test_hil_partition.cpp
  DEPS vtol_test_support
  LABELS common integration
  TIMEOUT 120)
add_dependencies(test_hil_partition vtol-bus-peer)
