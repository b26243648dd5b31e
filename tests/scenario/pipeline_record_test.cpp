// The pipeline's record of a run: alarms and reports as summary.json reports them, and the
// verdicts drawn from them.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "scenario_test_support.hpp"
#include "vtol/scenario/pipeline_record.hpp"

namespace vtol::scenario::test {
namespace {

FaultSchedule aileron_locked_at_10s() {
  ScheduledFault f;
  f.actuator_name = "aileron_left";
  f.actuator = tiltrotor().actuator_index("aileron_left");
  f.kind = plant::FaultKind::kLock;
  f.value = 0.262;
  f.at_time_s = 10.0;
  return {f};
}

std::string field(const PipelineRecord& r, const std::string& key) {
  for (const auto& [k, v] : r.json_fields()) {
    if (k == key) return v;
  }
  return "<absent>";
}

TEST(PipelineRecord, AlarmsBeforeTheOnsetAreFalseAndTheFirstAlarmIsNamed) {
  PipelineRecord r(aileron_locked_at_10s(), tiltrotor());
  r.on_alarm("pitch", true, 4.0);
  r.on_alarm("pitch", false, 4.5);
  r.on_alarm("roll_rate", true, 10.2);
  ASSERT_EQ(r.alarms().size(), 2u);
  EXPECT_DOUBLE_EQ(*r.alarms()[0].cleared_s, 4.5);
  EXPECT_FALSE(r.alarms()[1].cleared_s);  // still raised at the end
  EXPECT_EQ(r.false_alarms(), 1);
  EXPECT_EQ(field(r, "first_alarm_s"), "4");
  EXPECT_EQ(field(r, "first_alarm_pair"), "\"pitch\"");
  EXPECT_EQ(field(r, "alarms"), "[{\"pair\": \"pitch\", \"raised_s\": 4, \"cleared_s\": 4.5}, "
                                "{\"pair\": \"roll_rate\", \"raised_s\": 10.2, \"cleared_s\": null}]");
  // In a nominal run every alarm is false.
  PipelineRecord nominal({}, tiltrotor());
  nominal.on_alarm("yaw", true, 50.0);
  EXPECT_EQ(nominal.false_alarms(), 1);
}

TEST(PipelineRecord, IdentifiedCorrectlyOnlyWithTheRightActuatorKindAndValueAndNothingElse) {
  const int left = tiltrotor().actuator_index("aileron_left");
  const int right = tiltrotor().actuator_index("aileron_right");
  const auto report = [](double t, std::vector<ReportedFault> faults) { return ReportEntry{t, "identifier", std::move(faults)}; };
  {
    PipelineRecord r(aileron_locked_at_10s(), tiltrotor());
    EXPECT_FALSE(r.identified_correctly());  // nothing named
    r.on_report(report(10.1, {{left, plant::FaultKind::kLock, 0.20}}), false);  // 3.6 deg off: not yet right
    EXPECT_FALSE(r.identified_correctly());
    r.on_report(report(10.4, {{left, plant::FaultKind::kLock, 0.255}}), false);  // within 2 deg
    EXPECT_TRUE(r.identified_correctly());
    EXPECT_EQ(r.false_reports(), 0);
  }
  {
    PipelineRecord r(aileron_locked_at_10s(), tiltrotor());
    r.on_report(report(10.1, {{right, plant::FaultKind::kLock, 0.26}}), false);  // the other aileron
    r.on_report(report(10.4, {{left, plant::FaultKind::kLock, 0.262}}), false);
    EXPECT_EQ(r.false_reports(), 1);
    EXPECT_FALSE(r.identified_correctly()) << "a wrong actuator was named on the way";
  }
  {
    // The experimenter's own report (known runs) is recorded, never judged.
    PipelineRecord r(aileron_locked_at_10s(), tiltrotor());
    r.on_report({9.996, "scenario", {{left, plant::FaultKind::kLock, 0.262, kEvidenceTold}}}, true);
    EXPECT_FALSE(r.identified_correctly());
    EXPECT_EQ(field(r, "reports"),
              "[{\"actuator\": \"aileron_left\", \"kind\": \"lock\", \"value\": 0.262, \"time_s\": 9.996, \"source\": \"scenario\", "
              "\"evidence\": \"told\"}]");
  }
  {
    // The identifier's report says what named each fault.
    PipelineRecord r(aileron_locked_at_10s(), tiltrotor());
    r.on_report({10.15, "identifier", {{left, plant::FaultKind::kLock, 0.26, kEvidenceWrenchResidual | kEvidenceDetectorAlarm}}}, false);
    EXPECT_NE(field(r, "reports").find("\"evidence\": \"wrench_residual+detector_alarm\""), std::string::npos) << field(r, "reports");
  }
  {
    // A run told the failure (or told nothing, with no identifier) has no identification to
    // judge: identified_correctly is null, the reports are written all the same.
    PipelineRecord r(aileron_locked_at_10s(), tiltrotor());
    r.on_report(report(10.4, {{left, plant::FaultKind::kLock, 0.262}}), false);
    std::map<std::string, std::string> judged, unjudged;
    for (const auto& [k, v] : r.json_fields(true)) judged[k] = v;
    for (const auto& [k, v] : r.json_fields(false)) unjudged[k] = v;
    EXPECT_EQ(judged["identified_correctly"], "true");
    EXPECT_EQ(unjudged["identified_correctly"], "null");
    EXPECT_EQ(unjudged["reports"], judged["reports"]);
  }
  PipelineRecord healthy({}, tiltrotor());
  EXPECT_TRUE(healthy.identified_correctly());
  healthy.on_report(report(30.0, {{left, plant::FaultKind::kLoss, 0.0}}), false);
  EXPECT_EQ(healthy.false_reports(), 1);
  EXPECT_FALSE(healthy.identified_correctly());
}

}  // namespace
}  // namespace vtol::scenario::test
