#include "scenario_node.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "truth_messages.hpp"
#include "vtol/common/control_setpoint_message.hpp"
#include "vtol/control/controller_config.hpp"

namespace vtol::scenario {

const char* to_string(Knowledge k) {
  switch (k) {
    case Knowledge::kKnown: return "known";
    case Knowledge::kUnaware: return "unaware";
    case Knowledge::kNominal: return "nominal";
    case Knowledge::kIdentified: return "identified";
  }
  return "?";
}

ScenarioRun load_scenario_run(const std::string& scenario_file) {
  ScenarioRun run{load_scenario_definition(scenario_file), {}, {}, 0.0};
  run.vehicle = vehicle::load_vehicle(run.definition.files.vehicle);
  run.faults = read_fault_schedule(run.definition.sim_file, run.vehicle);
  run.control_dt_s = control::load_controller_config(run.definition.files.controller, run.vehicle).dt_s;
  return run;
}

ScenarioNode::ScenarioNode(bus::Participant& participant, const ScenarioRun& setup, ScenarioNodeOptions options)
    : setup_(setup),
      options_(std::move(options)),
      host_(participant, options_.host),
      dt_s_(setup.control_dt_s),
      judge_(setup.definition.criteria, setup.definition.mission, setup.vehicle, first_fault_time_s(setup.faults),
             setup.definition.run_duration_s(), setup.control_dt_s, failed_actuator_mask(setup.faults)),
      truth_(host_.trigger<vtol_msg_VehicleState>("VehicleState",
                                                  [this](const vtol_msg_VehicleState& s) {
                                                    on_truth(s);
                                                    return true;
                                                  })),
      setpoints_(host_.input<vtol_msg_ControlSetpoint>("ControlSetpoint")),
      commands_(host_.input<vtol_msg_ActuatorCommand>("ActuatorCommand", {}, "command_every")),
      fault_writer_(participant, "FaultReport"),
      statuses_(participant, "ComponentStatus", "component_status_log"),
      pipeline_(setup.faults, setup.vehicle),
      // Commands older than the command topic's deadline are a gap.
      restarts_(participant.qos().profile(participant.qos().topic("ActuatorCommand").profile).deadline_s) {
  // Lockstep: step k is judged with the setpoint and command of k. Realtime: with the newest
  // heard, so a component that dies does not stop the judge: it sees the flight to the
  // plant's end, a crash included, as the plant flew it (config/sim/plant.yaml's command_loss rule).
  host_.join(setpoints_, 0, bus::Await::kLockstepOnly);
  host_.join(commands_, 0, bus::Await::kLockstepOnly);
  host_.events<vtol_msg_Alarm>("Alarm", [this](const vtol_msg_Alarm& a) {
    pipeline_.on_alarm(a.pair, a.raised, static_cast<double>(a.header.stamp_ns) * 1e-9);
  });
  host_.events<vtol_msg_FaultReport>("FaultReport", [this](const vtol_msg_FaultReport& r) { on_report(r); });
  host_.log().info(std::string("judging ") + setup_.definition.name + " (" + to_string(options_.knowledge) + ")");
}

void ScenarioNode::publish_faults(uint64_t step, int64_t stamp_ns, int count) {
  vtol_msg_FaultReport r{};
  bus::stamp(r, step, stamp_ns, host_.options().id);
  r.report_id = ++report_id_;
  r.count = count;
  for (int i = 0; i < count; ++i) {
    const ScheduledFault& f = setup_.faults[i];
    r.faults[i].actuator = f.actuator;
    r.faults[i].kind = static_cast<vtol_msg_FaultKind>(f.kind);
    r.faults[i].value = f.value;
    r.faults[i].confidence = 1.0;
    r.faults[i].detected_stamp_ns = static_cast<int64_t>(std::llround(f.at_time_s * 1e9));
    r.faults[i].evidence = kEvidenceTold;
  }
  fault_writer_.write(r);
  host_.log().info("told the allocator: " + std::to_string(count) + " fault(s), latest " + setup_.faults[count - 1].actuator_name +
                   " at " + std::to_string(setup_.faults[count - 1].at_time_s) + " s");
}

void ScenarioNode::on_truth(const vtol_msg_VehicleState& s) {
  if (options_.knowledge != Knowledge::kKnown) return;
  // Tell one step ahead: the allocator then solves the onset step knowing the fault.
  const double next_t_s = static_cast<double>(s.header.stamp_ns) * 1e-9 + dt_s_;
  const int count = known_fault_count(setup_.faults, next_t_s, dt_s_);
  if (count > faults_told_) {
    faults_told_ = count;
    publish_faults(s.header.step, s.header.stamp_ns, count);
  }
}

void ScenarioNode::step(const bus::StepContext& ctx) {
  const vtol_msg_ActuatorCommand* newest_command = commands_.newest_up_to(ctx.step);
  const vtol_msg_ControlSetpoint* newest_setpoint = setpoints_.newest_up_to(ctx.step);
  statuses_.take_each([this](const vtol_msg_ComponentStatus& s, const dds_sample_info_t& info) {
    restarts_.on_status(s.component, info.publication_handle, s.state == vtol_msg_COMPONENT_STARTING,
                        static_cast<double>(s.header.stamp_ns) * 1e-9);
  });
  const vtol_msg_VehicleState& state = *truth_.at(ctx.step);
  restarts_.on_plant_time(static_cast<double>(state.header.stamp_ns) * 1e-9, state.command_age_s);
  if (newest_command == nullptr || newest_setpoint == nullptr) return;  // realtime, before the stack's first output
  const vtol_msg_ActuatorCommand& c = *newest_command;
  // A setpoint no core may see is counted and the last good one judged against instead.
  if (std::optional<ControlSetpoint> decoded = vtol::from_message(*newest_setpoint)) {
    setpoint_ = *decoded;
  } else {
    ++rejected_setpoints_;
    host_.log().warn("ControlSetpoint of step " + std::to_string(newest_setpoint->header.step) +
                     " rejected: non-finite value, attitude outside its range or unknown phase");
    if (!setpoint_) return;
  }
  const ControlSetpoint& setpoint = *setpoint_;
  plant::ActuatorValues command = plant::ActuatorValues::Zero();
  for (int i = 0; i < c.count && i < plant::kMaxActuators; ++i) command[i] = c.command[i];
  const plant::VehicleTruth truth = plant::from_message(state);
  judge_.update(truth.time_s, truth, setpoint, command);
  if (truth.time_s - last_progress_s_ >= options_.progress_period_s) {
    last_progress_s_ = truth.time_s;
    std::printf("t %6.1f s  phase %-22s  height %6.1f m  speed %5.1f m/s  attitude error %5.1f deg%s\n", truth.time_s,
                control::to_string(setpoint.phase), -truth.position_ned_m.z(),
                truth.velocity_ned_mps.norm(), judge_.last_attitude_error_deg(), truth.crashed ? "  CRASHED" : "");
    std::fflush(stdout);
  }
}

void ScenarioNode::on_report(const vtol_msg_FaultReport& r) {
  ReportEntry entry;
  entry.time_s = static_cast<double>(r.header.stamp_ns) * 1e-9;
  entry.source = r.header.source;
  for (int i = 0; i < std::clamp(r.count, 0, vtol_msg_MAX_FAULTS); ++i) {
    const vtol_msg_ActuatorFault& f = r.faults[i];
    if (f.kind == vtol_msg_FAULT_NONE) continue;
    entry.faults.push_back(
        {f.actuator, f.kind == vtol_msg_FAULT_LOCK ? plant::FaultKind::kLock : plant::FaultKind::kLoss, f.value, f.evidence});
  }
  pipeline_.on_report(entry, entry.source == host_.options().id);
}

bus::ComponentHealth ScenarioNode::health() const {
  bus::ComponentHealth h;
  h.rejected_samples = rejected_setpoints_;
  h.message = std::to_string(judge_.samples()) + " steps judged, " + std::to_string(faults_told_) + " fault(s) told";
  return h;
}

int ScenarioNode::finish() {
  const ScenarioSummary s = judge_.summary();
  if (!options_.summary_file.empty()) {
    const bool identifying = options_.knowledge != Knowledge::kKnown && options_.knowledge != Knowledge::kUnaware;
    std::vector<std::pair<std::string, std::string>> fields = pipeline_.json_fields(identifying);
    restarts_.finish();
    fields.emplace_back("restarts", restarts_.json());
    std::ofstream out(options_.summary_file);
    out << to_json(s, setup_.definition.name, to_string(options_.knowledge), fields) << '\n';
    if (!out) throw std::runtime_error("cannot write " + options_.summary_file);
  }
  for (const RestartEntry& r : restarts_.restarts()) {
    host_.log().info(r.component + " restarted: died at " + std::to_string(r.time_s) + " s, " +
                     (r.gap_s ? std::to_string(*r.gap_s) + " s" : std::string("an unmeasured gap")) + " without its " +
                     (r.command_gap ? "ActuatorCommands" : "ComponentStatus"));
  }
  host_.log().info(std::string("judged ") + std::to_string(judge_.samples()) + " steps: " + (s.passed ? "passed" : "failed"));
  return s.passed ? 0 : 1;
}

}  // namespace vtol::scenario
