// The range of Euler angles (roll, pitch, yaw; Z-Y-X) as an attitude is written on a topic:
// roll and yaw in [-pi, pi], pitch in [-pi/2, pi/2]. A value outside is not an attitude of
// this convention (a wrap bug, a corrupted sample) and is rejected like a non-finite one.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace vtol {

inline bool euler_rpy_in_range(const Eigen::Vector3d& euler_rpy_rad) {
  return std::abs(euler_rpy_rad.x()) <= M_PI && std::abs(euler_rpy_rad.y()) <= M_PI / 2 &&
         std::abs(euler_rpy_rad.z()) <= M_PI;
}

}  // namespace vtol
