#include "vtol/control/sensor_estimate.hpp"

namespace vtol::control {

SensorEstimate estimate_from(const sensing::SensorSample& s) {
  SensorEstimate e;
  e.time_s = s.time_s;
  e.accel_body_mps2 = s.accel_body_mps2;
  e.gyro_body_radps = s.gyro_body_radps;
  const Eigen::Quaterniond& q = s.attitude_body_to_ned;
  e.attitude_q_wxyz = Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
  e.euler_rpy_rad = s.euler_rpy_rad;
  e.airspeed_valid = s.airspeed_valid;
  e.airspeed_mps = s.airspeed_mps;
  e.gnss_valid = s.gnss_valid;
  e.position_ned_m = s.position_ned_m;
  e.velocity_ned_mps = s.velocity_ned_mps;
  return e;
}

}  // namespace vtol::control
