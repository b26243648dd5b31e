# deploy/run.sh's restart policy and partition map: the readers (vtol_supervision) and the
# tools that print them.
vtol_library(vtol_supervision
  SOURCES src/restart_policy.cpp src/partition.cpp
  DEPS vtol_common_config)
vtol_executable(vtol-supervision
  SOURCES main.cpp
  DEPS vtol_supervision vtol_common_util)
vtol_executable(vtol-partition
  SOURCES partition_main.cpp
  DEPS vtol_supervision vtol_common_util)
