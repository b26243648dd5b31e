// RLS: convergence to a known ARX system, tracking under forgetting, numerical health over
// a million updates, rejection of non-finite samples.
#include <gtest/gtest.h>

#include <random>

#include "vtol/detection/recursive_least_squares.hpp"

namespace vtol::detection {
namespace {

// y(t) = 0.6 y(t-1) - 0.2 y(t-2) + b u(t) + 0.3 u(t-1) + 0.1 + noise
struct ArxPlant {
  double b = 0.5;
  double y1 = 0, y2 = 0, u1 = 0;
  double step(double u, double noise, RegressorVector& phi) {
    phi.resize(5);
    phi << y1, y2, u, u1, 1.0;
    const double y = 0.6 * y1 - 0.2 * y2 + b * u + 0.3 * u1 + 0.1 + noise;
    y2 = y1;
    y1 = y;
    u1 = u;
    return y;
  }
};

TEST(RecursiveLeastSquares, ConvergesToKnownArxParameters) {
  std::mt19937 rng(1);
  std::normal_distribution<double> input(0.0, 1.0), noise(0.0, 0.01);
  RecursiveLeastSquares rls(5, RlsConfig{1.0, 1e3, 1e6});
  ArxPlant plant;
  RegressorVector phi;
  for (int t = 0; t < 3000; ++t) {
    const double y = plant.step(input(rng), noise(rng), phi);
    rls.update(phi, y);
  }
  const RegressorVector& theta = rls.parameters();
  EXPECT_NEAR(theta(0), 0.6, 0.01);
  EXPECT_NEAR(theta(1), -0.2, 0.01);
  EXPECT_NEAR(theta(2), 0.5, 0.01);
  EXPECT_NEAR(theta(3), 0.3, 0.01);
  EXPECT_NEAR(theta(4), 0.1, 0.01);
}

TEST(RecursiveLeastSquares, ForgettingTracksAParameterChangeThatPlainLeastSquaresDoesNot) {
  std::mt19937 rng(2);
  std::normal_distribution<double> input(0.0, 1.0), noise(0.0, 0.01);
  RecursiveLeastSquares forgetting(5, RlsConfig{0.98, 1e3, 1e6});
  RecursiveLeastSquares plain(5, RlsConfig{1.0, 1e3, 1e6});
  ArxPlant plant;
  RegressorVector phi;
  for (int t = 0; t < 4000; ++t) {
    if (t == 2000) plant.b = 1.0;  // input gain doubles (an actuator's effectiveness changes)
    const double y = plant.step(input(rng), noise(rng), phi);
    forgetting.update(phi, y);
    plain.update(phi, y);
    if (t == 2300) {
      // 300 samples = 6 memory lengths of lambda = 0.98 after the change.
      EXPECT_NEAR(forgetting.parameters()(2), 1.0, 0.02);
      EXPECT_LT(plain.parameters()(2), 0.8);  // still averaging old and new behaviour
    }
  }
}

TEST(RecursiveLeastSquares, CovarianceStaysSymmetricAndBoundedOverAMillionUpdates) {
  // Poor excitation (a nearly constant regressor) under forgetting is the covariance windup
  // case: without a bound P grows by 1/lambda per sample in the unexcited directions.
  std::mt19937 rng(3);
  std::normal_distribution<double> tiny(0.0, 1e-6);
  const RlsConfig config{0.99, 10.0, 1e4};
  RecursiveLeastSquares rls(11, config);
  RegressorVector phi(11);
  double max_trace = 0.0;
  double max_asymmetry = 0.0;
  for (long t = 0; t < 1000000; ++t) {
    const bool excited = (t / 50000) % 2 == 1;  // alternate poor and rich excitation
    for (int i = 0; i < 11; ++i) phi(i) = excited ? std::normal_distribution<double>(0, 1)(rng) : 1.0 + tiny(rng);
    double y = 0.0;
    for (int i = 0; i < 11; ++i) y += 0.1 * (i + 1) * phi(i);
    rls.update(phi, y);
    if (t % 1000 == 0) {
      const RegressorMatrix& p = rls.covariance();
      max_trace = std::max(max_trace, p.trace());
      max_asymmetry = std::max(max_asymmetry, (p - p.transpose()).cwiseAbs().maxCoeff());
      ASSERT_TRUE(p.allFinite());
      ASSERT_GT(p.diagonal().minCoeff(), 0.0);
    }
  }
  EXPECT_LE(max_trace, config.max_covariance_trace * (1.0 + 1e-9));
  EXPECT_EQ(max_asymmetry, 0.0);
  EXPECT_EQ(rls.updates(), 1000000);
  // The last phase was excited: the estimate is still right after hours' worth of data.
  for (int i = 0; i < 11; ++i) EXPECT_NEAR(rls.parameters()(i), 0.1 * (i + 1), 1e-4);
}

TEST(RecursiveLeastSquares, RejectsNonFiniteSamplesWithoutTouchingTheEstimate) {
  RecursiveLeastSquares rls(2, RlsConfig{});
  RegressorVector phi(2);
  phi << 1.0, 2.0;
  rls.update(phi, 3.0);
  const RegressorVector before = rls.parameters();
  EXPECT_TRUE(std::isnan(rls.update(phi, std::nan(""))));
  phi(1) = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(std::isnan(rls.update(phi, 1.0)));
  EXPECT_EQ(rls.rejected(), 2);
  EXPECT_EQ(rls.updates(), 1);
  EXPECT_EQ(rls.parameters(), before);
}

TEST(RecursiveLeastSquares, RefusesSizesBeyondItsInlineStorage) {
  EXPECT_THROW(RecursiveLeastSquares(0, RlsConfig{}), std::invalid_argument);
  EXPECT_THROW(RecursiveLeastSquares(kMaxRegressors + 1, RlsConfig{}), std::invalid_argument);
  EXPECT_THROW(RecursiveLeastSquares(3, RlsConfig{1.5, 1.0, 1e6}), std::invalid_argument);
}

}  // namespace
}  // namespace vtol::detection
