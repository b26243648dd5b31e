vtol_executable(vtol-topic
  SOURCES main.cpp list.cpp echo_hz.cpp record.cpp
  DEPS vtol_common_dds)
