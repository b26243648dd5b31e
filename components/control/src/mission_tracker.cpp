// Mission sequencing (see mission_tracker.hpp).
#include "vtol/control/mission_tracker.hpp"

#include <algorithm>
#include <cmath>

#include "vtol/control/rotation.hpp"

namespace vtol::control {

namespace {

double line_heading_rad(const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  const Eigen::Vector3d d = to - from;
  return std::atan2(d.y(), d.x());
}

}  // namespace

MissionTracker::MissionTracker(Mission mission, const ControllerConfig& config, const vehicle::VehicleDescription& vehicle)
    : mission_(std::move(mission)),
      multirotor_(config.multirotor),
      landing_(config.landing),
      transition_(config.transition),
      transition_airspeed_mps_(vehicle.envelope.transition_airspeed_mps),
      cruise_airspeed_mps_(vehicle.envelope.cruise_airspeed_mps) {}

bool MissionTracker::at_rest_near(const FlightState& s, const Eigen::Vector3d& point, double radius_m) const {
  return (s.position_ned_m - point).norm() < radius_m && s.velocity_ned_mps.norm() < multirotor_.hover_accept_speed_mps;
}

void MissionTracker::activate(std::size_t index, const FlightState& s) {
  index_ = index;
  stage_ = Stage::kApproach;
  timer_s_ = 0.0;
  const Waypoint& wp = mission_.waypoints[index];
  target_.waypoint_index = static_cast<int>(index);
  target_.position_ned_m = wp.position_ned_m;
  target_.line_start_ned_m = index > 0 ? mission_.waypoints[index - 1].position_ned_m : s.position_ned_m;
  target_.max_horizontal_speed_mps = wp.speed_mps.value_or(multirotor_.max_horizontal_speed_mps);
  target_.airspeed_mps = wp.airspeed_mps.value_or(cruise_airspeed_mps_);
  target_.descend = false;
  if (wp.yaw_rad) yaw_hold_rad_ = wrap_pi(*wp.yaw_rad);
  target_.yaw_rad = yaw_hold_rad_;

  switch (wp.action) {
    case WaypointAction::kTakeoff:
    case WaypointAction::kHover:
      target_.phase = FlightPhase::kMultirotor;
      break;
    case WaypointAction::kTransition:
      // Turn on the spot first: hold where the vehicle is, at the line's heading.
      target_.phase = FlightPhase::kMultirotor;
      target_.position_ned_m = s.position_ned_m;
      yaw_hold_rad_ = line_heading_rad(target_.line_start_ned_m, wp.position_ned_m);
      target_.yaw_rad = yaw_hold_rad_;
      break;
    case WaypointAction::kCruise:
      target_.phase = FlightPhase::kFixedWing;
      break;
    case WaypointAction::kBackTransition:
      target_.phase = FlightPhase::kTransitionToMultirotor;
      target_.airspeed_mps = 0.0;
      break;
    case WaypointAction::kLand:
      // Fly above the landing point at the present height first.
      target_.phase = FlightPhase::kMultirotor;
      target_.position_ned_m.z() = s.position_ned_m.z();
      break;
  }
}

// The waypoint's second stage begins: hover holds, transition accelerates, land descends.
void MissionTracker::enter_active(const Waypoint& wp) {
  stage_ = Stage::kActive;
  if (wp.action == WaypointAction::kTransition) {
    target_.phase = FlightPhase::kTransitionToFixedWing;
    target_.position_ned_m = wp.position_ned_m;
  } else if (wp.action == WaypointAction::kLand) {
    target_.phase = FlightPhase::kLanding;
    target_.descend = true;
    target_.position_ned_m = wp.position_ned_m;
  }
}

void MissionTracker::start(const FlightState& s) {
  started_ = true;
  yaw_hold_rad_ = s.yaw_rad();
  if (!resume_) {
    activate(0, s);
    return;
  }
  const MissionProgress& p = *resume_;
  activate(std::min(p.waypoint_index, mission_.waypoints.size() - 1), s);
  yaw_hold_rad_ = p.yaw_hold_rad;
  target_.yaw_rad = yaw_hold_rad_;
  if (p.active) enter_active(mission_.waypoints[index_]);
  timer_s_ = p.timer_s;
  if (p.complete) finish(s);
  resume_.reset();
}

MissionProgress MissionTracker::progress(double time_s) const {
  MissionProgress p;
  p.time_s = time_s;
  p.waypoint_index = index_;
  p.active = stage_ == Stage::kActive;
  p.timer_s = timer_s_;
  p.complete = complete_;
  p.yaw_hold_rad = yaw_hold_rad_;
  return p;
}

void MissionTracker::advance(const FlightState& s) {
  if (index_ + 1 < mission_.waypoints.size()) {
    activate(index_ + 1, s);
  } else {
    finish(s);
  }
}

void MissionTracker::finish(const FlightState& s) {
  complete_ = true;
  switch (mission_.waypoints[index_].action) {
    case WaypointAction::kLand:
      target_.phase = FlightPhase::kGround;
      target_.descend = false;
      break;
    case WaypointAction::kBackTransition:
      target_.phase = FlightPhase::kMultirotor;
      target_.position_ned_m = s.position_ned_m;
      break;
    default:
      break;  // hover: hold the waypoint; cruise: keep flying the line beyond it
  }
}

const MissionTarget& MissionTracker::update(const FlightState& s, double tilt_trim_rad, double tilt_target_rad, double dt_s) {
  if (mission_.waypoints.empty()) return target_;  // stays on the ground
  if (!started_) start(s);
  if (complete_) return target_;

  const Waypoint& wp = mission_.waypoints[index_];
  switch (wp.action) {
    case WaypointAction::kTakeoff:
      if ((s.position_ned_m - wp.position_ned_m).norm() < wp.acceptance_radius_m) advance(s);
      break;

    case WaypointAction::kHover:
      if (stage_ == Stage::kApproach && at_rest_near(s, wp.position_ned_m, wp.acceptance_radius_m)) enter_active(wp);
      if (stage_ == Stage::kActive) {
        timer_s_ += dt_s;
        if (timer_s_ >= wp.hold_s) advance(s);
      }
      break;

    case WaypointAction::kTransition:
      if (stage_ == Stage::kApproach) {
        const bool aligned = std::abs(wrap_pi(s.yaw_rad() - target_.yaw_rad)) < multirotor_.yaw_align_tolerance_rad;
        if (aligned && s.velocity_ned_mps.norm() < multirotor_.hover_accept_speed_mps) enter_active(wp);
      } else if (s.airspeed_mps >= transition_airspeed_mps_ &&
                 tilt_trim_rad >= transition_.tilt_fixed_wing_rad - transition_.tilt_complete_tolerance_rad) {
        advance(s);
      }
      break;

    case WaypointAction::kCruise: {
      const Eigen::Vector2d leg = (wp.position_ned_m - target_.line_start_ned_m).head<2>();
      const Eigen::Vector2d from_start = (s.position_ned_m - target_.line_start_ned_m).head<2>();
      const double to_go_m = (wp.position_ned_m - s.position_ned_m).head<2>().norm();
      const bool passed = leg.norm() > 1e-6 && from_start.dot(leg) >= leg.squaredNorm();
      if (to_go_m < wp.acceptance_radius_m || passed) advance(s);
      break;
    }

    case WaypointAction::kBackTransition:
      if (s.ground_speed_mps() <= transition_.back_transition_end_speed_mps &&
          tilt_trim_rad <= std::max(tilt_target_rad, 0.0) + transition_.tilt_complete_tolerance_rad) {
        yaw_hold_rad_ = s.yaw_rad();
        advance(s);
      }
      break;

    case WaypointAction::kLand:
      if (stage_ == Stage::kApproach) {
        const Eigen::Vector3d above = target_.position_ned_m;
        if (at_rest_near(s, above, wp.acceptance_radius_m)) enter_active(wp);
      } else {
        const double height_m = wp.position_ned_m.z() - s.position_ned_m.z();
        const bool stopped = std::abs(s.velocity_ned_mps.z()) < landing_.touchdown_vertical_speed_mps;
        timer_s_ = (height_m < landing_.touchdown_height_m && stopped) ? timer_s_ + dt_s : 0.0;
        if (timer_s_ >= landing_.touchdown_time_s) finish(s);
      }
      break;
  }
  return target_;
}

}  // namespace vtol::control
