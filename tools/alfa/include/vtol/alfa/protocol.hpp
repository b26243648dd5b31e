// The ALFA dataset's evaluation protocol (../shared/alfa/README.md), per sequence:
//   - any detection before the onset: false positive (fault and no-fault sequences alike);
//   - fault sequence, first detection at or after the onset within the timeout: true
//     positive, detection time = that detection - onset; otherwise a false negative;
//   - no-fault sequence without detection: true negative.
// A timeout of 0 means none (any detection after the onset counts). Metrics:
// accuracy = (tp + tn) / n, precision = tp / (tp + fp), recall = tp / (tp + fn); a ratio
// with an empty denominator is reported as 0. Detection times average over true positives.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace vtol::alfa {

enum class Outcome { true_positive, false_positive, true_negative, false_negative };

const char* outcome_name(Outcome o);  // "TP", "FP", "TN", "FN"

struct Verdict {
  Outcome outcome = Outcome::true_negative;
  std::optional<std::int64_t> first_detection_ns;  // first detection overall
  std::optional<double> detection_s;               // for true positives
};

// `detections_ns`: stamps at which the detector raised an alarm, in any order.
Verdict judge_sequence(const std::optional<std::int64_t>& onset_ns, const std::vector<std::int64_t>& detections_ns,
                       double timeout_s);

struct Metrics {
  int sequences = 0;
  int tp = 0, fp = 0, tn = 0, fn = 0;
  double accuracy = 0.0, precision = 0.0, recall = 0.0;
  std::optional<double> mean_detection_s;   // over true positives
  std::optional<double> max_detection_s;
};

Metrics summarize(const std::vector<Verdict>& verdicts);

}  // namespace vtol::alfa
