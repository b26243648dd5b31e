# Shared plumbing: configuration, errors, logging, CLI, time, and the RAII layer over the
# Cyclone DDS C API. Split so DDS-free cores link only what they need.
vtol_library(vtol_common_config
  SOURCES src/config.cpp
  DEPS yaml-cpp Eigen3::Eigen)
