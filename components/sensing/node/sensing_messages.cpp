#include "sensing_messages.hpp"

#include <cstdio>

#include "vtol/common/message_arrays.hpp"
#include "vtol/sensing/signal_pairing.hpp"

namespace vtol::sensing {

using detail::get3;
using detail::get_wxyz;
using detail::put3;
using detail::put_wxyz;

void to_message(const SensorSample& s, vtol_msg_SensorData& out) {
  put3(s.accel_body_mps2, out.accel_body_mps2);
  put3(s.gyro_body_radps, out.gyro_body_radps);
  put_wxyz(s.attitude_body_to_ned, out.attitude_q_wxyz);
  put3(s.euler_rpy_rad, out.euler_rpy_rad);
  out.airspeed_valid = s.airspeed_valid;
  out.airspeed_mps = s.airspeed_mps;
  out.gnss_valid = s.gnss_valid;
  put3(s.position_ned_m, out.position_ned_m);
  put3(s.velocity_ned_mps, out.velocity_ned_mps);
  out.actuator_count = s.actuator_count;
  for (int i = 0; i < kMaxActuators; ++i) {
    out.actuator_feedback_valid[i] = s.actuator_feedback_valid[i];
    out.actuator_feedback[i] = s.actuator_feedback[i];
  }
}

SensorSample from_message(const vtol_msg_SensorData& m) {
  SensorSample s;
  s.physics_step = m.header.step;
  s.time_s = static_cast<double>(m.header.stamp_ns) * 1e-9;
  s.accel_body_mps2 = get3(m.accel_body_mps2);
  s.gyro_body_radps = get3(m.gyro_body_radps);
  s.attitude_body_to_ned = get_wxyz(m.attitude_q_wxyz);
  s.euler_rpy_rad = get3(m.euler_rpy_rad);
  s.airspeed_valid = m.airspeed_valid;
  s.airspeed_mps = m.airspeed_mps;
  s.gnss_valid = m.gnss_valid;
  s.position_ned_m = get3(m.position_ned_m);
  s.velocity_ned_mps = get3(m.velocity_ned_mps);
  s.actuator_count = m.actuator_count >= 0 && m.actuator_count <= vtol_msg_MAX_ACTUATORS ? m.actuator_count : 0;
  for (int i = 0; i < s.actuator_count && i < kMaxActuators; ++i) {
    s.actuator_feedback_valid[static_cast<std::size_t>(i)] = m.actuator_feedback_valid[i];
    s.actuator_feedback[i] = m.actuator_feedback[i];
  }
  return s;
}


}  // namespace vtol::sensing
