// One detector channel, of one of two kinds:
//   arx            an ARX model of an output signal driven by one or more input signals, fitted
//                  online by RLS, whose prediction error is watched by a Z-score monitor. In
//                  the classic pair (Keipour et al., ICRA 2019) the input is a commanded
//                  signal and the output its measured counterpart; a channel may also explain
//                  one measurement by several others.
//   effectiveness  the gain from one input to the output, estimated only while the input is
//                  exciting, now against its own history (effectiveness_estimator.hpp); the
//                  alarm is the ratio staying below `monitor.threshold`.
// Both share the warm-up (settle + stabilisation), persistence and regime conditions.
// It takes already-resolved numbers: naming, unit and angle handling live in DetectorBank.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "vtol/detection/alarm_latch.hpp"
#include "vtol/detection/arx_model.hpp"
#include "vtol/detection/effectiveness_estimator.hpp"
#include "vtol/detection/input_shape.hpp"
#include "vtol/detection/zscore_monitor.hpp"

namespace vtol::detection {

// Which number of a named signal a channel reads. `error` is commanded - measured (wrapped
// for angle signals).
enum class SignalField { commanded, measured, error };

struct SignalRef {
  std::string signal;
  SignalField field = SignalField::measured;
};

// The flight regime a channel's model describes: min_abs <= |signal| <= max_abs, and not within
// `hold_samples` after it last left that range (transients settle). Outside it the channel neither learns
// nor scores nor raises an alarm: a linear model of a saturating autopilot loop is only
// valid where the loop does not saturate.
struct RegimeCondition {
  SignalRef signal;
  double min_abs = 0.0;
  double max_abs = std::numeric_limits<double>::infinity();
  int hold_samples = 0;
};

enum class ChannelModel { arx, effectiveness };

struct PairDetectorConfig {
  std::string name;                  // unique within a bank, e.g. "roll"
  ChannelModel model = ChannelModel::arx;
  SignalRef output;
  std::vector<SignalRef> inputs;     // arx: parallel to arx.inputs; effectiveness: exactly one
  std::vector<InputTransform> shapes;  // parallel to inputs (applied by the bank); empty: all linear
  ArxSpec arx;
  RlsConfig rls;
  EffectivenessConfig effectiveness;
  int settle_samples = 0;            // arx: model updates before its errors feed the monitor;
                                     // effectiveness: part of the warm-up, in samples
  ZScoreConfig monitor;              // effectiveness uses threshold (on the ratio, below),
                                     // persistence_samples, stabilisation_samples and
                                     // freeze_when_alarmed (the reference stops learning)
  std::vector<RegimeCondition> regime;   // all must hold; empty: always
};

// Mirrors the PairResidual topic (idl/detection.idl).
struct PairResidual {
  std::int64_t stamp_ns = 0;
  double prediction = 0.0;   // model output before seeing y(t)
  double measured = 0.0;     // y(t)
  double error = 0.0;        // measured - prediction
  double z_score = 0.0;      // single-sample score (effectiveness: the ratio)
  double statistic = 0.0;    // compared with the threshold (effectiveness: the ratio)
  bool valid = false;        // a prediction was made and scored at this sample
  bool stabilised = false;   // past the gate
  bool alarm = false;
};

struct PairStep {
  PairResidual residual;
  bool raised = false;
  bool cleared = false;
  std::int64_t onset_stamp_ns = 0;  // first sample over threshold of the raising run
};

class PairDetector {
 public:
  // Throws std::invalid_argument when inputs and arx.inputs disagree or orders are invalid.
  explicit PairDetector(const PairDetectorConfig& config);

  // One sample: y(t) and the inputs u_k(t) (size = config().inputs.size()), and whether
  // every regime condition holds now. Non-finite values are rejected (counted in rejected())
  // and leave the model untouched.
  PairStep step(std::int64_t stamp_ns, double y, const double* inputs, bool in_regime = true);

  const PairDetectorConfig& config() const { return config_; }
  bool alarm() const { return monitor_ ? monitor_->alarm() : latch_.alarm(); }
  long rejected() const { return rejected_; }
  long outside_regime() const { return outside_regime_; }   // samples not learnt or scored

 private:
  bool regime_holds(bool in_regime);
  PairStep step_arx(std::int64_t stamp_ns, double y, const double* inputs, bool regime);
  PairStep step_effectiveness(std::int64_t stamp_ns, double y, double u);

  PairDetectorConfig config_;
  std::optional<ArxModel> model_;                       // arx
  std::optional<ZScoreMonitor> monitor_;                // arx
  std::optional<EffectivenessEstimator> effectiveness_; // effectiveness
  AlarmLatch latch_;                                    // effectiveness
  long samples_ = 0;                                    // effectiveness: samples stepped
  long rejected_ = 0;
  long outside_regime_ = 0;
  int since_regime_ = 0;     // samples since the regime last failed to hold
  bool regime_seen_ = false; // false until the regime first failed
  bool regime_gap_ = false;  // samples were skipped since the monitor's last sample
};

}  // namespace vtol::detection
