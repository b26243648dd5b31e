# Fault identification tests. Label: identification.
#   vtol_identification_tests         the core on synthetic signals (no plant)
#   vtol_identification_flight_tests  every Table I scenario and both nominal ones flown
#                                     in-process in identified mode (with the plant)
#   vtol_identification_hover_tests   hover failures and nominal hovers without actuator
#                                     feedback, in-process
vtol_gtest(vtol_identification_tests
  SOURCES
    config_test.cpp
    feedback_test.cpp
    signature_fit_test.cpp
    identifier_test.cpp
    alarm_evidence_test.cpp
    identifier_state_test.cpp
  DEPS vtol_identification vtol_test_support
  LABELS identification
  TIMEOUT 60)

if(VTOL_BUILD_SIM)
  # One closed-loop run per test (30-100 simulated seconds through Ipopt): ~5-15 s each.
  vtol_gtest(vtol_identification_flight_tests
    SOURCES flight_test.cpp
    DEPS vtol_scenario_loop
    LABELS identification
    TIMEOUT 300)
  # Without actuator feedback in hover: failures and nominal flights (~10 runs).
  vtol_gtest(vtol_identification_hover_tests
    SOURCES hover_flight_test.cpp
    DEPS vtol_scenario_loop
    LABELS identification
    TIMEOUT 600)
endif()
