// Mission progress across a controller restart: a tracker resumed from the progress of
// another continues the hold where that one was, instead of flying the mission again.
#include <gtest/gtest.h>

#include "closed_loop.hpp"
#include "vtol/control/mission_progress.hpp"
#include "vtol/control/mission_tracker.hpp"

namespace vtol::control::test {
namespace {

constexpr double kDt_s = 0.004;
constexpr const char* kTwoHovers = R"(
acceptance_radius_m: 1
cruise_acceptance_radius_m: 20
waypoints:
  - {action: hover, position_ned_m: [0, 0, -10], hold_s: 22}
  - {action: hover, position_ned_m: [6, 0, -10], hold_s: 60}
)";

FlightState at_rest_at(const Eigen::Vector3d& p) {
  FlightState s;
  s.position_ned_m = p;
  return s;
}

// Steps at rest over the first waypoint until the second is active; returns the time taken.
double time_to_second_waypoint(MissionTracker& t) {
  const FlightState s = at_rest_at({0, 0, -10});
  for (int k = 0; k < 10000; ++k) {
    if (t.update(s, 0.0, 0.0, kDt_s).waypoint_index == 1) return k * kDt_s;
  }
  return 1e9;
}

TEST(MissionProgress, AResumedTrackerHoldsOnlyWhatIsLeftOfTheHold) {
  MissionTracker dead(mission_from_yaml(kTwoHovers), repository_controller_config(), repository_vehicle());
  const FlightState s = at_rest_at({0, 0, -10});
  for (int k = 0; k < 2500; ++k) dead.update(s, 0.0, 0.0, kDt_s);  // 10 s of the 22 s hold
  const MissionProgress before = dead.progress(10.0);
  EXPECT_EQ(before.waypoint_index, 0u);
  EXPECT_TRUE(before.active);
  EXPECT_NEAR(before.timer_s, 10.0, 2 * kDt_s);

  MissionTracker restarted(mission_from_yaml(kTwoHovers), repository_controller_config(), repository_vehicle());
  restarted.resume(parse_mission_progress(ConfigNode::parse(to_yaml(before), "progress.yaml"), 2));
  EXPECT_NEAR(time_to_second_waypoint(restarted), 12.0, 2 * kDt_s) << "the 22 s hold, 10 s of it done";

  MissionTracker fresh(mission_from_yaml(kTwoHovers), repository_controller_config(), repository_vehicle());
  EXPECT_NEAR(time_to_second_waypoint(fresh), 22.0, 2 * kDt_s) << "without the progress, the whole hold again";
}

TEST(MissionProgress, ACompletedMissionStaysComplete) {
  MissionTracker t(mission_from_yaml(kTwoHovers), repository_controller_config(), repository_vehicle());
  MissionProgress p;
  p.waypoint_index = 1;
  p.active = true;
  p.timer_s = 60.0;
  p.complete = true;
  t.resume(p);
  const MissionTarget& target = t.update(at_rest_at({6, 0, -10}), 0.0, 0.0, kDt_s);
  EXPECT_TRUE(t.complete());
  EXPECT_EQ(target.waypoint_index, 1);
  EXPECT_DOUBLE_EQ(target.position_ned_m.x(), 6.0);
}

TEST(MissionProgress, AWaypointBeyondTheMissionIsAConfigErrorNamingTheField) {
  MissionProgress p;
  p.waypoint_index = 5;
  try {
    parse_mission_progress(ConfigNode::parse(to_yaml(p), "progress.yaml"), 2);
    FAIL() << "waypoint 5 of 2 accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("waypoint_index"), std::string::npos) << e.what();
  }
}

// A back-transition in a 4 m/s wind: stopped over the ground, the airspeed stays 4 m/s, and
// the tilt schedule's target with it (0.14 rad, not upright). It ends once the rotors are
// where the airspeed asks; a tilt still moving towards that target does not end it.
TEST(MissionTracker, ABackTransitionInAWindEndsWithTheRotorsWhereTheAirspeedAsks) {
  const ControllerConfig config = repository_controller_config();
  MissionTracker t(mission_from_yaml("acceptance_radius_m: 1\ncruise_acceptance_radius_m: 20\nwaypoints:\n"
                                     "  - {action: back_transition, position_ned_m: [0, 0, -30]}\n"
                                     "  - {action: hover, position_ned_m: [10, 0, -30], hold_s: 5}\n"),
                   config, repository_vehicle());
  FlightState s = at_rest_at({0, 0, -30});
  s.airspeed_mps = 4.0;
  const double target_rad = 0.14;
  EXPECT_EQ(t.update(s, 1.0, target_rad, kDt_s).phase, FlightPhase::kTransitionToMultirotor);
  EXPECT_EQ(t.update(s, target_rad + 0.1, target_rad, kDt_s).phase, FlightPhase::kTransitionToMultirotor);
  EXPECT_EQ(t.update(s, target_rad, target_rad, kDt_s).phase, FlightPhase::kMultirotor);
}

}  // namespace
}  // namespace vtol::control::test
