// A slow link between the flight computer and the vehicle (two hosts, 20 ms each way): the
// attitude loops act on the body as it will be when their command applies, predicted over
// the commands still in flight (latency_predictor.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "closed_loop.hpp"
#include "vtol/control/latency_predictor.hpp"

namespace vtol::control::test {
namespace {

struct LegFigures {
  double max_rate_radps = 0.0;
  double max_tilt_rad = 0.0;   // body tilt from level
  double final_error_m = 0.0;
  bool finite = true;
};

// A 5 m hover leg and a lateral gust, flown with the commands `delay_steps` late.
LegFigures fly_leg(int delay_steps, int max_predicted_steps) {
  ControllerConfig config = repository_controller_config();
  config.latency_compensation.max_steps = max_predicted_steps;
  const Mission mission = hover_leg({0, 0, -10}, 2.0, {5, 0, -10}, 0.3);
  ClosedLoop loop(config, mission, TestAeroModel{}, state_at({0, 0, -10}));
  loop.command_delay_steps = delay_steps;
  loop.plant().set_wrench_time_constant(0.025);  // the rotors' spin-up
  LegFigures f;
  while (loop.time_s() < 16.0) {
    if (std::abs(loop.time_s() - 9.0) < 1e-9) loop.plant().set_disturbance_force_ned({0.0, 8.0, 0.0});
    const LoopSample& row = loop.step();
    if (!row.truth.rate_body_radps.allFinite() || !row.truth.position_ned_m.allFinite()) {
      f.finite = false;
      return f;
    }
    f.max_rate_radps = std::max(f.max_rate_radps, row.truth.rate_body_radps.norm());
    const Eigen::Vector3d body_down = row.truth.attitude * Eigen::Vector3d::UnitZ();
    f.max_tilt_rad = std::max(f.max_tilt_rad, std::acos(std::clamp(body_down.z(), -1.0, 1.0)));
    f.final_error_m = (row.truth.position_ned_m - Eigen::Vector3d(5, 0, -10)).norm();
  }
  return f;
}

void print(const char* what, const LegFigures& f) {
  std::cout << what << ": max rate " << f.max_rate_radps << " rad/s, max tilt " << f.max_tilt_rad
            << " rad, final error " << f.final_error_m << " m" << (f.finite ? "" : " (diverged)") << "\n";
}

TEST(CommandLatency, A40msLinkIsFlownWithThePredictionAsWithoutTheDelay) {
  const LegFigures prompt = fly_leg(0, 25);
  const LegFigures late = fly_leg(10, 25);
  print("no delay", prompt);
  print("40 ms, predicted", late);
  ASSERT_TRUE(late.finite);
  EXPECT_LT(late.max_rate_radps, 1.5 * prompt.max_rate_radps);
  EXPECT_LT(late.max_tilt_rad, prompt.max_tilt_rad + 0.05);
  EXPECT_LT(late.final_error_m, 0.3);
}

TEST(CommandLatency, WithoutThePredictionTheSame40msLinkShakesTheBody) {
  // The case above must be able to fail: the attitude loops tuned for the actuators'
  // own lags lose their phase margin to 40 ms more.
  const LegFigures prompt = fly_leg(0, 25);
  const LegFigures late = fly_leg(10, 0);
  print("no delay", prompt);
  print("40 ms, not predicted", late);
  EXPECT_TRUE(!late.finite || late.max_rate_radps > 2.0 * prompt.max_rate_radps);
}

TEST(CommandLatency, NothingInFlightLeavesTheMeasurementAsItIs) {
  LatencyPredictor predictor({25, 0.03});
  for (int i = 0; i < 30; ++i) {
    predictor.observe(Eigen::Vector3d(0.01, 0.0, 0.0) * i, 0, 0.004);
    predictor.record(Eigen::Vector3d(1.0, -2.0, 0.5) * i);
  }
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  const PredictedAttitude p = predictor.predict(q, Eigen::Vector3d(0.1, 0.2, 0.3), 0.004);
  EXPECT_EQ(p.attitude.coeffs(), q.coeffs());
  EXPECT_EQ(p.rate_body_radps, Eigen::Vector3d(0.1, 0.2, 0.3));
}

TEST(CommandLatency, ATrimHeldAgainstASteadyMomentPredictsNoMotion) {
  // The body holds still while every command asks 3 rad/s^2: something (a failed rotor,
  // the airframe) cancels it, and the prediction learns that from the gyro.
  LatencyPredictor predictor({25, 0.03});
  for (int i = 0; i < 500; ++i) {
    predictor.observe(Eigen::Vector3d::Zero(), 10, 0.004);
    predictor.record(Eigen::Vector3d(3.0, -1.0, 0.5));
  }
  EXPECT_LT((predictor.disturbance_radps2() + Eigen::Vector3d(3.0, -1.0, 0.5)).norm(), 1e-9);
  const PredictedAttitude p = predictor.predict(Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero(), 0.004);
  EXPECT_LT(p.rate_body_radps.norm(), 1e-9);
  EXPECT_LT(p.attitude.vec().norm(), 1e-9);
}

TEST(CommandLatency, TheInFlightDemandsAreIntegratedOldestFirst) {
  // A body at 0.5 rad/s of roll with no disturbance; the 10 commands in flight ask 0, 1, ..,
  // 9 rad/s^2. Rate: 0.5 + dt * 45; roll: the sum of the rates before each command acts.
  LatencyPredictor predictor({25, 0.03});
  const double dt = 0.004;
  for (int i = 0; i < 10; ++i) predictor.record(Eigen::Vector3d::Zero());
  for (int i = 0; i < 10; ++i) predictor.record(Eigen::Vector3d(i, 0.0, 0.0));
  predictor.observe(Eigen::Vector3d(0.5, 0.0, 0.0), 10, dt);  // the first observation: no disturbance yet
  const PredictedAttitude p = predictor.predict(Eigen::Quaterniond::Identity(), Eigen::Vector3d(0.5, 0.0, 0.0), dt);
  EXPECT_NEAR(p.rate_body_radps.x(), 0.5 + dt * 45.0, 1e-12);
  double roll = 0.0, rate = 0.5;
  for (int i = 0; i < 10; ++i) {
    roll += rate * dt;
    rate += i * dt;
  }
  EXPECT_NEAR(2.0 * std::atan2(p.attitude.x(), p.attitude.w()), roll, 1e-12);
  // A horizon beyond the configured one is cut to it; beyond what was recorded, to that.
  LatencyPredictor short_horizon({3, 0.03});
  for (int i = 0; i < 10; ++i) short_horizon.record(Eigen::Vector3d(1.0, 0.0, 0.0));
  short_horizon.observe(Eigen::Vector3d::Zero(), 10, dt);
  EXPECT_NEAR(short_horizon.predict(Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero(), dt).rate_body_radps.x(), 3 * dt, 1e-12);
  LatencyPredictor fresh({25, 0.03});
  fresh.record(Eigen::Vector3d(1.0, 0.0, 0.0));
  fresh.observe(Eigen::Vector3d::Zero(), 10, dt);
  EXPECT_NEAR(fresh.predict(Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero(), dt).rate_body_radps.x(), dt, 1e-12);
}

TEST(CommandLatency, AFailuresMomentIsPredictedOnAsTheGyroShowsIt) {
  // The commands ask nothing, and the body accelerates at 2 rad/s^2 (a rotor lost): once the
  // disturbance is learnt, the rate is carried on at that acceleration over the commands in flight.
  LatencyPredictor predictor({25, 0.03});
  const double dt = 0.004;
  Eigen::Vector3d rate = Eigen::Vector3d::Zero();
  for (int i = 0; i < 100; ++i) {
    predictor.observe(rate, 10, dt);
    predictor.record(Eigen::Vector3d::Zero());
    rate.x() += 2.0 * dt;
  }
  EXPECT_NEAR(predictor.disturbance_radps2().x(), 2.0, 1e-3);
  const PredictedAttitude p = predictor.predict(Eigen::Quaterniond::Identity(), rate, dt);
  EXPECT_NEAR(p.rate_body_radps.x(), rate.x() + 10 * dt * 2.0, 1e-4);
}

}  // namespace
}  // namespace vtol::control::test
