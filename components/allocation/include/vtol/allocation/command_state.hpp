// What a restarted allocator takes over from the process that died: the command it last
// sent and that step's plant time. The node keeps it in the run's state/ after every step
// (deploy/component.sh); without actuator feedback it is the only record of where the
// actuators were left, and a restart from the trim instead cost a motor-loss hover its
// recovery-time bound (docs/DEPLOYMENT.md, "Supervision and restarts").
#pragma once

#include <string>

#include "vtol/allocation/allocation_types.hpp"
#include "vtol/common/config.hpp"

namespace vtol::allocation {

struct CommandState {
  double time_s = 0.0;  // plant time of the step the command was sent for
  ActuatorVector command = ActuatorVector::Zero();
};

std::string to_yaml(const CommandState& state);
// ConfigError naming file, field and reason for anything that is not such a file.
CommandState parse_command_state(const ConfigNode& root);

}  // namespace vtol::allocation
