# Vehicle description (no DDS, no physics): read once from config/vehicle/*.yaml.
vtol_library(vtol_vehicle
  SOURCES src/vehicle_description.cpp
  DEPS vtol_common_config Eigen3::Eigen)
