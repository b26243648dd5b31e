// The detectors' alarms as evidence of the fault identifier (docs/IDENTIFICATION.md,
// "Fusion with the detectors"): which pairs are raised now and when each was last raised.
// An alarm with an onset within `window_s` of a fault's naming corroborates it (the report
// carries the detector_alarm evidence bit); a raise no fit has used yet may start one on a
// residual change below the trigger's threshold. The detectors see tracking, not
// wrenches: an alarm never names an actuator by itself.
#pragma once

#include <map>
#include <optional>
#include <string>

#include "vtol/identification/identification_config.hpp"

namespace vtol::identification {

class AlarmEvidence {
 public:
  explicit AlarmEvidence(const AlarmFusionConfig& config) : config_(config) {}

  void reset() { pairs_.clear(); }
  // A detector's Alarm: `pair` raised, its statistic first over threshold at `onset_s`, or
  // cleared. Ignored when fusion is off.
  void on_alarm(const std::string& pair, bool raised, double onset_s);
  // An alarm with its onset at or before time_s, still raised or with the onset within
  // window_s of it.
  bool corroborates(double time_s) const;
  // The earliest onset of the raises within the window that no fit has used yet.
  std::optional<double> unused_raise(double time_s) const;
  // Every raise so far has served a fit (started or corroborated it).
  void use_raises();
  // The pair of the latest raise, empty before any.
  const std::string& latest_pair() const { return latest_pair_; }

 private:
  struct PairState {
    bool raised = false;
    double onset_s = 0.0;
    bool used = false;
  };
  bool recent(const PairState& p, double time_s) const {
    return p.onset_s <= time_s && (p.raised || time_s - p.onset_s <= config_.window_s);
  }

  AlarmFusionConfig config_;
  std::map<std::string, PairState> pairs_;  // by pair name; a few entries, changed only on an alarm
  std::string latest_pair_;
};

}  // namespace vtol::identification
