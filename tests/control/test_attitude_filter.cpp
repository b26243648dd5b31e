// The controller's attitude estimate: the sensor's attitude carried along the gyro and pulled
// towards the sensor (vtol/control/attitude_filter.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "vtol/control/attitude_filter.hpp"

namespace vtol::control {
namespace {

constexpr double kDt_s = 0.004;

double angle_between_rad(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) { return a.angularDistance(b); }

Eigen::Quaterniond yaw_rad(double yaw) { return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())); }

TEST(AttitudeFilter, StartsAtTheSensorsAttitudeAndPassesItThroughWithoutATimeConstant) {
  AttitudeFilter filter(0.0);
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1.0, 2.0, -1.0).normalized()));
  EXPECT_LT(angle_between_rad(filter.update(q, Eigen::Vector3d(0.5, 0.0, 0.0), kDt_s), q), 1e-12);
  const Eigen::Quaterniond r = yaw_rad(1.0);
  EXPECT_LT(angle_between_rad(filter.update(r, Eigen::Vector3d(0.5, 0.0, 0.0), kDt_s), r), 1e-12) << "passed through";
  AttitudeFilter filtered(0.2);
  EXPECT_LT(angle_between_rad(filtered.update(r, Eigen::Vector3d::Zero(), kDt_s), r), 1e-12) << "first sample";
}

TEST(AttitudeFilter, FollowsARotationAlongTheGyroWithoutLag) {
  // Rolling and yawing at constant body rates, a noise-free sensor: the estimate stays on the
  // truth, where a low-pass of the attitude alone would trail it by rate x time constant.
  AttitudeFilter filter(0.2);
  const Eigen::Vector3d rate_body_radps(0.4, 0.0, 1.0);
  const Eigen::Quaterniond step(Eigen::AngleAxisd(rate_body_radps.norm() * kDt_s, rate_body_radps.normalized()));
  Eigen::Quaterniond truth = Eigen::Quaterniond::Identity();
  double worst_rad = 0.0;
  for (int k = 0; k < 500; ++k) {
    worst_rad = std::max(worst_rad, angle_between_rad(filter.update(truth, rate_body_radps, kDt_s), truth));
    truth = truth * step;
  }
  EXPECT_LT(worst_rad, 1e-9);
}

TEST(AttitudeFilter, CutsTheSensorsSampleNoiseAndFollowsAnOffsetWithItsTimeConstant) {
  const double tau_s = 0.2;
  AttitudeFilter filter(tau_s);
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.005);  // the heading noise of config/sensing/sensors.yaml
  double sensor_sq = 0.0, estimate_sq = 0.0;
  const int n = 5000;
  for (int k = 0; k < n; ++k) {
    const double e = noise(rng);
    sensor_sq += e * e;
    const Eigen::Quaterniond& q = filter.update(yaw_rad(e), Eigen::Vector3d::Zero(), kDt_s);
    const double yaw = 2.0 * std::atan2(q.z(), q.w());  // every input is a pure yaw, so is the estimate
    if (k > 250) estimate_sq += yaw * yaw;
  }
  const double ratio = std::sqrt(estimate_sq / (n - 251)) / std::sqrt(sensor_sq / n);
  // First order at gain dt / tau: sqrt(g / (2 - g)) = 0.10 of the sample noise.
  EXPECT_LT(ratio, 0.15);
  EXPECT_GT(ratio, 0.05);

  // The sensor's attitude steps by 0.1 rad (an estimator's correction): after 3 tau the
  // estimate is within e^-3 of it, and it never overshoots.
  AttitudeFilter step_filter(tau_s);
  step_filter.update(yaw_rad(0.0), Eigen::Vector3d::Zero(), kDt_s);
  double last_rad = 0.1;
  for (int k = 0; k < static_cast<int>(3.0 * tau_s / kDt_s); ++k) {
    const double left_rad = angle_between_rad(step_filter.update(yaw_rad(0.1), Eigen::Vector3d::Zero(), kDt_s), yaw_rad(0.1));
    EXPECT_LE(left_rad, last_rad + 1e-12);
    last_rad = left_rad;
  }
  EXPECT_LT(last_rad, 0.1 * std::exp(-3.0) * 1.05);
  EXPECT_GT(last_rad, 0.1 * std::exp(-3.0) * 0.9);
}

}  // namespace
}  // namespace vtol::control
