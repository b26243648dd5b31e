// Z-score monitor: gate, persistence, direction, robust scale, windowed statistic.
#include <gtest/gtest.h>

#include <random>

#include "vtol/detection/zscore_monitor.hpp"

namespace vtol::detection {
namespace {

ZScoreConfig base() {
  ZScoreConfig c;
  c.stabilisation_samples = 100;
  c.threshold = 4.0;
  c.persistence_samples = 3;
  return c;
}

// Feeds n samples of unit Gaussian noise; returns whether any alarm was raised.
bool feed_noise(ZScoreMonitor& m, int n, std::mt19937& rng, std::int64_t& stamp) {
  std::normal_distribution<double> noise(0.0, 1.0);
  bool raised = false;
  for (int i = 0; i < n; ++i) raised = m.step(stamp++, noise(rng)).raised || raised;
  return raised;
}

// Feeds `error` n times; returns whether the alarm was on after any of them.
bool alarmed(ZScoreMonitor& m, int n, double error, std::int64_t& stamp) {
  bool on = false;
  for (int i = 0; i < n; ++i) on = m.step(stamp++, error).alarm || on;
  return on;
}

TEST(ZScoreMonitor, NoAlarmBeforeTheStabilisationGate) {
  ZScoreMonitor m(base());
  std::mt19937 rng(6);
  std::int64_t stamp = 0;
  feed_noise(m, 50, rng, stamp);
  for (int i = 0; i < 10; ++i) EXPECT_FALSE(m.step(stamp++, 50.0).alarm);  // huge, but gated
  feed_noise(m, 200, rng, stamp);
  bool raised = false;
  for (int i = 0; i < 10; ++i) raised = m.step(stamp++, 50.0).raised || raised;
  EXPECT_TRUE(raised);
}

TEST(ZScoreMonitor, PersistenceNeedsConsecutiveSamplesAndReportsTheRunStart) {
  ZScoreMonitor m(base());
  std::mt19937 rng(7);
  std::int64_t stamp = 0;
  feed_noise(m, 300, rng, stamp);
  EXPECT_FALSE(m.step(stamp++, 30.0).alarm);
  EXPECT_FALSE(m.step(stamp++, 30.0).alarm);
  EXPECT_FALSE(m.step(stamp++, 0.0).alarm);  // run broken after 2 < 3
  const std::int64_t run_start = stamp;
  EXPECT_FALSE(m.step(stamp++, 30.0).alarm);
  EXPECT_FALSE(m.step(stamp++, 30.0).alarm);
  const ZScoreStep third = m.step(stamp++, 30.0);
  EXPECT_TRUE(third.raised);
  EXPECT_EQ(third.onset_stamp_ns, run_start);
  // Cleared after as many samples back within the threshold.
  feed_noise(m, 3, rng, stamp);
  EXPECT_FALSE(m.alarm());
}

TEST(ZScoreMonitor, OneSidedMonitorIgnoresTheOtherSide) {
  ZScoreConfig c = base();
  c.direction = AlarmDirection::below;
  ZScoreMonitor m(c);
  std::mt19937 rng(8);
  std::int64_t stamp = 0;
  feed_noise(m, 300, rng, stamp);
  bool raised = false;
  for (int i = 0; i < 5; ++i) raised = m.step(stamp++, 30.0).raised || raised;
  EXPECT_FALSE(raised);
  for (int i = 0; i < 5; ++i) raised = m.step(stamp++, -30.0).raised || raised;
  EXPECT_TRUE(raised);
}

TEST(ZScoreMonitor, ClippedUpdateKeepsTheScaleWhenAFaultPersists) {
  ZScoreConfig c = base();
  c.scale_samples = 200;
  ZScoreConfig robust = c;
  robust.clip_sigma = 3.0;
  ZScoreMonitor plain(c), clipped(robust);
  std::mt19937 rng(9), rng2(9);
  std::int64_t s1 = 0, s2 = 0;
  feed_noise(plain, 1000, rng, s1);
  feed_noise(clipped, 1000, rng2, s2);
  for (int i = 0; i < 20; ++i) {  // a fault: a bias of 20 sigma for 1 s at 20 Hz
    plain.step(s1++, 20.0);
    clipped.step(s2++, 20.0);
  }
  EXPECT_GT(plain.sigma(), 4.0);    // the fault inflated the plain spread
  EXPECT_LT(clipped.sigma(), 2.0);  // each clipped sample adds at most (clip^2 - 1) / memory
  EXPECT_TRUE(clipped.alarm());
}

TEST(ZScoreMonitor, FreezingWhileAlarmedKeepsALongFaultVisible) {
  // Clipping only slows the spread's growth; over a long fault it still adapts and the
  // alarm clears. Holding the statistics while alarmed keeps the alarm up.
  ZScoreConfig c = base();
  c.scale_samples = 200;
  c.clip_sigma = 3.0;
  ZScoreConfig frozen = c;
  frozen.freeze_when_alarmed = true;
  ZScoreMonitor adapting(c), holding(frozen);
  std::mt19937 rng(11), rng2(11);
  std::int64_t s1 = 0, s2 = 0;
  feed_noise(adapting, 1000, rng, s1);
  feed_noise(holding, 1000, rng2, s2);
  for (int i = 0; i < 300; ++i) {
    adapting.step(s1++, 20.0);
    holding.step(s2++, 20.0);
  }
  EXPECT_FALSE(adapting.alarm());
  EXPECT_TRUE(holding.alarm());
  EXPECT_LT(holding.sigma(), 1.5);
}

TEST(ZScoreMonitor, WindowedStatisticFindsASmallPersistentBiasTheSampleScoreMisses) {
  ZScoreConfig single = base();
  single.scale_samples = 500;
  single.clip_sigma = 3.0;
  ZScoreConfig windowed = single;
  windowed.window_samples = 20;
  ZScoreMonitor a(single), b(windowed);
  std::mt19937 rng(10);
  std::normal_distribution<double> noise(0.0, 1.0);
  bool raised_single = false, raised_windowed = false;
  for (int t = 0; t < 3000; ++t) {
    const double e = noise(rng) + (t >= 2000 ? 1.5 : 0.0);  // bias of 1.5 sigma from t = 2000
    const ZScoreStep sa = a.step(t, e);
    const ZScoreStep sb = b.step(t, e);
    if (t < 2000) {
      EXPECT_FALSE(sb.raised) << "false alarm at " << t;
    } else if (t < 2060) {
      raised_single = raised_single || sa.raised;
      raised_windowed = raised_windowed || sb.raised;
    }
  }
  EXPECT_TRUE(raised_windowed);
  EXPECT_FALSE(raised_single);
}

TEST(ZScoreMonitor, RejectsNonFiniteErrors) {
  ZScoreMonitor m(base());
  m.step(0, 1.0);
  m.step(1, std::nan(""));
  EXPECT_EQ(m.rejected(), 1);
  EXPECT_EQ(m.samples(), 1);
}

}  // namespace
}  // namespace vtol::detection

namespace vtol::detection {
namespace {

// A one-sided monitor held after an error of the sign its fault cannot produce: the fault's
// sign just after is not alarmed (the model was shown wrong), the same error later is.
TEST(ZScoreMonitor, ContradictionHoldsAOneSidedAlarm) {
  for (const int hold : {0, 50}) {
    SCOPED_TRACE(hold);
    ZScoreConfig c = base();
    c.direction = AlarmDirection::below;
    c.contradiction_hold_samples = hold;
    ZScoreMonitor m(c);
    std::mt19937 rng(11);
    std::int64_t stamp = 0;
    feed_noise(m, 300, rng, stamp);
    EXPECT_FALSE(alarmed(m, 5, 30.0, stamp));   // contradiction
    EXPECT_EQ(alarmed(m, 10, -30.0, stamp), hold == 0);
    feed_noise(m, 60, rng, stamp);   // past the hold
    EXPECT_TRUE(alarmed(m, 10, -30.0, stamp));
  }
  ZScoreConfig both = base();
  both.contradiction_hold_samples = 10;   // accepted, but a two-sided monitor has no impossible sign
  ZScoreMonitor m(both);
  std::mt19937 rng(12);
  std::int64_t stamp = 0;
  feed_noise(m, 300, rng, stamp);
  EXPECT_TRUE(alarmed(m, 5, 30.0, stamp));
}

}  // namespace
}  // namespace vtol::detection
