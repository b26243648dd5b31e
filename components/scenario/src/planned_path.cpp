// Planned-path geometry and waypoint progress (see planned_path.hpp).
#include "vtol/scenario/planned_path.hpp"

#include <algorithm>
#include <limits>

namespace vtol::scenario {

using control::WaypointAction;

namespace {

// Parameter of the point of the line a + s (b - a) nearest to p, in the plane or in 3D.
template <int N>
double nearest_parameter(const Eigen::Matrix<double, N, 1>& p, const Eigen::Matrix<double, N, 1>& a,
                         const Eigen::Matrix<double, N, 1>& b) {
  const Eigen::Matrix<double, N, 1> d = b - a;
  const double length2 = d.squaredNorm();
  return length2 < 1e-12 ? 0.0 : (p - a).dot(d) / length2;
}

template <int N>
double distance_to(const Eigen::Matrix<double, N, 1>& p, const Eigen::Matrix<double, N, 1>& a,
                   const Eigen::Matrix<double, N, 1>& b, bool ray) {
  double s = std::max(0.0, nearest_parameter<N>(p, a, b));
  if (!ray) s = std::min(1.0, s);
  return (p - (a + s * (b - a))).norm();
}

}  // namespace

double horizontal_distance_to_segment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                      bool ray) {
  return distance_to<2>(p.head<2>(), a.head<2>(), b.head<2>(), ray);
}

PlannedPath::PlannedPath(const control::Mission& mission, const Eigen::Vector3d& start_ned_m)
    : waypoints_(mission.waypoints), start_ned_m_(start_ned_m) {
  open_end_ = !waypoints_.empty() && waypoints_.back().action == WaypointAction::kCruise;
}

double PlannedPath::cross_track_m(const Eigen::Vector3d& p) const {
  double best = (p - start_ned_m_).head<2>().norm();
  for (int i = 0; i < waypoint_count(); ++i) {
    const bool ray = open_end_ && i + 1 == waypoint_count();
    best = std::min(best, horizontal_distance_to_segment(p, leg_start(i), waypoints_[i].position_ned_m, ray));
  }
  return best;
}

double PlannedPath::final_position_error_m(const Eigen::Vector3d& p) const {
  if (waypoints_.empty()) return (p - start_ned_m_).norm();
  const control::Waypoint& last = waypoints_.back();
  if (open_end_) return distance_to<3>(p, leg_start(waypoint_count() - 1), last.position_ned_m, true);
  if (last.action == WaypointAction::kLand) return (p - last.position_ned_m).head<2>().norm();
  return (p - last.position_ned_m).norm();
}

bool PlannedPath::reached(int i, const Eigen::Vector3d& p, bool on_ground, bool crashed) const {
  const control::Waypoint& wp = waypoints_[i];
  const Eigen::Vector3d& target = wp.position_ned_m;
  switch (wp.action) {
    case WaypointAction::kTakeoff:
    case WaypointAction::kHover:
      return (p - target).norm() <= wp.acceptance_radius_m;
    case WaypointAction::kCruise:
      return (p - target).head<2>().norm() <= wp.acceptance_radius_m ||
             nearest_parameter<2>(p.head<2>(), leg_start(i).head<2>(), target.head<2>()) >= 1.0;
    case WaypointAction::kLand:
      return on_ground && !crashed && (p - target).head<2>().norm() <= wp.acceptance_radius_m;
    case WaypointAction::kTransition:
    case WaypointAction::kBackTransition:
      return i + 1 < waypoint_count() && reached(i + 1, p, on_ground, crashed);
  }
  return false;
}

void PlannedPath::update_progress(const Eigen::Vector3d& p, bool on_ground, bool crashed) {
  while (reached_ < waypoint_count() && reached(reached_, p, on_ground, crashed)) ++reached_;
}

}  // namespace vtol::scenario
