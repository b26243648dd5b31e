# Scenarios: definitions (config/scenarios/*.yaml), the failure knowledge they derive from
# their sim files (read by the plant's own DART-free reader, vtol_sim_scenario), and the
# judge. DDS-free and plant-free, so the scenario process links it without DART.
vtol_library(vtol_scenario
  SOURCES
    src/scenario_definition.cpp
    src/fault_schedule.cpp
    src/planned_path.cpp
    src/scenario_judge.cpp
    src/pipeline_record.cpp
    src/command_quality.cpp
    src/restart_record.cpp
  DEPS vtol_sim_scenario vtol_control vtol_vehicle vtol_plant_truth vtol_common_config vtol_common_util Eigen3::Eigen)

# The whole control path in one process (plant -> sensing -> controller -> allocator), for
# tuning, tests and vtol-scenario-loop. Needs the plant.
if(VTOL_BUILD_SIM)
  vtol_library(vtol_scenario_loop
    SOURCES
      src/scenario_setup.cpp
      src/closed_loop.cpp
      src/trace_csv.cpp
    DEPS vtol_scenario vtol_sim vtol_sensing vtol_allocation vtol_identification vtol_detection_config)
  vtol_executable(vtol-scenario-loop
    SOURCES src/loop_main.cpp
    DEPS vtol_scenario_loop vtol_common_util vtol_fast_malloc)
endif()

add_subdirectory(node)
