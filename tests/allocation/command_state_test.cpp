// The command a restarted allocator takes over (command_state.hpp): what is written reads
// back exactly, and a file that is not such a record is a ConfigError naming the field.
#include <gtest/gtest.h>

#include <string>

#include "vtol/allocation/command_state.hpp"
#include "vtol/common/errors.hpp"

namespace vtol::allocation {
namespace {

std::string error_of(const std::string& yaml) {
  try {
    parse_command_state(ConfigNode::parse(yaml, "allocator_command.yaml"));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(CommandState, WhatIsWrittenReadsBackExactly) {
  CommandState s;
  s.time_s = 15.063999999999998;
  for (int i = 0; i < kActuatorCount; ++i) s.command[i] = 0.1 * i - 1.0 / 3.0;
  s.command[5] = 1.7129284737292769e-07;
  const CommandState r = parse_command_state(ConfigNode::parse(to_yaml(s), "allocator_command.yaml"));
  EXPECT_EQ(r.time_s, s.time_s);
  EXPECT_EQ(r.command, s.command);
}

TEST(CommandState, ABadFileIsAConfigErrorNamingTheField) {
  EXPECT_NE(error_of("time_s: 1\ncommand: [1, 2, 3]\n").find("command"), std::string::npos);
  EXPECT_NE(error_of("time_s: -1\ncommand: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]\n").find("time_s"), std::string::npos);
  EXPECT_NE(error_of("time_s: 1\ncommand: [0, 0, 0, 0, 0, .nan, 0, 0, 0, 0, 0, 0]\n").find("command"), std::string::npos);
  EXPECT_NE(error_of("time_s: 1\ncommand: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]\nwarm_start: []\n").find("warm_start"),
            std::string::npos);
}

}  // namespace
}  // namespace vtol::allocation
