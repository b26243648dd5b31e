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

# tools/plot_scenario.py's detection figure on a synthetic scenario folder the test writes
# (no build, no flight: ~5 s of CPU). Under the interpreter deploy/run.sh prefers, the one a
# Debian system gives numpy, matplotlib and yaml; exit 77 (skipped) where one is missing.
find_program(VTOL_PLOT_PYTHON python3 HINTS /usr/bin)
if(VTOL_PLOT_PYTHON)
  add_test(NAME plot_scenario.detection_figure
    COMMAND ${VTOL_PLOT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/plot_scenario_test.py
    WORKING_DIRECTORY ${VTOL_SOURCE_DIR})
  set_tests_properties(plot_scenario.detection_figure PROPERTIES LABELS scenario TIMEOUT 120 SKIP_RETURN_CODE 77)
endif()
