// When the wrench residual changed (see residual_trigger.hpp).
#include "vtol/identification/residual_trigger.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace vtol::identification {

ResidualTrigger::ResidualTrigger(const ResidualConfig& c, const std::string& source_file, double dt_s) {
  weights_ << c.force_scale_n.cwiseProduct(c.force_scale_n).cwiseInverse(), c.moment_scale_nm.cwiseProduct(c.moment_scale_nm).cwiseInverse();
  alpha_ = 1.0 - std::exp(-dt_s / c.baseline_time_constant_s);
  threshold_ = c.trigger_threshold;
  delay_steps_ = static_cast<int>(std::lround(c.baseline_delay_s / dt_s));
  if (delay_steps_ > kMaxDelaySteps) {
    throw ConfigError(source_file, 0, c.block + ".baseline_delay_s",
                      "gives " + std::to_string(delay_steps_) + " control steps; at most " + std::to_string(kMaxDelaySteps));
  }
  persistence_steps_ = std::max(1, static_cast<int>(std::lround(c.trigger_persistence_s / dt_s)));
  warmup_steps_ = static_cast<int>(std::lround(c.baseline_time_constant_s / dt_s)) + delay_steps_;
}

void ResidualTrigger::restart() {
  seen_ = 0;
  above_ = 0;
  head_ = 0;
  fired_ = false;
  change_norm_ = 0.0;
}

void ResidualTrigger::resume() {
  if (seen_ == 0) return;  // nothing seen yet: the next update starts the baseline anyway
  baseline_ = baseline_used_ = latest_;
  delayed_.fill(latest_);
  head_ = 0;
  seen_ = std::max(seen_, warmup_steps_);
  above_ = 0;
  fired_ = false;
  change_norm_ = 0.0;
}

bool ResidualTrigger::update(const Wrench& residual) {
  latest_ = residual;
  if (fired_) {
    const Wrench d = residual - baseline_used_;
    change_norm_ = std::sqrt(d.cwiseProduct(d).dot(weights_));
    return false;
  }
  const int slots = delay_steps_ + 1;
  if (seen_ == 0) {
    baseline_ = residual;
    for (int i = 0; i < slots; ++i) delayed_[static_cast<std::size_t>(i)] = residual;
  }
  baseline_ += alpha_ * (residual - baseline_);
  // delayed_[head_] holds the baseline of delay_steps_ steps ago.
  baseline_used_ = delayed_[static_cast<std::size_t>(head_)];
  delayed_[static_cast<std::size_t>(head_)] = baseline_;
  head_ = (head_ + 1) % slots;
  ++seen_;

  const Wrench d = residual - baseline_used_;
  change_norm_ = std::sqrt(d.cwiseProduct(d).dot(weights_));
  if (seen_ < warmup_steps_) return false;
  above_ = change_norm_ > threshold_ ? above_ + 1 : 0;
  if (above_ < persistence_steps_) return false;
  fired_ = true;
  return true;
}

}  // namespace vtol::identification
