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
