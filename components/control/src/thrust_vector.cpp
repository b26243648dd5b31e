// Multirotor thrust-vector law (see thrust_vector.hpp).
#include "vtol/control/thrust_vector.hpp"

#include <algorithm>
#include <cmath>

#include "vtol/control/rotation.hpp"

namespace vtol::control {

ThrustVectorCommand thrust_vector_command(const Eigen::Vector3d& force_ned_n, double yaw_rad,
                                          const Eigen::Quaterniond& attitude, const ThrustVectorLimits& limits) {
  ThrustVectorCommand out;
  Eigen::Vector3d f = force_ned_n;
  // Upward (NED -z) part at least the minimum thrust: the rotors cannot pull down.
  if (-f.z() < limits.min_thrust_n) {
    f.z() = -limits.min_thrust_n;
    out.saturated = true;
  }
  const double horizontal = f.head<2>().norm();
  const double max_horizontal = -f.z() * std::tan(limits.max_tilt_rad);
  if (horizontal > max_horizontal) {
    f.head<2>() *= max_horizontal / horizontal;
    out.saturated = true;
  }
  out.attitude_setpoint = attitude_from_body_z_and_yaw(-f.normalized(), yaw_rad);

  // Vertical priority: the thrust that makes the wanted vertical force at the present
  // tilt (bounded by the tilt limit), so a body still rotating towards its setpoint does
  // not sink.
  const Eigen::Vector3d body_up_ned = -(attitude * Eigen::Vector3d::UnitZ());
  const double cos_tilt = std::max(-body_up_ned.z(), std::cos(limits.max_tilt_rad));
  const double wanted = -f.z() / cos_tilt;
  out.thrust_n = std::clamp(wanted, limits.min_thrust_n, limits.max_thrust_n);
  if (out.thrust_n != wanted) out.saturated = true;
  return out;
}

}  // namespace vtol::control
