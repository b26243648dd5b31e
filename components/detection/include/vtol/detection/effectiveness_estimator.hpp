// Online control-effectiveness estimate: how much output one unit of an input buys,
//   y(t) = k u(t - d) + e(t),
// estimated only from samples where the input is exciting (|u| > excitation_min), twice:
// with a short exponential memory (the current effectiveness k_now) and with a long one
// (its own history, k_ref). The statistic is the ratio k_now / k_ref: about 1 while nothing
// changes, about 1/2 when one of two equal control surfaces stops moving (half the control
// moment per unit command), near 0 when all of them do.
//
// Why a gain and not a prediction error: an autopilot's loop (roll rate answering the roll
// command error, Keipour et al.'s roll pair) keeps the error small in straight flight and
// makes it large in every turn, so a prediction error scores turns, not faults. The gain is
// only estimated in turns and compares a turn with earlier turns.
//
// Both estimates are weighted least squares through the origin with per-sample (time)
// forgetting: k = sum(w u y) / sum(w u^2) over exciting samples. k_now exists only when the
// exciting samples of its memory carry at least min_rms^2 * fast_memory of input energy
// (RMS min_rms over the memory), k_ref when its memory carries as much; k_ref must be > 0.
// Non-finite samples are ignored and counted. No allocation after construction.
#pragma once

#include "vtol/detection/sample_history.hpp"

namespace vtol::detection {

struct EffectivenessConfig {
  int delay_samples = 0;             // d: u(t - d) explains y(t)
  double excitation_min = 0.0;       // |u| above which a sample informs k (unit of u)
  int fast_memory_samples = 40;      // memory of k_now
  int reference_memory_samples = 1200;  // memory of k_ref
  double min_rms = 0.0;              // input RMS over the fast memory needed for k_now (unit of u)
};

struct EffectivenessStep {
  bool valid = false;         // both estimates exist: ratio is meaningful
  double current = 0.0;       // k_now
  double reference = 0.0;     // k_ref
  double ratio = 0.0;         // k_now / k_ref
  double prediction = 0.0;    // k_ref * u(t - d): y if the effectiveness had not changed
};

class EffectivenessEstimator {
 public:
  // Throws std::invalid_argument on a negative delay or threshold or a memory below 1.
  explicit EffectivenessEstimator(const EffectivenessConfig& config);

  // One sample. With `learn_reference` false the reference keeps its history (a channel in
  // alarm need not learn the fault as the new normal); the current estimate always learns.
  EffectivenessStep step(double y, double u, bool learn_reference = true);

  const EffectivenessConfig& config() const { return config_; }
  long rejected() const { return rejected_; }

 private:
  struct Sums {
    double uu = 0.0;
    double uy = 0.0;
  };
  EffectivenessConfig config_;
  double fast_forgetting_;
  double reference_forgetting_;
  double min_energy_;
  Sums fast_;
  Sums reference_;
  SampleHistory inputs_;
  long rejected_ = 0;
};

}  // namespace vtol::detection
