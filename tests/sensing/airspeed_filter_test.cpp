// The airspeed filter: follows a real acceleration without the lag of a low-pass, takes
// the pitot's sample noise out, and comes back to the pitot when the prediction is wrong.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "vtol/sensing/airspeed_filter.hpp"

namespace vtol::sensing {
namespace {

constexpr double kDt = 0.004;     // the control step
constexpr double kTau = 0.5;

// A 50 Hz pitot: a new noisy reading every fifth step, held in between.
struct Pitot {
  std::mt19937 rng{42};
  std::normal_distribution<double> noise{0.0, 0.3};
  double held = 0.0;
  double read(int step, double true_mps) {
    if (step % 5 == 0) held = true_mps + noise(rng);
    return held;
  }
};

TEST(AirspeedFilter, FirstReadingStartsIt) {
  AirspeedFilter f(kTau);
  EXPECT_FALSE(f.started());
  EXPECT_DOUBLE_EQ(f.update(17.3, Eigen::Vector3d(1.0, 0, 0), Eigen::Vector3d(18.0, 0, 0), kDt), 17.3);
  EXPECT_TRUE(f.started());
}

TEST(AirspeedFilter, ZeroTimeConstantPassesThePitotThrough) {
  AirspeedFilter f(0.0);
  f.update(17.0, Eigen::Vector3d::Zero(), Eigen::Vector3d(18.0, 0, 0), kDt);
  EXPECT_DOUBLE_EQ(f.update(19.5, Eigen::Vector3d(3.0, 0, 0), Eigen::Vector3d(18.0, 0, 0), kDt), 19.5);
}

TEST(AirspeedFilter, TakesTheNoiseOutInSteadyFlight) {
  AirspeedFilter f(kTau);
  Pitot pitot;
  double sq_raw = 0.0, sq_filtered = 0.0;
  int n = 0;
  for (int k = 0; k < 5000; ++k) {
    const double reading = pitot.read(k, 18.0);
    const double v = f.update(reading, Eigen::Vector3d::Zero(), Eigen::Vector3d(18.0, 0, 0), kDt);
    if (k < 1000) continue;
    sq_raw += (reading - 18.0) * (reading - 18.0);
    sq_filtered += (v - 18.0) * (v - 18.0);
    ++n;
  }
  EXPECT_LT(std::sqrt(sq_filtered / n), 0.25 * std::sqrt(sq_raw / n));
}

// Accelerating along the path at 2 m/s^2 from 12 to 20 m/s: the filter stays with the
// airspeed; a low-pass of the same time constant lags it by a * tau = 1 m/s.
TEST(AirspeedFilter, FollowsAnAccelerationWithoutLag) {
  AirspeedFilter f(kTau);
  Pitot pitot;
  double low_pass = 12.0, max_error = 0.0, max_low_pass_error = 0.0;
  double v_true = 12.0;
  for (int k = 0; k < 1000; ++k) {
    const double a = v_true < 20.0 ? 2.0 : 0.0;
    v_true += a * kDt;
    const double reading = pitot.read(k, v_true);
    // Climbing at 10 deg while it accelerates: only the component along the path counts.
    const Eigen::Vector3d direction(std::cos(0.1745), 0.0, -std::sin(0.1745));
    const double v = f.update(reading, a * direction + Eigen::Vector3d(0.0, 0.3, 0.0), v_true * direction, kDt);
    low_pass += kDt / kTau * (reading - low_pass);
    if (k < 250) continue;
    max_error = std::max(max_error, std::abs(v - v_true));
    max_low_pass_error = std::max(max_low_pass_error, std::abs(low_pass - v_true));
  }
  EXPECT_LT(max_error, 0.25);
  EXPECT_GT(max_low_pass_error, 0.8);
}

// A wind change the ground-referenced prediction does not see: the pitot brings it back
// within a few time constants.
TEST(AirspeedFilter, AGustComesInThroughThePitot) {
  AirspeedFilter f(kTau);
  Pitot pitot;
  for (int k = 0; k < 250; ++k) f.update(pitot.read(k, 18.0), Eigen::Vector3d::Zero(), Eigen::Vector3d(18.0, 0, 0), kDt);
  double v = 0.0;
  for (int k = 250; k < 250 + static_cast<int>(4.0 * kTau / kDt); ++k) {
    v = f.update(pitot.read(k, 21.0), Eigen::Vector3d::Zero(), Eigen::Vector3d(18.0, 0, 0), kDt);
  }
  EXPECT_NEAR(v, 21.0, 0.25);
}

TEST(AirspeedFilter, HoverHasNoPathToPredictAlong) {
  AirspeedFilter f(kTau);
  f.update(0.5, Eigen::Vector3d::Zero(), Eigen::Vector3d(0.2, 0, 0), kDt);
  // 5 m/s^2 of acceleration noise along a 0.2 m/s drift must not run the estimate away.
  const double v = f.update(0.5, Eigen::Vector3d(5.0, 0, 0), Eigen::Vector3d(0.2, 0, 0), kDt);
  EXPECT_DOUBLE_EQ(v, 0.5);
}

TEST(AirspeedFilter, ResetStartsAgainAndResumeContinues) {
  AirspeedFilter f(kTau);
  f.update(18.0, Eigen::Vector3d::Zero(), Eigen::Vector3d(18.0, 0, 0), kDt);
  f.reset();
  EXPECT_DOUBLE_EQ(f.update(9.0, Eigen::Vector3d::Zero(), Eigen::Vector3d(18.0, 0, 0), kDt), 9.0);
  f.resume(17.0);
  EXPECT_NEAR(f.update(17.0, Eigen::Vector3d::Zero(), Eigen::Vector3d(18.0, 0, 0), kDt), 17.0, 1e-12);
}

}  // namespace
}  // namespace vtol::sensing
