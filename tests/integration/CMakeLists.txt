# Multi-process and multi-host tests that span components.
vtol_gtest(test_hil_partition
  SOURCES test_hil_partition.cpp
  DEPS vtol_test_support
  LABELS common integration
  TIMEOUT 120)
add_dependencies(test_hil_partition vtol-bus-peer)

vtol_gtest(test_allocator_node
  SOURCES test_allocator_node.cpp
  DEPS vtol_common_dds vtol_vehicle vtol_test_support
  LABELS allocation integration
  TIMEOUT 120)
add_dependencies(test_allocator_node vtol-allocator)

if(VTOL_BUILD_SIM)
  vtol_gtest(test_main_job
    SOURCES test_main_job.cpp
    DEPS vtol_test_support
    LABELS control integration
    TIMEOUT 900)
  add_dependencies(test_main_job vtol-plant vtol-sensing vtol-controller vtol-allocator vtol-scenario vtol-identifier vtol-detector vtol-topic)
  # The realtime run paces on the wall clock: alone on the machine, not beside a lockstep
  # run that takes every core it can (set after discovery, as the labels are).
  set(serial_script ${CMAKE_CURRENT_BINARY_DIR}/test_main_job_serial.cmake)
  file(WRITE ${serial_script}
    "foreach(realtime MainJob.PacedOnTheWallClockTheStackKeepsFlying MainJob.AnAllocatorKilledInFlightIsJudgedToThePlantsEnd)\n"
    "  list(FIND test_main_job_TESTS \${realtime} realtime_index)\n"
    "  if(realtime_index GREATER -1)\n"
    "    set_tests_properties(\${realtime} PROPERTIES RUN_SERIAL TRUE)\n"
    "  endif()\n"
    "endforeach()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${serial_script})

  # Every scenario of config/scenarios/ through run.sh, compared step by step with the
  # in-process loop: one test per scenario and knowledge, ~10-60 s each.
  vtol_gtest(test_scenarios_as_processes
    SOURCES test_scenarios_as_processes.cpp
    DEPS vtol_test_support vtol_scenario_loop
    LABELS scenario integration
    TIMEOUT 900)
  add_dependencies(test_scenarios_as_processes vtol-plant vtol-sensing vtol-controller vtol-allocator vtol-scenario vtol-identifier vtol-detector vtol-topic)

  vtol_gtest(test_deploy_files
    SOURCES test_deploy_files.cpp
    DEPS vtol_test_support vtol_scenario
    LABELS scenario integration
    TIMEOUT 120)
  add_dependencies(test_deploy_files vtol-scenario vtol-detector)

  # tools/matrix.sh on two of its cases (two hover runs of the in-process loop): ~10-25 s, the
  # timeout for a machine loaded several times over.
  vtol_gtest(test_matrix_tool
    SOURCES test_matrix_tool.cpp
    DEPS vtol_test_support
    LABELS scenario integration
    TIMEOUT 300)
  add_dependencies(test_matrix_tool vtol-scenario-loop)
endif()

vtol_gtest(test_identifier_node
  SOURCES test_identifier_node.cpp
  DEPS vtol_common_dds vtol_vehicle vtol_test_support
  LABELS identification integration
  TIMEOUT 120)
add_dependencies(test_identifier_node vtol-identifier)
