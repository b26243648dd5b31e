// The scenario process: the experimenter's part of a run. Per step k it reads the plant's
// truth, the controller's setpoint and the allocator's command of step k, feeds the judge,
// and acknowledges k (it is on the lockstep path so its FaultReport timing is
// deterministic). In a "known" run it publishes the injected faults as a FaultReport one
// step before their onset, so the allocator solves the onset step already knowing, as the
// paper assumes; an "unaware" run never tells, nor does an "identified" run (there the
// vtol-identifier process is the FaultReport's only source). It hears every ComponentStatus
// and records the components that restarted and the gap each left (RestartRecord). At the
// final step it writes summary.json.
#pragma once

#include <optional>
#include <string>

#include "vtol/common/component_host.hpp"
#include "vtol/scenario/fault_schedule.hpp"
#include "vtol/scenario/pipeline_record.hpp"
#include "vtol/scenario/restart_record.hpp"
#include "vtol/scenario/scenario_judge.hpp"
#include "vtol/scenario/scenario_definition.hpp"

namespace vtol::scenario {

enum class Knowledge { kKnown, kUnaware, kNominal, kIdentified };
const char* to_string(Knowledge k);

struct ScenarioNodeOptions {
  bus::HostOptions host;
  Knowledge knowledge = Knowledge::kKnown;
  std::string summary_file;             // where summary.json goes
  double progress_period_s = 5.0;       // progress line period, simulation time
};

// What the scenario process needs of a scenario: no plant, no DART.
struct ScenarioRun {
  ScenarioDefinition definition;
  vehicle::VehicleDescription vehicle;
  FaultSchedule faults;     // the sim file's injected faults: the "known" knowledge
  double control_dt_s;      // the controller's step
};
ScenarioRun load_scenario_run(const std::string& scenario_file);

class ScenarioNode final : public bus::StepComponent {
 public:
  ScenarioNode(bus::Participant& participant, const ScenarioRun& setup, ScenarioNodeOptions options);
  // Runs to the final step (or SIGTERM); writes the summary. Returns 0 when it passed, 1 if not.
  int run() { return host_.run(*this); }

  void step(const bus::StepContext& ctx) override;
  void resend(const bus::StepContext&) override {}   // its FaultReports are kept for late joiners
  bus::ComponentHealth health() const override;
  int finish() override;

 private:
  void on_truth(const vtol_msg_VehicleState& s);
  void publish_faults(uint64_t step, int64_t stamp_ns, int count);
  void on_report(const vtol_msg_FaultReport& r);

  const ScenarioRun& setup_;
  ScenarioNodeOptions options_;
  bus::ComponentHost host_;
  double dt_s_;
  ScenarioJudge judge_;
  bus::StepInput<vtol_msg_VehicleState>& truth_;
  bus::StepInput<vtol_msg_ControlSetpoint>& setpoints_;
  bus::StepInput<vtol_msg_ActuatorCommand>& commands_;
  bus::Writer<vtol_msg_FaultReport> fault_writer_;
  // Every ComponentStatus, kept all: with keep-last 1 a restarted component's STARTING was
  // overwritten by its first RUNNING before the judge took it.
  bus::Reader<vtol_msg_ComponentStatus> statuses_;
  PipelineRecord pipeline_;
  RestartRecord restarts_;

  std::optional<ControlSetpoint> setpoint_;   // the last good one
  uint64_t rejected_setpoints_ = 0;
  int faults_told_ = 0;
  uint64_t report_id_ = 0;
  double last_progress_s_ = -1e9;
};

}  // namespace vtol::scenario
