// Closed-loop wing-borne tests in the ideal plant with the test wing: airspeed and
// altitude hold, speed and height changes, line following, and that the actuators make
// thrust and control moments only (the wing carries the weight).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <string>

#include "closed_loop.hpp"
#include "vtol/control/rotation.hpp"

namespace vtol::control::test {
namespace {

TestAeroModel test_wing() {
  TestAeroModel aero;
  aero.enabled = true;
  return aero;
}

struct Band {
  double max_airspeed_error_mps = 0.0;
  double max_altitude_error_m = 0.0;
};

// A wing-borne air start at 18 m/s, 30 m, heading north, flying the given waypoints.
std::unique_ptr<ClosedLoop> cruise_from(const std::string& waypoints, const Eigen::Vector3d& start = {0, 0, -30}) {
  return std::make_unique<ClosedLoop>(
      repository_controller_config(),
      mission_from_yaml("acceptance_radius_m: 1\ncruise_acceptance_radius_m: 20\nwaypoints:\n" + waypoints), test_wing(),
      state_at(start, 0.0, 18.0));
}

Band errors_after(const ClosedLoop& loop, double from_s, double airspeed_mps, double altitude_m) {
  Band b;
  for (const auto& row : loop.log()) {
    if (row.time_s < from_s) continue;
    b.max_airspeed_error_mps = std::max(b.max_airspeed_error_mps, std::abs(row.truth.velocity_ned_mps.norm() - airspeed_mps));
    b.max_altitude_error_m = std::max(b.max_altitude_error_m, std::abs(-row.truth.position_ned_m.z() - altitude_m));
  }
  return b;
}

TEST(Cruise, HoldsAirspeedAndAltitudeWithThrustOnly) {
  const auto owned = cruise_from("  - {action: cruise, position_ned_m: [3000, 0, -30], airspeed_mps: 18}\n");
  ClosedLoop& loop = *owned;
  loop.run_for(60.0);
  const Band b = errors_after(loop, 20.0, 18.0, 30.0);
  const Band all = errors_after(loop, 0.0, 18.0, 30.0);
  std::cout << "cruise 18 m/s at 30 m: after 20 s airspeed error " << b.max_airspeed_error_mps << " m/s, altitude error "
            << b.max_altitude_error_m << " m; from the start " << all.max_airspeed_error_mps << " m/s, "
            << all.max_altitude_error_m << " m\n";
  EXPECT_LT(b.max_airspeed_error_mps, 0.3);
  EXPECT_LT(b.max_altitude_error_m, 0.5);
  EXPECT_LT(all.max_altitude_error_m, 1.5);

  // The actuators make thrust along body x only: the wing carries the weight. The thrust
  // balances the test wing's drag (which the controller only estimates).
  const LoopSample& last = loop.log().back();
  EXPECT_EQ(last.output.wrench.phase, FlightPhase::kFixedWing);
  EXPECT_EQ(last.output.wrench.force_body_n.y(), 0.0);
  EXPECT_EQ(last.output.wrench.force_body_n.z(), 0.0);
  Eigen::Vector3d aero_force, aero_moment;
  loop.plant().aero_wrench(last.truth, aero_force, aero_moment);
  const double weight_n = repository_vehicle().weight_n();
  EXPECT_NEAR(-(last.truth.attitude * aero_force).z(), weight_n, 0.01 * weight_n);
  EXPECT_NEAR(last.output.wrench.force_body_n.x(), -aero_force.x(), 0.02 * weight_n);
  EXPECT_NEAR(last.output.wrench.tilt_trim_rad, repository_controller_config().transition.tilt_fixed_wing_rad, 1e-12);
  EXPECT_DOUBLE_EQ(last.output.setpoint.airspeed_mps, 18.0);
  EXPECT_DOUBLE_EQ(last.output.setpoint.altitude_m, 30.0);
  // In steady flight the commanded motion (what sensing pairs with the measurements for
  // the detectors) matches the measured one.
  const Eigen::Vector3d euler = euler_rpy_from_quaternion(last.truth.attitude);
  EXPECT_LT((last.output.setpoint.euler_rpy_rad - euler).norm(), 0.01);
  EXPECT_LT((last.output.setpoint.body_rate_radps - last.truth.rate_body_radps).norm(), 0.01);
  EXPECT_LT((last.output.setpoint.velocity_ned_mps - last.truth.velocity_ned_mps).norm(), 0.05);
}

TEST(Cruise, ClimbsAndSlowsToNewSetpointsWithoutLargeOvershoot) {
  const auto owned = cruise_from("  - {action: cruise, position_ned_m: [5000, 0, -40], airspeed_mps: 16}\n");
  ClosedLoop& loop = *owned;
  loop.run_for(60.0);
  double max_altitude_m = 0.0, min_airspeed_mps = 1e9;
  for (const auto& row : loop.log()) {
    max_altitude_m = std::max(max_altitude_m, -row.truth.position_ned_m.z());
    min_airspeed_mps = std::min(min_airspeed_mps, row.truth.velocity_ned_mps.norm());
  }
  const Band b = errors_after(loop, 40.0, 16.0, 40.0);
  std::cout << "climb 10 m and slow 18 -> 16 m/s: altitude overshoot " << max_altitude_m - 40.0
            << " m, airspeed undershoot " << 16.0 - min_airspeed_mps << " m/s, after 40 s errors "
            << b.max_airspeed_error_mps << " m/s, " << b.max_altitude_error_m << " m\n";
  EXPECT_LT(max_altitude_m - 40.0, 1.0);
  EXPECT_LT(16.0 - min_airspeed_mps, 1.0);
  EXPECT_LT(b.max_airspeed_error_mps, 0.3);
  EXPECT_LT(b.max_altitude_error_m, 0.5);
  // Never near the stall on the way.
  EXPECT_GT(min_airspeed_mps, repository_vehicle().envelope.stall_airspeed_mps + 3.0);
}

TEST(Cruise, CapturesALineFrom40mOffsetAndTurnsCoordinated) {
  // The first waypoint is accepted at once (its radius covers the start) and anchors the
  // line north through the origin; the vehicle starts 40 m east of it, heading north.
  // Then a right-angle turn onto a line to the west.
  const ControllerConfig config = repository_controller_config();
  const auto owned = cruise_from(
      "  - {action: cruise, position_ned_m: [0, 0, -30], acceptance_radius_m: 100}\n"
      "  - {action: cruise, position_ned_m: [600, 0, -30]}\n"
      "  - {action: cruise, position_ned_m: [600, -2000, -30]}\n",
      {0, 40, -30});
  ClosedLoop& loop = *owned;
  EXPECT_TRUE(loop.run_until([](const LoopSample& r) { return r.waypoint_index == 2; }, 120.0));
  const double turn_s = loop.time_s();
  loop.run_for(80.0);

  double max_sideslip = 0.0, max_bank = 0.0, max_altitude_error = 0.0;
  double leg1_cross_track = 0.0, leg2_cross_track = 0.0, overshoot_west = 0.0;
  for (const auto& row : loop.log()) {
    const Eigen::Vector3d v_body = row.truth.attitude.conjugate() * row.truth.velocity_ned_mps;
    const Eigen::Vector3d& p = row.truth.position_ned_m;
    max_sideslip = std::max(max_sideslip, std::abs(std::asin(v_body.y() / v_body.norm())));
    max_bank = std::max(max_bank, std::abs(euler_rpy_from_quaternion(row.truth.attitude).x()));
    max_altitude_error = std::max(max_altitude_error, std::abs(-p.z() - 30.0));
    if (row.waypoint_index == 1 && p.x() > 300.0 && p.x() < 500.0) leg1_cross_track = std::max(leg1_cross_track, std::abs(p.y()));
    if (row.time_s > turn_s) overshoot_west = std::max(overshoot_west, p.x() - 600.0);
    if (row.time_s > turn_s + 50.0) leg2_cross_track = std::max(leg2_cross_track, std::abs(p.x() - 600.0));
  }
  std::cout << "40 m line capture: cross-track " << leg1_cross_track << " m at 300-500 m along; 90 deg turn at "
            << turn_s << " s: overshoot " << overshoot_west << " m, cross-track 50 s later " << leg2_cross_track
            << " m; max sideslip " << max_sideslip << " rad, max bank " << max_bank << " rad, max altitude error "
            << max_altitude_error << " m\n";
  EXPECT_LT(leg1_cross_track, 1.0);
  EXPECT_LT(leg2_cross_track, 1.0);
  // Turning at the bank limit takes a radius V^2 / (g tan(bank)) (~60 m); accepting the
  // corner 20 m early, the vehicle should swing past the new line by less than that.
  const double turn_radius_m = 18.0 * 18.0 / (repository_vehicle().gravity_mps2 * std::tan(config.fixed_wing.max_bank_rad));
  EXPECT_LT(overshoot_west, turn_radius_m);
  EXPECT_LT(max_sideslip, 0.05);
  EXPECT_LT(max_bank, config.fixed_wing.max_bank_rad + 0.05);
  EXPECT_LT(max_altitude_error, 1.5);
}

// A steady side force (4 N east, 0.8 m/s^2: a stuck rudder's fin load at cruise) while
// flying a line north. L1 alone has no integrator and leaves the line by a_side over its
// gain near the line (~6 m here); the bank cancels the measured side specific force.
double steady_cross_track_under_side_force(const ControllerConfig& config) {
  const auto loop = std::make_unique<ClosedLoop>(
      config, mission_from_yaml("acceptance_radius_m: 1\ncruise_acceptance_radius_m: 20\nwaypoints:\n"
                                "  - {action: cruise, position_ned_m: [0, 0, -30], acceptance_radius_m: 100}\n"
                                "  - {action: cruise, position_ned_m: [3000, 0, -30]}\n"),
      test_wing(), state_at({0, 0, -30}, 0.0, 18.0));
  loop->run_for(10.0);
  loop->plant().set_disturbance_force_ned(Eigen::Vector3d(0.0, 4.0, 0.0));
  loop->run_for(50.0);
  double worst_m = 0.0;
  for (const auto& row : loop->log()) {
    if (row.time_s > 40.0) worst_m = std::max(worst_m, std::abs(row.truth.position_ned_m.y()));
  }
  return worst_m;
}

TEST(Cruise, ASteadySideForceIsCancelledByTheBankNotLeftAsAnOffset) {
  ControllerConfig config = repository_controller_config();
  const double compensated_m = steady_cross_track_under_side_force(config);
  config.fixed_wing.side_force_time_constant_s = 0.0;
  config.wind.time_constant_s = 0.0;  // the drift would read as wind and turn the nose into it
  const double uncompensated_m = steady_cross_track_under_side_force(config);
  std::cout << "4 N side force, 30-50 s after it: cross-track " << compensated_m << " m compensated, " << uncompensated_m
            << " m without\n";
  EXPECT_LT(compensated_m, 0.5);
  EXPECT_GT(uncompensated_m, 3.0) << "without the compensation the offset should show: the test would prove nothing";
}

}  // namespace
}  // namespace vtol::control::test
