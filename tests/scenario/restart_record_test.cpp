// RestartRecord: the judge's view of restarts, from ComponentStatus and the plant's command age.
#include <gtest/gtest.h>

#include <cmath>

#include "vtol/scenario/restart_record.hpp"

namespace vtol::scenario {
namespace {

constexpr double kDt_s = 0.004;

// The plant and the age of its command: a fresh one answers each step one step late, except
// in [dead_from_s, dead_to_s) where none come.
struct Flight {
  RestartRecord record{0.1};  // the command topic's 100 ms deadline
  std::optional<double> newest_command_s;
  void fly(double from_s, double to_s, double dead_from_s = 1e9, double dead_to_s = 1e9) {
    for (int k = static_cast<int>(std::lround(from_s / kDt_s)); k < std::lround(to_s / kDt_s); ++k) {
      const double t = k * kDt_s, answered = (k - 1) * kDt_s;
      if (k > 0 && !(answered >= dead_from_s - 1e-9 && answered < dead_to_s - 1e-9)) newest_command_s = answered;
      record.on_plant_time(t, newest_command_s ? t - *newest_command_s : 0.0);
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

// A supervisor that restarts at once: the new instance's STARTING is heard while the
// commands are still within their deadline; the gap that opens after it is still its own.
TEST(RestartRecord, AnAllocatorBackBeforeTheCommandsAreStaleIsStillTheCommandGap) {
  Flight f;
  RestartRecord& r = f.record;
  r.on_status("allocator", 1, true, 0.0);
  r.on_status("allocator", 1, false, 9.0);
  f.fly(0.0, 10.0);
  f.fly(10.0, 10.04, 10.0, 10.4);              // dies at 10.0 s
  r.on_status("allocator", 2, true, 0.0);      // back 40 ms later: the commands are not yet stale
  f.fly(10.04, 11.0, 10.0, 10.4);              // answers again from 10.4 s
  r.on_status("allocator", 2, false, 10.404);
  r.finish();
  ASSERT_EQ(r.restarts().size(), 1u);
  const RestartEntry& e = r.restarts()[0];
  EXPECT_TRUE(e.command_gap) << r.json();
  EXPECT_NEAR(e.time_s, 10.0 - kDt_s, 1e-6);
  ASSERT_TRUE(e.gap_s);
  EXPECT_NEAR(*e.gap_s, 0.4 + kDt_s, 1e-6);
}

// The new instance's STARTING lost in discovery and its first RUNNING heard only after its
// first commands: the gap that closed before is still its own, as the plant flew it.
TEST(RestartRecord, ARestartHeardOnlyAfterTheCommandsReturnedIsStillTheCommandGap) {
  Flight f;
  RestartRecord& r = f.record;
  r.on_status("allocator", 1, true, 0.0);
  r.on_status("allocator", 1, false, 9.0);
  f.fly(0.0, 10.0);
  f.fly(10.0, 11.0, 10.0, 10.2);               // dies at 10.0 s, answers again from 10.2 s
  r.on_status("allocator", 2, false, 10.2);    // heard at 11 s
  f.fly(11.0, 12.0);
  r.finish();
  ASSERT_EQ(r.restarts().size(), 1u);
  const RestartEntry& e = r.restarts()[0];
  EXPECT_TRUE(e.command_gap) << r.json();
  EXPECT_NEAR(e.time_s, 10.0 - kDt_s, 1e-6);
  ASSERT_TRUE(e.gap_s);
  EXPECT_NEAR(*e.gap_s, 0.2 + kDt_s, 1e-6);
}

// A command gap that began before a component's last status (it was alive after it) is
// not that component's: a detector restarted later is judged by its own status.
TEST(RestartRecord, AnEarlierCommandGapIsNotALaterRestartsGap) {
  Flight f;
  RestartRecord& r = f.record;
  r.on_status("detector_roll", 1, false, 1.0);
  f.fly(0.0, 3.0, 2.0, 2.5);                   // the commands paused at 2.0-2.5 s
  for (double t : {2.0, 3.0}) r.on_status("detector_roll", 1, false, t);
  f.fly(3.0, 4.0);
  r.on_status("detector_roll", 2, false, 4.2);
  r.finish();
  ASSERT_EQ(r.restarts().size(), 1u);
  EXPECT_FALSE(r.restarts()[0].command_gap) << r.json();
  EXPECT_DOUBLE_EQ(r.restarts()[0].time_s, 3.0);
  EXPECT_DOUBLE_EQ(*r.restarts()[0].gap_s, 1.2);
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

// Whichever of the new writer's samples comes first, STARTING (a component killed before
// its first step: dead from 0) or RUNNING (its STARTING lost in discovery), it is a restart.
TEST(RestartRecord, ANewWriterIsARestartWhicheverOfItsSamplesComesFirst) {
  struct Case { const char* component; bool first_heard_starting; double last_stamp_s, first_after_s, died_s; };
  for (const Case c : {Case{"identifier", true, 0.0, 1.2, 0.0}, Case{"controller", false, 9.0, 10.5, 9.0}}) {
    Flight f;
    RestartRecord& r = f.record;
    r.on_status(c.component, 1, c.first_heard_starting, c.last_stamp_s);
    f.fly(0.0, 1.0);
    if (c.first_heard_starting) r.on_status(c.component, 2, true, 0.0);
    r.on_status(c.component, 2, false, c.first_after_s);
    r.finish();
    ASSERT_EQ(r.restarts().size(), 1u) << c.component;
    EXPECT_DOUBLE_EQ(r.restarts()[0].time_s, c.died_s) << c.component;
    EXPECT_DOUBLE_EQ(*r.restarts()[0].gap_s, c.first_after_s - c.died_s) << c.component;
  }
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
