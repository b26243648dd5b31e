#include "controller_node.hpp"

#include <cstring>

#include "vtol/common/shutdown.hpp"

namespace vtol::control {

static_assert(static_cast<int>(FlightPhase::kGround) == vtol_msg_PHASE_GROUND);
static_assert(static_cast<int>(FlightPhase::kMultirotor) == vtol_msg_PHASE_MULTIROTOR);
static_assert(static_cast<int>(FlightPhase::kTransitionToFixedWing) == vtol_msg_PHASE_TRANSITION_TO_FW);
static_assert(static_cast<int>(FlightPhase::kFixedWing) == vtol_msg_PHASE_FIXED_WING);
static_assert(static_cast<int>(FlightPhase::kTransitionToMultirotor) == vtol_msg_PHASE_TRANSITION_TO_MC);
static_assert(static_cast<int>(FlightPhase::kLanding) == vtol_msg_PHASE_LANDING);

namespace {
template <int N>
Eigen::Matrix<double, N, 1> vec(const double (&a)[N]) {
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) v[i] = a[i];
  return v;
}
template <typename V, int N>
void copy(const V& v, double (&a)[N]) {
  for (int i = 0; i < N; ++i) a[i] = v[i];
}
}  // namespace

SensorEstimate to_estimate(const vtol_msg_SensorData& s) {
  SensorEstimate e;
  e.accel_body_mps2 = vec(s.accel_body_mps2);
  e.gyro_body_radps = vec(s.gyro_body_radps);
  e.attitude_q_wxyz = vec(s.attitude_q_wxyz);
  e.euler_rpy_rad = vec(s.euler_rpy_rad);
  e.airspeed_valid = s.airspeed_valid;
  e.airspeed_mps = s.airspeed_mps;
  e.gnss_valid = s.gnss_valid;
  e.position_ned_m = vec(s.position_ned_m);
  e.velocity_ned_mps = vec(s.velocity_ned_mps);
  return e;
}

void to_message(const WrenchSetpoint& w, vtol_msg_WrenchSetpoint& out) {
  out.phase = static_cast<vtol_msg_FlightPhase>(w.phase);
  copy(w.force_body_n, out.force_body_n);
  copy(w.moment_body_nm, out.moment_body_nm);
  out.tilt_trim_rad = w.tilt_trim_rad;
}

void to_message(const ControlSetpoint& c, vtol_msg_ControlSetpoint& out) {
  out.phase = static_cast<vtol_msg_FlightPhase>(c.phase);
  copy(c.position_ned_m, out.position_ned_m);
  copy(c.velocity_ned_mps, out.velocity_ned_mps);
  copy(c.euler_rpy_rad, out.euler_rpy_rad);
  copy(c.body_rate_radps, out.body_rate_radps);
  out.airspeed_mps = c.airspeed_mps;
  out.altitude_m = c.altitude_m;
}

ControllerNode::ControllerNode(bus::Participant& participant, std::unique_ptr<FlightController> controller,
                               ControllerNodeOptions options)
    : participant_(participant),
      controller_(std::move(controller)),
      options_(std::move(options)),
      log_(options_.id),
      sensors_(participant, "SensorData"),
      steps_(participant, "SimStep"),
      wrench_writer_(participant, "WrenchSetpoint"),
      setpoint_writer_(participant, "ControlSetpoint"),
      status_writer_(participant, "ComponentStatus") {
  if (options_.acknowledge_steps) ack_ = std::make_unique<bus::StepAcknowledger>(participant, options_.id);
  if (options_.allocation_feedback) {
    allocation_status_ = std::make_unique<bus::Reader<vtol_msg_AllocationStatus>>(participant, "AllocationStatus");
  }
}

void ControllerNode::on_allocation_status(const vtol_msg_AllocationStatus& status) {
  Eigen::Vector3d unallocated_body_nm;
  for (int i = 0; i < 3; ++i) unallocated_body_nm[i] = status.desired_wrench[3 + i] - status.achieved_wrench[3 + i];
  // The step counts as known even when its moment is unusable: waiting longer would stall
  // the lockstep, and the controller keeps the last good feedback.
  if (!have_feedback_ || status.header.step > feedback_step_) {
    have_feedback_ = true;
    feedback_step_ = status.header.step;
  }
  if (!unallocated_body_nm.allFinite()) {
    ++rejected_feedback_;
    log_.warn("AllocationStatus of step " + std::to_string(status.header.step) +
              " has a non-finite wrench; keeping the previous saturation feedback (" + std::to_string(rejected_feedback_) +
              " rejected so far)");
    return;
  }
  controller_->set_unallocated_moment(unallocated_body_nm);
}

bool ControllerNode::feedback_ready_for(uint64_t step) const {
  // Only the step right after the last one handled waits: in lockstep every step is that
  // step. Paced on the wall clock a step can be skipped (keep-last-1 samples), and the
  // allocator may then never answer the step waited for; the newer sample goes ahead.
  if (!allocation_status_ || !ack_ || !have_step_ || step != last_step_ + 1) return true;
  return have_feedback_ && feedback_step_ >= last_step_;
}

void ControllerNode::publish(uint64_t step, int64_t stamp_ns) {
  const ControllerOutput& out = controller_->output();
  vtol_msg_WrenchSetpoint w{};
  bus::stamp(w, step, stamp_ns, options_.id);
  to_message(out.wrench, w);
  vtol_msg_ControlSetpoint c{};
  bus::stamp(c, step, stamp_ns, options_.id);
  to_message(out.setpoint, c);
  wrench_writer_.write(w);
  setpoint_writer_.write(c);
}

void ControllerNode::publish_status(uint64_t step, int64_t stamp_ns, vtol_msg_ComponentState state) {
  const ControllerStatus& st = controller_->status();
  vtol_msg_ComponentStatus s{};
  bus::stamp(s, step, stamp_ns, options_.id);
  std::snprintf(s.component, sizeof s.component, "%s", options_.id.c_str());
  s.state = st.consecutive_rejections > 0 ? vtol_msg_COMPONENT_DEGRADED : state;
  s.rejected_samples = st.samples_rejected;
  std::snprintf(s.message, sizeof s.message, "phase %s, waypoint %d%s", to_string(st.phase), st.waypoint_index,
                st.mission_complete ? ", mission complete" : "");
  status_writer_.write(s);
}

void ControllerNode::on_sensor(const vtol_msg_SensorData& sample) {
  const uint64_t step = sample.header.step;
  if (have_step_ && step <= last_step_) {
    // The plant re-sent a step we already handled: answer again, do not step twice.
    if (step == last_step_) {
      publish(step, sample.header.stamp_ns);
      if (ack_) ack_->ack(step);
    }
    return;
  }
  if (!feedback_ready_for(step)) {
    waiting_sensor_ = sample;
    return;
  }
  waiting_sensor_.reset();
  controller_->step(to_estimate(sample));
  const ControllerStatus& st = controller_->status();
  if (st.samples_rejected > rejected_reported_) {
    rejected_reported_ = st.samples_rejected;
    log_.warn("sensor sample of step " + std::to_string(step) + " rejected; holding the last good output (" +
              std::to_string(st.samples_rejected) + " rejected so far)");
  }
  have_step_ = true;
  last_step_ = step;
  publish(step, sample.header.stamp_ns);
  const double t_s = static_cast<double>(sample.header.stamp_ns) * 1e-9;
  if (t_s - last_status_time_s_ >= options_.status_period_s) {
    last_status_time_s_ = t_s;
    publish_status(step, sample.header.stamp_ns, vtol_msg_COMPONENT_RUNNING);
  }
  if (ack_) ack_->ack(step);
}

int ControllerNode::run() {
  bus::WaitSet ws(participant_);
  ws.attach(sensors_);
  ws.attach(steps_);
  if (allocation_status_) ws.attach(*allocation_status_);
  std::printf("ready\n");
  std::fflush(stdout);
  log_.info("running; mission of " + std::to_string(controller_->mission().mission().waypoints.size()) + " waypoints");
  while (!ShutdownSignal::requested() && !final_step_done()) {
    ws.wait(0.5);
    // Feedback first: the allocation of step k-1 applies to step k.
    if (allocation_status_) {
      allocation_status_->take_each([&](const vtol_msg_AllocationStatus& a) { on_allocation_status(a); });
    }
    sensors_.take_each([&](const vtol_msg_SensorData& s) { on_sensor(s); });
    if (waiting_sensor_ && feedback_ready_for(waiting_sensor_->header.step)) on_sensor(*waiting_sensor_);
    steps_.take_each([&](const vtol_msg_SimStep& s) { note_final_step(s); });
  }
  publish_status(last_step_, 0, vtol_msg_COMPONENT_STOPPING);
  const ControllerStatus& st = controller_->status();
  log_.info("stopped at step " + std::to_string(last_step_) + "; " + std::to_string(st.samples_accepted) +
            " samples accepted, " + std::to_string(st.samples_rejected) + " rejected; phase " + to_string(st.phase) +
            (allocation_status_ ? "; " + std::to_string(rejected_feedback_) + " allocation statuses rejected" : ""));
  return 0;
}

}  // namespace vtol::control
