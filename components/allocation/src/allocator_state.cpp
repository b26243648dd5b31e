#include "vtol/allocation/allocator_state.hpp"

#include "vtol/allocation/fault_set.hpp"
#include "vtol/common/errors.hpp"

namespace vtol::allocation {

std::string to_yaml(const AllocatorState& state, const vehicle::VehicleDescription& vehicle) {
  std::string out = "time_s: " + yaml_exact(state.time_s) + "\ncommand: [";
  for (int i = 0; i < kActuatorCount; ++i) out += (i ? ", " : "") + yaml_exact(state.command[i]);
  out += "]\nfaults:";
  if (state.faults.count == 0) return out + " []\n";
  out += "\n";
  for (int i = 0; i < state.faults.count; ++i) {
    const ActuatorFault& f = state.faults.faults[static_cast<std::size_t>(i)];
    out += "  - {actuator: " + vehicle.actuators[static_cast<std::size_t>(f.actuator)].name +
           ", kind: " + fault_kind_name(f.kind) + ", value: " + yaml_exact(f.value) + "}\n";
  }
  return out;
}

AllocatorState parse_allocator_state(const ConfigNode& root, const vehicle::VehicleDescription& vehicle) {
  root.allow_only({"time_s", "command", "faults"});
  AllocatorState state;
  state.time_s = root.get_double_in("time_s", 0.0, 1e9);
  const ConfigNode command_node = root["command"];
  const std::vector<double> command = command_node.as_doubles();
  if (command.size() != static_cast<std::size_t>(kActuatorCount)) {
    command_node.fail(std::to_string(kActuatorCount) + " actuator commands expected, got " + std::to_string(command.size()));
  }
  for (int i = 0; i < kActuatorCount; ++i) state.command[i] = command[static_cast<std::size_t>(i)];  // finite: as_doubles
  const ConfigNode faults = root["faults"];
  if (!faults.is_sequence()) faults.fail("a list of faults expected");
  if (faults.size() > static_cast<std::size_t>(kMaxFaults)) faults.fail("at most " + std::to_string(kMaxFaults) + " faults");
  for (std::size_t i = 0; i < faults.size(); ++i) {
    const ConfigNode f = faults.at(i);
    f.allow_only({"actuator", "kind", "value"});
    ActuatorFault fault;
    fault.actuator = vehicle::actuator_named(f, "actuator", vehicle);
    const std::string kind = f.get_string("kind");
    if (!failure_kind_from_name(kind, fault.kind)) f["kind"].fail("'" + kind + "' is neither loss nor lock");
    fault.value = f.get_double("value");
    state.faults.add(fault);
  }
  const FaultValidation v = validate_fault_set(vehicle, state.faults);
  if (!v.valid) (v.entry >= 0 ? faults.at(static_cast<std::size_t>(v.entry)) : faults).fail(v.reason);
  return state;
}

}  // namespace vtol::allocation
