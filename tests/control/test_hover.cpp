// Closed-loop hover tests in the ideal plant: the hover wrench, disturbance rejection by
// the velocity integral, and 10 m steps (horizontal and vertical).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "closed_loop.hpp"

namespace vtol::control::test {
namespace {

Mission hover_at(const Eigen::Vector3d& p, double hold_s = 600.0) {
  Mission m;
  Waypoint w;
  w.action = WaypointAction::kHover;
  w.position_ned_m = p;
  w.acceptance_radius_m = 0.5;
  w.hold_s = hold_s;
  m.waypoints.push_back(w);
  return m;
}

TEST(Hover, WrenchEqualsWeightWhenLevelAtRestOnTheSetpoint) {
  const auto& vehicle = repository_vehicle();
  FlightController controller(repository_controller_config(), vehicle, hover_at({0, 0, -10}));
  IdealPlant plant(vehicle, TestAeroModel{});
  plant.set_state(state_at({0, 0, -10}, 0.3));
  const ControllerOutput& out = controller.step(plant.sense());
  EXPECT_EQ(out.wrench.phase, FlightPhase::kMultirotor);
  EXPECT_NEAR(out.wrench.force_body_n.z(), -vehicle.weight_n(), 0.005 * vehicle.weight_n());
  EXPECT_NEAR(out.wrench.force_body_n.head<2>().norm(), 0.0, 1e-9);
  EXPECT_NEAR(out.wrench.moment_body_nm.norm(), 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(out.wrench.tilt_trim_rad, 0.0);
  EXPECT_NEAR(out.setpoint.altitude_m, 10.0, 1e-12);
}

TEST(Hover, WrenchStaysAtWeightInALongClosedLoopHover) {
  const auto& vehicle = repository_vehicle();
  ClosedLoop loop(repository_controller_config(), hover_at({0, 0, -10}), TestAeroModel{}, state_at({0, 0, -10}));
  loop.run_for(10.0);
  const LoopSample& last = loop.log().back();
  EXPECT_NEAR(last.output.wrench.force_body_n.z(), -vehicle.weight_n(), 0.005 * vehicle.weight_n());
  EXPECT_LT((last.truth.position_ned_m - Eigen::Vector3d(0, 0, -10)).norm(), 1e-3);
}

// Largest distance from `p` over the log rows with time in [from_s, to_s].
double max_error(const ClosedLoop& loop, const Eigen::Vector3d& p, double from_s, double to_s) {
  double worst = 0.0;
  for (const auto& row : loop.log()) {
    if (row.time_s >= from_s && row.time_s <= to_s) worst = std::max(worst, (row.truth.position_ned_m - p).norm());
  }
  return worst;
}

TEST(Hover, HoldsPositionWithin10cmUnderAConstantDisturbanceForce) {
  const Eigen::Vector3d target(0, 0, -10);
  const Eigen::Vector3d disturbance_n(3.0, -2.0, 1.5);  // a steady gust and a heavier payload
  ClosedLoop loop(repository_controller_config(), hover_at(target), TestAeroModel{}, state_at(target));
  loop.run_for(2.0);
  loop.plant().set_disturbance_force_ned(disturbance_n);
  loop.run_for(28.0);
  const double peak = max_error(loop, target, 2.0, 30.0);
  const double settled = max_error(loop, target, 20.0, 30.0);
  std::cout << "disturbance " << disturbance_n.norm() << " N: peak error " << peak << " m, after 18 s " << settled << " m\n";
  EXPECT_LT(settled, 0.1);
  EXPECT_LT(peak, 0.5);
  // The actuators now push against the disturbance: their NED force cancels it.
  const LoopSample& last = loop.log().back();
  const Eigen::Vector3d actuator_ned = last.truth.attitude * last.output.wrench.force_body_n;
  const Eigen::Vector3d weight_ned(0, 0, repository_vehicle().weight_n());
  EXPECT_LT((actuator_ned + disturbance_n + weight_ned).norm(), 0.05);
}

TEST(Hover, WithoutTheVelocityIntegralTheSameDisturbanceLeavesAnOffset) {
  // The check above must be able to fail: the same loop without integral action holds
  // the position off by more than 10 cm (steady offset d / (m Kv Kp) ~ 0.26 m).
  ControllerConfig config = repository_controller_config();
  config.multirotor.velocity_integral_gain_horizontal_per_s2 = 0.0;
  config.multirotor.velocity_integral_gain_vertical_per_s2 = 0.0;
  const Eigen::Vector3d target(0, 0, -10);
  ClosedLoop loop(config, hover_at(target), TestAeroModel{}, state_at(target));
  loop.plant().set_disturbance_force_ned({3.0, -2.0, 1.5});
  loop.run_for(30.0);
  EXPECT_GT(max_error(loop, target, 20.0, 30.0), 0.1);
}

struct StepResult {
  double overshoot_m = 0.0;
  double settling_time_s = 0.0;   // last time outside the 2 % band
  double max_off_axis_m = 0.0;
};

StepResult run_step(const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  Mission m = hover_at(from, 0.0);
  m.waypoints.push_back(hover_at(to).waypoints.front());
  ClosedLoop loop(repository_controller_config(), std::move(m), TestAeroModel{}, state_at(from));
  loop.run_for(30.0);
  const Eigen::Vector3d axis = (to - from).normalized();
  const double length = (to - from).norm();
  StepResult r;
  for (const auto& row : loop.log()) {
    const Eigen::Vector3d rel = row.truth.position_ned_m - from;
    const double along = rel.dot(axis);
    r.overshoot_m = std::max(r.overshoot_m, along - length);
    r.max_off_axis_m = std::max(r.max_off_axis_m, (rel - along * axis).norm());
    if (std::abs(along - length) > 0.02 * length) r.settling_time_s = row.time_s;
  }
  return r;
}

TEST(Hover, TenMetreHorizontalStepWithoutOvershootAndSettles) {
  const StepResult r = run_step({0, 0, -10}, {10, 0, -10});
  std::cout << "10 m north step: overshoot " << r.overshoot_m << " m, 2 % settling " << r.settling_time_s
            << " s, off-axis " << r.max_off_axis_m << " m\n";
  EXPECT_LT(r.overshoot_m, 1.0);
  EXPECT_LT(r.settling_time_s, 8.0);
  EXPECT_LT(r.max_off_axis_m, 0.2);
}

TEST(Hover, TenMetreClimbWithoutOvershootAndSettles) {
  const StepResult r = run_step({0, 0, -10}, {0, 0, -20});
  std::cout << "10 m climb: overshoot " << r.overshoot_m << " m, 2 % settling " << r.settling_time_s << " s, off-axis "
            << r.max_off_axis_m << " m\n";
  EXPECT_LT(r.overshoot_m, 1.0);
  EXPECT_LT(r.settling_time_s, 10.0);
  EXPECT_LT(r.max_off_axis_m, 0.05);
}

}  // namespace
}  // namespace vtol::control::test
