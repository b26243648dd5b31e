# Plant physics, actuator dynamics, aerodynamics, trim and vehicle consistency, config.
vtol_gtest(vtol_sim_tests
  SOURCES
    actuator_dynamics_test.cpp
    aerodynamics_test.cpp
    plant_physics_test.cpp
    plant_contact_test.cpp
    plant_inputs_test.cpp
    scenario_config_test.cpp
    vehicle_consistency_test.cpp
    wind_test.cpp
  DEPS vtol_sim
  LABELS sim
  TIMEOUT 120)
