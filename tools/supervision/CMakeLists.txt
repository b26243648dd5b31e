# deploy/run.sh's restart policy: the reader (vtol_supervision) and the tool that prints it.
vtol_library(vtol_supervision
  SOURCES src/restart_policy.cpp
  DEPS vtol_common_config)
vtol_executable(vtol-supervision
  SOURCES main.cpp
  DEPS vtol_supervision vtol_common_util)
