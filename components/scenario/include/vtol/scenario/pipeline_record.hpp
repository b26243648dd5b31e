// What the detection -> identification pipeline did in a run, for summary.json: the injected
// failures, every detector alarm (raised, cleared), every FaultReport of the identifier, and
// the verdicts drawn from them (first alarm, false alarms, false reports, whether every
// injected failure was named right and nothing else).
//
// A false alarm is one raised before the first onset (or in a nominal run). A report entry
// is correct when it names an injected actuator with its kind and a value within the
// bounds (lock angle within angle_tolerance_rad, loss efficiency within
// efficiency_tolerance); a false report names anything else. No DDS: the scenario node feeds
// it what it reads from the Alarm and FaultReport topics.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "vtol/common/fault_evidence.hpp"
#include "vtol/scenario/fault_schedule.hpp"
#include "vtol/vehicle/vehicle_description.hpp"

namespace vtol::scenario {

struct AlarmSpan {
  std::string pair;
  double raised_s = 0.0;
  std::optional<double> cleared_s;  // none while still raised at the end
};

struct ReportedFault {
  int actuator = -1;
  plant::FaultKind kind = plant::FaultKind::kNone;
  double value = 0.0;
  std::uint32_t evidence = kEvidenceNone;  // what named it: bits of vtol::FaultEvidence
};

struct ReportEntry {
  double time_s = 0.0;
  std::string source;
  std::vector<ReportedFault> faults;  // the complete set the report names
};

struct IdentificationBounds {
  double angle_tolerance_rad = 2.0 * M_PI / 180.0;
  double efficiency_tolerance = 0.1;
};

class PipelineRecord {
 public:
  PipelineRecord(const FaultSchedule& injected, const vehicle::VehicleDescription& vehicle,
                 IdentificationBounds bounds = {});

  void on_alarm(const std::string& pair, bool raised, double time_s);
  // A report from `source`; the experimenter's own reports (known runs) are recorded but
  // never judged as identification.
  void on_report(const ReportEntry& report, bool from_experimenter);

  const std::vector<AlarmSpan>& alarms() const { return alarms_; }
  std::optional<std::pair<double, std::string>> first_alarm() const;  // time, pair
  int false_alarms() const;
  int false_reports() const;         // identifier entries naming what was not injected
  bool identified_correctly() const; // every injected failure named right, nothing else

  // The summary.json fields (key, JSON value) of this record, in a fixed order. Without
  // `judge_identification` (a run told the failure, or told nothing with no identifier
  // flying) identified_correctly is null: there was no identification to judge.
  std::vector<std::pair<std::string, std::string>> json_fields(bool judge_identification = true) const;

 private:
  bool matches(const ReportedFault& f, const ScheduledFault& s) const;
  const ScheduledFault* injected_match(const ReportedFault& f) const;

  FaultSchedule injected_;
  const vehicle::VehicleDescription& vehicle_;
  IdentificationBounds bounds_;
  std::vector<AlarmSpan> alarms_;
  std::vector<ReportEntry> reports_;
  std::vector<bool> from_experimenter_;
};

}  // namespace vtol::scenario
