// Pair detector: validate the sample, predict-then-update the ARX model, score the error.
#include "vtol/detection/pair_detector.hpp"

#include <cmath>
#include <stdexcept>

namespace vtol::detection {

PairDetector::PairDetector(const PairDetectorConfig& config)
    : config_(config), model_(config.arx, config.rls), monitor_(config.monitor) {
  if (config.inputs.size() != config.arx.inputs.size()) {
    throw std::invalid_argument("pair '" + config.name + "': inputs and ARX input orders differ in count");
  }
}

PairStep PairDetector::step(std::int64_t stamp_ns, double y, const double* inputs) {
  PairStep out;
  out.residual.stamp_ns = stamp_ns;
  out.residual.measured = y;
  bool finite = std::isfinite(y);
  for (std::size_t k = 0; k < config_.inputs.size(); ++k) finite = finite && std::isfinite(inputs[k]);
  if (!finite) {
    ++rejected_;
    out.residual.alarm = monitor_.alarm();
    return out;
  }
  const ArxStep arx = model_.step(y, inputs);
  if (!arx.predicted || model_.estimator().updates() <= config_.settle_samples) {
    out.residual.alarm = monitor_.alarm();
    return out;
  }
  const ZScoreStep z = monitor_.step(stamp_ns, arx.error);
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

}  // namespace vtol::detection
