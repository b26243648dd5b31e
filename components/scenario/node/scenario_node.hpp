// The scenario process: the experimenter's part of a run. Per step k it reads the plant's
// truth, the controller's setpoint and the allocator's command of step k, feeds the judge,
// and acknowledges k (it is on the lockstep path so its FaultReport timing is
// deterministic). In a "known" run it publishes the injected faults as a FaultReport one
// step before their onset, so the allocator solves the onset step already knowing, as the
// paper assumes; an "unaware" run never tells, nor does an "identified" run (there the
// vtol-identifier process is the FaultReport's only source). At the final step it writes
// summary.json.
#pragma once

#include <optional>
#include <string>

#include "vtol/common/lockstep.hpp"
#include "vtol/common/log.hpp"
#include "vtol/scenario/fault_schedule.hpp"
#include "vtol/scenario/pipeline_record.hpp"
#include "vtol/scenario/scenario_judge.hpp"
#include "vtol/scenario/scenario_definition.hpp"

namespace vtol::scenario {

enum class Knowledge { kKnown, kUnaware, kNominal, kIdentified };
const char* to_string(Knowledge k);

struct ScenarioNodeOptions {
  std::string id = "scenario";
  Knowledge knowledge = Knowledge::kKnown;
  std::string summary_file;             // where summary.json goes
  double progress_period_s = 5.0;       // progress line period, simulation time
  bool acknowledge_steps = true;
};

// What the scenario process needs of a scenario: no plant, no DART.
struct ScenarioRun {
  ScenarioDefinition definition;
  vehicle::VehicleDescription vehicle;
  FaultSchedule faults;     // the sim file's injected faults: the "known" knowledge
  double control_dt_s;      // the controller's step
};
ScenarioRun load_scenario_run(const std::string& scenario_file);

class ScenarioNode {
 public:
  ScenarioNode(bus::Participant& participant, const ScenarioRun& setup, ScenarioNodeOptions options);
  // Runs to the final step (or SIGTERM); writes the summary. Returns 0 when it passed, 1 if not.
  int run();

 private:
  void note_final_step(const vtol_msg_SimStep& s) { final_step_.note(s); }
  bool final_step_done() const { return final_step_.done(have_step_, last_step_); }

  void on_truth(const vtol_msg_VehicleState& s);
  void try_judge();
  void publish_faults(uint64_t step, int64_t stamp_ns, int count);
  bool write_summary();
  void record_pipeline();  // the Alarms and FaultReports that arrived

  bus::Participant& participant_;
  const ScenarioRun& setup_;
  ScenarioNodeOptions options_;
  Log log_;
  double dt_s_;
  ScenarioJudge judge_;
  bus::Reader<vtol_msg_VehicleState> truth_reader_;
  bus::Reader<vtol_msg_ControlSetpoint> setpoint_reader_;
  bus::Reader<vtol_msg_ActuatorCommand> command_reader_;
  bus::Reader<vtol_msg_SimStep> step_reader_;
  bus::Writer<vtol_msg_FaultReport> fault_writer_;
  bus::Reader<vtol_msg_Alarm> alarm_reader_;
  bus::Reader<vtol_msg_FaultReport> report_reader_;
  PipelineRecord pipeline_;
  std::optional<bus::StepAcknowledger> ack_;

  std::optional<vtol_msg_VehicleState> truth_;
  std::optional<vtol_msg_ControlSetpoint> setpoint_;
  std::optional<vtol_msg_ActuatorCommand> command_;
  bool have_step_ = false;
  uint64_t last_step_ = 0;
  int faults_told_ = 0;
  uint64_t report_id_ = 0;
  double last_progress_s_ = -1e9;
  bus::FinalStepWatch final_step_;
};

// Edge conversion (public for tests); the plant truth uses plant::from_message.
control::ControlSetpoint to_setpoint(const vtol_msg_ControlSetpoint& s);

}  // namespace vtol::scenario
