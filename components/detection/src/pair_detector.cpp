// Pair detector: validate the sample, apply the regime conditions, then either
// predict-then-update the ARX model and score its error, or update the effectiveness
// estimate and compare its ratio with the threshold.
#include "vtol/detection/pair_detector.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vtol::detection {

PairDetector::PairDetector(const PairDetectorConfig& config) : config_(config), latch_(config.monitor.persistence_samples) {
  if (config.model == ChannelModel::arx) {
    if (config.inputs.size() != config.arx.inputs.size()) {
      throw std::invalid_argument("pair '" + config.name + "': inputs and ARX input orders differ in count");
    }
    model_.emplace(config.arx, config.rls);
    monitor_.emplace(config.monitor);
  } else {
    if (config.inputs.size() != 1) throw std::invalid_argument("pair '" + config.name + "': an effectiveness channel has one input");
    if (config.monitor.threshold <= 0.0 || config.monitor.persistence_samples < 1 || config.monitor.stabilisation_samples < 0) {
      throw std::invalid_argument("pair '" + config.name + "': invalid threshold, persistence or stabilisation");
    }
    effectiveness_.emplace(config.effectiveness);
  }
}

bool PairDetector::regime_holds(bool in_regime) {
  int hold = 0;
  for (const RegimeCondition& r : config_.regime) hold = std::max(hold, r.hold_samples);
  if (!in_regime) {
    regime_seen_ = true;
    since_regime_ = 0;
  } else if (since_regime_ <= hold) {
    ++since_regime_;
  }
  return !regime_seen_ || since_regime_ > hold;
}

PairStep PairDetector::step(std::int64_t stamp_ns, double y, const double* inputs, bool in_regime) {
  PairStep out;
  out.residual.stamp_ns = stamp_ns;
  out.residual.measured = y;
  bool finite = std::isfinite(y);
  for (std::size_t k = 0; k < config_.inputs.size(); ++k) finite = finite && std::isfinite(inputs[k]);
  if (!finite) {
    ++rejected_;
    out.residual.alarm = alarm();
    return out;
  }
  const bool regime = regime_holds(in_regime);
  if (!regime) ++outside_regime_;
  if (effectiveness_) {
    if (!regime) {
      out.residual.alarm = alarm();
      return out;
    }
    return step_effectiveness(stamp_ns, y, inputs[0]);
  }
  return step_arx(stamp_ns, y, inputs, regime);
}

PairStep PairDetector::step_arx(std::int64_t stamp_ns, double y, const double* inputs, bool regime) {
  PairStep out;
  out.residual.stamp_ns = stamp_ns;
  out.residual.measured = y;
  // Outside the regime the model keeps its lag history but learns nothing and is not scored.
  const ArxStep arx = model_->step(y, inputs, regime);
  if (!regime) {
    out.residual.alarm = monitor_->alarm();
    regime_gap_ = true;
    return out;
  }
  if (regime_gap_) {
    monitor_->restart_window();
    regime_gap_ = false;
  }
  if (!arx.predicted || model_->estimator().updates() <= config_.settle_samples) {
    out.residual.alarm = monitor_->alarm();
    return out;
  }
  const ZScoreStep z = monitor_->step(stamp_ns, arx.error);
  out.residual.prediction = arx.prediction;
  out.residual.error = arx.error;
  out.residual.z_score = z.z;
  out.residual.statistic = z.statistic;
  out.residual.valid = true;
  out.residual.stabilised = z.stabilised;
  out.residual.alarm = z.alarm;
  out.raised = z.raised;
  out.cleared = z.cleared;
  out.onset_stamp_ns = z.onset_stamp_ns;
  return out;
}

PairStep PairDetector::step_effectiveness(std::int64_t stamp_ns, double y, double u) {
  PairStep out;
  out.residual.stamp_ns = stamp_ns;
  out.residual.measured = y;
  const EffectivenessStep e = effectiveness_->step(y, u, !(latch_.alarm() && config_.monitor.freeze_when_alarmed));
  ++samples_;
  out.residual.stabilised = samples_ > static_cast<long>(config_.settle_samples) + config_.monitor.stabilisation_samples;
  out.residual.alarm = latch_.alarm();
  if (!e.valid) return out;  // no turn to judge: the alarm state stands
  out.residual.prediction = e.prediction;
  out.residual.error = y - e.prediction;
  out.residual.z_score = e.ratio;
  out.residual.statistic = e.ratio;
  out.residual.valid = true;
  const LatchStep latch = latch_.step(stamp_ns, out.residual.stabilised && e.ratio < config_.monitor.threshold);
  out.residual.alarm = latch.alarm;
  out.raised = latch.raised;
  out.cleared = latch.cleared;
  out.onset_stamp_ns = latch.onset_stamp_ns;
  return out;
}

}  // namespace vtol::detection
