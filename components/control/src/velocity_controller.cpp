// Position and velocity loops of the rotor-borne phases (see velocity_controller.hpp).
#include "vtol/control/velocity_controller.hpp"

#include <algorithm>
#include <cmath>

namespace vtol::control {

namespace {

// Scales the horizontal part of v down to `limit` (keeps its direction).
Eigen::Vector3d limit_horizontal(Eigen::Vector3d v, double limit) {
  const double h = v.head<2>().norm();
  if (h > limit) v.head<2>() *= limit / h;
  return v;
}

}  // namespace

Eigen::Vector3d velocity_setpoint_ned(const MultirotorConfig& c, const Eigen::Vector3d& position_setpoint_ned_m,
                                      const Eigen::Vector3d& position_ned_m, const Eigen::Vector3d& velocity_ff_ned_mps,
                                      const SpeedLimits& limits) {
  const Eigen::Vector3d error = position_setpoint_ned_m - position_ned_m;
  Eigen::Vector3d v = velocity_ff_ned_mps;
  v.head<2>() += c.position_gain_horizontal_per_s * error.head<2>();
  v.z() += c.position_gain_vertical_per_s * error.z();
  // Braking profile: never faster than what stops at the setpoint with setpoint_accel,
  // v <= sqrt(2 a d), so the approach does not end in a full-authority flip of the body.
  const double horizontal_brake_mps = std::sqrt(2.0 * c.setpoint_accel_mps2 * error.head<2>().norm());
  const double vertical_brake_mps = std::sqrt(2.0 * c.setpoint_accel_mps2 * std::abs(error.z()));
  v = limit_horizontal(v, std::min(limits.horizontal_mps, horizontal_brake_mps));
  v.z() = std::clamp(v.z(), -std::min(limits.climb_mps, vertical_brake_mps),
                     std::min(limits.descent_mps, vertical_brake_mps));  // NED: climbing is -z
  return v;
}

Eigen::Vector3d slew_velocity_setpoint(const Eigen::Vector3d& previous_ned_mps, const Eigen::Vector3d& target_ned_mps,
                                       double accel_mps2, double dt_s, Eigen::Vector3d& accel_ff_ned_mps2) {
  const double step = accel_mps2 * dt_s;
  Eigen::Vector3d change = limit_horizontal(target_ned_mps - previous_ned_mps, step);
  change.z() = std::clamp(change.z(), -step, step);
  accel_ff_ned_mps2 = change / dt_s;
  return previous_ned_mps + change;
}

VelocityController::VelocityController(const MultirotorConfig& config) : config_(config) {}

Eigen::Vector3d VelocityController::update(const Eigen::Vector3d& velocity_setpoint_ned_mps,
                                           const Eigen::Vector3d& velocity_ned_mps,
                                           const Eigen::Vector3d& accel_ff_ned_mps2, const AccelerationLimits& limits,
                                           double dt_s) {
  const Eigen::Vector3d error = velocity_setpoint_ned_mps - velocity_ned_mps;
  Eigen::Vector3d accel = accel_ff_ned_mps2 + integral_ned_mps2_;
  accel.head<2>() += config_.velocity_gain_horizontal_per_s * error.head<2>();
  accel.z() += config_.velocity_gain_vertical_per_s * error.z();

  const Eigen::Vector3d limited_accel = [&] {
    Eigen::Vector3d a = limit_horizontal(accel, limits.horizontal_mps2);
    a.z() = std::clamp(a.z(), -limits.up_mps2, limits.down_mps2);
    return a;
  }();
  const bool horizontal_saturated = accel.head<2>().norm() > limits.horizontal_mps2;
  const bool vertical_saturated = limited_accel.z() != accel.z();

  const double lim = config_.velocity_integral_limit_mps2;
  if (!horizontal_saturated) {
    integral_ned_mps2_.head<2>() += config_.velocity_integral_gain_horizontal_per_s2 * error.head<2>() * dt_s;
    integral_ned_mps2_.head<2>() = limit_horizontal(integral_ned_mps2_, lim).head<2>();
  }
  if (!vertical_saturated) {
    integral_ned_mps2_.z() =
        std::clamp(integral_ned_mps2_.z() + config_.velocity_integral_gain_vertical_per_s2 * error.z() * dt_s, -lim, lim);
  }
  return limited_accel;
}

void VelocityController::reset(const Eigen::Vector3d& integral_ned_mps2) { integral_ned_mps2_ = integral_ned_mps2; }

}  // namespace vtol::control
