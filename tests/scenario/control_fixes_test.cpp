// The flight-controller fixes the closed-loop scenarios needed, checked on their own: the
// GNSS/accelerometer navigation filter and the allocator saturation feedback of the rate
// integrators. (They live in components/control; their tests sit with the scenarios that
// showed the need.)
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "vtol/control/attitude_controller.hpp"
#include "vtol/control/navigation_filter.hpp"

namespace vtol::control {
namespace {

constexpr double kDt = 0.004;
const NavigationConfig kFilter{2.0, 1.0, 0.2, 0.1};

TEST(NavigationFilter, TurnsA10HzNoisyFixIntoASmoothPosition) {
  // At rest: GNSS position noise 0.5 m horizontal held for 0.1 s between fixes, as the
  // sensor suite delivers it. Raw, each fix steps the position by ~0.7 m; filtered, the
  // estimate stays within a few centimetres and moves by well under a millimetre a step.
  NavigationFilter filter(kFilter);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 0.5);
  Eigen::Vector3d fix = Eigen::Vector3d::Zero(), previous = Eigen::Vector3d::Zero();
  double worst_m = 0.0, worst_step_m = 0.0;
  for (int k = 0; k < 20 * 250; ++k) {
    if (k % 25 == 0) fix = Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    filter.update(fix, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.0, kDt);
    if (k > 10 * 250) {
      worst_m = std::max(worst_m, filter.position_ned_m().norm());
      worst_step_m = std::max(worst_step_m, (filter.position_ned_m() - previous).norm());
    }
    previous = filter.position_ned_m();
  }
  EXPECT_LT(worst_m, 0.2);
  EXPECT_LT(worst_step_m, 5e-4);
}

TEST(NavigationFilter, FollowsAnAccelerationWithoutLag) {
  // 2 m/s^2 along north for 5 s with a consistent GNSS: the estimate propagates with the
  // accelerometer and stays on the truth (a 2 s low-pass of GNSS alone would lag ~10 m).
  NavigationFilter filter(kFilter);
  const Eigen::Vector3d a(2.0, 0.0, 0.0);
  for (int k = 0; k <= 5 * 250; ++k) {
    const double t = k * kDt;
    filter.update(0.5 * a * t * t, a * t, a, 0.0, kDt);
  }
  EXPECT_NEAR(filter.position_ned_m().x(), 0.5 * 2.0 * 25.0, 0.05);
  EXPECT_NEAR(filter.velocity_ned_mps().x(), 10.0, 0.02);
}

TEST(NavigationFilter, AnAccelerometerBiasLeavesTheOffsetItsTimeConstantsPredict) {
  // A 0.05 m/s^2 bias at rest: steady position offset b tau_p^2 = 0.2 m, velocity none.
  NavigationFilter filter(kFilter);
  for (int k = 0; k < 60 * 250; ++k) filter.update(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), {0.05, 0, 0}, 0.0, kDt);
  EXPECT_NEAR(filter.position_ned_m().x(), 0.05 * 2.0 * 2.0, 0.005);
  EXPECT_NEAR(filter.velocity_ned_mps().x(), 0.0, 1e-3);
}

TEST(NavigationFilter, ZeroTimeConstantsPassTheMeasurementsThrough) {
  NavigationFilter filter(NavigationConfig{});
  filter.update({1, 2, 3}, {4, 5, 6}, {0, 0, 0}, 7.0, kDt);
  filter.update({1.5, 2, 3}, {4, 5.5, 6}, {9, 9, 9}, 8.0, kDt);
  EXPECT_EQ(filter.position_ned_m(), Eigen::Vector3d(1.5, 2, 3));
  EXPECT_EQ(filter.velocity_ned_mps(), Eigen::Vector3d(4, 5.5, 6));
  EXPECT_EQ(filter.acceleration_ned_mps2(), Eigen::Vector3d(9, 9, 9));
  EXPECT_DOUBLE_EQ(filter.airspeed_mps(), 8.0);
}

AttitudeGains gains() {
  AttitudeGains g;
  g.attitude_gain_per_s = {8, 8, 3};
  g.rate_gain_per_s = {20, 20, 10};
  g.rate_integral_gain_per_s2 = {10, 10, 5};
  g.rate_integral_limit_radps2 = {5, 5, 3};
  g.max_rate_radps = {3, 3, 1.5};
  return g;
}

TEST(SaturationFeedback, ARateIntegralDoesNotGrowTowardsAMomentThatWasNotDelivered) {
  // A steady 0.1 rad roll error for 1 s: the roll integral grows. Told that positive roll
  // moment was not delivered, it does not grow further that way, and still unwinds the
  // other way.
  const Eigen::Quaterniond rolled(Eigen::AngleAxisd(-0.1, Eigen::Vector3d::UnitX()));
  const Eigen::Quaterniond level = Eigen::Quaterniond::Identity();
  AttitudeController free_axis(Eigen::Vector3d(0.293, 0.359, 0.630).asDiagonal());
  AttitudeController saturated(Eigen::Vector3d(0.293, 0.359, 0.630).asDiagonal());
  saturated.set_saturation({1, 0, 0}, {0, 0, 0});
  for (int k = 0; k < 250; ++k) {
    free_axis.update(gains(), rolled, Eigen::Vector3d::Zero(), level, Eigen::Vector3d::Zero(), kDt);
    saturated.update(gains(), rolled, Eigen::Vector3d::Zero(), level, Eigen::Vector3d::Zero(), kDt);
  }
  EXPECT_GT(free_axis.integral_radps2().x(), 1.0);
  EXPECT_DOUBLE_EQ(saturated.integral_radps2().x(), 0.0);
  saturated.set_saturation({0, 0, 0}, {0, 0, 0});
  saturated.update(gains(), rolled, Eigen::Vector3d::Zero(), level, Eigen::Vector3d::Zero(), kDt);
  EXPECT_GT(saturated.integral_radps2().x(), 0.0);
  saturated.set_saturation({1, 0, 0}, {0, 0, 0});
  const double before = saturated.integral_radps2().x();
  saturated.update(gains(), Eigen::Quaterniond(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX())), Eigen::Vector3d::Zero(), level,
                   Eigen::Vector3d::Zero(), kDt);
  EXPECT_LT(saturated.integral_radps2().x(), before);
}

}  // namespace
}  // namespace vtol::control
