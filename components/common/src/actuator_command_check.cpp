#include "vtol/common/actuator_command_check.hpp"

#include <cstring>

namespace vtol {

std::optional<std::string> actuator_count_mismatch(const vtol_msg_ActuatorCommand& command, int expected) {
  if (command.count == expected) return std::nullopt;
  const std::string source(command.header.source, ::strnlen(command.header.source, sizeof command.header.source));
  return "ActuatorCommand of step " + std::to_string(command.header.step) + " from '" + source + "' has " +
         std::to_string(command.count) + " actuators, expected " + std::to_string(expected);
}

}  // namespace vtol
