#include "allocator_node.hpp"

#include <cmath>
#include <cstring>

#include "vtol/common/shutdown.hpp"

namespace vtol::allocation {

static_assert(static_cast<int>(FlightPhase::kGround) == vtol_msg_PHASE_GROUND);
static_assert(static_cast<int>(FlightPhase::kLanding) == vtol_msg_PHASE_LANDING);
static_assert(static_cast<int>(FaultKind::kLoss) == vtol_msg_FAULT_LOSS);
static_assert(static_cast<int>(FaultKind::kLock) == vtol_msg_FAULT_LOCK);
static_assert(static_cast<int>(SolveOutcome::kDeadline) == vtol_msg_SOLVE_DEADLINE);
static_assert(kActuatorCount <= vtol_msg_MAX_ACTUATORS);
static_assert(kMaxFaults == vtol_msg_MAX_FAULTS);

AllocatorNode::AllocatorNode(bus::Participant& participant, const vehicle::VehicleDescription& vehicle,
                             const AllocationConfig& config, SolverKind solver, AllocatorNodeOptions options)
    : participant_(participant),
      vehicle_(vehicle),
      options_(std::move(options)),
      log_(options_.id),
      allocator_(vehicle, config, clock_, solver),
      wrench_reader_(participant, "WrenchSetpoint"),
      sensor_reader_(participant, "SensorData"),
      fault_reader_(participant, "FaultReport"),
      step_reader_(participant, "SimStep"),
      command_writer_(participant, "ActuatorCommand"),
      status_writer_(participant, "AllocationStatus"),
      component_writer_(participant, "ComponentStatus") {
  if (options_.acknowledge_steps) ack_ = std::make_unique<bus::StepAcknowledger>(participant, options_.id);
}

std::optional<FaultSet> AllocatorNode::to_fault_set(const vtol_msg_FaultReport& report, std::string& reason) {
  if (report.count < 0 || report.count > vtol_msg_MAX_FAULTS) {
    reason = "fault count " + std::to_string(report.count) + " outside 0.." + std::to_string(vtol_msg_MAX_FAULTS);
    return std::nullopt;
  }
  FaultSet set;
  for (int i = 0; i < report.count; ++i) {
    const vtol_msg_ActuatorFault& f = report.faults[i];
    if (f.kind != vtol_msg_FAULT_NONE && f.kind != vtol_msg_FAULT_LOSS && f.kind != vtol_msg_FAULT_LOCK) {
      reason = "fault " + std::to_string(i) + " has unknown kind " + std::to_string(static_cast<int>(f.kind));
      return std::nullopt;
    }
    if (!std::isfinite(f.value)) {
      reason = "fault " + std::to_string(i) + " has a non-finite value";
      return std::nullopt;
    }
    if (f.kind == vtol_msg_FAULT_NONE) continue;
    set.add({f.actuator, static_cast<FaultKind>(f.kind), f.value});
  }
  return set;
}

ActuatorFeedback AllocatorNode::feedback_of(const vtol_msg_SensorData& s) {
  ActuatorFeedback f;
  for (int i = 0; i < kActuatorCount; ++i) {
    f.valid[static_cast<std::size_t>(i)] = s.actuator_feedback_valid[i];
    f.value[i] = s.actuator_feedback[i];
  }
  return f;
}

MeasuredAir AllocatorNode::air_of(const vtol_msg_SensorData& s) {
  MeasuredAir air;
  air.airspeed_valid = s.airspeed_valid;
  air.airspeed_mps = s.airspeed_mps;
  air.ground_speed_mps = std::sqrt(s.velocity_ned_mps[0] * s.velocity_ned_mps[0] + s.velocity_ned_mps[1] * s.velocity_ned_mps[1] +
                                   s.velocity_ned_mps[2] * s.velocity_ned_mps[2]);
  return air;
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
    log_.warn("FaultReport " + std::to_string(report.report_id) + " from " + report.header.source + " rejected: " + reason);
    return;
  }
  if (*set != faults_) {
    faults_ = *set;
    std::string text;
    for (int i = 0; i < faults_.count; ++i) {
      const ActuatorFault& f = faults_.faults[i];
      text += std::string(i ? ", " : "") + vehicle_.actuators[f.actuator].name + (f.kind == FaultKind::kLoss ? " loss " : " lock ") +
              std::to_string(f.value);
    }
    log_.info("fault set from " + std::string(report.header.source) + ": " + (text.empty() ? "healthy" : text));
  }
}

void AllocatorNode::apply_reports_before(uint64_t step) {
  while (!waiting_reports_.empty() && waiting_reports_.front().header.step < step) {
    on_fault_report(waiting_reports_.front());
    waiting_reports_.pop_front();
  }
}

void AllocatorNode::publish(uint64_t step, int64_t stamp_ns) {
  const AllocationResult& r = last_;
  vtol_msg_ActuatorCommand cmd{};
  bus::stamp(cmd, step, stamp_ns, options_.id);
  cmd.count = kActuatorCount;
  for (int i = 0; i < kActuatorCount; ++i) cmd.command[i] = r.command[i];
  command_writer_.write(cmd);

  vtol_msg_AllocationStatus st{};
  bus::stamp(st, step, stamp_ns, options_.id);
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

void AllocatorNode::publish_component_status(uint64_t step, int64_t stamp_ns, vtol_msg_ComponentState state) {
  const AllocationStatus& a = last_.status;
  vtol_msg_ComponentStatus s{};
  bus::stamp(s, step, stamp_ns, options_.id);
  std::snprintf(s.component, sizeof s.component, "%s", options_.id.c_str());
  s.state = (a.rejected_requests > 0 || rejected_reports_ > 0) && state == vtol_msg_COMPONENT_RUNNING ? vtol_msg_COMPONENT_DEGRADED
                                                                                                    : state;
  s.rejected_samples = a.rejected_requests + rejected_reports_;
  s.deadline_misses = a.deadline_misses;
  std::snprintf(s.message, sizeof s.message, "%s, %d faults, %llu fault reports rejected", solver_name(a.solver),
                faults_.count, static_cast<unsigned long long>(rejected_reports_));
  component_writer_.write(s);
}

void AllocatorNode::try_solve() {
  if (!pending_wrench_ || !pending_sensors_) return;
  const uint64_t step = pending_wrench_->header.step;
  if (pending_sensors_->header.step != step) {
    // Inputs of different steps: keep the newer of each and wait for its partner.
    return;
  }
  const int64_t stamp_ns = pending_wrench_->header.stamp_ns;
  if (have_step_ && step <= last_step_) {
    if (step == last_step_) {
      publish(step, stamp_ns);
      if (ack_) ack_->ack(step);
    }
    pending_wrench_.reset();
    pending_sensors_.reset();
    return;
  }
  apply_reports_before(step);
  AllocationRequest request;
  const vtol_msg_WrenchSetpoint& w = *pending_wrench_;
  for (int i = 0; i < 3; ++i) {
    request.desired_wrench_body[i] = w.force_body_n[i];
    request.desired_wrench_body[3 + i] = w.moment_body_nm[i];
  }
  request.phase = static_cast<FlightPhase>(w.phase);
  request.tilt_trim_rad = w.tilt_trim_rad;
  const ActuatorFeedback feedback = feedback_of(*pending_sensors_);
  // Without history (the run's first step, or a restart) the actuators are where their
  // feedback says, else at trim: not at zero, which in cruise would command the tilts upright.
  const ActuatorVector previous =
      have_step_ ? last_.command
                 : startup_command(vehicle_, allocator_.config(), request.phase, request.tilt_trim_rad, feedback);
  request.operating_point =
      measured_operating_point(vehicle_, allocator_.model(), feedback, air_of(*pending_sensors_), previous);
  last_ = allocator_.allocate(request, faults_);
  have_step_ = true;
  last_step_ = step;
  publish(step, stamp_ns);
  const double t_s = static_cast<double>(stamp_ns) * 1e-9;
  if (t_s - last_status_time_s_ >= options_.status_period_s) {
    last_status_time_s_ = t_s;
    publish_component_status(step, stamp_ns, vtol_msg_COMPONENT_RUNNING);
  }
  if (ack_) ack_->ack(step);
  pending_wrench_.reset();
  pending_sensors_.reset();
}

int AllocatorNode::run() {
  bus::WaitSet ws(participant_);
  ws.attach(wrench_reader_);
  ws.attach(sensor_reader_);
  ws.attach(fault_reader_);
  ws.attach(step_reader_);
  std::printf("ready\n");
  std::fflush(stdout);
  log_.info(std::string("running with solver ") + solver_name(allocator_.solver_kind()));
  while (!ShutdownSignal::requested() && !final_step_done()) {
    ws.wait(0.5);
    fault_reader_.take_each([&](const vtol_msg_FaultReport& r) { waiting_reports_.push_back(r); });
    sensor_reader_.take_each([&](const vtol_msg_SensorData& s) {
      if (!pending_sensors_ || s.header.step >= pending_sensors_->header.step) pending_sensors_ = s;
    });
    wrench_reader_.take_each([&](const vtol_msg_WrenchSetpoint& w) {
      if (!pending_wrench_ || w.header.step >= pending_wrench_->header.step) pending_wrench_ = w;
    });
    try_solve();
    step_reader_.take_each([&](const vtol_msg_SimStep& s) { note_final_step(s); });
  }
  publish_component_status(last_step_, 0, vtol_msg_COMPONENT_STOPPING);
  const AllocationStatus& a = last_.status;
  log_.info("stopped at step " + std::to_string(last_step_) + "; deadline misses " + std::to_string(a.deadline_misses) +
            ", rejected requests " + std::to_string(a.rejected_requests) + ", rejected fault reports " +
            std::to_string(rejected_reports_));
  return 0;
}

}  // namespace vtol::allocation
