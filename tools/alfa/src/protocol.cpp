// ALFA protocol: per-sequence verdict and summary metrics (see the header for the rules).
#include "vtol/alfa/protocol.hpp"

#include <algorithm>

namespace vtol::alfa {

const char* outcome_name(Outcome o) {
  switch (o) {
    case Outcome::true_positive: return "TP";
    case Outcome::false_positive: return "FP";
    case Outcome::true_negative: return "TN";
    case Outcome::false_negative: return "FN";
  }
  return "?";
}

Verdict judge_sequence(const std::optional<std::int64_t>& onset_ns, const std::vector<std::int64_t>& detections_ns,
                       double timeout_s) {
  Verdict v;
  std::vector<std::int64_t> sorted = detections_ns;
  std::sort(sorted.begin(), sorted.end());
  if (!sorted.empty()) v.first_detection_ns = sorted.front();
  if (!onset_ns) {
    v.outcome = sorted.empty() ? Outcome::true_negative : Outcome::false_positive;
    return v;
  }
  if (!sorted.empty() && sorted.front() < *onset_ns) {
    v.outcome = Outcome::false_positive;
    return v;
  }
  if (sorted.empty()) {
    v.outcome = Outcome::false_negative;
    return v;
  }
  const double delay_s = static_cast<double>(sorted.front() - *onset_ns) * 1e-9;
  if (timeout_s > 0.0 && delay_s > timeout_s) {
    v.outcome = Outcome::false_negative;
    return v;
  }
  v.outcome = Outcome::true_positive;
  v.detection_s = delay_s;
  return v;
}

Metrics summarize(const std::vector<Verdict>& verdicts) {
  Metrics m;
  double sum = 0.0;
  for (const Verdict& v : verdicts) {
    ++m.sequences;
    switch (v.outcome) {
      case Outcome::true_positive:
        ++m.tp;
        sum += *v.detection_s;
        m.max_detection_s = std::max(m.max_detection_s.value_or(0.0), *v.detection_s);
        break;
      case Outcome::false_positive: ++m.fp; break;
      case Outcome::true_negative: ++m.tn; break;
      case Outcome::false_negative: ++m.fn; break;
    }
  }
  const auto ratio = [](int num, int den) { return den > 0 ? static_cast<double>(num) / den : 0.0; };
  m.accuracy = ratio(m.tp + m.tn, m.sequences);
  m.precision = ratio(m.tp, m.tp + m.fp);
  m.recall = ratio(m.tp, m.tp + m.fn);
  if (m.tp > 0) m.mean_detection_s = sum / m.tp;
  return m;
}

}  // namespace vtol::alfa
