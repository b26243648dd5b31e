// Wind model: mean, turbulence statistics and correlation, 1-cosine gust, seeding.
#include <gtest/gtest.h>

#include <cmath>

#include "vtol/sim/wind.hpp"

namespace vtol::sim {
namespace {

TEST(WindModel, TurbulenceHasTheConfiguredStdAndCorrelationTime) {
  WindConfig c;
  c.mean_ned_mps = Eigen::Vector3d(-3.0, 0.0, 0.0);
  c.turbulence_std_mps = Eigen::Vector3d(1.0, 0.5, 0.0);
  c.turbulence_time_constant_s = 0.5;
  const double dt = 0.01;
  WindModel wind(c, 7, dt);
  const int n = 400000;  // 4000 s: ~8000 correlation times
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sum_sq = Eigen::Vector3d::Zero();
  double lag_product = 0.0;
  const int lag = 50;  // one correlation time
  std::vector<double> north(n);
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d w = wind.step(k * dt) - c.mean_ned_mps;
    sum += w;
    sum_sq += w.cwiseProduct(w);
    north[k] = w.x();
  }
  for (int k = lag; k < n; ++k) lag_product += north[k] * north[k - lag];
  const Eigen::Vector3d mean = sum / n;
  const Eigen::Vector3d stddev = (sum_sq / n - mean.cwiseProduct(mean)).cwiseSqrt();
  EXPECT_NEAR(stddev.x(), 1.0, 0.05);
  EXPECT_NEAR(stddev.y(), 0.5, 0.025);
  EXPECT_EQ(stddev.z(), 0.0);
  EXPECT_NEAR(mean.x(), 0.0, 0.05);
  // Gauss-Markov autocorrelation at one time constant: exp(-1).
  EXPECT_NEAR(lag_product / (n - lag) / (stddev.x() * stddev.x()), std::exp(-1.0), 0.05);
}

TEST(WindModel, OneCosineGustPeaksAtHalfItsDuration) {
  WindConfig c;
  c.gusts.push_back({2.0, 1.0, Eigen::Vector3d(0.0, 4.0, 0.0)});
  WindModel wind(c, 1, 0.01);
  EXPECT_EQ(wind.step(1.99).y(), 0.0);
  EXPECT_NEAR(wind.step(2.25).y(), 2.0, 1e-12);
  EXPECT_NEAR(wind.step(2.5).y(), 4.0, 1e-12);
  EXPECT_NEAR(wind.step(3.0).y(), 0.0, 1e-12);
  EXPECT_EQ(wind.step(3.01).y(), 0.0);
}

TEST(WindModel, SameSeedSameWindOtherSeedOtherWind) {
  WindConfig c;
  c.turbulence_std_mps = Eigen::Vector3d::Constant(1.0);
  WindModel a(c, 5, 0.001), b(c, 5, 0.001), other(c, 6, 0.001);
  for (int k = 0; k < 1000; ++k) {
    const Eigen::Vector3d wa = a.step(k * 0.001), wb = b.step(k * 0.001);
    other.step(k * 0.001);
    ASSERT_EQ(wa, wb);
  }
  EXPECT_NE(a.turbulence_ned_mps(), other.turbulence_ned_mps());
}

}  // namespace
}  // namespace vtol::sim
