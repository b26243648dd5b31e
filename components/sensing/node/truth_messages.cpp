#include "truth_messages.hpp"

#include "vtol/common/message_arrays.hpp"

namespace vtol::plant {

namespace {

using detail::get3;
using detail::get_wxyz;
using detail::put3;
using detail::put_wxyz;

vtol_msg_FaultKind to_message(FaultKind kind) {
  switch (kind) {
    case FaultKind::kLoss: return vtol_msg_FAULT_LOSS;
    case FaultKind::kLock: return vtol_msg_FAULT_LOCK;
    case FaultKind::kNone: break;
  }
  return vtol_msg_FAULT_NONE;
}

FaultKind from_message(vtol_msg_FaultKind kind) {
  switch (kind) {
    case vtol_msg_FAULT_LOSS: return FaultKind::kLoss;
    case vtol_msg_FAULT_LOCK: return FaultKind::kLock;
    default: break;
  }
  return FaultKind::kNone;
}

}  // namespace

void to_message(const VehicleTruth& t, vtol_msg_VehicleState& out) {
  put3(t.position_ned_m, out.position_ned_m);
  put3(t.velocity_ned_mps, out.velocity_ned_mps);
  put3(t.acceleration_ned_mps2, out.acceleration_ned_mps2);
  put_wxyz(t.attitude_body_to_ned, out.attitude_q_wxyz);
  put3(t.euler_rpy_rad, out.euler_rpy_rad);
  put3(t.angular_velocity_body_radps, out.angular_velocity_body_radps);
  put3(t.angular_acceleration_body_radps2, out.angular_acceleration_body_radps2);
  put3(t.specific_force_body_mps2, out.specific_force_body_mps2);
  put3(t.wind_ned_mps, out.wind_ned_mps);
  out.airspeed_mps = t.airspeed_mps;
  out.angle_of_attack_rad = t.angle_of_attack_rad;
  out.sideslip_rad = t.sideslip_rad;
  out.on_ground = t.on_ground;
  out.crashed = t.crashed;
}

void to_message(const ActuatorTruth& a, vtol_msg_ActuatorState& out) {
  out.count = a.count;
  for (int i = 0; i < kMaxActuators; ++i) {
    out.value[i] = a.value[i];
    out.rotor_speed_radps[i] = a.rotor_speed_radps[i];
    out.injected[i] = to_message(a.injected[i]);
  }
}

VehicleTruth from_message(const vtol_msg_VehicleState& m) {
  VehicleTruth t;
  t.physics_step = m.header.step;
  t.time_s = static_cast<double>(m.header.stamp_ns) * 1e-9;
  t.position_ned_m = get3(m.position_ned_m);
  t.velocity_ned_mps = get3(m.velocity_ned_mps);
  t.acceleration_ned_mps2 = get3(m.acceleration_ned_mps2);
  t.attitude_body_to_ned = get_wxyz(m.attitude_q_wxyz);
  t.euler_rpy_rad = get3(m.euler_rpy_rad);
  t.angular_velocity_body_radps = get3(m.angular_velocity_body_radps);
  t.angular_acceleration_body_radps2 = get3(m.angular_acceleration_body_radps2);
  t.specific_force_body_mps2 = get3(m.specific_force_body_mps2);
  t.wind_ned_mps = get3(m.wind_ned_mps);
  t.airspeed_mps = m.airspeed_mps;
  t.angle_of_attack_rad = m.angle_of_attack_rad;
  t.sideslip_rad = m.sideslip_rad;
  t.on_ground = m.on_ground;
  t.crashed = m.crashed;
  return t;
}

ActuatorTruth from_message(const vtol_msg_ActuatorState& m) {
  ActuatorTruth a;
  a.count = m.count;
  for (int i = 0; i < kMaxActuators; ++i) {
    a.value[i] = m.value[i];
    a.rotor_speed_radps[i] = m.rotor_speed_radps[i];
    a.injected[i] = from_message(m.injected[i]);
  }
  return a;
}

}  // namespace vtol::plant
