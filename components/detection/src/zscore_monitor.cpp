// Z-score monitor: scoring before learning, windowed statistic, gate and persistence.
#include "vtol/detection/zscore_monitor.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vtol::detection {

ZScoreMonitor::ZScoreMonitor(const ZScoreConfig& config)
    : config_(config),
      window_(static_cast<std::size_t>(std::max(1, config.window_samples))),
      latch_(config.persistence_samples) {
  if (config.threshold <= 0.0 || config.persistence_samples < 1 || config.window_samples < 1 ||
      config.scale_samples < 0 || config.clip_sigma < 0.0 || !(config.min_sigma > 0.0) ||
      config.stabilisation_samples < 0 || config.contradiction_hold_samples < 0) {
    throw std::invalid_argument("Z-score monitor: invalid configuration");
  }
}

double ZScoreMonitor::RunningMoments::sigma(double floor) const { return std::max(std::sqrt(variance), floor); }

bool ZScoreMonitor::beyond(double statistic) const {
  switch (config_.direction) {
    case AlarmDirection::above: return statistic > config_.threshold;
    case AlarmDirection::below: return statistic < -config_.threshold;
    case AlarmDirection::both: break;
  }
  return std::abs(statistic) > config_.threshold;
}

bool ZScoreMonitor::contradicts(double statistic) const {
  switch (config_.direction) {
    case AlarmDirection::above: return statistic < -config_.threshold;
    case AlarmDirection::below: return statistic > config_.threshold;
    case AlarmDirection::both: break;
  }
  return false;
}

void ZScoreMonitor::RunningMoments::learn(double value, long samples, const ZScoreConfig& config) {
  // `samples` counts this value. Clipping starts once a spread exists.
  if (config.clip_sigma > 0.0 && samples > 2) {
    const double bound = config.clip_sigma * sigma(config.min_sigma);
    value = std::clamp(value, mean - bound, mean + bound);
  }
  // Weight 1/n (Welford) until the memory is reached, then exponential with 1/memory.
  double weight = 1.0 / static_cast<double>(samples);
  if (config.scale_samples > 0) weight = std::max(weight, 1.0 / config.scale_samples);
  const double delta = value - mean;
  mean += weight * delta;
  variance = (1.0 - weight) * (variance + weight * delta * delta);
}

void ZScoreMonitor::restart_window() {
  window_.clear();
  window_sum_ = 0.0;
  window_pushes_ = 0;
}

ZScoreStep ZScoreMonitor::step(std::int64_t stamp_ns, double error) {
  ZScoreStep out;
  if (!std::isfinite(error)) {
    ++rejected_;
    out.alarm = latch_.alarm();
    out.stabilised = samples_ >= config_.stabilisation_samples;
    return out;
  }
  out.z = samples_ > 1 ? (error - error_.mean) / error_.sigma(config_.min_sigma) : 0.0;

  // Window mean of the error; the running sum is rebuilt once per window length (no drift).
  if (window_.count() == window_.capacity()) window_sum_ -= window_.ago(window_.capacity() - 1);
  window_.push(error);
  window_sum_ += error;
  if (window_.count() == window_.capacity() && ++window_pushes_ % static_cast<long>(window_.capacity()) == 0) {
    window_sum_ = 0.0;
    for (std::size_t k = 0; k < window_.count(); ++k) window_sum_ += window_.ago(k);
  }
  const double window_mean = window_sum_ / static_cast<double>(window_.count());
  out.statistic = window_.capacity() == 1 ? out.z
                  : samples_ > 1          ? (window_mean - windowed_.mean) / windowed_.sigma(config_.min_sigma)
                                          : 0.0;

  out.stabilised = samples_ >= config_.stabilisation_samples;
  if (out.stabilised && contradicts(out.statistic)) {
    since_contradiction_ = 0;
  } else if (since_contradiction_ >= 0) {
    ++since_contradiction_;
  }
  const bool held = since_contradiction_ >= 0 && since_contradiction_ < config_.contradiction_hold_samples;
  out.beyond = out.stabilised && !held && beyond(out.statistic);
  const LatchStep latch = latch_.step(stamp_ns, out.beyond);
  out.alarm = latch.alarm;
  out.raised = latch.raised;
  out.cleared = latch.cleared;
  out.onset_stamp_ns = latch.onset_stamp_ns;
  if (!(latch.alarm && config_.freeze_when_alarmed)) {
    ++samples_;
    error_.learn(error, samples_, config_);
    windowed_.learn(window_mean, samples_, config_);
  }
  return out;
}

}  // namespace vtol::detection
