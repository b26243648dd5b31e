# DART-backed plant. DART is linked here and nowhere else.
#
# vtol_sim_scenario: the reader of a simulation scenario (config/sim/*.yaml: initial
#   condition, wind, faults). DART-free and built with or without the plant, so the plant,
#   the judge (what a "known" run tells) and the fuzz build read one file one way.
# vtol_sim: the plant core (DART world, actuator dynamics, aerodynamics, wind, failures,
#   trim) and its config reader. No DDS: the plant node binds it to topics separately.
# vtol_sim_node: the core bound to topics, the lockstep clock; vtol-plant its tiny main.
vtol_library(vtol_sim_scenario
  SOURCES src/scenario.cpp
  DEPS vtol_vehicle vtol_common_config vtol_plant_truth Eigen3::Eigen)

if(NOT VTOL_BUILD_SIM)
  return()
endif()
find_package(DART 6 REQUIRED CONFIG)

vtol_library(vtol_sim
  SOURCES
    src/actuator_dynamics.cpp
    src/aerodynamics.cpp
    src/dart_airframe.cpp
    src/min_norm_solver.cpp
    src/command_loss.cpp
    src/plant_config.cpp
    src/tiltrotor_plant.cpp
    src/trim.cpp
    src/wind.cpp
  DEPS vtol_sim_scenario vtol_vehicle vtol_common_config vtol_plant_truth Eigen3::Eigen)
# DART's headers stay private: the public headers do not include them.
target_link_libraries(vtol_sim PRIVATE dart)

add_subdirectory(node)

# A stand-in for the control chain in lockstep (tests and benchmarks only, never a product).
add_library(vtol_sim_lockstep_commander STATIC testing/lockstep_commander.cpp)
target_include_directories(vtol_sim_lockstep_commander PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/testing/include)
target_link_libraries(vtol_sim_lockstep_commander PUBLIC vtol_common_dds)
vtol_warnings(vtol_sim_lockstep_commander)

vtol_benchmark(vtol_sim_benchmark
  SOURCES bench/plant_benchmark.cpp bench/plant_lockstep_benchmark.cpp
  DEPS vtol_sim vtol_sim_lockstep_commander vtol_test_support dart)
if(TARGET vtol_sim_benchmark)
  add_dependencies(vtol_sim_benchmark vtol-plant)
endif()
