// Effectiveness estimator: delayed input, excitation gate, fast and reference weighted sums.
#include "vtol/detection/effectiveness_estimator.hpp"

#include <cmath>
#include <stdexcept>

namespace vtol::detection {

EffectivenessEstimator::EffectivenessEstimator(const EffectivenessConfig& config)
    : config_(config), inputs_(static_cast<std::size_t>(config.delay_samples < 0 ? 1 : config.delay_samples + 1)) {
  if (config.delay_samples < 0 || config.excitation_min < 0.0 || config.min_rms < 0.0 ||
      config.fast_memory_samples < 1 || config.reference_memory_samples < config.fast_memory_samples) {
    throw std::invalid_argument(
        "effectiveness: need delay >= 0, excitation_min >= 0, min_rms >= 0, 1 <= fast memory <= reference memory");
  }
  // Memory N samples <-> forgetting factor 1 - 1/N (weights sum to N in steady state).
  fast_forgetting_ = 1.0 - 1.0 / config.fast_memory_samples;
  reference_forgetting_ = 1.0 - 1.0 / config.reference_memory_samples;
  min_energy_ = config.min_rms * config.min_rms * config.fast_memory_samples;
}

EffectivenessStep EffectivenessEstimator::step(double y, double u, bool learn_reference) {
  EffectivenessStep out;
  if (!std::isfinite(y) || !std::isfinite(u)) {
    ++rejected_;
    return out;
  }
  inputs_.push(u);
  fast_.uu *= fast_forgetting_;
  fast_.uy *= fast_forgetting_;
  if (learn_reference) {
    reference_.uu *= reference_forgetting_;
    reference_.uy *= reference_forgetting_;
  }
  if (inputs_.count() < inputs_.capacity()) return out;  // u(t - d) not yet seen
  const double delayed = inputs_.ago(static_cast<std::size_t>(config_.delay_samples));
  if (std::abs(delayed) > config_.excitation_min) {
    fast_.uu += delayed * delayed;
    fast_.uy += delayed * y;
    if (learn_reference) {
      reference_.uu += delayed * delayed;
      reference_.uy += delayed * y;
    }
  }
  const bool have_current = fast_.uu >= min_energy_ && fast_.uu > 0.0;
  const bool have_reference = reference_.uu >= min_energy_ && reference_.uu > 0.0;
  if (have_reference) {
    out.reference = reference_.uy / reference_.uu;
    out.prediction = out.reference * delayed;
  }
  if (have_current) out.current = fast_.uy / fast_.uu;
  out.valid = have_current && have_reference && out.reference > 0.0;
  if (out.valid) out.ratio = out.current / out.reference;
  return out;
}

}  // namespace vtol::detection
