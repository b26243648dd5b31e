// The allocator node's edge conversions (see allocator_messages.hpp).
#include "allocator_messages.hpp"

#include <cmath>

namespace vtol::allocation {

std::optional<FaultSet> to_fault_set(const vtol_msg_FaultReport& report, std::string& reason) {
  if (report.count < 0 || report.count > vtol_msg_MAX_FAULTS) {
    reason = "fault count " + std::to_string(report.count) + " outside 0.." + std::to_string(vtol_msg_MAX_FAULTS);
    return std::nullopt;
  }
  FaultSet set;
  for (int i = 0; i < report.count; ++i) {
    const vtol_msg_ActuatorFault& f = report.faults[i];
    if (f.kind != vtol_msg_FAULT_NONE && f.kind != vtol_msg_FAULT_LOSS && f.kind != vtol_msg_FAULT_LOCK) {
      reason = "fault " + std::to_string(i) + " has unknown kind " + std::to_string(static_cast<int>(f.kind));
      return std::nullopt;
    }
    if (!std::isfinite(f.value)) {
      reason = "fault " + std::to_string(i) + " has a non-finite value";
      return std::nullopt;
    }
    if (f.kind == vtol_msg_FAULT_NONE) continue;
    set.add({f.actuator, static_cast<FaultKind>(f.kind), f.value});
  }
  return set;
}

ActuatorFeedback feedback_of(const vtol_msg_SensorData& s) {
  ActuatorFeedback f;
  for (int i = 0; i < kActuatorCount; ++i) {
    f.valid[static_cast<std::size_t>(i)] = s.actuator_feedback_valid[i];
    f.value[i] = s.actuator_feedback[i];
  }
  return f;
}

MeasuredAir air_of(const vtol_msg_SensorData& s) {
  MeasuredAir air;
  air.airspeed_valid = s.airspeed_valid;
  air.airspeed_mps = s.airspeed_mps;
  air.ground_speed_mps = std::sqrt(s.velocity_ned_mps[0] * s.velocity_ned_mps[0] + s.velocity_ned_mps[1] * s.velocity_ned_mps[1] +
                                   s.velocity_ned_mps[2] * s.velocity_ned_mps[2]);
  return air;
}

AllocationRequest request_of(const vtol_msg_WrenchSetpoint& w) {
  AllocationRequest request;
  for (int i = 0; i < 3; ++i) {
    request.desired_wrench_body[i] = w.force_body_n[i];
    request.desired_wrench_body[3 + i] = w.moment_body_nm[i];
  }
  request.phase = static_cast<FlightPhase>(w.phase);
  request.tilt_trim_rad = w.tilt_trim_rad;
  return request;
}

}  // namespace vtol::allocation
