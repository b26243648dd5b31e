// AlarmEvidence: which alarms corroborate a decision at a time, and which raises may still
// start a fit.
#include <gtest/gtest.h>

#include "vtol/identification/alarm_evidence.hpp"

namespace vtol::identification {
namespace {

AlarmFusionConfig fusion(bool enabled = true) {
  AlarmFusionConfig c;
  c.enabled = enabled;
  c.window_s = 1.0;
  c.start_fraction = 0.5;
  return c;
}

TEST(AlarmEvidence, ARaisedAlarmCorroboratesUntilAWindowAfterItsOnsetOnceCleared) {
  AlarmEvidence a(fusion());
  EXPECT_FALSE(a.corroborates(5.0));
  a.on_alarm("roll_rate", true, 5.0);
  EXPECT_FALSE(a.corroborates(4.9)) << "before its onset";
  EXPECT_TRUE(a.corroborates(5.0));
  EXPECT_TRUE(a.corroborates(9.0)) << "still raised";
  a.on_alarm("roll_rate", false, 0.0);
  EXPECT_TRUE(a.corroborates(5.9));
  EXPECT_FALSE(a.corroborates(6.1)) << "cleared, and its onset more than the window ago";
  EXPECT_EQ(a.latest_pair(), "roll_rate");
}

TEST(AlarmEvidence, ARaiseStartsOneFitOnly) {
  AlarmEvidence a(fusion());
  a.on_alarm("pitch_rate", true, 5.2);
  a.on_alarm("roll", true, 5.1);
  ASSERT_TRUE(a.unused_raise(5.3));
  EXPECT_DOUBLE_EQ(*a.unused_raise(5.3), 5.1) << "the earliest onset";
  a.use_raises();
  EXPECT_FALSE(a.unused_raise(5.3));
  EXPECT_TRUE(a.corroborates(5.3)) << "used, it still corroborates";
  a.on_alarm("roll", false, 0.0);
  a.on_alarm("roll", true, 7.0);  // raised again: a new raise
  ASSERT_TRUE(a.unused_raise(7.0));
  EXPECT_DOUBLE_EQ(*a.unused_raise(7.0), 7.0);
}

TEST(AlarmEvidence, SwitchedOffItHearsNothing) {
  AlarmEvidence a(fusion(false));
  a.on_alarm("roll_rate", true, 5.0);
  EXPECT_FALSE(a.corroborates(5.0));
  EXPECT_FALSE(a.unused_raise(5.0));
}

}  // namespace
}  // namespace vtol::identification
