#include "plant_messages.hpp"

#include <algorithm>

namespace vtol::sim {

ActuatorCommand from_message(const vtol_msg_ActuatorCommand& m) {
  ActuatorCommand c;
  c.count = m.count;
  const int n = std::max(0, std::min<int>(m.count, kMaxActuators));
  for (int i = 0; i < n; ++i) c.value[i] = m.command[i];
  return c;
}

ActuatorFault from_message(const vtol_msg_FaultInjection& m) {
  ActuatorFault f;
  f.actuator = m.actuator;
  f.kind = m.kind == vtol_msg_FAULT_LOSS ? FaultKind::kLoss : m.kind == vtol_msg_FAULT_LOCK ? FaultKind::kLock : FaultKind::kNone;
  f.value = m.value;
  f.at_time_s = m.at_time_s;
  return f;
}

}  // namespace vtol::sim
