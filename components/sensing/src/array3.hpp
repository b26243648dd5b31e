// Three-element IDL arrays (double[3]) to and from Eigen vectors, for the message
// conversions of this component.
#pragma once

#include <Eigen/Core>

namespace vtol::detail {

inline void put3(const Eigen::Vector3d& v, double (&out)[3]) {
  for (int i = 0; i < 3; ++i) out[i] = v[i];
}

inline Eigen::Vector3d get3(const double (&in)[3]) { return Eigen::Vector3d(in[0], in[1], in[2]); }

}  // namespace vtol::detail
