// Attitude helpers shared by the control laws: quaternion <-> Euler (ZYX: yaw, pitch,
// roll), the attitude that points the body z axis along a direction at a given heading,
// and angle wrapping. Quaternions rotate body FRD into NED. No control logic here.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace vtol::control {

// (w, x, y, z) as the topics carry it, to Eigen's quaternion (normalised).
Eigen::Quaterniond quaternion_from_wxyz(const Eigen::Vector4d& q_wxyz);
Eigen::Vector4d wxyz_from_quaternion(const Eigen::Quaterniond& q);

// Roll, pitch, yaw (ZYX convention: R = Rz(yaw) Ry(pitch) Rx(roll)).
Eigen::Vector3d euler_rpy_from_quaternion(const Eigen::Quaterniond& q);
Eigen::Quaterniond quaternion_from_euler_rpy(const Eigen::Vector3d& euler_rpy_rad);

// The attitude whose body z axis points along `body_z_ned` (unit, NED) and whose body x axis
// lies in the vertical plane of heading `yaw_rad` (the multirotor thrust-vector attitude).
Eigen::Quaterniond attitude_from_body_z_and_yaw(const Eigen::Vector3d& body_z_ned, double yaw_rad);

// Angle in (-pi, pi].
double wrap_pi(double angle_rad);

}  // namespace vtol::control
