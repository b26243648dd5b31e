// Fixed IDL arrays to and from Eigen: double[3] vectors and double[4] w, x, y, z
// quaternions, for the message conversions of every node (no DDS or IDL type here).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace vtol::detail {

inline void put3(const Eigen::Vector3d& v, double (&out)[3]) {
  for (int i = 0; i < 3; ++i) out[i] = v[i];
}

inline Eigen::Vector3d get3(const double (&in)[3]) { return Eigen::Vector3d(in[0], in[1], in[2]); }

inline void put_wxyz(const Eigen::Quaterniond& q, double (&out)[4]) {
  out[0] = q.w();
  out[1] = q.x();
  out[2] = q.y();
  out[3] = q.z();
}

inline Eigen::Quaterniond get_wxyz(const double (&in)[4]) { return Eigen::Quaterniond(in[0], in[1], in[2], in[3]); }

}  // namespace vtol::detail
