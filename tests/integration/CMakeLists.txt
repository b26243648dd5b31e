# Multi-process and multi-host tests that span components.

# vtol_run_serial(TARGET [TEST...]): the named discovered tests of TARGET (every one when none
# is named) run alone (RUN_SERIAL), set after discovery as the labels are.
function(vtol_run_serial target)
  set(script ${CMAKE_CURRENT_BINARY_DIR}/${target}_serial.cmake)
  if(ARGN)
    string(REPLACE ";" " " names "${ARGN}")
  else()
    set(names "\${${target}_TESTS}")
  endif()
  file(WRITE ${script}
    "foreach(serial_test ${names})\n"
    "  list(FIND ${target}_TESTS \${serial_test} serial_index)\n"
    "  if(serial_index GREATER -1)\n"
    "    set_tests_properties(\${serial_test} PROPERTIES RUN_SERIAL TRUE)\n"
    "  endif()\n"
    "endforeach()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${script})
endfunction()

vtol_gtest(test_supervision_policy
  SOURCES test_supervision_policy.cpp
  DEPS vtol_supervision
  LABELS common)

vtol_gtest(test_hil_partition
  SOURCES test_hil_partition.cpp
  DEPS vtol_test_support
  LABELS common integration hil
  TIMEOUT 120)
add_dependencies(test_hil_partition vtol-bus-peer vtol-partition)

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
  add_dependencies(test_main_job vtol-plant vtol-sensing vtol-controller vtol-allocator vtol-scenario vtol-identifier vtol-detector vtol-topic vtol-supervision)
  # The realtime runs pace on the wall clock: alone on the machine, not beside a lockstep
  # run that takes every core it can.
  vtol_run_serial(test_main_job MainJob.PacedOnTheWallClockTheStackKeepsFlying MainJob.AnAllocatorKilledInFlightIsJudgedToThePlantsEnd)

  # Every scenario of config/scenarios/ through run.sh, compared step by step with the
  # in-process loop: one test per scenario and knowledge, ~10-60 s each.
  vtol_gtest(test_scenarios_as_processes
    SOURCES test_scenarios_as_processes.cpp
    DEPS vtol_test_support vtol_scenario_loop
    LABELS scenario integration
    TIMEOUT 900)
  add_dependencies(test_scenarios_as_processes vtol-plant vtol-sensing vtol-controller vtol-allocator vtol-scenario vtol-identifier vtol-detector vtol-topic vtol-supervision)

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

if(VTOL_BUILD_SIM)
  # Supervision: components killed in realtime flights and restarted by deploy/run.sh
  # (~40 s each). Realtime, so alone on the machine.
  vtol_gtest(test_restarts
    SOURCES test_restarts.cpp
    DEPS vtol_test_support
    LABELS faults integration
    TIMEOUT 300)
  add_dependencies(test_restarts vtol-plant vtol-sensing vtol-controller vtol-allocator vtol-scenario vtol-identifier vtol-detector vtol-topic vtol-supervision)
  vtol_run_serial(test_restarts)
endif()

if(VTOL_BUILD_SIM)
  # A whole flight across two network namespaces (deploy/run.sh --partition), in lockstep:
  # 145-193 s at load average 12-32, less on an idle machine. Needs root.
  vtol_gtest(test_hil_flight
    SOURCES test_hil_flight.cpp
    DEPS vtol_test_support
    LABELS hil integration
    TIMEOUT 600)
  add_dependencies(test_hil_flight vtol-plant vtol-sensing vtol-controller vtol-allocator vtol-scenario vtol-identifier vtol-detector vtol-topic vtol-supervision vtol-partition)
endif()

if(VTOL_BUILD_SIM)
  # DDS Security (deploy/security/): the rogue publisher, the material, short flights
  # secured and open, and hover_motor_loss twice (~1-3 min at load, most of it).
  vtol_executable(vtol-rogue SOURCES rogue_publisher.cpp DEPS vtol_common_dds)
  vtol_gtest(test_security
    SOURCES test_security.cpp
    DEPS vtol_test_support
    LABELS security integration
    TIMEOUT 900)
  add_dependencies(test_security vtol-rogue vtol-plant vtol-sensing vtol-controller vtol-allocator vtol-scenario vtol-identifier vtol-detector vtol-topic vtol-supervision)
endif()
