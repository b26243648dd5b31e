// The pipeline's record of a run (see pipeline_record.hpp).
#include "vtol/scenario/pipeline_record.hpp"

#include <cmath>
#include <limits>

#include "json_text.hpp"
#include "vtol/common/fault_kind.hpp"

namespace vtol::scenario {

using json::number;
using json::quoted;

PipelineRecord::PipelineRecord(const FaultSchedule& injected, const vehicle::VehicleDescription& vehicle,
                               IdentificationBounds bounds)
    : injected_(injected), vehicle_(vehicle), bounds_(bounds) {}

void PipelineRecord::on_alarm(const std::string& pair, bool raised, double time_s) {
  if (raised) {
    alarms_.push_back({pair, time_s, std::nullopt});
    return;
  }
  for (auto it = alarms_.rbegin(); it != alarms_.rend(); ++it) {
    if (it->pair == pair && !it->cleared_s) {
      it->cleared_s = time_s;
      return;
    }
  }
}

void PipelineRecord::on_report(const ReportEntry& report, bool from_experimenter) {
  reports_.push_back(report);
  from_experimenter_.push_back(from_experimenter);
}

std::optional<std::pair<double, std::string>> PipelineRecord::first_alarm() const {
  std::optional<std::pair<double, std::string>> first;
  for (const AlarmSpan& a : alarms_) {
    if (!first || a.raised_s < first->first) first = std::make_pair(a.raised_s, a.pair);
  }
  return first;
}

int PipelineRecord::false_alarms() const {
  const double onset_s = injected_.empty() ? std::numeric_limits<double>::infinity() : injected_.front().at_time_s;
  int n = 0;
  for (const AlarmSpan& a : alarms_) n += a.raised_s < onset_s ? 1 : 0;
  return n;
}

bool PipelineRecord::matches(const ReportedFault& f, const ScheduledFault& s) const {
  if (f.actuator != s.actuator || f.kind != s.kind) return false;
  const double tolerance = s.kind == plant::FaultKind::kLock ? bounds_.angle_tolerance_rad : bounds_.efficiency_tolerance;
  return std::abs(f.value - s.value) <= tolerance;
}

const ScheduledFault* PipelineRecord::injected_match(const ReportedFault& f) const {
  for (const ScheduledFault& s : injected_) {
    if (matches(f, s)) return &s;
  }
  return nullptr;
}

int PipelineRecord::false_reports() const {
  int n = 0;
  for (std::size_t i = 0; i < reports_.size(); ++i) {
    if (from_experimenter_[i]) continue;
    for (const ReportedFault& f : reports_[i].faults) {
      // Naming an actuator that did fail, with its kind, before the value settles is no
      // false report; naming another actuator or kind is.
      bool same_actuator_and_kind = false;
      for (const ScheduledFault& s : injected_) same_actuator_and_kind |= f.actuator == s.actuator && f.kind == s.kind;
      n += same_actuator_and_kind ? 0 : 1;
    }
  }
  return n;
}

bool PipelineRecord::identified_correctly() const {
  // The identifier's last report is its final word: it must name every injected failure
  // within the bounds, and nothing else.
  const ReportEntry* last = nullptr;
  for (std::size_t i = 0; i < reports_.size(); ++i) {
    if (!from_experimenter_[i]) last = &reports_[i];
  }
  if (injected_.empty()) return last == nullptr || last->faults.empty();
  if (last == nullptr || last->faults.size() != injected_.size()) return false;
  for (const ReportedFault& f : last->faults) {
    if (injected_match(f) == nullptr) return false;
  }
  return false_reports() == 0;
}

std::vector<std::pair<std::string, std::string>> PipelineRecord::json_fields(bool judge_identification) const {
  std::vector<std::pair<std::string, std::string>> out;
  const auto name_of = [&](int actuator) {
    return actuator >= 0 && actuator < vehicle_.actuator_count() ? vehicle_.actuators[static_cast<std::size_t>(actuator)].name
                                                                 : "actuator " + std::to_string(actuator);
  };
  std::string injected = "[";
  for (std::size_t i = 0; i < injected_.size(); ++i) {
    const ScheduledFault& s = injected_[i];
    injected += std::string(i ? ", " : "") + "{\"actuator\": " + quoted(s.actuator_name) + ", \"kind\": " +
                quoted(fault_kind_name(s.kind)) + ", \"value\": " + number(s.value) + ", \"onset_s\": " + number(s.at_time_s) + "}";
  }
  out.emplace_back("injected", injected + "]");
  std::string alarms = "[";
  for (std::size_t i = 0; i < alarms_.size(); ++i) {
    const AlarmSpan& a = alarms_[i];
    alarms += std::string(i ? ", " : "") + "{\"pair\": " + quoted(a.pair) + ", \"raised_s\": " + number(a.raised_s) +
              ", \"cleared_s\": " + (a.cleared_s ? number(*a.cleared_s) : "null") + "}";
  }
  out.emplace_back("alarms", alarms + "]");
  const auto first = first_alarm();
  out.emplace_back("first_alarm_s", first ? number(first->first) : "null");
  out.emplace_back("first_alarm_pair", first ? quoted(first->second) : "null");
  out.emplace_back("false_alarms", std::to_string(false_alarms()));
  std::string reports = "[";
  bool any = false;
  for (std::size_t i = 0; i < reports_.size(); ++i) {
    for (const ReportedFault& f : reports_[i].faults) {
      reports += std::string(any ? ", " : "") + "{\"actuator\": " + quoted(name_of(f.actuator)) + ", \"kind\": " +
                 quoted(fault_kind_name(f.kind)) + ", \"value\": " + number(f.value) + ", \"time_s\": " +
                 number(reports_[i].time_s) + ", \"source\": " + quoted(reports_[i].source) +
                 ", \"evidence\": " + quoted(evidence_text(f.evidence)) + "}";
      any = true;
    }
  }
  out.emplace_back("reports", reports + "]");
  out.emplace_back("false_reports", std::to_string(false_reports()));
  out.emplace_back("identified_correctly", !judge_identification ? "null" : identified_correctly() ? "true" : "false");
  return out;
}

}  // namespace vtol::scenario
