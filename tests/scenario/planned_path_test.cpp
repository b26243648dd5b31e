// The planned path: cross-track distance, the mission's end, and waypoint progress in order.
#include <gtest/gtest.h>

#include "scenario_test_support.hpp"
#include "vtol/scenario/planned_path.hpp"

namespace vtol::scenario::test {
namespace {

control::Waypoint waypoint(control::WaypointAction action, const Eigen::Vector3d& p, double radius_m) {
  control::Waypoint w;
  w.action = action;
  w.position_ned_m = p;
  w.acceptance_radius_m = radius_m;
  return w;
}

TEST(PlannedPath, CrossTrackIsTheHorizontalDistanceToTheNearestLeg) {
  const PlannedPath path(hover_mission({{20, 0, -10}, {20, 10, -10}}), {0, 0, -10});
  EXPECT_NEAR(path.cross_track_m({10, 3, -15}), 3.0, 1e-12);      // beside leg 1, height ignored
  EXPECT_NEAR(path.cross_track_m({22, 5, -10}), 2.0, 1e-12);      // beside leg 2
  EXPECT_NEAR(path.cross_track_m({-4, 3, -10}), 5.0, 1e-12);      // behind the start: to the start point
  EXPECT_NEAR(path.cross_track_m({20, 14, -10}), 4.0, 1e-12);     // beyond a hover end: to the end point
}

TEST(PlannedPath, ACruiseEndingIsALineBeyondItsLastWaypoint) {
  control::Mission m;
  m.waypoints = {waypoint(control::WaypointAction::kCruise, {250, 0, -50}, 20.0),
                 waypoint(control::WaypointAction::kCruise, {500, 0, -50}, 20.0)};
  PlannedPath path(m, {0, 0, -50});
  EXPECT_NEAR(path.cross_track_m({800, 2, -50}), 2.0, 1e-12);                // the controller keeps flying the line
  EXPECT_NEAR(path.final_position_error_m({800, 3, -46}), 5.0, 1e-12);       // 3D distance to that line
  path.update_progress({240, 0, -50}, false, false);                         // within 20 m of the first
  EXPECT_EQ(path.waypoints_reached(), 1);
  path.update_progress({470, 1, -50}, false, false);                         // 30 m short of the second
  EXPECT_EQ(path.waypoints_reached(), 1);
  path.update_progress({520, 30, -50}, false, false);                        // past it along the leg
  EXPECT_TRUE(path.complete());
}

TEST(PlannedPath, WaypointsCountOnlyInOrderAndALandingOnlyOnTheGround) {
  control::Mission m;
  m.waypoints = {waypoint(control::WaypointAction::kTakeoff, {0, 0, -20}, 1.0),
                 waypoint(control::WaypointAction::kTransition, {200, 0, -20}, 1.0),
                 waypoint(control::WaypointAction::kCruise, {500, 0, -20}, 20.0),
                 waypoint(control::WaypointAction::kBackTransition, {620, 0, -20}, 1.0),
                 waypoint(control::WaypointAction::kLand, {620, 0, 0}, 1.0)};
  PlannedPath path(m, {0, 0, -0.17});
  path.update_progress({619.8, 0, -0.2}, true, false);  // on the landing point before anything else
  EXPECT_EQ(path.waypoints_reached(), 0);
  path.update_progress({0, 0, -19.5}, false, false);
  EXPECT_EQ(path.waypoints_reached(), 1);
  path.update_progress({490, 0, -20}, false, false);    // the transition ends where the cruise begins
  EXPECT_EQ(path.waypoints_reached(), 3);
  path.update_progress({620.3, 0, -8}, false, false);   // above the landing point, still flying
  EXPECT_EQ(path.waypoints_reached(), 3);
  path.update_progress({620.3, 0, -0.17}, true, true);  // on the ground, but crashed
  EXPECT_EQ(path.waypoints_reached(), 3);
  path.update_progress({620.3, 0, -0.17}, true, false);
  EXPECT_TRUE(path.complete());
  EXPECT_NEAR(path.final_position_error_m({620.3, 0.4, -0.17}), 0.5, 1e-12);  // horizontal for a landing
}

}  // namespace
}  // namespace vtol::scenario::test
