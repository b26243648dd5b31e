#include "allocator_node.hpp"

#include "allocator_messages.hpp"
#include "sensing_messages.hpp"

namespace vtol::allocation {

static_assert(static_cast<int>(SolveOutcome::kDeadline) == vtol_msg_SOLVE_DEADLINE);
static_assert(kActuatorCount <= vtol_msg_MAX_ACTUATORS);
static_assert(kMaxFaults == vtol_msg_MAX_FAULTS);

AllocatorNode::AllocatorNode(bus::Participant& participant, const vehicle::VehicleDescription& vehicle,
                             const AllocationConfig& config, SolverKind solver, bus::HostOptions options,
                             std::string state_file)
    : vehicle_(vehicle),
      host_(participant, std::move(options)),
      allocator_(vehicle, config, clock_, solver),
      wrench_(host_.trigger<vtol_msg_WrenchSetpoint>("WrenchSetpoint")),
      sensors_(host_.input<vtol_msg_SensorData>("SensorData")),
      command_writer_(participant, "ActuatorCommand"),
      status_writer_(participant, "AllocationStatus"),
      kept_(std::move(state_file), [&vehicle](const ConfigNode& root) { return parse_allocator_state(root, vehicle); }) {
  host_.join(sensors_, 0, bus::Await::kAlways);
  host_.events<vtol_msg_FaultReport>("FaultReport", [this](const vtol_msg_FaultReport& r) {
    report_sources_.count(r.header.source);
    waiting_reports_.hold(r);
  });
  host_.log().info(std::string("solver ") + solver_name(allocator_.allocator().solver_kind()));
}

void AllocatorNode::on_fault_report(const vtol_msg_FaultReport& report) {
  std::string reason;
  const std::optional<FaultSet> set = to_fault_set(report, reason);
  if (set) {
    const FaultValidation v = validate_fault_set(vehicle_, *set);
    if (!v.valid) reason = "entry " + std::to_string(v.entry) + ": " + v.reason;
  }
  if (!reason.empty()) {
    ++rejected_reports_;
    host_.log().warn("FaultReport " + std::to_string(report.report_id) + " from " + report.header.source + " rejected: " + reason);
    return;
  }
  if (*set != faults_) {
    faults_ = *set;
    std::string text;
    for (int i = 0; i < faults_.count; ++i) {
      const ActuatorFault& f = faults_.faults[i];
      text += std::string(i ? ", " : "") + vehicle_.actuators[f.actuator].name + " " + fault_kind_name(f.kind) + " " +
              std::to_string(f.value);
    }
    host_.log().info("fault set from " + std::string(report.header.source) + ": " + (text.empty() ? "healthy" : text));
  }
}

void AllocatorNode::apply_reports_before(uint64_t step) {
  waiting_reports_.apply_before(step, [this](const vtol_msg_FaultReport& r) { on_fault_report(r); });
}

void AllocatorNode::publish(uint64_t step, int64_t stamp_ns) {
  const AllocationResult& r = allocator_.last();
  vtol_msg_ActuatorCommand cmd{};
  bus::stamp(cmd, step, stamp_ns, host_.options().id);
  cmd.count = kActuatorCount;
  for (int i = 0; i < kActuatorCount; ++i) cmd.command[i] = r.command[i];
  command_writer_.write(cmd);

  vtol_msg_AllocationStatus st{};
  bus::stamp(st, step, stamp_ns, host_.options().id);
  std::snprintf(st.solver, sizeof st.solver, "%s", solver_name(r.status.solver));
  st.outcome = static_cast<vtol_msg_SolverOutcome>(r.status.outcome);
  st.solve_time_us = r.status.solve_time_us;
  st.iterations = r.status.iterations;
  for (int i = 0; i < 6; ++i) {
    st.desired_wrench[i] = r.status.desired_wrench[i];
    st.achieved_wrench[i] = r.status.achieved_wrench[i];
  }
  st.residual_norm = r.status.residual_norm;
  st.active_bounds_mask = r.status.active_bounds_mask;
  st.failed_mask = r.status.failed_mask;
  st.deadline_misses = r.status.deadline_misses;
  status_writer_.write(st);
}

bus::ComponentHealth AllocatorNode::health() const {
  const AllocationStatus& a = allocator_.last().status;
  bus::ComponentHealth h;
  h.rejected_samples = a.rejected_requests + rejected_reports_;
  h.deadline_misses = a.deadline_misses;
  h.degraded = h.rejected_samples > 0;
  h.message = std::string(solver_name(a.solver)) + ", " + std::to_string(faults_.count) + " faults, " +
              std::to_string(rejected_reports_) + " fault reports rejected";
  return h;
}

void AllocatorNode::resume_if_restarted(double time_s) {
  const std::optional<AllocatorState> state = kept_.take(time_s, host_.log(), "starting from the trim");
  if (!state) return;
  allocator_.resume_from(state->command);
  faults_ = state->faults;
  host_.log().info("restarted: continuing from the command and the fault set (" + std::to_string(faults_.count) +
                   " fault(s)) of t=" + std::to_string(state->time_s) + " s kept in " + kept_.path());
}

void AllocatorNode::step(const bus::StepContext& ctx) {
  const double time_s = static_cast<double>(ctx.stamp_ns) * 1e-9;
  if (!allocator_.started()) resume_if_restarted(time_s);
  apply_reports_before(ctx.step);
  const AllocationRequest request = request_of(*wrench_.at(ctx.step));
  allocator_.step(request.desired_wrench_body, request.phase, request.tilt_trim_rad, sensing::from_message(*sensors_.at(ctx.step)),
                  faults_);
  publish(ctx.step, ctx.stamp_ns);
  // After publishing: the plant is already integrating this step while the file is written.
  if (kept_.enabled()) kept_.write(to_yaml(AllocatorState{time_s, allocator_.last_command(), faults_}, vehicle_));
}

int AllocatorNode::finish() {
  const AllocationStatus& a = allocator_.last().status;
  host_.log().info("deadline misses " + std::to_string(a.deadline_misses) + ", rejected requests " +
                   std::to_string(a.rejected_requests) + ", rejected fault reports " + std::to_string(rejected_reports_));
  host_.log().info("FaultReports heard by source: " + report_sources_.text());
  return 0;
}

}  // namespace vtol::allocation
