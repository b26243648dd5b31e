// Multirotor thrust-vector law: the actuator force wanted in NED becomes a body attitude
// (body -z along the force, at the commanded heading) and a collective thrust along -z
// body, as any multirotor tilts its whole body to accelerate sideways.
//
// Saturations: the force is kept upward (at least the minimum thrust), its tilt from the
// vertical is limited to max_tilt_rad by shortening the horizontal part (the vertical part,
// which holds altitude, has priority), and the thrust is what makes the wanted vertical
// force at the body's present tilt (T = -F_z / cos(tilt), tilt bounded by max_tilt_rad), so a
// vehicle still rotating towards its setpoint does not sink; clamped to [min, max] thrust.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace vtol::control {

struct ThrustVectorLimits {
  double max_tilt_rad;
  double min_thrust_n;
  double max_thrust_n;
};

struct ThrustVectorCommand {
  Eigen::Quaterniond attitude_setpoint = Eigen::Quaterniond::Identity();
  double thrust_n = 0.0;            // along -z body
  bool saturated = false;           // tilt or thrust limit active
};

ThrustVectorCommand thrust_vector_command(const Eigen::Vector3d& force_ned_n, double yaw_rad,
                                          const Eigen::Quaterniond& attitude, const ThrustVectorLimits& limits);

}  // namespace vtol::control
