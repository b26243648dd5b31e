// A full mission in the ideal plant with the test wing: take-off, hover waypoints,
// transition, cruise waypoints with turns, back-transition, hover, landing. Checks the
// phase sequence, altitude bounds, the tilt schedule, rotor lift fading in the
// transition, and the touchdown.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

#include "closed_loop.hpp"
#include "vtol/control/rotation.hpp"

namespace vtol::control::test {
namespace {

// The transition heads east from a north-facing hover: the vehicle turns on the spot
// first. Three cruise legs with right-angle turns, then back-transition heading south.
constexpr const char* kMission = R"(
acceptance_radius_m: 1
cruise_acceptance_radius_m: 20
waypoints:
  - {action: takeoff, position_ned_m: [0, 0, -20]}
  - {action: hover, position_ned_m: [20, 0, -20], hold_s: 2}
  - {action: hover, position_ned_m: [20, 20, -20], hold_s: 2}
  - {action: transition, position_ned_m: [20, 220, -20]}
  - {action: cruise, position_ned_m: [20, 450, -30]}
  - {action: cruise, position_ned_m: [300, 450, -30]}
  - {action: cruise, position_ned_m: [300, 100, -30]}
  - {action: back_transition, position_ned_m: [300, -100, -30]}
  - {action: hover, position_ned_m: [300, 0, -30], hold_s: 2}
  - {action: land, position_ned_m: [300, 0, 0]}
)";

class FullMission : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    TestAeroModel aero;
    aero.enabled = true;
    loop_ = new ClosedLoop(repository_controller_config(), mission_from_yaml(kMission), aero, state_at({0, 0, 0}));
    completed_ = loop_->run_until([](const LoopSample&) { return loop_->controller().status().mission_complete; }, 400.0);
    loop_->run_for(2.0);  // resting on the ground after touchdown
  }
  static void TearDownTestSuite() {
    delete loop_;
    loop_ = nullptr;
  }
  static ClosedLoop* loop_;
  static bool completed_;
};
ClosedLoop* FullMission::loop_ = nullptr;
bool FullMission::completed_ = false;

TEST_F(FullMission, CompletesWithThePhasesInOrderAndLandsOnTheWaypoint) {
  ASSERT_TRUE(completed_) << "mission not complete after " << loop_->time_s() << " s";
  std::vector<FlightPhase> phases;
  for (const auto& row : loop_->log()) {
    if (phases.empty() || phases.back() != row.output.wrench.phase) phases.push_back(row.output.wrench.phase);
  }
  const std::vector<FlightPhase> expected{FlightPhase::kMultirotor, FlightPhase::kTransitionToFixedWing,
                                          FlightPhase::kFixedWing, FlightPhase::kTransitionToMultirotor,
                                          FlightPhase::kMultirotor, FlightPhase::kLanding, FlightPhase::kGround};
  EXPECT_EQ(phases, expected);

  // The transition starts only once the vehicle has turned to the (eastbound) line.
  for (const auto& row : loop_->log()) {
    if (row.output.wrench.phase != FlightPhase::kTransitionToFixedWing) continue;
    const double yaw = euler_rpy_from_quaternion(row.truth.attitude).z();
    EXPECT_NEAR(yaw, M_PI / 2, repository_controller_config().multirotor.yaw_align_tolerance_rad);
    break;
  }

  const LoopSample& last = loop_->log().back();
  const double landing_error_m = (last.truth.position_ned_m - Eigen::Vector3d(300, 0, 0)).norm();
  std::cout << "mission: complete after " << loop_->time_s() - 2.0 << " s, landing error " << landing_error_m
            << " m, touchdown at " << loop_->plant().touchdown_speed_mps() << " m/s\n";
  EXPECT_TRUE(loop_->plant().on_ground());
  EXPECT_LT(landing_error_m, 0.5);
  EXPECT_LT(loop_->plant().touchdown_speed_mps(), repository_vehicle().ground.crash_vertical_speed_mps / 2.0);
  EXPECT_EQ(last.output.wrench.force_body_n.norm(), 0.0);  // motors idle on the ground
  EXPECT_LT(loop_->time_s(), 250.0);
}

TEST_F(FullMission, AltitudeStaysWithinAMetreOfTheMissionBandAndTransitionSetpoint) {
  // Waypoint heights span 20..30 m in the air: from reaching 20 m after take-off to the
  // landing descent the vehicle stays within 1 m of that band, and within 1 m of the
  // commanded altitude during both transitions.
  double worst_band_m = 0.0, worst_transition_m = 0.0;
  bool airborne = false;
  for (const auto& row : loop_->log()) {
    const double altitude_m = -row.truth.position_ned_m.z();
    const FlightPhase phase = row.output.wrench.phase;
    if (row.waypoint_index >= 1 && altitude_m >= 20.0 && phase == FlightPhase::kMultirotor) airborne = true;
    if (phase == FlightPhase::kLanding) airborne = false;
    if (airborne) worst_band_m = std::max({worst_band_m, 20.0 - altitude_m, altitude_m - 30.0});
    if (phase == FlightPhase::kTransitionToFixedWing || phase == FlightPhase::kTransitionToMultirotor) {
      worst_transition_m = std::max(worst_transition_m, std::abs(altitude_m - row.output.setpoint.altitude_m));
    }
  }
  std::cout << "mission: worst excursion outside 20..30 m " << worst_band_m << " m, worst transition altitude error "
            << worst_transition_m << " m\n";
  EXPECT_LT(worst_band_m, 1.0);
  EXPECT_LT(worst_transition_m, 1.0);
}

TEST_F(FullMission, TiltTrimFollowsTheScheduleWithinItsRateAndRange) {
  const ControllerConfig config = repository_controller_config();
  const double rate_limit = repository_vehicle().envelope.max_tilt_rate_schedule_radps;
  double previous = 0.0, max_rate = 0.0, max_tilt = 0.0;
  for (const auto& row : loop_->log()) {
    const double tilt = row.output.wrench.tilt_trim_rad;
    max_rate = std::max(max_rate, std::abs(tilt - previous) / config.dt_s);
    max_tilt = std::max(max_tilt, tilt);
    previous = tilt;
    const FlightPhase phase = row.output.wrench.phase;
    if (phase == FlightPhase::kMultirotor || phase == FlightPhase::kLanding || phase == FlightPhase::kGround) {
      EXPECT_EQ(tilt, 0.0) << "at " << row.time_s << " s";
    }
    if (phase == FlightPhase::kFixedWing) {
      EXPECT_NEAR(tilt, config.transition.tilt_fixed_wing_rad, 1e-9);
    }
  }
  EXPECT_LE(max_rate, rate_limit + 1e-9);
  EXPECT_NEAR(max_tilt, config.transition.tilt_fixed_wing_rad, 1e-9);
}

TEST_F(FullMission, RotorLiftFadesAsWingLiftBuildsInTheTransition) {
  // Forward transition: the actuators' upward force is the weight at low airspeed and at
  // most a small fraction of it once the wing flies; body-x force accelerates the vehicle.
  const double weight_n = repository_vehicle().weight_n();
  double lift_slow = 0.0, lift_fast = 0.0, max_forward_n = 0.0;
  for (const auto& row : loop_->log()) {
    if (row.output.wrench.phase != FlightPhase::kTransitionToFixedWing) continue;
    const double airspeed = row.truth.velocity_ned_mps.norm();
    const double rotor_lift_n = -row.output.wrench.force_body_n.z();
    if (airspeed < 2.0) lift_slow = std::max(lift_slow, rotor_lift_n);
    if (airspeed > 13.0) lift_fast = std::max(lift_fast, rotor_lift_n);
    max_forward_n = std::max(max_forward_n, row.output.wrench.force_body_n.x());
  }
  std::cout << "transition: rotor lift " << lift_slow / weight_n << " W below 2 m/s, " << lift_fast / weight_n
            << " W (at most) above 13 m/s, max forward force " << max_forward_n << " N\n";
  EXPECT_GT(lift_slow, 0.9 * weight_n);
  EXPECT_LT(lift_fast, 0.2 * weight_n);
  EXPECT_GT(max_forward_n, 0.5 * repository_vehicle().mass_kg * repository_controller_config().transition.forward_accel_mps2);
}

// Where the back-transition ends, the multirotor law takes the attitude from the wing
// trim's pitch to its own thrust-vector attitude: blended over transition.hover_entry_blend_s,
// not stepped (a step there cost a three-rotor vehicle 18-25 deg of attitude error).
double largest_setpoint_step_at_hover_entry_rad(const ClosedLoop& loop) {
  const auto& log = loop.log();
  for (std::size_t i = 1; i < log.size(); ++i) {
    if (log[i - 1].output.setpoint.phase == FlightPhase::kTransitionToMultirotor &&
        log[i].output.setpoint.phase == FlightPhase::kMultirotor) {
      double largest = 0.0;
      for (std::size_t k = i; k < std::min(log.size(), i + 50); ++k) {
        const Eigen::Quaterniond a = quaternion_from_euler_rpy(log[k - 1].output.setpoint.euler_rpy_rad);
        const Eigen::Quaterniond b = quaternion_from_euler_rpy(log[k].output.setpoint.euler_rpy_rad);
        largest = std::max(largest, a.angularDistance(b));
      }
      return largest;
    }
  }
  return -1.0;  // no hover entry
}

TEST_F(FullMission, TheAttitudeSetpointRampsIntoTheHoverWhereTheBackTransitionEnds) {
  ASSERT_TRUE(completed_);
  const double with_blend = largest_setpoint_step_at_hover_entry_rad(*loop_);
  ControllerConfig stepped = repository_controller_config();
  stepped.transition.hover_entry_blend_s = 0.0;
  TestAeroModel aero;
  aero.enabled = true;
  ClosedLoop without(stepped, mission_from_yaml(kMission), aero, state_at({0, 0, 0}));
  without.run_until([&](const LoopSample&) { return without.controller().status().mission_complete; }, 400.0);
  const double without_blend = largest_setpoint_step_at_hover_entry_rad(without);
  std::cout << "hover entry: largest setpoint step " << with_blend * 180.0 / M_PI << " deg blended, "
            << without_blend * 180.0 / M_PI << " deg stepped\n";
  ASSERT_GE(with_blend, 0.0) << "no hover entry after the back-transition";
  ASSERT_GT(without_blend, 0.02) << "the stepped setpoint makes no step here: the case tests nothing";
  EXPECT_LT(with_blend, 0.25 * without_blend);
}

TEST(MissionRobustness, CompletesWithA40msLagOnTheWrench) {
  // The real actuators are not ideal (rotor spin-up 12-25 ms, tilt servos 40 ms, surfaces
  // 30 ms): the same mission with a 40 ms first-order lag between command and wrench.
  TestAeroModel aero;
  aero.enabled = true;
  ClosedLoop loop(repository_controller_config(), mission_from_yaml(kMission), aero, state_at({0, 0, 0}));
  loop.plant().set_wrench_time_constant(0.04);
  ASSERT_TRUE(loop.run_until([&](const LoopSample&) { return loop.controller().status().mission_complete; }, 400.0));
  double max_rate = 0.0, worst_band_m = 0.0;
  bool airborne = false;
  for (const auto& row : loop.log()) {
    max_rate = std::max(max_rate, row.truth.rate_body_radps.norm());
    const double altitude_m = -row.truth.position_ned_m.z();
    if (row.waypoint_index >= 1 && altitude_m >= 20.0 && row.output.wrench.phase == FlightPhase::kMultirotor) airborne = true;
    if (row.output.wrench.phase == FlightPhase::kLanding) airborne = false;
    if (airborne) worst_band_m = std::max({worst_band_m, 20.0 - altitude_m, altitude_m - 30.0});
  }
  std::cout << "mission with 40 ms wrench lag: " << loop.time_s() << " s, max body rate " << max_rate
            << " rad/s, worst excursion outside 20..30 m " << worst_band_m << " m\n";
  EXPECT_LT(max_rate, 3.0);
  EXPECT_LT(worst_band_m, 1.0);
  EXPECT_LT(loop.plant().touchdown_speed_mps(), 1.0);
}

}  // namespace
}  // namespace vtol::control::test
