# Shared plumbing. Split so DDS-free cores link only what they need:
#   vtol_common_types   the domain types every component shares (header only, no DDS)
#   vtol_common_config  YAML config with file/line/field errors, error types (no DDS)
#   vtol_common_util    logging, flags, shutdown, config paths
#   vtol_common_dds     RAII layer over the Cyclone DDS C API, QoS catalog
add_library(vtol_common_types INTERFACE)
target_include_directories(vtol_common_types INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)

vtol_library(vtol_common_config
  SOURCES src/config.cpp
  DEPS vtol_common_types yaml-cpp Eigen3::Eigen)
vtol_library(vtol_common_util
  SOURCES src/log.cpp src/cli.cpp src/paths.cpp src/state_file.cpp
  DEPS vtol_common_config)
vtol_library(vtol_common_dds
  SOURCES src/qos.cpp src/participant.cpp src/endpoint.cpp src/waitset.cpp src/shutdown.cpp
          src/sample_format.cpp src/lockstep.cpp src/component_host.cpp src/step_trace.cpp src/idl_enums.cpp
          src/signal_frame_message.cpp src/control_setpoint_message.cpp src/actuator_command_check.cpp
  DEPS vtol_common_util vtol_idl_reflection CycloneDDS::ddsc Threads::Threads)
