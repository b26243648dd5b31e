// Fault schedule of a scenario from its sim file (see fault_schedule.hpp).
#include "vtol/scenario/fault_schedule.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "vtol/common/config.hpp"

namespace vtol::scenario {

namespace {

ScheduledFault read_entry(const ConfigNode& entry, const vehicle::VehicleDescription& vehicle) {
  entry.allow_only({"actuator", "kind", "efficiency", "angle_rad", "at_time_s"});
  ScheduledFault f;
  f.actuator_name = entry.get_string("actuator");
  f.actuator = vehicle.actuator_index(f.actuator_name);
  if (f.actuator < 0) entry.fail("actuator", "'" + f.actuator_name + "' is no actuator of vehicle '" + vehicle.name + "'");
  const vehicle::ActuatorInfo& info = vehicle.actuators[f.actuator];
  const bool rotor = info.kind == vehicle::ActuatorKind::kRotorThrust;
  const std::string kind = entry.get_string("kind");
  if (kind == "loss") {
    if (!rotor) entry.fail("kind", "only a rotor can lose efficiency (" + f.actuator_name + " is a servo)");
    f.kind = plant::FaultKind::kLoss;
    f.value = entry.get_double_in("efficiency", 0.0, 1.0);
  } else if (kind == "lock") {
    if (rotor) entry.fail("kind", "a rotor cannot lock (" + f.actuator_name + ")");
    f.kind = plant::FaultKind::kLock;
    f.value = entry.get_double_in("angle_rad", info.min, info.max);
  } else {
    entry.fail("kind", "must be loss or lock, got '" + kind + "'");
  }
  f.at_time_s = entry.get_double_in("at_time_s", 0.0, 1e6);
  return f;
}

}  // namespace

FaultSchedule read_fault_schedule(const std::string& sim_file, const vehicle::VehicleDescription& vehicle) {
  const ConfigNode root = ConfigNode::load_file(sim_file);
  FaultSchedule schedule;
  if (!root.has("faults")) return schedule;
  const ConfigNode list = root["faults"];
  if (!list.is_sequence()) list.fail("must be a list");
  for (std::size_t i = 0; i < list.size(); ++i) schedule.push_back(read_entry(list.at(i), vehicle));
  std::stable_sort(schedule.begin(), schedule.end(),
                   [](const ScheduledFault& a, const ScheduledFault& b) { return a.at_time_s < b.at_time_s; });
  return schedule;
}

int known_fault_count(const FaultSchedule& schedule, double time_s, double control_dt_s) {
  int count = 0;
  while (count < static_cast<int>(schedule.size()) && schedule[count].at_time_s <= time_s + 0.5 * control_dt_s) ++count;
  return count;
}

double first_fault_time_s(const FaultSchedule& schedule) {
  return schedule.empty() ? std::numeric_limits<double>::quiet_NaN() : schedule.front().at_time_s;
}

std::uint32_t failed_actuator_mask(const FaultSchedule& schedule) {
  std::uint32_t mask = 0;
  for (const ScheduledFault& f : schedule) mask |= 1u << f.actuator;
  return mask;
}

}  // namespace vtol::scenario
