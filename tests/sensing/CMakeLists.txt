# Sensor models and commanded/measured pairing.
vtol_gtest(vtol_sensing_tests
  SOURCES
    sensor_model_test.cpp
    signal_pairing_test.cpp
  DEPS vtol_sensing
  LABELS sensing
  TIMEOUT 60)
