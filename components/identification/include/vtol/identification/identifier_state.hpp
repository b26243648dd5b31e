// What a restarted identifier takes over from the process that died: the fault set it had
// reported and the last report's id and plant time. The node keeps it in the run's state/
// (deploy/component.sh) after its first step and after every report; a new instance adopts
// it and sends the set again, so an allocator that joins later still hears it (the dead
// writer's transient-local history went with it).
#pragma once

#include <cstdint>
#include <string>

#include "vtol/common/config.hpp"
#include "vtol/identification/identification_types.hpp"
#include "vtol/vehicle/vehicle_description.hpp"

namespace vtol::identification {

struct IdentifierState {
  double time_s = 0.0;          // plant time of the step it was kept at
  std::uint64_t report_id = 0;  // of the last FaultReport sent (0: none yet)
  IdentifiedFaultSet faults;
};

// YAML, actuators by name and evidence as its text ("wrench_residual+detector_alarm").
std::string to_yaml(const IdentifierState& state, const vehicle::VehicleDescription& vehicle);
// ConfigError naming file, field and reason for anything that is not such a file.
IdentifierState parse_identifier_state(const ConfigNode& root, const vehicle::VehicleDescription& vehicle);

}  // namespace vtol::identification
