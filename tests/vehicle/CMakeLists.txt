# Vehicle suite: the description reader's refusals, and the flight code's effectiveness
# model against the loaded description.
vtol_gtest(vehicle_effectiveness_test
  SOURCES effectiveness_test.cpp vehicle_description_test.cpp
  DEPS vtol_vehicle
  LABELS vehicle)
