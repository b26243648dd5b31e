// Prediction over the commands in flight (see latency_predictor.hpp).
#include "vtol/control/latency_predictor.hpp"

#include <algorithm>

#include "vtol/common/low_pass.hpp"

namespace vtol::control {

LatencyPredictor::LatencyPredictor(const LatencyCompensationConfig& config)
    : config_(config),
      demands_(config.max_steps > 0 ? static_cast<std::size_t>(config.max_steps + 1) : 0, Eigen::Vector3d::Zero()) {}

const Eigen::Vector3d* LatencyPredictor::recorded(int back) const {
  if (back < 0 || back >= count_) return nullptr;
  const int size = static_cast<int>(demands_.size());
  return &demands_[static_cast<std::size_t>((next_ - 1 - back + 2 * size) % size)];
}

void LatencyPredictor::observe(const Eigen::Vector3d& rate_body_radps, int in_flight, double dt_s) {
  if (demands_.empty()) return;
  in_flight_ = std::max(in_flight, 0);
  // Over the period just measured the command in force was the one before those in flight.
  const Eigen::Vector3d* in_force = recorded(in_flight_);
  if (observed_ && in_force != nullptr) {
    const Eigen::Vector3d measured_radps2 = (rate_body_radps - last_rate_body_radps_) / dt_s;
    disturbance_radps2_ += low_pass_gain(config_.disturbance_time_constant_s, dt_s) * (measured_radps2 - *in_force - disturbance_radps2_);
  }
  last_rate_body_radps_ = rate_body_radps;
  observed_ = true;
}

PredictedAttitude LatencyPredictor::predict(const Eigen::Quaterniond& attitude, const Eigen::Vector3d& rate_body_radps,
                                            double dt_s) const {
  PredictedAttitude p{attitude, rate_body_radps};
  const int horizon = std::min({in_flight_, config_.max_steps, count_});
  if (horizon <= 0) return p;
  Eigen::Vector3d angle_body_rad = Eigen::Vector3d::Zero();
  for (int n = horizon - 1; n >= 0; --n) {  // the oldest in flight acts first
    angle_body_rad += p.rate_body_radps * dt_s;
    p.rate_body_radps += (*recorded(n) + disturbance_radps2_) * dt_s;
  }
  const double angle = angle_body_rad.norm();
  if (angle > 0.0) p.attitude = (attitude * Eigen::Quaterniond(Eigen::AngleAxisd(angle, angle_body_rad / angle))).normalized();
  return p;
}

void LatencyPredictor::record(const Eigen::Vector3d& demanded_accel_body_radps2) {
  if (demands_.empty()) return;
  demands_[static_cast<std::size_t>(next_)] = demanded_accel_body_radps2;
  next_ = (next_ + 1) % static_cast<int>(demands_.size());
  count_ = std::min(count_ + 1, static_cast<int>(demands_.size()));
}

}  // namespace vtol::control
