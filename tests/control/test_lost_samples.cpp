// Samples lost or overtaken on the way to the controller (realtime, a lossy link): a step
// covers the time since the last sample taken, so the mission's clock and the integrators
// keep the vehicle's time instead of counting samples.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

#include "closed_loop.hpp"

namespace vtol::control::test {
namespace {

constexpr double kHoldS = 3.0;

// A hover hold of kHoldS on the spot, then the next hover waypoint.
Mission hold_then_move() { return hover_leg({0, 0, -10}, kHoldS, {5, 0, -10}, 0.5); }

// Vehicle time at which the mission moved on to the second waypoint (or -1).
double hold_end_s(const std::function<bool(double)>& lost) {
  ClosedLoop loop(repository_controller_config(), hold_then_move(), TestAeroModel{}, state_at({0, 0, -10}));
  loop.lost = lost;
  const bool moved = loop.run_until([](const LoopSample& row) { return row.waypoint_index >= 1; }, 4.0 * kHoldS);
  return moved ? loop.time_s() : -1.0;
}

TEST(LostSamples, TheHoverHoldLastsItsTimeWhenEveryOtherSampleIsLost) {
  const double dt = repository_controller_config().dt_s;
  const double all = hold_end_s(nullptr);
  ASSERT_GT(all, 0.0) << "the hold never ended with every sample";
  const double half = hold_end_s([dt](double t) { return std::lround(t / dt) % 2 == 1; });
  std::cout << "hold ends at " << all << " s with every sample, " << half << " s with every other lost\n";
  ASSERT_GT(half, 0.0) << "the hold never ended: counting samples it would end at about " << 2.0 * all << " s";
  EXPECT_NEAR(half, all, 3.0 * dt);
}

TEST(LostSamples, TheHoverHoldLastsItsTimeWithThirtyPercentOfSamplesLost) {
  const double dt = repository_controller_config().dt_s;
  const double all = hold_end_s(nullptr);
  std::mt19937 random(7);
  std::bernoulli_distribution lose(0.3);
  const double lossy = hold_end_s([&](double) { return lose(random); });
  std::cout << "hold ends at " << all << " s with every sample, " << lossy << " s with 30 % lost\n";
  ASSERT_GT(lossy, 0.0);
  EXPECT_NEAR(lossy, all, 10.0 * dt);  // the last samples before the end may be the lost ones
}

TEST(LostSamples, TheVelocityIntegralCancelsADisturbanceAtTheSameRateWithHalfTheSamples) {
  // The integral's growth per second, not per sample, is what the gains were chosen for:
  // with every other sample lost the disturbance is cancelled as fast (the same peak).
  const double dt = repository_controller_config().dt_s;
  const Eigen::Vector3d target(0, 0, -10);
  const auto peak_error_m = [&](const std::function<bool(double)>& lost) {
    ClosedLoop loop(repository_controller_config(), hover_leg(target, 600.0, target, 0.5), TestAeroModel{}, state_at(target));
    loop.lost = lost;
    loop.plant().set_disturbance_force_ned({3.0, -2.0, 0.0});
    double peak = 0.0, end = 0.0;
    while (loop.time_s() < 10.0) {
      const LoopSample& row = loop.step();
      end = (row.truth.position_ned_m - target).norm();
      peak = std::max(peak, end);
    }
    return std::make_pair(peak, end);
  };
  const auto all = peak_error_m(nullptr);
  const auto half = peak_error_m([dt](double t) { return std::lround(t / dt) % 2 == 1; });
  std::cout << "disturbance: peak " << all.first << " m, at 10 s " << all.second << " m with every sample; "
            << half.first << " / " << half.second << " m with every other lost\n";
  EXPECT_NEAR(half.first, all.first, 0.1 * all.first);
  EXPECT_LT(half.second, 0.1);
}

TEST(LostSamples, ALongGapCountsAsTheConfiguredMaximum) {
  // A sample after a long outage must not step the integrators by the whole outage.
  ControllerConfig config = repository_controller_config();
  const double dt = config.dt_s;
  config.max_sample_gap_s = 10.0 * dt;
  const double gap_s = 2.0;
  const auto hold_end = [&](double outage_s) {
    ClosedLoop loop(config, hold_then_move(), TestAeroModel{}, state_at({0, 0, -10}));
    loop.lost = [&](double t) { return t > 1.0 && t < 1.0 + outage_s; };
    loop.run_until([](const LoopSample& row) { return row.waypoint_index >= 1; }, 4.0 * kHoldS + gap_s);
    return loop.time_s();
  };
  const double without = hold_end(0.0);
  const double with = hold_end(gap_s);
  std::cout << "hold ends at " << without << " s, " << with << " s after a " << gap_s << " s outage\n";
  // The outage's 2 s count as 10 steps: the hold ends ~2 s later, not at the same time.
  EXPECT_NEAR(with - without, gap_s - 10.0 * dt, 3.0 * dt);
}

}  // namespace
}  // namespace vtol::control::test
