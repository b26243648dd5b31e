// RestartRecord: the judge's view of restarts, from ComponentStatus and command stamps.
#include <gtest/gtest.h>

#include <cmath>

#include "vtol/scenario/restart_record.hpp"

namespace vtol::scenario {
namespace {

constexpr double kDt_s = 0.004;

// The plant and the newest command the judge holds: commands answer one step late, except
// in [dead_from_s, dead_to_s) where none come.
struct Flight {
  RestartRecord record{0.1};  // the command topic's 100 ms deadline
  std::optional<double> newest_command_s;
  void fly(double from_s, double to_s, double dead_from_s = 1e9, double dead_to_s = 1e9) {
    for (int k = static_cast<int>(std::lround(from_s / kDt_s)); k < std::lround(to_s / kDt_s); ++k) {
      const double t = k * kDt_s, answered = (k - 1) * kDt_s;
      if (k > 0 && !(answered >= dead_from_s - 1e-9 && answered < dead_to_s - 1e-9)) newest_command_s = answered;
      record.on_plant_time(t, newest_command_s);
    }
  }
};

TEST(RestartRecord, AnAllocatorRestartIsTheCommandGapItEnds) {
  Flight f;
  RestartRecord& r = f.record;
  r.on_status("allocator", 1, true, 0.0);      // the first start
  r.on_status("allocator", 1, false, 0.004);   // running
  r.on_status("detector_roll", 1, true, 0.0);
  r.on_status("detector_roll", 1, false, 0.004);
  f.fly(0.0, 10.0);
  f.fly(10.0, 10.5, 10.0, 10.7);           // dies at 10.0 s
  r.on_status("allocator", 2, true, 0.0);      // the new instance starts while the commands are stale
  f.fly(10.5, 12.0, 10.0, 10.7);           // answers again from 10.7 s
  r.on_status("allocator", 2, false, 11.0);
  r.finish();
  ASSERT_EQ(r.restarts().size(), 1u);
  const RestartEntry& e = r.restarts()[0];
  EXPECT_EQ(e.component, "allocator");
  EXPECT_TRUE(e.command_gap);
  EXPECT_NEAR(e.time_s, 10.0 - kDt_s, 1e-6) << "the last command before the death";
  ASSERT_TRUE(e.gap_s);
  EXPECT_NEAR(*e.gap_s, 0.7 + kDt_s, 1e-6);
  EXPECT_NE(r.json().find("\"component\": \"allocator\""), std::string::npos) << r.json();
}

TEST(RestartRecord, ADetectorRestartIsTheGapInItsOwnStatus) {
  Flight f;
  RestartRecord& r = f.record;
  r.on_status("detector_roll", 1, true, 0.0);
  f.fly(0.0, 5.0);
  for (double t : {1.0, 2.0, 3.0}) r.on_status("detector_roll", 1, false, t);
  r.on_status("detector_roll", 2, true, 0.0);   // restarted; the commands never stopped
  r.on_status("detector_roll", 2, false, 4.5);  // its first step
  r.finish();
  ASSERT_EQ(r.restarts().size(), 1u);
  EXPECT_FALSE(r.restarts()[0].command_gap);
  EXPECT_DOUBLE_EQ(r.restarts()[0].time_s, 3.0);
  EXPECT_DOUBLE_EQ(*r.restarts()[0].gap_s, 1.5);
}

TEST(RestartRecord, FirstStartsAndAHealthyFlightAreNoRestart) {
  Flight f;
  RestartRecord& r = f.record;
  for (const char* c : {"allocator", "controller", "sensing"}) r.on_status(c, 1, true, 0.0);
  f.fly(0.0, 3.0);
  for (const char* c : {"allocator", "controller", "sensing"}) r.on_status(c, 1, false, 1.0);
  r.finish();
  EXPECT_TRUE(r.restarts().empty());
  EXPECT_EQ(r.json(), "[]");
}

TEST(RestartRecord, AComponentKilledBeforeItsFirstStepIsARestartFromZero) {
  Flight f;
  RestartRecord& r = f.record;
  r.on_status("identifier", 1, true, 0.0);
  f.fly(0.0, 1.0);
  r.on_status("identifier", 2, true, 0.0);   // killed before any RUNNING; the new instance starts
  r.on_status("identifier", 2, false, 1.2);
  r.finish();
  ASSERT_EQ(r.restarts().size(), 1u);
  EXPECT_EQ(r.restarts()[0].time_s, 0.0);
  EXPECT_DOUBLE_EQ(*r.restarts()[0].gap_s, 1.2);
}

TEST(RestartRecord, ANewInstanceIsSeenWhenItsStartingWasLost) {
  Flight f;
  RestartRecord& r = f.record;
  r.on_status("controller", 1, false, 9.0);
  f.fly(0.0, 10.0);
  r.on_status("controller", 2, false, 10.5);  // a late reader hears only the new writer's RUNNING
  r.finish();
  ASSERT_EQ(r.restarts().size(), 1u);
  EXPECT_DOUBLE_EQ(r.restarts()[0].time_s, 9.0);
  EXPECT_DOUBLE_EQ(*r.restarts()[0].gap_s, 1.5);
}

TEST(RestartRecord, AGapStillOpenAtTheEndRunsToTheEnd) {
  Flight f;
  RestartRecord& r = f.record;
  r.on_status("controller", 1, false, 1.0);
  f.fly(0.0, 2.0);
  f.fly(2.0, 3.0, 2.0, 1e9);
  r.on_status("controller", 2, true, 0.0);  // restarted, never answers
  f.fly(3.0, 4.0, 2.0, 1e9);
  r.finish();
  ASSERT_EQ(r.restarts().size(), 1u);
  EXPECT_NEAR(*r.restarts()[0].gap_s, 4.0 - kDt_s - (2.0 - kDt_s), 0.01);
}

}  // namespace
}  // namespace vtol::scenario
