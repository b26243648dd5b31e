// Motor and servo dynamics, alone and inside the plant: time constants, rate limits, locks.
#include <gtest/gtest.h>

#include <cmath>

#include "sim_test_support.hpp"
#include "vtol/sim/actuator_dynamics.hpp"

namespace vtol::sim {
namespace {

using test::plant_config;
using test::tiltrotor;

TEST(MotorModel, SpinsUpAndDownWithTheirOwnTimeConstants) {
  const double k = 2e-5, tau_up = 0.0125, tau_down = 0.025, dt = 1e-3;
  MotorModel motor(k, tau_up, tau_down, dt);
  const double target_speed = std::sqrt(20.0 / k);
  motor.command_thrust(20.0);
  for (int i = 0; i < 25; ++i) motor.step();  // 25 ms = 2 tau_up
  EXPECT_NEAR(motor.speed_radps() / target_speed, 1.0 - std::exp(-2.0), 1e-9);
  motor.reset_to_thrust(20.0);
  motor.command_thrust(0.0);
  for (int i = 0; i < 25; ++i) motor.step();  // 25 ms = 1 tau_down
  EXPECT_NEAR(motor.speed_radps() / target_speed, std::exp(-1.0), 1e-9);
}

TEST(ServoModel, SlewsNoFasterThanItsRateLimit) {
  const double rate_limit = 2.0, dt = 1e-3;
  ServoModel servo(-0.35, 1.75, rate_limit, 0.04, dt);
  servo.command(1.5);
  double previous = servo.position_rad();
  double fastest = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const double p = servo.step();
    fastest = std::max(fastest, std::abs(p - previous) / dt);
    previous = p;
  }
  EXPECT_LE(fastest, rate_limit * (1.0 + 1e-12));
  EXPECT_GT(fastest, 0.99 * rate_limit);  // a large step does saturate the rate
  EXPECT_NEAR(servo.position_rad(), 1.5, 1e-6);
}

TEST(ServoModel, SmallStepFollowsTheFirstOrderLag) {
  const double tau = 0.04, dt = 1e-3;
  ServoModel servo(-1.0, 1.0, 100.0, tau, dt);
  servo.command(0.01);
  for (int i = 0; i < 40; ++i) servo.step();
  EXPECT_NEAR(servo.position_rad(), 0.01 * (1.0 - std::exp(-1.0)), 1e-9);
}

TEST(ServoModel, ClampsToItsTravel) {
  ServoModel servo(-0.5, 0.5, 10.0, 0.01, 1e-3);
  servo.command(3.0);
  for (int i = 0; i < 1000; ++i) {
    servo.step();
    ASSERT_LE(servo.position_rad(), 0.5);
  }
  EXPECT_NEAR(servo.position_rad(), 0.5, 1e-12);
}

TEST(PlantServos, TiltRateLimitObeyedInThePlant) {
  TiltrotorPlant plant(tiltrotor(), plant_config(), test::hover_at(20.0));
  ActuatorCommand cmd = plant.command();
  const int tilt = tiltrotor().tilt_index(0);
  cmd.value[tilt] = 1.5;
  plant.apply_command(cmd);
  const double dt = plant.physics_dt_s();
  const double limit = tiltrotor().rotors[0].tilt_rate_limit_radps;
  double previous = plant.actuator_state().value[tilt];
  double fastest = 0.0;
  for (int i = 0; i < 300; ++i) {
    plant.step_physics();
    const double now = plant.actuator_state().value[tilt];
    fastest = std::max(fastest, std::abs(now - previous) / dt);
    previous = now;
  }
  EXPECT_LE(fastest, limit * (1.0 + 1e-9));
  EXPECT_GT(fastest, 0.99 * limit);
  // The DART joint follows the servo: after 0.3 s at the limit the arm is at 0.6 rad.
  EXPECT_NEAR(previous, 0.3 * limit, 0.02);
}

TEST(PlantServos, LockedTiltIgnoresCommands) {
  TiltrotorPlant plant(tiltrotor(), plant_config(), test::hover_at(20.0));
  const auto& v = tiltrotor();
  const int tilt = v.actuator_index("tilt_front_left");
  ASSERT_EQ(plant.inject({tilt, FaultKind::kLock, 0.5, 0.1}), InjectResult::kAccepted);
  ActuatorCommand cmd = plant.command();
  test::run_for(plant, 0.1);
  EXPECT_NEAR(plant.actuator_state().value[tilt], 0.0, 1e-12);  // healthy before onset
  for (double commanded : {1.2, -0.3, 0.0}) {
    cmd.value[tilt] = commanded;
    plant.apply_command(cmd);
    test::run_for(plant, 0.8);
    EXPECT_NEAR(plant.actuator_state().value[tilt], 0.5, 1e-6) << "commanded " << commanded;
  }
  EXPECT_EQ(plant.actuator_state().injected[tilt], FaultKind::kLock);
}

TEST(PlantServos, LockedSurfaceIgnoresCommands) {
  TiltrotorPlant plant(tiltrotor(), plant_config(), test::hover_at(20.0));
  const int elevator = tiltrotor().actuator_index("elevator");
  ASSERT_EQ(plant.inject({elevator, FaultKind::kLock, 0.105, 0.0}), InjectResult::kAccepted);
  ActuatorCommand cmd = plant.command();
  cmd.value[elevator] = -0.4;
  plant.apply_command(cmd);
  test::run_for(plant, 0.5);
  EXPECT_NEAR(plant.actuator_state().value[elevator], 0.105, 1e-6);
}

TEST(PlantMotors, LostMotorThrustDecaysWithItsTimeConstant) {
  TiltrotorPlant plant(tiltrotor(), plant_config(), test::hover_at(20.0));
  const auto& rotor = tiltrotor().rotors[0];
  const double onset_s = 0.2;
  ASSERT_EQ(plant.inject({0, FaultKind::kLoss, 0.0, onset_s}), InjectResult::kAccepted);
  test::run_for(plant, onset_s);
  const double speed0 = plant.actuator_state().rotor_speed_radps[0];
  const double thrust0 = plant.actuator_state().value[0];
  // Speed decays as exp(-t / tau_down), thrust (k w^2) as exp(-2 t / tau_down).
  for (int n : {1, 2, 3}) {
    test::run_for(plant, rotor.time_constant_down_s);
    EXPECT_NEAR(plant.actuator_state().rotor_speed_radps[0] / speed0, std::exp(-n), 1e-9);
    EXPECT_NEAR(plant.actuator_state().value[0] / thrust0, std::exp(-2.0 * n), 1e-9);
  }
  EXPECT_EQ(plant.actuator_state().injected[0], FaultKind::kLoss);
  // The healthy rotors keep their thrust.
  EXPECT_NEAR(plant.actuator_state().value[1], thrust0, 1e-9);
}

TEST(PlantMotors, PartialLossSettlesAtItsEfficiency) {
  TiltrotorPlant plant(tiltrotor(), plant_config(), test::hover_at(20.0));
  const double commanded = plant.command().value[2];
  ASSERT_EQ(plant.inject({2, FaultKind::kLoss, 0.6, 0.0}), InjectResult::kAccepted);
  test::run_for(plant, 0.5);
  EXPECT_NEAR(plant.actuator_state().value[2], 0.6 * commanded, 1e-6 * commanded);
}

}  // namespace
}  // namespace vtol::sim
