# Scenario tests: definitions and their failure knowledge, the planned path and the judge on
# hand-made flights (no plant), then every scenario flown in-process with the DART plant in
# known and unaware mode (with the plant only). Label: scenario.
vtol_gtest(vtol_scenario_tests
  SOURCES
    definition_test.cpp
    planned_path_test.cpp
    judge_test.cpp
    pipeline_record_test.cpp
    command_quality_test.cpp
    restart_record_test.cpp
    control_fixes_test.cpp
  DEPS vtol_scenario vtol_control
  LABELS scenario
  TIMEOUT 60)

if(VTOL_BUILD_SIM)
  # One closed-loop run per test (tens of simulated seconds through Ipopt): ~5-40 s each.
  vtol_gtest(vtol_scenario_flight_tests
    SOURCES flight_test.cpp
    DEPS vtol_scenario_loop
    LABELS scenario
    TIMEOUT 400)
endif()
