// Commanded/measured pairs: names, order, the right signal in each, validity rules.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "vtol/sensing/signal_pairing.hpp"

namespace vtol::sensing {
namespace {

ControlSetpoint distinct_setpoint() {
  ControlSetpoint sp;
  sp.phase = FlightPhase::kFixedWing;
  sp.euler_rpy_rad = Eigen::Vector3d(0.11, 0.12, 0.13);
  sp.velocity_ned_mps = Eigen::Vector3d(17.1, 1.2, -0.3);
  sp.body_rate_radps = Eigen::Vector3d(0.01, 0.02, 0.03);
  sp.airspeed_mps = 18.0;
  return sp;
}

SensorSample distinct_sample() {
  SensorSample s;
  s.physics_step = 400;
  s.time_s = 0.4;
  s.euler_rpy_rad = Eigen::Vector3d(0.21, 0.22, 0.23);
  s.velocity_ned_mps = Eigen::Vector3d(16.5, 1.4, -0.2);
  s.gyro_body_radps = Eigen::Vector3d(0.04, 0.05, 0.06);
  s.accel_body_mps2 = Eigen::Vector3d(0.7, -0.3, -9.6);
  s.airspeed_mps = 17.6;
  s.airspeed_valid = true;
  s.gnss_valid = true;
  return s;
}

const SignalSample& pair_named(const SignalFrame& f, const std::string& name) {
  for (const SignalSample& p : f.signals) {
    if (name == p.name) return p;
  }
  throw std::runtime_error("no pair " + name);
}

TEST(SignalPairing, PairsCarryTheRightSignals) {
  ControlSetpoint sp = distinct_setpoint();
  sp.altitude_m = 21.5;
  SensorSample s = distinct_sample();
  s.position_ned_m.z() = -19.25;
  const SignalFrame f = pair_signals(sp, s);
  ASSERT_EQ(f.signals.size(), 14u);
  EXPECT_EQ(f.stamp_ns, 400'000'000);
  const char* expected_names[] = {"roll",       "pitch",      "yaw",       "velocity_x", "velocity_y",
                                  "velocity_z", "airspeed",   "roll_rate", "pitch_rate", "yaw_rate",
                                  "height",     "accel_x",    "accel_y",   "accel_z"};
  for (int i = 0; i < 14; ++i) {
    EXPECT_EQ(f.signals[i].name, expected_names[i]);
    EXPECT_LE(f.signals[i].name.size(), 23u);  // the topic's string bound
    EXPECT_TRUE(f.signals[i].valid) << f.signals[i].name;
  }
  for (int axis = 0; axis < 3; ++axis) {
    EXPECT_EQ(f.signals[axis].commanded, sp.euler_rpy_rad[axis]);
    EXPECT_EQ(f.signals[axis].measured, s.euler_rpy_rad[axis]);
    EXPECT_EQ(f.signals[3 + axis].commanded, sp.velocity_ned_mps[axis]);
    EXPECT_EQ(f.signals[3 + axis].measured, s.velocity_ned_mps[axis]);
    EXPECT_EQ(f.signals[7 + axis].commanded, sp.body_rate_radps[axis]);
    EXPECT_EQ(f.signals[7 + axis].measured, s.gyro_body_radps[axis]);
    // Measured only: the accelerometer's specific force, nothing commanded.
    EXPECT_EQ(f.signals[11 + axis].commanded, 0.0);
    EXPECT_EQ(f.signals[11 + axis].measured, s.accel_body_mps2[axis]);
  }
  EXPECT_EQ(pair_named(f, "airspeed").commanded, 18.0);
  EXPECT_EQ(pair_named(f, "airspeed").measured, 17.6);
  EXPECT_EQ(pair_named(f, "height").commanded, sp.altitude_m);
  EXPECT_EQ(pair_named(f, "height").measured, -s.position_ned_m.z());
}

TEST(SignalPairing, MeasuredYawIsUnwrappedNextToTheCommand) {
  ControlSetpoint sp = distinct_setpoint();
  SensorSample s = distinct_sample();
  sp.euler_rpy_rad.z() = 3.1;
  s.euler_rpy_rad.z() = -3.1;  // 0.083 rad away across the +-pi seam
  const SignalSample yaw = pair_named(pair_signals(sp, s), "yaw");
  EXPECT_NEAR(yaw.measured - yaw.commanded, 2.0 * M_PI - 6.2, 1e-12);
}

TEST(SignalPairing, AirspeedPairOnlyWhereAirspeedIsCommandedAndMeasured) {
  ControlSetpoint sp = distinct_setpoint();
  SensorSample s = distinct_sample();
  for (FlightPhase phase : {FlightPhase::kGround, FlightPhase::kMultirotor, FlightPhase::kLanding}) {
    sp.phase = phase;
    EXPECT_FALSE(pair_named(pair_signals(sp, s), "airspeed").valid);
  }
  for (FlightPhase phase : {FlightPhase::kTransitionToFixedWing, FlightPhase::kFixedWing, FlightPhase::kTransitionToMultirotor}) {
    sp.phase = phase;
    EXPECT_TRUE(pair_named(pair_signals(sp, s), "airspeed").valid);
  }
  s.airspeed_valid = false;
  EXPECT_FALSE(pair_named(pair_signals(sp, s), "airspeed").valid);
}

TEST(SignalPairing, VelocityPairsNeedGnss) {
  SensorSample s = distinct_sample();
  s.gnss_valid = false;
  const SignalFrame f = pair_signals(distinct_setpoint(), s);
  for (const char* name : {"velocity_x", "velocity_y", "velocity_z"}) EXPECT_FALSE(pair_named(f, name).valid) << name;
  EXPECT_TRUE(pair_named(f, "roll").valid);
}

TEST(SignalPairing, NonFiniteValuesMakeThePairInvalidNotNan) {
  ControlSetpoint sp = distinct_setpoint();
  sp.body_rate_radps.y() = std::numeric_limits<double>::quiet_NaN();
  SensorSample s = distinct_sample();
  s.euler_rpy_rad.x() = std::numeric_limits<double>::infinity();
  s.accel_body_mps2.z() = std::numeric_limits<double>::quiet_NaN();
  const SignalFrame f = pair_signals(sp, s);
  for (const char* name : {"pitch_rate", "roll", "accel_z"}) {
    const SignalSample& p = pair_named(f, name);
    EXPECT_FALSE(p.valid) << name;
    EXPECT_TRUE(std::isfinite(p.commanded) && std::isfinite(p.measured)) << name;
  }
  EXPECT_TRUE(pair_named(f, "pitch").valid);
  EXPECT_TRUE(pair_named(f, "accel_x").valid);
}

CommandedActuators three_actuators() {
  CommandedActuators a;
  a.names = {"rotor_front_right", "tilt_front_right", "elevator"};
  a.feedback_names = {"rotor_front_right_fb", "tilt_front_right_fb", "elevator_fb"};
  return a;
}

TEST(SignalPairing, ActuatorCommandsAndThePhaseFollowThePairsAsCommandedOnlySignals) {
  CommandedActuators actuators = three_actuators();
  SignalFrame f;
  write_signal_frame(nullptr, distinct_sample(), f, &actuators);
  constexpr std::size_t kPhase = kSignalPairCount;  // the pairs first, then the phase
  ASSERT_EQ(f.signals.size(), kPhase + 7);
  EXPECT_EQ(f.signals[kPhase].name, "phase");
  EXPECT_EQ(f.signals[kPhase + 3].name, "elevator");
  EXPECT_EQ(f.signals[kPhase + 4].name, "rotor_front_right_fb");
  EXPECT_EQ(f.signals[kPhase + 6].name, "elevator_fb");
  // No setpoint, no command yet: nothing is valid, not even a zero command.
  for (const SignalSample& x : f.signals) EXPECT_FALSE(x.valid) << x.name;

  actuators.command = {12.5, 0.3, -0.05};
  write_signal_frame(nullptr, distinct_sample(), f, &actuators);
  EXPECT_FALSE(pair_named(f, "phase").valid);
  EXPECT_TRUE(pair_named(f, "tilt_front_right").valid) << "a command needs no setpoint";

  const ControlSetpoint sp = distinct_setpoint();
  write_signal_frame(&sp, distinct_sample(), f, &actuators);
  ASSERT_EQ(f.signals.size(), kPhase + 7);
  EXPECT_TRUE(pair_named(f, "roll").valid);
  EXPECT_TRUE(pair_named(f, "phase").valid);
  EXPECT_EQ(pair_named(f, "phase").commanded, 3.0);  // FlightPhase::kFixedWing
  const double expected[] = {12.5, 0.3, -0.05};
  for (int i = 0; i < 3; ++i) {
    const SignalSample& a = f.signals[kPhase + 1 + static_cast<std::size_t>(i)];
    EXPECT_EQ(a.name, actuators.names[static_cast<std::size_t>(i)]);
    EXPECT_TRUE(a.valid) << a.name;
    EXPECT_EQ(a.commanded, expected[i]) << a.name;
    EXPECT_EQ(a.measured, 0.0) << a.name << ": an actuator command is commanded only";
  }
}

TEST(SignalPairing, AFeedbackPairHoldsTheCommandBesideTheFeedbackOnlyWhereFeedbackIsFitted) {
  CommandedActuators actuators = three_actuators();
  SensorSample s = distinct_sample();
  s.actuator_feedback_valid[0] = true;  // ESC thrust estimate
  s.actuator_feedback[0] = 11.75;
  s.actuator_feedback_valid[1] = true;  // tilt potentiometer
  s.actuator_feedback[1] = 0.28;
  // elevator: no position sensor; its reading is stale garbage that must not show
  s.actuator_feedback[2] = 99.0;
  const ControlSetpoint sp = distinct_setpoint();
  SignalFrame f;
  write_signal_frame(&sp, s, f, &actuators);
  for (const char* name : {"rotor_front_right_fb", "tilt_front_right_fb", "elevator_fb"}) {
    EXPECT_FALSE(pair_named(f, name).valid) << name << ": no command yet";
  }

  actuators.command = {12.5, 0.3, -0.05};
  write_signal_frame(&sp, s, f, &actuators);
  const SignalSample& rotor = pair_named(f, "rotor_front_right_fb");
  EXPECT_TRUE(rotor.valid);
  EXPECT_EQ(rotor.commanded, 12.5);
  EXPECT_EQ(rotor.measured, 11.75);
  const SignalSample& tilt = pair_named(f, "tilt_front_right_fb");
  EXPECT_TRUE(tilt.valid);
  EXPECT_EQ(tilt.commanded, 0.3);
  EXPECT_EQ(tilt.measured, 0.28);
  const SignalSample& elevator = pair_named(f, "elevator_fb");
  EXPECT_FALSE(elevator.valid) << "no sensor, no pair";
  EXPECT_EQ(elevator.measured, 0.0);
  EXPECT_TRUE(pair_named(f, "elevator").valid) << "the command alone stays a signal";

  s.actuator_feedback[1] = std::numeric_limits<double>::infinity();
  write_signal_frame(&sp, s, f, &actuators);
  EXPECT_FALSE(pair_named(f, "tilt_front_right_fb").valid) << "a non-finite reading is no sample";
  EXPECT_TRUE(std::isfinite(pair_named(f, "tilt_front_right_fb").measured));
  EXPECT_TRUE(pair_named(f, "tilt_front_right").valid);
}

TEST(SignalPairing, ANonFiniteActuatorCommandIsAnInvalidSignalNotNan) {
  CommandedActuators actuators = three_actuators();
  actuators.command = {12.5, std::numeric_limits<double>::quiet_NaN(), -0.05};
  const ControlSetpoint sp = distinct_setpoint();
  SignalFrame f;
  write_signal_frame(&sp, distinct_sample(), f, &actuators);
  const SignalSample& tilt = pair_named(f, "tilt_front_right");
  EXPECT_FALSE(tilt.valid);
  EXPECT_TRUE(std::isfinite(tilt.commanded));
  EXPECT_TRUE(pair_named(f, "elevator").valid);
}

TEST(SignalPairing, TheVehicleNamesItsActuatorSignals) {
  vehicle::VehicleDescription v;
  v.actuators = {{"rotor_front_right", vehicle::ActuatorKind::kRotorThrust, 0, 0.0, 30.0, 100.0},
                 {"rudder", vehicle::ActuatorKind::kSurface, 3, -0.5, 0.5, 2.0}};
  const CommandedActuators a = commanded_actuators_of(v);
  ASSERT_EQ(a.names.size(), 2u);
  EXPECT_EQ(a.names[0], "rotor_front_right");
  EXPECT_EQ(a.names[1], "rudder");
  EXPECT_EQ(a.feedback_names[0], "rotor_front_right_fb");
  EXPECT_EQ(a.feedback_names[1], "rudder_fb");
  EXPECT_TRUE(a.command.empty());
}

}  // namespace
}  // namespace vtol::sensing
