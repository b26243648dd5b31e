// Unit checks of the smaller control laws: tilt schedule, thrust-vector saturation, L1
// guidance signs, the total-energy controller's trim, the wind estimate and the heading
// into it.
#include <gtest/gtest.h>

#include <cmath>

#include "closed_loop.hpp"
#include "vtol/control/attitude_blend.hpp"
#include "vtol/control/l1_guidance.hpp"
#include "vtol/control/rotation.hpp"
#include "vtol/control/rotor_borne_law.hpp"
#include "vtol/control/thrust_vector.hpp"
#include "vtol/control/tilt_schedule.hpp"
#include "vtol/control/total_energy_controller.hpp"
#include "vtol/control/wind_estimate.hpp"
#include "vtol/control/wing_borne_law.hpp"

namespace vtol::control {
namespace {

TEST(TiltSchedule, RisesWithAirspeedToTheFixedWingTiltAtTheTransitionAirspeed) {
  const auto& vehicle = test::repository_vehicle();
  const TransitionConfig c = test::repository_controller_config().transition;
  const TiltSchedule schedule(c, vehicle);
  const FlightPhase tr = FlightPhase::kTransitionToFixedWing;
  const double v_start = c.tilt_schedule_start_airspeed_mps, v_end = vehicle.envelope.transition_airspeed_mps;
  EXPECT_EQ(schedule.target_rad(tr, 0.0), 0.0);
  EXPECT_EQ(schedule.target_rad(tr, v_start), 0.0);
  EXPECT_NEAR(schedule.target_rad(tr, 0.5 * (v_start + v_end)), 0.5 * c.tilt_fixed_wing_rad, 1e-12);
  EXPECT_NEAR(schedule.target_rad(tr, v_end), c.tilt_fixed_wing_rad, 1e-12);
  EXPECT_NEAR(schedule.target_rad(tr, 30.0), c.tilt_fixed_wing_rad, 1e-12);
  EXPECT_EQ(schedule.target_rad(FlightPhase::kTransitionToMultirotor, 8.0), schedule.target_rad(tr, 8.0));
  EXPECT_EQ(schedule.target_rad(FlightPhase::kMultirotor, 20.0), 0.0);
  EXPECT_EQ(schedule.target_rad(FlightPhase::kFixedWing, 5.0), c.tilt_fixed_wing_rad);
}

TEST(TiltSchedule, MovesAtMostAtTheEnvelopeRate) {
  const auto& vehicle = test::repository_vehicle();
  TiltSchedule schedule(test::repository_controller_config().transition, vehicle);
  double tilt = 0.0;
  for (int i = 0; i < 250; ++i) tilt = schedule.update(FlightPhase::kFixedWing, 18.0, 0.004);
  EXPECT_NEAR(tilt, vehicle.envelope.max_tilt_rate_schedule_radps * 1.0, 1e-9);
}

TEST(ThrustVector, LevelHoverAndTiltLimitWithVerticalPriority) {
  const ThrustVectorLimits limits{0.5, 5.0, 150.0};
  const Eigen::Quaterniond level = Eigen::Quaterniond::Identity();
  // Pure weight: level attitude, thrust = weight.
  ThrustVectorCommand c = thrust_vector_command({0, 0, -49}, 0.0, level, limits);
  EXPECT_NEAR(c.thrust_n, 49.0, 1e-9);
  EXPECT_LT(c.attitude_setpoint.angularDistance(level), 1e-9);
  EXPECT_FALSE(c.saturated);
  // A horizontal demand beyond the tilt limit: the tilt is capped, the vertical part kept.
  c = thrust_vector_command({49, 0, -49}, 0.0, level, limits);
  EXPECT_TRUE(c.saturated);
  const Eigen::Vector3d body_z = c.attitude_setpoint * Eigen::Vector3d::UnitZ();
  EXPECT_NEAR(std::acos(body_z.z()), 0.5, 1e-9);
  EXPECT_LT(euler_rpy_from_quaternion(c.attitude_setpoint).y(), 0.0);  // nose down to go forward
  EXPECT_NEAR(c.thrust_n, 49.0, 1e-9);  // still level now: the vertical part only
  // The rotors cannot pull down.
  EXPECT_NEAR(thrust_vector_command({0, 0, 20}, 0.0, level, limits).thrust_n, 5.0, 1e-12);
  // Heading is honoured.
  EXPECT_NEAR(euler_rpy_from_quaternion(thrust_vector_command({0, 0, -49}, 1.2, level, limits).attitude_setpoint).z(), 1.2, 1e-9);
}

TEST(L1Guidance, SteersTowardsTheLineFromEitherSide) {
  const FixedWingConfig c = test::repository_controller_config().fixed_wing;
  const Eigen::Vector3d a(0, 0, -30), b(1000, 0, -30), north(18, 0, 0);
  // West of a northbound line: turn right (east); east of it: turn left.
  const LateralGuidance west = l1_lateral_guidance(c, a, b, {100, -20, -30}, north);
  const LateralGuidance east = l1_lateral_guidance(c, a, b, {100, 20, -30}, north);
  EXPECT_GT(west.lateral_accel_mps2, 0.0);
  EXPECT_LT(east.lateral_accel_mps2, 0.0);
  EXPECT_NEAR(west.cross_track_m, -20.0, 1e-9);
  EXPECT_NEAR(east.cross_track_m, 20.0, 1e-9);
  // On the line and along it: nothing to do.
  EXPECT_NEAR(l1_lateral_guidance(c, a, b, {100, 0, -30}, north).lateral_accel_mps2, 0.0, 1e-9);
  // Heading away from the line (flying east, on it): turn back left.
  EXPECT_LT(l1_lateral_guidance(c, a, b, {100, 0, -30}, {12, 12, 0}).lateral_accel_mps2, 0.0);
}

// Nose north at 18 m/s through the air, drifting west at 3 m/s: a 3 m/s wind toward the
// west, at once on the first sample; held below the pitot's airspeed; followed with its
// time constant after.
TEST(WindEstimate, IsGroundVelocityLessThePitotAlongTheNose) {
  WindEstimate wind({5.0, 10.0});
  const Eigen::Vector3d north(1, 0, 0);
  wind.update({5, 0, 0}, north, 5.0, 0.004);  // hover-slow: held at zero
  EXPECT_EQ(wind.wind_ne_mps(), Eigen::Vector2d::Zero());
  wind.update({18, -3, 0}, north, 18.0, 0.004);
  EXPECT_NEAR((wind.wind_ne_mps() - Eigen::Vector2d(0, -3)).norm(), 0.0, 1e-12);
  for (int i = 0; i < 1250; ++i) wind.update({18, 0, 0}, north, 18.0, 0.004);  // 5 s: 1/e left
  EXPECT_NEAR(wind.wind_ne_mps().y(), -3.0 * std::exp(-1.0), 0.01);
  wind.update({0, 0, 0}, north, 2.0, 0.004);  // slow again: held
  EXPECT_NEAR(wind.wind_ne_mps().y(), -3.0 * std::exp(-1.0), 0.01);
}

// On a northbound line, the ground velocity north and a 3 m/s wind toward the west: the
// nose points 9.5 deg right of the track, into the wind, with the air along it.
TEST(WingBorneLaw, InACrosswindTheNoseCrabsIntoTheWind) {
  const auto& vehicle = test::repository_vehicle();
  const ControllerConfig config = test::repository_controller_config();
  const AirframeAeroEstimate aero(vehicle, config.aero_estimate);
  FlightState s;
  s.position_ned_m = Eigen::Vector3d(100, 0, -30);
  s.velocity_ned_mps = Eigen::Vector3d(18, 0, 0);
  s.airspeed_mps = std::hypot(18.0, 3.0);
  s.wind_ne_mps = Eigen::Vector2d(0, -3);
  MissionTarget target;
  target.phase = FlightPhase::kFixedWing;
  target.line_start_ned_m = Eigen::Vector3d(0, 0, -30);
  target.position_ned_m = Eigen::Vector3d(1000, 0, -30);
  target.airspeed_mps = s.airspeed_mps;
  WingBorneLaw law(config, vehicle, aero);
  const PhaseCommand c = law.update(s, target, config.dt_s);
  EXPECT_NEAR(euler_rpy_from_quaternion(c.attitude_setpoint).z(), std::atan2(3.0, 18.0), 1e-9);
  EXPECT_NEAR(std::atan2(c.velocity_setpoint_ned_mps.y(), c.velocity_setpoint_ned_mps.x()), 0.0, 1e-9);  // the track
  s.wind_ne_mps.setZero();  // still air: the nose on the ground course
  EXPECT_NEAR(euler_rpy_from_quaternion(WingBorneLaw(config, vehicle, aero).update(s, target, config.dt_s).attitude_setpoint).z(),
              0.0, 1e-9);
}

// A rotor-borne hover at 10 m, pitched, moving north over the ground in 7 m/s of air.
FlightState pitched_in_the_air(double pitch_rad, double north_mps) {
  FlightState s;
  s.position_ned_m = Eigen::Vector3d(0, 0, -10);
  s.velocity_ned_mps = Eigen::Vector3d(north_mps, 0, 0);
  s.airspeed_mps = 7.0;
  s.euler_rpy_rad = Eigen::Vector3d(0, pitch_rad, 0);
  s.attitude = quaternion_from_euler_rpy(s.euler_rpy_rad);
  s.body_to_ned = s.attitude.toRotationMatrix();
  return s;
}

// The multirotor law's command for one step from a fresh law, holding or flying to `to`.
PhaseCommand multirotor_step(const FlightState& s, const Eigen::Vector3d& to) {
  const ControllerConfig config = test::repository_controller_config();
  const AirframeAeroEstimate aero(test::repository_vehicle(), config.aero_estimate);
  MissionTarget target;
  target.phase = FlightPhase::kMultirotor;
  target.position_ned_m = to;
  target.max_horizontal_speed_mps = config.multirotor.max_horizontal_speed_mps;
  RotorBorneLaw law(config, test::repository_vehicle(), aero);
  return law.multirotor(s, target, config.dt_s);
}

// Braking into a 4 m/s headwind at 3 m/s over the ground: the wing lifts more the more the
// body pitches up. The multirotor law's attitude setpoint is the wanted force's direction;
// it must not depend on the measured pitch through the airframe estimate, or the pitch-up
// lifts, the lift tilts the force, and the setpoint runs away.
TEST(RotorBorneLaw, TheMultirotorAttitudeSetpointDoesNotChaseTheWingsLiftAtTheMeasuredPitch) {
  const AirframeAeroEstimate aero(test::repository_vehicle(), test::repository_controller_config().aero_estimate);
  auto setpoint_at_pitch = [&](double pitch_rad) {
    FlightState s = pitched_in_the_air(pitch_rad, 3.0);
    s.aero = aero.estimate(s.body_to_ned.transpose() * s.velocity_ned_mps * (7.0 / 3.0), 7.0, Eigen::Vector3d::Zero());
    return multirotor_step(s, Eigen::Vector3d(2, 0, -10)).attitude_setpoint;
  };
  const Eigen::Quaterniond level = setpoint_at_pitch(0.0);
  const Eigen::Quaterniond pitched = setpoint_at_pitch(0.3);
  EXPECT_NEAR(level.angularDistance(pitched), 0.0, 1e-9);
  // It brakes: the nose up, against the motion.
  EXPECT_GT(euler_rpy_from_quaternion(level).y(), 0.05);
}

// Nose down into 7 m/s of air the wing pushes down; that the law does take (asking for the
// downforce levels the wanted force, a loop that settles), so the rotors carry it.
TEST(RotorBorneLaw, TheMultirotorThrustCarriesTheWingsDownforceAtTheMeasuredPitch) {
  const AirframeAeroEstimate aero(test::repository_vehicle(), test::repository_controller_config().aero_estimate);
  // A 7 m/s headwind, holding over the ground.
  auto thrust_at_pitch = [&](double pitch_rad) {
    return -multirotor_step(pitched_in_the_air(pitch_rad, 0.0), Eigen::Vector3d(0, 0, -10)).force_body_n.z();
  };
  // The airframe's vertical force (NED, down) nose down 0.2 rad, less level's.
  const Eigen::Vector3d flow_ned(7, 0, 0);
  const Eigen::Quaterniond nose_down = quaternion_from_euler_rpy(Eigen::Vector3d(0, -0.2, 0));
  const double downforce_n = (nose_down * aero.estimate(nose_down.conjugate() * flow_ned, 7.0, Eigen::Vector3d::Zero()).force_body_n).z() -
                             aero.estimate(flow_ned, 7.0, Eigen::Vector3d::Zero()).force_body_n.z();
  ASSERT_GT(downforce_n, 5.0);  // the case is one where the wing matters
  // The thrust along the tilted body makes the weight, the level lift's complement and the
  // downforce: at least the downforce more than level.
  EXPECT_GT(thrust_at_pitch(-0.2) - thrust_at_pitch(0.0), 0.9 * downforce_n);
}

TEST(TotalEnergy, AtTrimItAsksForDragAndTheTrimPitch) {
  const auto& vehicle = test::repository_vehicle();
  TotalEnergyController tecs(test::repository_controller_config().fixed_wing, vehicle.mass_kg, vehicle.gravity_mps2, 90.0);
  EnergyInputs in;
  in.altitude_setpoint_m = in.altitude_m = 30.0;
  in.airspeed_setpoint_mps = in.airspeed_mps = 18.0;
  in.drag_n = 9.0;
  in.trim_alpha_rad = 0.02;
  const EnergyCommand cmd = tecs.update(in, 0.004);
  EXPECT_NEAR(cmd.thrust_n, 9.0, 1e-9);
  EXPECT_NEAR(cmd.pitch_setpoint_rad, 0.02, 1e-9);
  // Too low: climb (more thrust, nose up). Too slow at the right height: more thrust,
  // nose down (trade height for speed).
  in.altitude_m = 25.0;
  EnergyCommand low = tecs.update(in, 0.004);
  EXPECT_GT(low.thrust_n, 9.0);
  EXPECT_GT(low.pitch_setpoint_rad, 0.02);
  EXPECT_GT(low.climb_rate_setpoint_mps, 0.0);
  TotalEnergyController fresh(test::repository_controller_config().fixed_wing, vehicle.mass_kg, vehicle.gravity_mps2, 90.0);
  in.altitude_m = 30.0;
  in.airspeed_mps = 15.0;
  const EnergyCommand slow = fresh.update(in, 0.004);
  EXPECT_GT(slow.thrust_n, 9.0);
  EXPECT_LT(slow.pitch_setpoint_rad, 0.02);
}

// A failed actuator's force accelerates the airframe at once; the balance reads it as too
// much speed. The pitch setpoint follows at most a_max / V, and the balance integral does
// not wind up while the slew holds it back.
TEST(TotalEnergy, AnUnaskedAccelerationSlewsThePitchSetpoint) {
  const auto& vehicle = test::repository_vehicle();
  const FixedWingConfig config = test::repository_controller_config().fixed_wing;
  TotalEnergyController tecs(config, vehicle.mass_kg, vehicle.gravity_mps2, 90.0);
  EnergyInputs in;
  in.altitude_setpoint_m = in.altitude_m = 50.0;
  in.airspeed_setpoint_mps = in.airspeed_mps = 18.0;
  in.drag_n = 9.0;
  tecs.engage(in, 9.0, 0.0);
  const double dt_s = 0.004, max_step_rad = config.max_vertical_accel_mps2 / 18.0 * dt_s;
  in.airspeed_rate_mps2 = 5.0;
  double previous_rad = 0.0;
  for (int k = 0; k < 25; ++k) {
    const double pitch_rad = tecs.update(in, dt_s).pitch_setpoint_rad;
    EXPECT_GT(pitch_rad, previous_rad) << "nose up: trade the surplus speed for height";
    EXPECT_LE(pitch_rad - previous_rad, max_step_rad + 1e-12) << "step " << k;
    previous_rad = pitch_rad;
  }
  EXPECT_NEAR(previous_rad, 25 * max_step_rad, 1e-9) << "the slew binds for 0.1 s";
  EXPECT_NEAR(tecs.balance_integral_rad(), 0.0, 1e-12) << "frozen while held back";
  // Unslewed the same balance error asked for the pitch limit within the first step.
  TotalEnergyController restarted(config, vehicle.mass_kg, vehicle.gravity_mps2, 90.0);
  EXPECT_NEAR(restarted.update(in, dt_s).pitch_setpoint_rad, config.max_pitch_rad, 1e-12);
}

}  // namespace
}  // namespace vtol::control

namespace vtol::control {
namespace {

TEST(AttitudeBlend, StartsAtTheOldSetpointAndReachesTheNewLawsWithinItsDuration) {
  const Eigen::Quaterniond from(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY()));
  const Eigen::Quaterniond to = Eigen::Quaterniond::Identity();
  AttitudeBlend blend;
  EXPECT_TRUE(blend.apply(to, 0.004).isApprox(to)) << "not started: the new law's own";
  blend.start(from, 1.0);
  EXPECT_NEAR(blend.apply(to, 0.5).angularDistance(from), 0.0, 1e-12);
  EXPECT_NEAR(blend.apply(to, 0.25).angularDistance(to), 0.05, 1e-9) << "half way after half the time";
  EXPECT_NEAR(blend.apply(to, 0.25).angularDistance(to), 0.025, 1e-9);
  EXPECT_FALSE(blend.active());
  EXPECT_TRUE(blend.apply(to, 0.004).isApprox(to));
  blend.start(from, 0.0);
  EXPECT_TRUE(blend.apply(to, 0.004).isApprox(to)) << "a zero duration is a step";
}

}  // namespace
}  // namespace vtol::control
