// The fault identifier bound to its topics (see identifier_node.hpp).
#include "identifier_node.hpp"

#include <cmath>
#include <cstdio>

#include "vtol/common/shutdown.hpp"

namespace vtol::identification {

static_assert(static_cast<int>(FaultKind::kLoss) == vtol_msg_FAULT_LOSS);
static_assert(static_cast<int>(FaultKind::kLock) == vtol_msg_FAULT_LOCK);
static_assert(kActuatorCount <= vtol_msg_MAX_ACTUATORS);
static_assert(kMaxIdentifiedFaults == vtol_msg_MAX_FAULTS);

namespace {
Eigen::Vector3d vec3(const double (&a)[3]) { return Eigen::Vector3d(a[0], a[1], a[2]); }
}  // namespace

sensing::SensorSample to_sample(const vtol_msg_SensorData& m) {
  sensing::SensorSample s;
  s.physics_step = m.header.step;
  s.time_s = static_cast<double>(m.header.stamp_ns) * 1e-9;
  s.accel_body_mps2 = vec3(m.accel_body_mps2);
  s.gyro_body_radps = vec3(m.gyro_body_radps);
  s.attitude_body_to_ned = Eigen::Quaterniond(m.attitude_q_wxyz[0], m.attitude_q_wxyz[1], m.attitude_q_wxyz[2], m.attitude_q_wxyz[3]);
  s.euler_rpy_rad = vec3(m.euler_rpy_rad);
  s.airspeed_valid = m.airspeed_valid;
  s.airspeed_mps = m.airspeed_mps;
  s.gnss_valid = m.gnss_valid;
  s.position_ned_m = vec3(m.position_ned_m);
  s.velocity_ned_mps = vec3(m.velocity_ned_mps);
  // A count outside the bound marks no feedback valid rather than reading past the arrays.
  s.actuator_count = m.actuator_count >= 0 && m.actuator_count <= vtol_msg_MAX_ACTUATORS ? m.actuator_count : 0;
  for (int i = 0; i < s.actuator_count && i < sensing::kMaxActuators; ++i) {
    s.actuator_feedback_valid[static_cast<std::size_t>(i)] = m.actuator_feedback_valid[i];
    s.actuator_feedback[i] = m.actuator_feedback[i];
  }
  return s;
}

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
  }
}

IdentifierNode::IdentifierNode(bus::Participant& participant, const vehicle::VehicleDescription& vehicle,
                               const IdentificationConfig& config, double dt_s, IdentifierNodeOptions options)
    : participant_(participant),
      vehicle_(vehicle),
      options_(std::move(options)),
      log_(options_.id),
      model_(vehicle),
      identifier_(vehicle, config, dt_s),
      sensor_reader_(participant, "SensorData"),
      command_reader_(participant, "ActuatorCommand"),
      step_reader_(participant, "SimStep"),
      fault_writer_(participant, "FaultReport") {
  if (options_.acknowledge_steps) ack_ = std::make_unique<bus::StepAcknowledger>(participant, options_.id);
}

void IdentifierNode::on_command(const vtol_msg_ActuatorCommand& c) {
  if (c.count != kActuatorCount) {
    ++rejected_commands_;
    log_.warn("ActuatorCommand of step " + std::to_string(c.header.step) + " has " + std::to_string(c.count) +
              " actuators, expected " + std::to_string(kActuatorCount) + "; ignored");
    return;
  }
  auto& newest = commands_[1];
  if (newest && c.header.step <= newest->header.step) {
    if (c.header.step == newest->header.step) newest = c;  // a re-sent step
    return;
  }
  commands_[0] = newest;
  newest = c;
}

void IdentifierNode::publish_report(uint64_t step, int64_t stamp_ns) {
  const IdentifiedFaultSet& faults = identifier_.faults();
  if (faults.revision == published_revision_) return;
  published_revision_ = faults.revision;
  vtol_msg_FaultReport r{};
  bus::stamp(r, step, stamp_ns, options_.id);
  r.report_id = ++report_id_;
  to_message(faults, r);
  fault_writer_.write(r);
  std::string text;
  for (int i = 0; i < faults.count; ++i) {
    const IdentifiedFault& f = faults.faults[static_cast<std::size_t>(i)];
    char entry[160];
    std::snprintf(entry, sizeof entry, "%s%s %s %.4f (confidence %.2f, %s)", i ? "; " : "",
                  vehicle_.actuators[static_cast<std::size_t>(f.actuator)].name.c_str(), f.kind == FaultKind::kLoss ? "loss" : "lock",
                  f.value, f.confidence, f.evidence == Evidence::kFeedback ? "feedback" : "wrench residual");
    text += entry;
  }
  log_.info("FaultReport " + std::to_string(report_id_) + " at step " + std::to_string(step) + ": " + text);
}

// The command with exactly this step, if held.
static const vtol_msg_ActuatorCommand* command_of(const std::array<std::optional<vtol_msg_ActuatorCommand>, 2>& held, uint64_t step) {
  for (const auto& c : held) {
    if (c && c->header.step == step) return &*c;
  }
  return nullptr;
}

void IdentifierNode::try_step() {
  if (!pending_sensors_) return;
  const uint64_t step = pending_sensors_->header.step;
  const int64_t stamp_ns = pending_sensors_->header.stamp_ns;
  if (have_step_ && step <= last_step_) {
    if (step == last_step_ && ack_) ack_->ack(step);  // re-sent: answer again, do not feed twice
    pending_sensors_.reset();
    return;
  }
  // Lockstep: step k is released by ActuatorCommand k (see the header); realtime: at once.
  const vtol_msg_ActuatorCommand* release = command_of(commands_, step);
  if (ack_ && release == nullptr) return;
  if (!started_) {
    // The actuators start where the first sample's feedback says, the others where the
    // first command puts them (the plant's initial state is not on any topic); this sample
    // is not judged.
    const vtol_msg_ActuatorCommand* first = release != nullptr ? release : (commands_[1] ? &*commands_[1] : nullptr);
    if (first == nullptr) return;
    const sensing::SensorSample sample = to_sample(*pending_sensors_);
    ActuatorVector u;
    for (int i = 0; i < kActuatorCount; ++i) {
      const bool fed_back = sample.actuator_feedback_valid[static_cast<std::size_t>(i)] && std::isfinite(sample.actuator_feedback[i]);
      u[i] = fed_back ? sample.actuator_feedback[i] : first->command[i];
    }
    identifier_.reset(u);
    started_ = true;
  } else {
    const vtol_msg_ActuatorCommand* input = step > 0 ? command_of(commands_, step - 1) : nullptr;
    if (input == nullptr && !ack_ && commands_[1]) input = &*commands_[1];  // realtime: the newest
    if (input == nullptr) {
      if (ack_) log_.warn("no ActuatorCommand of step " + std::to_string(step - 1) + " for SensorData " + std::to_string(step));
    } else {
      const sensing::SensorSample sample = to_sample(*pending_sensors_);
      IdentifierInput in;
      in.sample = &sample;
      for (int i = 0; i < kActuatorCount; ++i) in.applied_command[i] = input->command[i];
      const double airspeed_mps = sample.airspeed_valid ? sample.airspeed_mps : sample.velocity_ned_mps.norm();
      in.dynamic_pressure_pa = model_.dynamic_pressure_pa(airspeed_mps);
      identifier_.update(in);
    }
  }
  have_step_ = true;
  last_step_ = step;
  publish_report(step, stamp_ns);
  if (ack_) ack_->ack(step);
  pending_sensors_.reset();
}

int IdentifierNode::run() {
  bus::WaitSet ws(participant_);
  ws.attach(sensor_reader_);
  ws.attach(command_reader_);
  ws.attach(step_reader_);
  std::printf("ready\n");
  std::fflush(stdout);
  log_.info("running");
  while (!ShutdownSignal::requested() && !final_step_.done(have_step_, last_step_)) {
    ws.wait(0.5);
    command_reader_.take_each([&](const vtol_msg_ActuatorCommand& c) { on_command(c); });
    sensor_reader_.take_each([&](const vtol_msg_SensorData& s) {
      if (!pending_sensors_ || s.header.step >= pending_sensors_->header.step) pending_sensors_ = s;
    });
    try_step();
    step_reader_.take_each([&](const vtol_msg_SimStep& s) { final_step_.note(s); });
  }
  const IdentifierDiagnostics& d = identifier_.diagnostics();
  log_.info("stopped at step " + std::to_string(last_step_) + "; " + std::to_string(identifier_.faults().count) +
            " fault(s) identified, " + std::to_string(report_id_) + " report(s), " + std::to_string(d.triggers) +
            " residual trigger(s), " + std::to_string(d.dropped_fits) + " dropped, " + std::to_string(d.rejected_samples) +
            " rejected sample(s), " + std::to_string(rejected_commands_) + " rejected command(s)");
  return 0;
}

}  // namespace vtol::identification
