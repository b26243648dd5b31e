// The path a mission plans, as the judge measures flights against it: the polyline from
// the start position through every waypoint, with the last leg extended beyond its
// waypoint when the mission ends in cruise (the controller keeps flying that line).
//
// It answers three geometric questions: how far the vehicle is from the planned ground
// track (horizontal cross-track distance to the nearest leg), how far it ended from the
// mission's end (3D distance to the last waypoint; horizontal for a landing, whose height
// is set by the gear; 3D distance to the last line for a cruise ending), and which
// waypoints it has reached, in order (takeoff, hover: within the acceptance radius; cruise:
// within the radius horizontally or past the waypoint along its leg; land: on the ground
// within the radius, not crashed; transition and back_transition, which end where the
// airspeed does, count as reached with the next waypoint). No controller knowledge.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "vtol/control/mission.hpp"

namespace vtol::scenario {

class PlannedPath {
 public:
  PlannedPath(const control::Mission& mission, const Eigen::Vector3d& start_ned_m);

  double cross_track_m(const Eigen::Vector3d& position_ned_m) const;
  double final_position_error_m(const Eigen::Vector3d& position_ned_m) const;

  // Advances the waypoint progress with one sample of the flight.
  void update_progress(const Eigen::Vector3d& position_ned_m, bool on_ground, bool crashed);
  int waypoints_reached() const { return reached_; }
  int waypoint_count() const { return static_cast<int>(waypoints_.size()); }
  bool complete() const { return reached_ == waypoint_count(); }

 private:
  bool reached(int index, const Eigen::Vector3d& position_ned_m, bool on_ground, bool crashed) const;
  Eigen::Vector3d leg_start(int index) const { return index == 0 ? start_ned_m_ : waypoints_[index - 1].position_ned_m; }

  std::vector<control::Waypoint> waypoints_;
  Eigen::Vector3d start_ned_m_;
  bool open_end_ = false;  // last leg is a cruise line: a ray beyond its waypoint
  int reached_ = 0;
};

// Horizontal distance from p to the segment a-b (to the ray from a through b when `ray`).
double horizontal_distance_to_segment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                      bool ray = false);

}  // namespace vtol::scenario
