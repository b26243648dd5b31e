// Bad commands and fault injections: rejected or clamped, counted, never integrated.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sim_test_support.hpp"

namespace vtol::sim {
namespace {

using test::plant_config;
using test::tiltrotor;

TEST(PlantInputs, NanAndInfCommandsAreRejectedCountedAndNotIntegrated) {
  TiltrotorPlant plant(tiltrotor(), plant_config(), test::hover_at(20.0));
  const ActuatorCommand before = plant.command();
  ActuatorCommand cmd = before;
  cmd.value[1] = std::numeric_limits<double>::quiet_NaN();
  cmd.value[5] = std::numeric_limits<double>::infinity();
  cmd.value[9] = -std::numeric_limits<double>::infinity();
  cmd.value[2] = before.value[2] + 0.5;  // a good value in the same command is applied
  const CommandReport report = plant.apply_command(cmd);
  EXPECT_TRUE(report.accepted);
  EXPECT_EQ(report.rejected_nonfinite, 3);
  EXPECT_EQ(report.clamped, 0);
  EXPECT_EQ(plant.counters().values_rejected, 3u);
  EXPECT_EQ(plant.command().value[1], before.value[1]);
  EXPECT_EQ(plant.command().value[5], before.value[5]);
  EXPECT_EQ(plant.command().value[9], before.value[9]);
  EXPECT_EQ(plant.command().value[2], before.value[2] + 0.5);
  plant.step_control_period();
  const auto& truth = plant.vehicle_state();
  EXPECT_TRUE(truth.position_ned_m.allFinite() && truth.velocity_ned_mps.allFinite() && truth.attitude_body_to_ned.coeffs().allFinite());
  EXPECT_TRUE(plant.actuator_state().value.allFinite());
}

TEST(PlantInputs, OutOfRangeCommandsAreClampedAndCounted) {
  TiltrotorPlant plant(tiltrotor(), plant_config(), test::hover_at(20.0));
  const auto& v = tiltrotor();
  ActuatorCommand cmd = plant.command();
  cmd.value[0] = 3.0 * v.rotors[0].max_thrust_n;
  cmd.value[1] = -5.0;
  cmd.value[v.tilt_index(2)] = -1.5;
  cmd.value[v.actuator_index("rudder")] = 2.0;
  const CommandReport report = plant.apply_command(cmd);
  EXPECT_EQ(report.clamped, 4);
  EXPECT_EQ(plant.counters().values_clamped, 4u);
  EXPECT_DOUBLE_EQ(plant.command().value[0], v.rotors[0].max_thrust_n);
  EXPECT_DOUBLE_EQ(plant.command().value[1], 0.0);
  EXPECT_DOUBLE_EQ(plant.command().value[v.tilt_index(2)], v.rotors[2].tilt_min_rad);
  EXPECT_DOUBLE_EQ(plant.command().value[v.actuator_index("rudder")], v.surfaces.back().max_rad);
}

TEST(PlantInputs, CommandWithTheWrongCountIsRejectedWhole) {
  TiltrotorPlant plant(tiltrotor(), plant_config(), test::hover_at(20.0));
  const ActuatorCommand before = plant.command();
  ActuatorCommand cmd = before;
  cmd.count = 8;
  cmd.value[0] = 1.0;
  const CommandReport report = plant.apply_command(cmd);
  EXPECT_FALSE(report.accepted);
  EXPECT_EQ(plant.counters().commands_rejected, 1u);
  EXPECT_EQ(plant.command().value[0], before.value[0]);
}

TEST(PlantInputs, FaultsThatDoNotFitTheActuatorAreRejected) {
  TiltrotorPlant plant(tiltrotor(), plant_config(), test::hover_at(20.0));
  const auto& v = tiltrotor();
  EXPECT_EQ(plant.inject({99, FaultKind::kLoss, 0.0, 1.0}), InjectResult::kUnknownActuator);
  EXPECT_EQ(plant.inject({v.tilt_index(0), FaultKind::kLoss, 0.5, 1.0}), InjectResult::kKindMismatch);
  EXPECT_EQ(plant.inject({0, FaultKind::kLock, 0.5, 1.0}), InjectResult::kKindMismatch);
  EXPECT_EQ(plant.inject({0, FaultKind::kLoss, 1.5, 1.0}), InjectResult::kValueOutOfRange);
  EXPECT_EQ(plant.inject({v.actuator_index("elevator"), FaultKind::kLock, 2.0, 1.0}), InjectResult::kValueOutOfRange);
  EXPECT_EQ(plant.inject({0, FaultKind::kLoss, std::numeric_limits<double>::quiet_NaN(), 1.0}), InjectResult::kValueOutOfRange);
  EXPECT_EQ(plant.counters().faults_rejected, 6u);
  EXPECT_EQ(plant.counters().faults_accepted, 0u);
  test::run_for(plant, 1.5);
  for (int i = 0; i < v.actuator_count(); ++i) EXPECT_EQ(plant.actuator_state().injected[i], FaultKind::kNone);
}

TEST(PlantInputs, EveryTableOneFailureIsExpressible) {
  // The paper's Table I, each from its scenario file: the fault is scheduled and active
  // after its onset time.
  struct Case {
    const char* file;
    const char* actuator;
    FaultKind kind;
  };
  for (const Case& c : {Case{"config/sim/tilt_locked_hover.yaml", "tilt_front_right", FaultKind::kLock},
                        Case{"config/sim/motor_lost_hover.yaml", "rotor_front_right", FaultKind::kLoss},
                        Case{"config/sim/motor_lost_cruise.yaml", "rotor_front_right", FaultKind::kLoss},
                        Case{"config/sim/elevator_locked_cruise.yaml", "elevator", FaultKind::kLock},
                        Case{"config/sim/aileron_locked_cruise.yaml", "aileron_left", FaultKind::kLock}}) {
    const Scenario s = load_scenario(c.file, tiltrotor());
    ASSERT_EQ(s.faults.size(), 1u) << c.file;
    const int index = tiltrotor().actuator_index(c.actuator);
    TiltrotorPlant plant(tiltrotor(), plant_config(), s);
    test::run_for(plant, s.faults[0].at_time_s - 0.01);
    EXPECT_EQ(plant.actuator_state().injected[index], FaultKind::kNone) << c.file;
    test::run_for(plant, 0.02);
    EXPECT_EQ(plant.actuator_state().injected[index], c.kind) << c.file;
  }
}

}  // namespace
}  // namespace vtol::sim
