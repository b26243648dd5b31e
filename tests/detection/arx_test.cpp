// ARX: prediction before update, y(t) outside its own regressor, H-step output error.
#include <gtest/gtest.h>

#include <random>

#include "vtol/detection/arx_model.hpp"

namespace vtol::detection {
namespace {

ArxSpec first_order(int horizon = 1) {
  ArxSpec spec;
  spec.na = 1;
  spec.inputs = {ArxInputSpec{2, 1}};  // u(t-1), u(t-2)
  spec.bias = true;
  spec.horizon_samples = horizon;
  return spec;
}

// y(t) = a y(t-1) + g (u(t-1) + 0.5 u(t-2)) + 0.2
struct Plant {
  double a = 0.8, gain = 1.0, y1 = 0, u1 = 0, u2 = 0;
  double step(double u) {
    const double y = a * y1 + gain * (u1 + 0.5 * u2) + 0.2;
    y1 = y;
    u2 = u1;
    u1 = u;
    return y;
  }
};

TEST(ArxModel, PredictionIsMadeBeforeTheMeasurementIsUsed) {
  std::mt19937 rng(4);
  std::normal_distribution<double> input(0.0, 1.0);
  ArxModel model(first_order(), RlsConfig{0.995, 1e3, 1e6});
  Plant plant;
  for (int t = 0; t < 500; ++t) {
    const double u = input(rng);
    const double y = plant.step(u);
    model.step(y, &u);
  }
  // Two copies see the same past; one gets a wild y(t). Their predictions must agree: y(t)
  // is not in its own regressor, and the error is y(t) minus that prediction.
  ArxModel wild = model;
  const double u = 0.3;
  const ArxStep normal = model.step(plant.step(u), &u);
  const ArxStep spiked = wild.step(1000.0, &u);
  EXPECT_DOUBLE_EQ(normal.prediction, spiked.prediction);
  EXPECT_DOUBLE_EQ(spiked.error, 1000.0 - spiked.prediction);
  EXPECT_NEAR(normal.error, 0.0, 1e-6);  // the converged model predicts the plant exactly
  // And the update did happen after the scoring: the spike moved the wild copy's estimate.
  EXPECT_GT((wild.estimator().parameters() - model.estimator().parameters()).norm(), 1e-3);
}

TEST(ArxModel, OutputErrorOverAHorizonRevealsAGainLossTheOneStepErrorHides) {
  std::mt19937 rng(5);
  std::normal_distribution<double> input(0.0, 1.0);
  ArxModel one_step(first_order(1), RlsConfig{0.99, 1e3, 1e6});
  ArxModel horizon(first_order(20), RlsConfig{0.99, 1e3, 1e6});
  Plant plant;
  double one_step_healthy = 0, horizon_healthy = 0, one_step_fault = 0, horizon_fault = 0;
  for (int t = 0; t < 2000; ++t) {
    if (t == 1500) plant.gain = 0.5;  // half the control effectiveness
    // Command steps (period 80 samples) with a little excitation, as an autopilot gives.
    const double u = ((t / 40) % 2 == 0 ? 1.0 : -1.0) + 0.1 * input(rng);
    const double y = plant.step(u);
    const ArxStep a = one_step.step(y, &u);
    const ArxStep b = horizon.step(y, &u);
    if (t >= 1000 && t < 1500) {
      one_step_healthy = std::max(one_step_healthy, std::abs(a.error));
      horizon_healthy = std::max(horizon_healthy, std::abs(b.error));
    } else if (t >= 1500 && t < 1540) {
      one_step_fault += std::abs(a.error) / 40;
      horizon_fault += std::abs(b.error) / 40;
    }
    if (t > 100) {
      EXPECT_TRUE(b.predicted);
    }
  }
  EXPECT_LT(one_step_healthy, 1e-6);  // exact model: no error when healthy
  EXPECT_LT(horizon_healthy, 1e-6);
  EXPECT_GT(horizon_fault, 2.0 * one_step_fault);  // the fault accumulates over the horizon
}

TEST(ArxModel, NeedsHistoryBeforePredicting) {
  ArxSpec spec;
  spec.na = 3;
  spec.inputs = {ArxInputSpec{2, 4}};  // lags up to u(t-5)
  ArxModel model(spec, RlsConfig{});
  const double u = 1.0;
  int first = -1;
  for (int t = 0; t < 10 && first < 0; ++t) {
    if (model.step(1.0, &u).predicted) first = t;
  }
  EXPECT_EQ(first, 5);
}

TEST(ArxModel, RejectsOrdersBeyondStorage) {
  ArxSpec spec;
  spec.na = kMaxRegressors;
  spec.bias = true;
  EXPECT_THROW(ArxModel(spec, RlsConfig{}), std::invalid_argument);
}

}  // namespace
}  // namespace vtol::detection
