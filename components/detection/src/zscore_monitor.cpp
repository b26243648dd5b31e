// Z-score monitor: scoring before learning, windowed statistic, gate and persistence.
#include "vtol/detection/zscore_monitor.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vtol::detection {

ZScoreMonitor::ZScoreMonitor(const ZScoreConfig& config)
    : config_(config), window_(static_cast<std::size_t>(std::max(1, config.window_samples))) {
  if (config.threshold <= 0.0 || config.persistence_samples < 1 || config.window_samples < 1 ||
      config.scale_samples < 0 || config.clip_sigma < 0.0 || !(config.min_sigma > 0.0) ||
      config.stabilisation_samples < 0) {
    throw std::invalid_argument("Z-score monitor: invalid configuration");
  }
}

double ZScoreMonitor::sigma() const { return std::max(std::sqrt(variance_), config_.min_sigma); }

bool ZScoreMonitor::beyond(double statistic) const {
  switch (config_.direction) {
    case AlarmDirection::above: return statistic > config_.threshold;
    case AlarmDirection::below: return statistic < -config_.threshold;
    case AlarmDirection::both: break;
  }
  return std::abs(statistic) > config_.threshold;
}

void ZScoreMonitor::learn(double error) {
  if (config_.clip_sigma > 0.0 && samples_ > 1) {
    const double bound = config_.clip_sigma * sigma();
    error = std::clamp(error, mean_ - bound, mean_ + bound);
  }
  ++samples_;
  // Weight 1/n (Welford) until the memory is reached, then exponential with 1/memory.
  double weight = 1.0 / static_cast<double>(samples_);
  if (config_.scale_samples > 0) weight = std::max(weight, 1.0 / config_.scale_samples);
  const double delta = error - mean_;
  mean_ += weight * delta;
  variance_ = (1.0 - weight) * (variance_ + weight * delta * delta);
}

ZScoreStep ZScoreMonitor::step(std::int64_t stamp_ns, double error) {
  ZScoreStep out;
  if (!std::isfinite(error)) {
    ++rejected_;
    out.alarm = alarm_;
    out.stabilised = samples_ >= config_.stabilisation_samples;
    return out;
  }
  out.z = samples_ > 1 ? (error - mean_) / sigma() : 0.0;

  // Windowed mean of z; the running sum is rebuilt once per window length to stop drift.
  if (window_.count() == window_.capacity()) window_sum_ -= window_.ago(window_.capacity() - 1);
  window_.push(out.z);
  window_sum_ += out.z;
  if (window_.count() == window_.capacity() && ++window_pushes_ % static_cast<long>(window_.capacity()) == 0) {
    window_sum_ = 0.0;
    for (std::size_t k = 0; k < window_.count(); ++k) window_sum_ += window_.ago(k);
  }
  out.statistic = window_sum_ / static_cast<double>(window_.count());

  out.stabilised = samples_ >= config_.stabilisation_samples;
  out.beyond = out.stabilised && beyond(out.statistic);
  if (!alarm_) {
    if (out.beyond) {
      if (run_ == 0) run_start_ns_ = stamp_ns;
      ++run_;
      if (run_ >= config_.persistence_samples) {
        alarm_ = true;
        out.raised = true;
        onset_ns_ = run_start_ns_;
        run_ = 0;
      }
    } else {
      run_ = 0;
    }
  } else {
    run_ = out.beyond ? 0 : run_ + 1;
    if (run_ >= config_.persistence_samples) {
      alarm_ = false;
      out.cleared = true;
      run_ = 0;
    }
  }
  out.alarm = alarm_;
  out.onset_stamp_ns = onset_ns_;
  if (!(alarm_ && config_.freeze_when_alarmed)) learn(error);
  return out;
}

}  // namespace vtol::detection
