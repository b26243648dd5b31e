# Plant physics, actuator dynamics, aerodynamics, trim and vehicle consistency, config.
vtol_gtest(vtol_sim_tests
  SOURCES
    actuator_dynamics_test.cpp
    aerodynamics_test.cpp
    command_loss_test.cpp
    plant_physics_test.cpp
    plant_contact_test.cpp
    plant_inputs_test.cpp
    scenario_config_test.cpp
    vehicle_consistency_test.cpp
    wind_test.cpp
  DEPS vtol_sim
  LABELS sim
  TIMEOUT 120)

# vtol-plant as a process, this test as its lockstep commander.
vtol_gtest(vtol_sim_process_tests
  SOURCES plant_process_test.cpp
  DEPS vtol_sim vtol_sim_lockstep_commander vtol_test_support
  LABELS sim integration
  TIMEOUT 60)
add_dependencies(vtol_sim_process_tests vtol-plant)

# vtol-plant + vtol-sensing in lockstep, recorded twice by vtol-topic; the example component in the loop.
vtol_gtest(vtol_sim_sensing_lockstep_tests
  SOURCES plant_sensing_lockstep_test.cpp
  DEPS vtol_sim vtol_sim_lockstep_commander vtol_test_support
  LABELS sim sensing integration
  TIMEOUT 60)
add_dependencies(vtol_sim_sensing_lockstep_tests vtol-plant vtol-sensing vtol-topic vtol-attitude-monitor)
