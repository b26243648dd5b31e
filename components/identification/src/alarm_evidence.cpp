// The detectors' alarms as evidence (see alarm_evidence.hpp).
#include "vtol/identification/alarm_evidence.hpp"

#include <algorithm>

namespace vtol::identification {

void AlarmEvidence::on_alarm(const std::string& pair, bool raised, double onset_s) {
  if (!config_.enabled) return;
  PairState& p = pairs_[pair];
  if (!raised) {
    p.raised = false;
    return;
  }
  p = PairState{true, onset_s, false};
  latest_pair_ = pair;
}

bool AlarmEvidence::corroborates(double time_s) const {
  return std::any_of(pairs_.begin(), pairs_.end(), [&](const auto& p) { return recent(p.second, time_s); });
}

std::optional<double> AlarmEvidence::unused_raise(double time_s) const {
  std::optional<double> earliest;
  for (const auto& [name, p] : pairs_) {
    if (p.used || !recent(p, time_s)) continue;
    if (!earliest || p.onset_s < *earliest) earliest = p.onset_s;
  }
  return earliest;
}

void AlarmEvidence::use_raises() {
  for (auto& [name, p] : pairs_) p.used = true;
}

}  // namespace vtol::identification
