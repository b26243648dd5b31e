# Allocation suite: fault handling, config, the dense LDL^T, the problem and every solver.
vtol_gtest(allocation_core_test
  SOURCES dense_ldl_test.cpp fault_set_test.cpp allocation_config_test.cpp ipopt_task_clock_test.cpp
          ipopt_option_cache_test.cpp measured_operating_point_test.cpp allocator_state_test.cpp
  DEPS vtol_allocation_scenarios vtol_test_support
  LABELS allocation)
vtol_gtest(allocation_solver_test
  SOURCES allocator_test.cpp solver_agreement_test.cpp property_test.cpp recovery_test.cpp idle_tilt_aim_test.cpp
  DEPS vtol_allocation_scenarios
  LABELS allocation
  TIMEOUT 180)
# Its own binary: it replaces the global operator new to count allocations.
vtol_gtest(allocation_no_allocation_test
  SOURCES no_allocation_test.cpp
  DEPS vtol_allocation_scenarios
  LABELS allocation)
