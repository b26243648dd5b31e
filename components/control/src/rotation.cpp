// Attitude helpers (see rotation.hpp).
#include "vtol/control/rotation.hpp"

#include <algorithm>
#include <cmath>

namespace vtol::control {

Eigen::Quaterniond quaternion_from_wxyz(const Eigen::Vector4d& q_wxyz) {
  return Eigen::Quaterniond(q_wxyz(0), q_wxyz(1), q_wxyz(2), q_wxyz(3)).normalized();
}

Eigen::Vector4d wxyz_from_quaternion(const Eigen::Quaterniond& q) { return Eigen::Vector4d(q.w(), q.x(), q.y(), q.z()); }

Eigen::Vector3d euler_rpy_from_quaternion(const Eigen::Quaterniond& q) {
  const double w = q.w(), x = q.x(), y = q.y(), z = q.z();
  const double roll = std::atan2(2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y));
  const double sin_pitch = std::clamp(2.0 * (w * y - z * x), -1.0, 1.0);
  const double yaw = std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
  return Eigen::Vector3d(roll, std::asin(sin_pitch), yaw);
}

Eigen::Quaterniond quaternion_from_euler_rpy(const Eigen::Vector3d& euler_rpy_rad) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(euler_rpy_rad.z(), Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(euler_rpy_rad.y(), Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(euler_rpy_rad.x(), Eigen::Vector3d::UnitX()));
}

Eigen::Quaterniond attitude_from_body_z_and_yaw(const Eigen::Vector3d& body_z_ned, double yaw_rad) {
  // Body y is perpendicular to z and to the heading direction; body x completes the frame
  // (the usual thrust-vector construction, e.g. Mellinger and Kumar 2011, Eq. (8)).
  const Eigen::Vector3d heading(std::cos(yaw_rad), std::sin(yaw_rad), 0.0);
  const Eigen::Vector3d z = body_z_ned.normalized();
  Eigen::Vector3d y = z.cross(heading);
  if (y.norm() < 1e-6) y = z.cross(Eigen::Vector3d::UnitX());  // z horizontal along heading
  y.normalize();
  const Eigen::Vector3d x = y.cross(z);
  Eigen::Matrix3d r;
  r.col(0) = x;
  r.col(1) = y;
  r.col(2) = z;
  return Eigen::Quaterniond(r).normalized();
}

double wrap_pi(double angle_rad) {
  double a = std::remainder(angle_rad, 2.0 * M_PI);
  if (a <= -M_PI) a += 2.0 * M_PI;
  return a;
}

}  // namespace vtol::control
