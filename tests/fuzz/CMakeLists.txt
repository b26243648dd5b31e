# libFuzzer targets, one per input edge (configured only with -DVTOL_FUZZ=ON and clang;
# see the top-level CMakeLists.txt and docs/DEPLOYMENT.md "Fuzzing").
#
# Each target is a CTest test labelled `fuzz` that fuzzes for VTOL_FUZZ_SECONDS from its
# seed corpus tests/fuzz/corpus/<target>/ (read only; new inputs go to the build tree) and
# fails on any crash, sanitizer report, leak, timeout or escaped exception.
set(VTOL_FUZZ_SECONDS 5 CACHE STRING "Seconds of fuzzing per target in the CTest run")

add_library(vtol_fuzz_support STATIC fuzz_support.cpp)
target_include_directories(vtol_fuzz_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vtol_fuzz_support PUBLIC vtol_vehicle vtol_idl)
target_compile_definitions(vtol_fuzz_support PRIVATE VTOL_SOURCE_DIR="${VTOL_SOURCE_DIR}")
vtol_warnings(vtol_fuzz_support)

add_custom_target(vtol_fuzz_targets)
set(fuzz_out ${CMAKE_BINARY_DIR}/fuzz)

# vtol_fuzz_target(NAME SOURCES ... DEPS ... [INCLUDES ...])
function(vtol_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;INCLUDES" ${ARGN})
  add_executable(${name} ${name}.cpp ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE vtol_fuzz_support ${ARG_DEPS})
  target_include_directories(${name} PRIVATE ${ARG_INCLUDES})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  vtol_warnings(${name})
  add_dependencies(vtol_fuzz_targets ${name})
  file(MAKE_DIRECTORY ${fuzz_out}/corpus/${name} ${fuzz_out}/artifacts)
  add_test(NAME fuzz.${name}
    COMMAND ${name} -max_total_time=${VTOL_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
            -artifact_prefix=${fuzz_out}/artifacts/${name}-
            ${fuzz_out}/corpus/${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
    WORKING_DIRECTORY ${VTOL_SOURCE_DIR})
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 300
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:abort_on_error=0;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
endfunction()

# Config and data files.
vtol_fuzz_target(fuzz_config_yaml DEPS vtol_common_config)
vtol_fuzz_target(fuzz_vehicle_description DEPS vtol_vehicle)
# The plant's scenario reader is DART-free (vtol_sim_scenario, built without the plant).
vtol_fuzz_target(fuzz_sim_scenario DEPS vtol_sim_scenario)
# The scenario reader and the mission parser alone: vtol_scenario would bring the whole
# flight controller (vtol_control) into the fuzz build for one function.
vtol_fuzz_target(fuzz_scenario_definition
  SOURCES ${VTOL_SOURCE_DIR}/components/scenario/src/scenario_definition.cpp
          ${VTOL_SOURCE_DIR}/components/scenario/src/command_quality.cpp
          ${VTOL_SOURCE_DIR}/components/control/src/mission.cpp
  INCLUDES ${VTOL_SOURCE_DIR}/components/scenario/include ${VTOL_SOURCE_DIR}/components/control/include
           ${VTOL_SOURCE_DIR}/components/control/src
  DEPS vtol_vehicle vtol_plant_truth vtol_common_util)
vtol_fuzz_target(fuzz_alfa_csv
  SOURCES ${VTOL_SOURCE_DIR}/tools/alfa/src/topic_csv.cpp
  INCLUDES ${VTOL_SOURCE_DIR}/tools/alfa/include
  DEPS vtol_common_config)

# Topic samples at the edge of the node that reads them. The nodes' edge files are compiled
# here without the nodes themselves, so the fuzz build needs no DDS layer (vtol_common_dds).
set(sensing_node_dir ${VTOL_SOURCE_DIR}/components/sensing/node)
set(sensing_edge ${sensing_node_dir}/sensing_messages.cpp ${sensing_node_dir}/truth_messages.cpp)
vtol_fuzz_target(fuzz_topic_fault_report DEPS vtol_allocation_messages)
vtol_fuzz_target(fuzz_topic_control_setpoint
  SOURCES ${VTOL_SOURCE_DIR}/components/common/src/control_setpoint_message.cpp
  DEPS vtol_sensing vtol_idl)
vtol_fuzz_target(fuzz_topic_signal_frame
  SOURCES ${VTOL_SOURCE_DIR}/components/common/src/signal_frame_message.cpp
  DEPS vtol_detection_config vtol_idl)
vtol_fuzz_target(fuzz_topic_wrench_setpoint DEPS vtol_allocation_messages vtol_sensing_messages)
vtol_fuzz_target(fuzz_topic_sensor_data DEPS vtol_allocation_messages vtol_sensing_messages)
vtol_fuzz_target(fuzz_topic_vehicle_state SOURCES ${sensing_edge} INCLUDES ${sensing_node_dir} DEPS vtol_sensing vtol_idl)
vtol_fuzz_target(fuzz_topic_actuator_state SOURCES ${sensing_edge} INCLUDES ${sensing_node_dir} DEPS vtol_sensing vtol_idl)
# The plant's edge and fault check are DART-free: compiled here without the plant.
vtol_fuzz_target(fuzz_topic_fault_injection
  SOURCES ${VTOL_SOURCE_DIR}/sim/node/plant_messages.cpp
  INCLUDES ${VTOL_SOURCE_DIR}/sim/node
  DEPS vtol_sim_scenario vtol_idl)

# The harness's own check (not a fuzz target): every topic sample cut short is refused,
# and so are the inputs kept in findings/.
add_executable(check_cut_samples check_cut_samples.cpp)
target_link_libraries(check_cut_samples PRIVATE vtol_fuzz_support)
vtol_warnings(check_cut_samples)
add_dependencies(vtol_fuzz_targets check_cut_samples)
add_test(NAME fuzz.check_cut_samples COMMAND check_cut_samples WORKING_DIRECTORY ${VTOL_SOURCE_DIR})
set_tests_properties(fuzz.check_cut_samples PROPERTIES LABELS fuzz TIMEOUT 60)

# The topic seeds' writer (not a fuzz target, not a test; see make_seeds.cpp).
add_executable(vtol-fuzz-make-seeds make_seeds.cpp)
target_link_libraries(vtol-fuzz-make-seeds PRIVATE vtol_fuzz_support vtol_sensing)
vtol_warnings(vtol-fuzz-make-seeds)
