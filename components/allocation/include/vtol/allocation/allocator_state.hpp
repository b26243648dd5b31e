// What a restarted allocator takes over from the process that died: the command it last
// sent, the fault set it was applying, and that step's plant time. The node keeps it in the
// run's state/ after every step (deploy/component.sh). Without actuator feedback the command
// is the only record of where the actuators were left: a restart from the trim instead cost
// a motor-loss hover its recovery-time bound. The fault set is in force from the first step,
// also where the FaultReports of a live writer (transient local) arrive after it (realtime:
// ~0.1 s after); later reports replace it as ever (docs/DEPLOYMENT.md, "Supervision and restarts").
#pragma once

#include <string>

#include "vtol/allocation/allocation_types.hpp"
#include "vtol/common/config.hpp"
#include "vtol/vehicle/vehicle_description.hpp"

namespace vtol::allocation {

struct AllocatorState {
  double time_s = 0.0;  // plant time of the step the command was sent for
  ActuatorVector command = ActuatorVector::Zero();
  FaultSet faults;
};

// YAML, the faults' actuators by name.
std::string to_yaml(const AllocatorState& state, const vehicle::VehicleDescription& vehicle);
// ConfigError naming file, field and reason for anything that is not such a file.
AllocatorState parse_allocator_state(const ConfigNode& root, const vehicle::VehicleDescription& vehicle);

}  // namespace vtol::allocation
