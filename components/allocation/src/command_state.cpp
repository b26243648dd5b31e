#include "vtol/allocation/command_state.hpp"

#include <cmath>
#include <cstdio>

#include "vtol/common/errors.hpp"

namespace vtol::allocation {

std::string to_yaml(const CommandState& state) {
  char number[32];
  std::snprintf(number, sizeof number, "%.17g", state.time_s);
  std::string out = std::string("time_s: ") + number + "\ncommand: [";
  for (int i = 0; i < kActuatorCount; ++i) {
    std::snprintf(number, sizeof number, "%.17g", state.command[i]);
    out += (i ? ", " : "") + std::string(number);
  }
  return out + "]\n";
}

CommandState parse_command_state(const ConfigNode& root) {
  root.allow_only({"time_s", "command"});
  CommandState state;
  state.time_s = root.get_double_in("time_s", 0.0, 1e9);
  const ConfigNode node = root["command"];
  const std::vector<double> command = node.as_doubles();
  if (command.size() != static_cast<std::size_t>(kActuatorCount)) {
    throw ConfigError(node.file(), node.line(), node.path(),
                      std::to_string(kActuatorCount) + " actuator commands expected, got " + std::to_string(command.size()));
  }
  for (int i = 0; i < kActuatorCount; ++i) {
    if (!std::isfinite(command[static_cast<std::size_t>(i)])) {
      throw ConfigError(node.file(), node.line(), node.path(), "command " + std::to_string(i) + " is not finite");
    }
    state.command[i] = command[static_cast<std::size_t>(i)];
  }
  return state;
}

}  // namespace vtol::allocation
