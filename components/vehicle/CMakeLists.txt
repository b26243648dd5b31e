# Vehicle description (no DDS, no physics): read once from config/vehicle/*.yaml, and the
# flight code's effectiveness and actuator-lag models built on it.
vtol_library(vtol_vehicle
  SOURCES src/vehicle_description.cpp src/effectiveness.cpp src/actuator_lag.cpp
  DEPS vtol_common_config Eigen3::Eigen)
