// The ActuatorCommand count check every reader of the topic shares: a command for the
// airframe passes, any other count is refused with a reason that names step, source and
// both counts.
#include <gtest/gtest.h>

#include <cstdio>

#include "vtol/common/actuator_command_check.hpp"

namespace vtol {
namespace {

vtol_msg_ActuatorCommand command_of(int count) {
  vtol_msg_ActuatorCommand c{};
  c.header.step = 7;
  std::snprintf(c.header.source, sizeof c.header.source, "%s", "allocator");
  c.count = count;
  return c;
}

TEST(ActuatorCommandCheck, TheAirframesCountPassesAndAnyOtherIsRefusedWithItsReason) {
  EXPECT_FALSE(actuator_count_mismatch(command_of(12), 12));
  for (int count : {0, 3, 11, 13, -1, vtol_msg_MAX_ACTUATORS + 1}) {
    const std::optional<std::string> why = actuator_count_mismatch(command_of(count), 12);
    ASSERT_TRUE(why) << count;
    EXPECT_EQ(*why, "ActuatorCommand of step 7 from 'allocator' has " + std::to_string(count) + " actuators, expected 12");
  }
}

TEST(ActuatorCommandCheck, ASourceWithoutItsTerminatorIsReadToItsBound) {
  vtol_msg_ActuatorCommand c = command_of(3);
  for (char& ch : c.header.source) ch = 'x';  // no NUL anywhere: the check must not read past it
  const std::optional<std::string> why = actuator_count_mismatch(c, 12);
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("'" + std::string(sizeof c.header.source, 'x') + "'"), std::string::npos);
}

}  // namespace
}  // namespace vtol
