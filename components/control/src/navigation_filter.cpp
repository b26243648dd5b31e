// Complementary position/velocity filter (see navigation_filter.hpp).
#include "vtol/control/navigation_filter.hpp"

#include "vtol/common/low_pass.hpp"

namespace vtol::control {

void NavigationFilter::update(const Eigen::Vector3d& gnss_position_ned_m, const Eigen::Vector3d& gnss_velocity_ned_mps,
                              const Eigen::Vector3d& accel_ned_mps2, double airspeed_mps, double dt_s) {
  airspeed_.update(airspeed_mps, accel_ned_mps2, velocity_ned_mps_, dt_s);  // starts itself on its first reading
  if (!started_) {
    started_ = true;
    position_ned_m_ = gnss_position_ned_m;
    velocity_ned_mps_ = gnss_velocity_ned_mps;
    acceleration_ned_mps2_ = accel_ned_mps2;
    return;
  }
  acceleration_ned_mps2_ += low_pass_gain(config_.acceleration_time_constant_s, dt_s) * (accel_ned_mps2 - acceleration_ned_mps2_);
  const double tau_p = config_.position_time_constant_s, tau_v = config_.velocity_time_constant_s;
  Eigen::Vector3d correction = Eigen::Vector3d::Zero();
  if (tau_p > 0.0) correction += (gnss_position_ned_m - position_ned_m_) / (tau_p * tau_p);
  if (tau_v > 0.0) correction += (gnss_velocity_ned_mps - velocity_ned_mps_) / tau_v;
  position_ned_m_ += velocity_ned_mps_ * dt_s + 0.5 * accel_ned_mps2 * dt_s * dt_s;
  velocity_ned_mps_ += (accel_ned_mps2 + correction) * dt_s;
  if (tau_p <= 0.0) position_ned_m_ = gnss_position_ned_m;
  if (tau_v <= 0.0) velocity_ned_mps_ = gnss_velocity_ned_mps;
}

}  // namespace vtol::control
