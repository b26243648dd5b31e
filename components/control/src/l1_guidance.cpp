// L1 lateral guidance (see l1_guidance.hpp).
#include "vtol/control/l1_guidance.hpp"

#include <algorithm>
#include <cmath>

namespace vtol::control {

namespace {
// z component of the planar cross product: positive when b is clockwise (to the right,
// seen from above in NED) of a.
double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }
}  // namespace

LateralGuidance l1_lateral_guidance(const FixedWingConfig& c, const Eigen::Vector3d& line_start_ned_m,
                                    const Eigen::Vector3d& line_end_ned_m, const Eigen::Vector3d& position_ned_m,
                                    const Eigen::Vector3d& velocity_ned_mps) {
  LateralGuidance out;
  const Eigen::Vector2d a = line_start_ned_m.head<2>();
  const Eigen::Vector2d b = line_end_ned_m.head<2>();
  const Eigen::Vector2d p = position_ned_m.head<2>();
  Eigen::Vector2d v = velocity_ned_mps.head<2>();
  const double speed = std::max(v.norm(), 1.0);  // below 1 m/s the heading is meaningless
  if (v.norm() < 1.0) v = (b - p).normalized();

  const double l1_m = c.l1_damping * c.l1_period_s * speed / M_PI;
  const double k_l1 = 4.0 * c.l1_damping * c.l1_damping;

  Eigen::Vector2d ab = b - a;
  if (ab.norm() < 1e-6) ab = b - p;
  if (ab.norm() < 1e-6) return out;
  ab.normalize();
  const Eigen::Vector2d a_to_p = p - a;
  out.cross_track_m = cross2(ab, a_to_p);  // positive right of the line

  double eta;
  const double distance_a_m = a_to_p.norm();
  if (distance_a_m > l1_m && a_to_p.dot(ab) / distance_a_m < -M_SQRT1_2) {
    const Eigen::Vector2d p_to_a = -a_to_p / distance_a_m;  // far behind A: fly to A
    eta = std::atan2(cross2(v, p_to_a), v.dot(p_to_a));
  } else {
    const double eta_track = std::atan2(cross2(v, ab), v.dot(ab));
    const double eta_cross = std::asin(std::clamp(-out.cross_track_m / l1_m, -1.0, 1.0));
    eta = eta_track + eta_cross;
  }
  eta = std::clamp(eta, -M_PI / 2, M_PI / 2);
  out.lateral_accel_mps2 = k_l1 * speed * speed / l1_m * std::sin(eta);
  return out;
}

}  // namespace vtol::control
