# Fault identification: actuator feedback and model-based wrench residuals -> the identified
# fault set (which actuator, loss or lock, at what value). vtol_identification is the
# DDS-free core; node/ the DDS shell and the vtol-identifier process.
vtol_library(vtol_identification
  SOURCES
    src/identification_config.cpp
    src/actuator_lag.cpp
    src/feedback_monitor.cpp
    src/wrench_residual.cpp
    src/residual_trigger.cpp
    src/signature_fit.cpp
    src/fault_identifier.cpp
  DEPS vtol_vehicle vtol_sensing vtol_control vtol_common_config Eigen3::Eigen)
