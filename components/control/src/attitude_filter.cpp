// Complementary attitude filter (see attitude_filter.hpp).
#include "vtol/control/attitude_filter.hpp"

#include "vtol/common/low_pass.hpp"

namespace vtol::control {

const Eigen::Quaterniond& AttitudeFilter::update(const Eigen::Quaterniond& sensor_body_to_ned, const Eigen::Vector3d& gyro_body_radps,
                                                 double dt_s) {
  const double gain = low_pass_gain(time_constant_s_, dt_s);
  if (!started_ || gain >= 1.0) {
    started_ = true;
    body_to_ned_ = sensor_body_to_ned.normalized();
    return body_to_ned_;
  }
  // Body rates rotate the body frame: q' = q (x) (0, omega / 2).
  const double angle_rad = gyro_body_radps.norm() * dt_s;
  if (angle_rad > 0.0) body_to_ned_ = body_to_ned_ * Eigen::Quaterniond(Eigen::AngleAxisd(angle_rad, gyro_body_radps.normalized()));
  body_to_ned_ = body_to_ned_.slerp(gain, sensor_body_to_ned.normalized()).normalized();
  return body_to_ned_;
}

}  // namespace vtol::control
