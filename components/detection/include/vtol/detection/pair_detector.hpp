// One detector channel: an ARX model of an output signal driven by one or more input signals,
// fitted online by RLS, whose prediction error is watched by a Z-score monitor. In the
// classic pair (Keipour et al., ICRA 2019) the input is a commanded signal and the output
// its measured counterpart; a channel may also explain one measurement by several others.
// It takes already-resolved numbers: naming, unit and angle handling live in DetectorBank.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vtol/detection/arx_model.hpp"
#include "vtol/detection/zscore_monitor.hpp"

namespace vtol::detection {

// Which number of a named signal a channel reads. `error` is commanded - measured (wrapped
// for angle signals).
enum class SignalField { commanded, measured, error };

struct SignalRef {
  std::string signal;
  SignalField field = SignalField::measured;
};

struct PairDetectorConfig {
  std::string name;                  // unique within a bank, e.g. "roll"
  SignalRef output;
  std::vector<SignalRef> inputs;     // parallel to arx.inputs
  ArxSpec arx;
  RlsConfig rls;
  int settle_samples = 0;            // model updates before its errors feed the monitor
  ZScoreConfig monitor;
};

// Mirrors the PairResidual topic (idl/detection.idl).
struct PairResidual {
  std::int64_t stamp_ns = 0;
  double prediction = 0.0;   // model output before seeing y(t)
  double measured = 0.0;     // y(t)
  double error = 0.0;        // measured - prediction
  double z_score = 0.0;      // single-sample score
  double statistic = 0.0;    // windowed score compared with the threshold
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

  // One sample: y(t) and the inputs u_k(t) (size = config().inputs.size()). Non-finite
  // values are rejected (counted in rejected()) and leave the model untouched.
  PairStep step(std::int64_t stamp_ns, double y, const double* inputs);

  const PairDetectorConfig& config() const { return config_; }
  const ArxModel& model() const { return model_; }
  const ZScoreMonitor& monitor() const { return monitor_; }
  long rejected() const { return rejected_; }

 private:
  PairDetectorConfig config_;
  ArxModel model_;
  ZScoreMonitor monitor_;
  long rejected_ = 0;
};

}  // namespace vtol::detection
