# Fault identification: actuator feedback and model-based wrench residuals -> the identified
# fault set (which actuator, loss or lock, at what value). vtol_identification is the
# DDS-free core; node/ the DDS shell and the vtol-identifier process.
vtol_library(vtol_identification
  SOURCES
    src/identification_config.cpp
    src/feedback_monitor.cpp
    src/wrench_residual.cpp
    src/residual_trigger.cpp
    src/signature_fit.cpp
    src/alarm_evidence.cpp
    src/fault_identifier.cpp
    src/identifier_state.cpp
  DEPS vtol_vehicle vtol_sensing vtol_control vtol_common_config Eigen3::Eigen)

# DDS node and process.
add_library(vtol_identification_node STATIC node/identifier_node.cpp)
target_include_directories(vtol_identification_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/node)
target_link_libraries(vtol_identification_node PUBLIC vtol_identification vtol_sensing_messages vtol_common_dds)
vtol_warnings(vtol_identification_node)
vtol_executable(vtol-identifier SOURCES node/main.cpp DEPS vtol_identification_node vtol_common_util)

vtol_benchmark(identification_bench
  SOURCES bench/identification_bench.cpp
  DEPS vtol_identification)
