// The fault identifier bound to its topics (see identifier_node.hpp).
#include "identifier_node.hpp"

#include "sensing_messages.hpp"
#include "vtol/common/actuator_command_check.hpp"
#include "vtol/common/command_in_force.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>

namespace vtol::identification {

static_assert(kActuatorCount <= vtol_msg_MAX_ACTUATORS);
static_assert(kMaxIdentifiedFaults == vtol_msg_MAX_FAULTS);

void to_message(const IdentifiedFaultSet& faults, vtol_msg_FaultReport& out) {
  out.count = faults.count;
  for (int i = 0; i < faults.count; ++i) {
    const IdentifiedFault& f = faults.faults[static_cast<std::size_t>(i)];
    vtol_msg_ActuatorFault& m = out.faults[i];
    m.actuator = f.actuator;
    m.kind = static_cast<vtol_msg_FaultKind>(f.kind);
    m.value = f.value;
    m.confidence = f.confidence;
    m.detected_stamp_ns = static_cast<int64_t>(std::llround(f.detected_time_s * 1e9));
    m.evidence = f.evidence;
  }
}

IdentifierNode::IdentifierNode(bus::Participant& participant, const vehicle::VehicleDescription& vehicle,
                               const IdentificationConfig& config, double dt_s, bus::HostOptions options,
                               std::string state_file)
    : vehicle_(vehicle),
      host_(participant, std::move(options)),
      identifier_(vehicle, config, dt_s),
      sensors_(host_.trigger<vtol_msg_SensorData>("SensorData")),
      commands_(host_.input<vtol_msg_ActuatorCommand>(
          "ActuatorCommand", [this](const vtol_msg_ActuatorCommand& c) { return accept_command(c); }, "command_every")),
      fault_writer_(participant, "FaultReport"),
      kept_(std::move(state_file), [&vehicle](const ConfigNode& root) { return parse_identifier_state(root, vehicle); }) {
  // Lockstep: step k is released by ActuatorCommand k (see the header); realtime: at once.
  host_.join(commands_, 0, bus::Await::kLockstepOnly);
  host_.events<vtol_msg_Alarm>("Alarm", [this](const vtol_msg_Alarm& a) { hold_alarm(a); });
}

void IdentifierNode::hold_alarm(const vtol_msg_Alarm& a) {
  const std::size_t length = ::strnlen(a.pair, sizeof a.pair);
  if (length == 0 || length == sizeof a.pair || !(a.onset_stamp_ns >= 0)) {
    ++rejected_alarms_;
    return;
  }
  if (started_ && a.header.step < computed_step_) {
    // Its frame's step has passed: counts from now on (a slow detector in realtime).
    if (late_alarms_++ < 10) host_.log().warn("Alarm of step " + std::to_string(a.header.step) + " heard after step " +
                                               std::to_string(computed_step_) + ": applied late");
  }
  held_alarms_.hold(a);
}


bool IdentifierNode::accept_command(const vtol_msg_ActuatorCommand& c) {
  const std::optional<std::string> mismatch = actuator_count_mismatch(c, kActuatorCount);
  if (!mismatch) return true;
  ++rejected_commands_;
  host_.log().warn(*mismatch + "; ignored");
  return false;
}

bool IdentifierNode::publish_report(uint64_t step, int64_t stamp_ns) {
  const IdentifiedFaultSet& faults = identifier_.faults();
  if (faults.revision == published_revision_) return false;
  published_revision_ = faults.revision;
  vtol_msg_FaultReport r{};
  bus::stamp(r, step, stamp_ns, host_.options().id);
  r.report_id = ++report_id_;
  to_message(faults, r);
  fault_writer_.write(r);
  std::string text;
  for (int i = 0; i < faults.count; ++i) {
    const IdentifiedFault& f = faults.faults[static_cast<std::size_t>(i)];
    char entry[160];
    std::snprintf(entry, sizeof entry, "%s%s %s %.4f (confidence %.2f, %s)", i ? "; " : "",
                  vehicle_.actuators[static_cast<std::size_t>(f.actuator)].name.c_str(), fault_kind_name(f.kind),
                  f.value, f.confidence, evidence_text(f.evidence).c_str());
    text += entry;
  }
  host_.log().info("FaultReport " + std::to_string(report_id_) + " at step " + std::to_string(step) + ": " + text);
  return true;
}

void IdentifierNode::take_over_if_restarted(double time_s) {
  const std::optional<IdentifierState> state = kept_.take(time_s, host_.log(), "starting with no fault");
  if (!state) return;
  report_id_ = state->report_id;
  if (state->faults.count > 0) identifier_.take_over(state->faults);
  host_.log().info("restarted: fault set taken over from " + kept_.path() + " of t=" + std::to_string(state->time_s) + " s: " +
                   std::to_string(state->faults.count) + " fault(s), last report " + std::to_string(state->report_id));
}

void IdentifierNode::keep_state(double time_s) {
  if (!kept_.enabled()) return;
  IdentifierState state;
  state.time_s = time_s;
  state.report_id = report_id_;
  state.faults = identifier_.faults();
  kept_.write(to_yaml(state, vehicle_));
}

static ActuatorVector command_vector(const vtol_msg_ActuatorCommand& c) {
  ActuatorVector u;
  for (int i = 0; i < kActuatorCount; ++i) u[i] = c.command[i];
  return u;
}

void IdentifierNode::step(const bus::StepContext& ctx) {
  const sensing::SensorSample sample = sensing::from_message(*sensors_.at(ctx.step));
  held_alarms_.apply_before(ctx.step, [this](const vtol_msg_Alarm& a) {
    identifier_.on_alarm(std::string(a.pair, ::strnlen(a.pair, sizeof a.pair)), a.raised, static_cast<double>(a.onset_stamp_ns) * 1e-9);
  });
  computed_step_ = ctx.step;
  bool first_step = false;
  if (!started_) {
    // In lockstep the release (command k) is held; in realtime the newest command serves.
    const vtol_msg_ActuatorCommand* first = commands_.at(ctx.step) ? commands_.at(ctx.step) : commands_.newest();
    if (first == nullptr) return;  // realtime, no command heard yet: start at a later step
    in_force_ = command_vector(*first);
    identifier_.start(sample, in_force_);
    take_over_if_restarted(sample.time_s);
    started_ = true;
    first_step = true;
  } else {
    // The command the plant applied to reach this sample (in lockstep k-1, which the join
    // holds; in realtime older: docs/IDENTIFICATION.md, "Where it runs").
    const std::optional<std::uint64_t> applied = bus::applied_command_step(*sensors_.at(ctx.step));
    const vtol_msg_ActuatorCommand* input = bus::command_in_force(commands_, applied, ctx.step);
    if (input != nullptr) {
      in_force_ = command_vector(*input);
    } else if (!applied) {
      host_.log().warn("no ActuatorCommand of step " + std::to_string(ctx.step - 1) + " for SensorData " + std::to_string(ctx.step) +
                       ": the last one held");
    }
    identifier_.update(sample, in_force_);
  }
  if (publish_report(ctx.step, ctx.stamp_ns) || first_step) keep_state(sample.time_s);
}

bus::ComponentHealth IdentifierNode::health() const {
  const IdentifierDiagnostics& d = identifier_.diagnostics();
  bus::ComponentHealth h;
  h.rejected_samples = d.rejected_samples + rejected_commands_ + rejected_alarms_;
  h.degraded = h.rejected_samples > 0;
  h.message = std::to_string(identifier_.faults().count) + " fault(s) identified, " + std::to_string(report_id_) +
              " report(s), " + std::to_string(d.triggers) + " residual trigger(s)";
  return h;
}

int IdentifierNode::finish() {
  const IdentifierDiagnostics& d = identifier_.diagnostics();
  host_.log().info(std::to_string(identifier_.faults().count) + " fault(s) identified, " + std::to_string(report_id_) +
                   " report(s), " + std::to_string(d.triggers) + " residual trigger(s) (" + std::to_string(d.alarm_starts) +
                   " started by an alarm), " +
                   std::to_string(d.dropped_fits) + " dropped (" + std::to_string(d.wind_explained_fits) + " explained by wind, " +
                   std::to_string(d.further_fault_drops) + " a second actuator on too little evidence), " + std::to_string(d.rejected_samples) + " rejected sample(s), " +
                   std::to_string(rejected_commands_) + " rejected command(s), " + std::to_string(rejected_alarms_) +
                   " rejected alarm(s), " + std::to_string(late_alarms_) + " late alarm(s)");
  return 0;
}

}  // namespace vtol::identification
