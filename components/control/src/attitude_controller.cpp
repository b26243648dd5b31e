// Quaternion attitude and body-rate control (see attitude_controller.hpp).
#include "vtol/control/attitude_controller.hpp"

#include <algorithm>

namespace vtol::control {

AttitudeController::AttitudeController(const Eigen::Matrix3d& inertia_kgm2) : inertia_kgm2_(inertia_kgm2) {}

AttitudeCommand AttitudeController::update(const AttitudeGains& g, const Eigen::Quaterniond& attitude,
                                           const Eigen::Vector3d& rate_body_radps,
                                           const Eigen::Quaterniond& attitude_setpoint,
                                           const Eigen::Vector3d& rate_feedforward_body_radps, double dt_s) {
  Eigen::Quaterniond error = attitude.conjugate() * attitude_setpoint;
  if (error.w() < 0.0) error.coeffs() = -error.coeffs();  // the short way round

  AttitudeCommand out;
  const Eigen::Vector3d unclamped = g.attitude_gain_per_s.cwiseProduct(2.0 * error.vec()) + rate_feedforward_body_radps;
  out.rate_setpoint_body_radps = unclamped.cwiseMax(-g.max_rate_radps).cwiseMin(g.max_rate_radps);

  const Eigen::Vector3d rate_error = out.rate_setpoint_body_radps - rate_body_radps;
  for (int axis = 0; axis < 3; ++axis) {
    // Anti-windup: no integration while the rate setpoint of this axis is saturated.
    if (unclamped(axis) != out.rate_setpoint_body_radps(axis)) continue;
    const double lim = g.rate_integral_limit_radps2(axis);
    integral_radps2_(axis) =
        std::clamp(integral_radps2_(axis) + g.rate_integral_gain_per_s2(axis) * rate_error(axis) * dt_s, -lim, lim);
  }
  const Eigen::Vector3d angular_accel = g.rate_gain_per_s.cwiseProduct(rate_error) + integral_radps2_;
  out.moment_body_nm = inertia_kgm2_ * angular_accel + rate_body_radps.cross(inertia_kgm2_ * rate_body_radps);
  return out;
}

}  // namespace vtol::control
