// Is config/vehicle/tiltrotor.yaml a vehicle that can fly? Computed from the loaded
// description and the plant's own force models (trim solves), not from hard-coded numbers:
// hover well inside the rotors' range, hover with any one motor lost, a cruise trim near
// 18 m/s with the rotors forward, stall below cruise, and a trim for every Table I failure.
#include <gtest/gtest.h>

#include <cmath>

#include "sim_test_support.hpp"
#include "vtol/sim/trim.hpp"

namespace vtol::sim {
namespace {

using test::plant_config;
using test::tiltrotor;

// Margins the flight code needs to manoeuvre around a trim: a trim must exist with every
// rotor below 80 % of its maximum thrust, every tilt 5 deg inside its backward limit and
// every surface within half its travel. Checked by solving on a copy of the vehicle whose
// limits are shrunk by these margins.
constexpr double kMaxTrimThrustFraction = 0.8;
constexpr double kTiltMarginRad = 5.0 * M_PI / 180.0;
constexpr double kSurfaceTravelFraction = 0.5;

vehicle::VehicleDescription with_margins(vehicle::VehicleDescription v) {
  for (auto& r : v.rotors) {
    r.max_thrust_n *= kMaxTrimThrustFraction;
    r.tilt_min_rad += kTiltMarginRad;
  }
  for (auto& a : v.actuators) {
    if (a.kind == vehicle::ActuatorKind::kRotorThrust) a.max *= kMaxTrimThrustFraction;
    if (a.kind == vehicle::ActuatorKind::kTilt) a.min += kTiltMarginRad;
    if (a.kind == vehicle::ActuatorKind::kSurface) {
      a.min *= kSurfaceTravelFraction;
      a.max *= kSurfaceTravelFraction;
    }
  }
  return v;
}

class VehicleConsistency : public ::testing::Test {
 protected:
  const vehicle::VehicleDescription& v = tiltrotor();
  const vehicle::VehicleDescription margined = with_margins(tiltrotor());
  StaticForceModel model{tiltrotor(), plant_config().rotor_drag_coefficient};
  StaticForceModel margined_model{margined, plant_config().rotor_drag_coefficient};
};

TEST_F(VehicleConsistency, HoversAtAboutAQuarterOfMaximumThrust) {
  const TrimResult hover = solve_hover_trim(model);
  ASSERT_TRUE(hover.converged);
  // The authors' model hovers at about 27 % of maximum thrust per rotor.
  EXPECT_NEAR(hover.max_thrust_fraction, 0.27, 0.02);
  double total = 0.0;
  for (int r = 0; r < v.rotor_count(); ++r) {
    total += hover.actuators[v.thrust_index(r)];
    EXPECT_NEAR(hover.actuators[v.tilt_index(r)], 0.0, 1e-9);
  }
  EXPECT_NEAR(total, v.weight_n(), 1e-6);
}

TEST_F(VehicleConsistency, HoverWithAnyOneMotorLost) {
  for (int lost = 0; lost < v.rotor_count(); ++lost) {
    const TrimResult t = solve_hover_trim(margined_model, lost);
    const std::string what = "motor " + v.rotors[lost].name + " lost";
    EXPECT_TRUE(t.converged) << what << ": residual " << t.residual_norm;
    EXPECT_EQ(t.actuators[v.thrust_index(lost)], 0.0) << what;
    // The yaw torque of the remaining diagonal pair is cancelled by tilting (thrust
    // vectoring), one arm forward and one back: some tilt is back of vertical.
    EXPECT_LT(t.actuators.segment(v.tilt_index(0), v.rotor_count()).minCoeff(), -0.05) << what;
  }
}

TEST_F(VehicleConsistency, CruiseTrimNearEighteenMetresPerSecondWithRotorsForward) {
  const double cruise = v.envelope.cruise_airspeed_mps;
  EXPECT_NEAR(cruise, 18.0, 2.0);
  const TrimResult t = solve_cruise_trim(margined_model, cruise, M_PI / 2);
  ASSERT_TRUE(t.converged);
  for (int r = 0; r < v.rotor_count(); ++r) EXPECT_NEAR(t.actuators[v.tilt_index(r)], M_PI / 2, 1e-9);  // fully forward
  // The wing carries the weight: the rotors only overcome drag.
  EXPECT_LT(t.max_thrust_fraction, 0.25);
  EXPECT_GT(t.max_thrust_fraction, 0.0);
  EXPECT_NEAR(-t.aerodynamic.force_body_n.z() / v.weight_n(), 1.0, 0.02);
  // Pitch moment balance: wing, tail and elevator trim (within half its travel, as solved
  // on the margined vehicle), and the elevator does real work.
  EXPECT_GT(std::abs(t.actuators[v.actuator_index("elevator")]), 0.01);
  // The wing flies well below its stall angle.
  const StallPoint stall = wing_stall_point(v);
  EXPECT_LT(t.angle_of_attack_rad, stall.alpha_at_max_rad - 0.1);
}

// Lowest airspeed with a level wing-borne trim (rotors forward), to 0.1 m/s.
double minimum_trim_airspeed(const StaticForceModel& model, double from_mps) {
  double speed = from_mps;
  while (speed > 1.0 && solve_cruise_trim(model, speed - 0.1, M_PI / 2).converged) speed -= 0.1;
  return speed;
}

TEST_F(VehicleConsistency, StallSpeedBelowCruiseAndTheEnvelopeIsConservative) {
  const auto& env = v.envelope;
  const StallPoint stall = wing_stall_point(v);
  EXPECT_LT(stall.stall_speed_mps, 0.7 * env.cruise_airspeed_mps);
  // Wing-borne flight ends where the wing stalls or the elevator runs out of travel,
  // whichever comes first; the envelope's stall speed may be cautious, never optimistic.
  const double lowest = minimum_trim_airspeed(model, env.cruise_airspeed_mps);
  EXPECT_GE(lowest, stall.stall_speed_mps);
  EXPECT_GE(env.stall_airspeed_mps, lowest);
  // Transition ends above it with margin: the trim there leaves half the elevator travel.
  EXPECT_GT(env.transition_airspeed_mps, env.stall_airspeed_mps);
  EXPECT_LT(env.transition_airspeed_mps, env.cruise_airspeed_mps);
  EXPECT_TRUE(solve_cruise_trim(margined_model, env.transition_airspeed_mps, M_PI / 2).converged);
}

TEST_F(VehicleConsistency, EveryTableOneFailureHasATrim) {
  const TrimResult hover = solve_hover_trim(margined_model);
  const TrimResult cruise = solve_cruise_trim(margined_model, v.envelope.cruise_airspeed_mps, M_PI / 2);
  auto in_hover = [&](ActuatorFault f) {
    TrimCondition c;
    c.reference = hover.actuators;
    c.faults.push_back(f);
    return solve_trim(margined_model, c);
  };
  auto in_cruise = [&](ActuatorFault f) {
    TrimCondition c;
    c.airspeed_mps = cruise.airspeed_mps;
    c.reference = cruise.actuators;
    c.reference_alpha_rad = cruise.angle_of_attack_rad;
    c.faults.push_back(f);
    return solve_trim(margined_model, c);
  };
  auto expect_trim = [](const TrimResult& t, const char* what) { EXPECT_TRUE(t.converged) << what << ": residual " << t.residual_norm; };
  const double deg = M_PI / 180.0;
  expect_trim(in_hover({v.actuator_index("tilt_front_right"), FaultKind::kLock, 60 * deg, 0}), "tilt locked 60 deg, hover");
  expect_trim(in_hover({v.actuator_index("rotor_front_right"), FaultKind::kLoss, 0.0, 0}), "motor lost, hover");
  expect_trim(in_cruise({v.actuator_index("rotor_front_right"), FaultKind::kLoss, 0.0, 0}), "motor lost, cruise");
  expect_trim(in_cruise({v.actuator_index("elevator"), FaultKind::kLock, 6 * deg, 0}), "elevator locked 6 deg, cruise");
  expect_trim(in_cruise({v.actuator_index("aileron_left"), FaultKind::kLock, 15 * deg, 0}), "aileron locked 15 deg, cruise");
}

TEST_F(VehicleConsistency, FlightCodeDampingMatchesThePlantAtCruise) {
  // The description's lumped damping (for the linearised flight code) against the plant's
  // aerodynamics: moment per rad/s per Pa about each axis at the cruise airspeed.
  const double speed = v.envelope.cruise_airspeed_mps;
  const double q = 0.5 * v.air_density_kgpm3 * speed * speed;
  const Eigen::Vector3d air(speed, 0.0, 0.0);
  const BodyWrench still = model.aerodynamics().wrench(air, Eigen::Vector3d::Zero(), SurfaceDeflections::Zero());
  for (int axis = 0; axis < 3; ++axis) {
    Eigen::Vector3d rate = Eigen::Vector3d::Zero();
    rate[axis] = 0.01;
    const BodyWrench turning = model.aerodynamics().wrench(air, rate, SurfaceDeflections::Zero());
    const double plant_damping = -(turning.moment_body_nm[axis] - still.moment_body_nm[axis]) / (rate[axis] * q);
    EXPECT_NEAR(v.damping_nm_per_radps_per_pa[axis] / plant_damping, 1.0, 0.1) << "axis " << axis;
  }
}

TEST_F(VehicleConsistency, TrimNeedsTheTiltsBackOfVerticalWhenAMotorIsLost) {
  // The check of the vehicle reference: with tilts limited to >= 0 no level hover trim
  // exists after a motor loss, so the description's tilt range must reach back.
  vehicle::VehicleDescription forward_only = v;
  for (auto& r : forward_only.rotors) r.tilt_min_rad = 0.0;
  for (auto& a : forward_only.actuators) {
    if (a.kind == vehicle::ActuatorKind::kTilt) a.min = 0.0;
  }
  const StaticForceModel limited(forward_only, plant_config().rotor_drag_coefficient);
  EXPECT_FALSE(solve_hover_trim(limited, 0).converged);
  for (const auto& r : v.rotors) EXPECT_LT(r.tilt_min_rad, -10.0 * M_PI / 180.0);
}

}  // namespace
}  // namespace vtol::sim
