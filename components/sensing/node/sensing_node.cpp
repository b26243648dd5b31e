#include "sensing_node.hpp"

#include <cinttypes>
#include <cstdio>

#include "sensing_messages.hpp"
#include "truth_messages.hpp"
#include "vtol/common/actuator_command_check.hpp"
#include "vtol/common/command_in_force.hpp"
#include "vtol/common/control_setpoint_message.hpp"
#include "vtol/common/signal_frame_message.hpp"

namespace vtol::sensing {

SensingNode::SensingNode(bus::Participant& participant, const SensorConfig& config, const vehicle::VehicleDescription& vehicle,
                         bus::HostOptions options, bool expect_setpoints, bool expect_commands)
    : host_(participant, std::move(options)),
      model_(config, vehicle),
      vehicle_state_(host_.trigger<vtol_msg_VehicleState>("VehicleState")),
      actuator_state_(host_.input<vtol_msg_ActuatorState>("ActuatorState")),
      commands_(host_.input<vtol_msg_ActuatorCommand>(
          "ActuatorCommand", [this](const vtol_msg_ActuatorCommand& c) { return on_command(c); }, "command_every")),
      sensor_data_(participant, "SensorData"),
      signal_frame_(participant, "SignalFrame"),
      actuators_(commanded_actuators_of(vehicle)) {
  host_.join(actuator_state_, 0, bus::Await::kAlways);
  // Setpoints pair the signals whenever they come; with expect_setpoints step k also waits for
  // k-1's, in lockstep only. In realtime that wait is a round trip to the controller within one
  // control period: across a link of a few ms each way (deploy/run.sh --partition) it missed
  // every other step, halving the control rate; the newest setpoint held pairs the signals.
  auto& setpoints =
      host_.input<vtol_msg_ControlSetpoint>("ControlSetpoint", [this](const vtol_msg_ControlSetpoint& s) { return on_setpoint(s); });
  if (expect_setpoints) host_.join(setpoints, -1, bus::Await::kLockstepOnly);
  // The command of step k-1 is the one the plant applied to reach step k: in lockstep it has
  // been written before the truth of k, so waiting for it costs no round trip.
  if (expect_commands) host_.join(commands_, -1, bus::Await::kLockstepOnly);
}

bool SensingNode::on_command(const vtol_msg_ActuatorCommand& c) {
  const std::optional<std::string> mismatch = actuator_count_mismatch(c, static_cast<int>(actuators_.names.size()));
  if (!mismatch) return true;
  ++rejected_commands_;
  if (rejected_commands_ <= 10) host_.log().warn(*mismatch + ": rejected, the last good one held");
  return false;  // not held: it releases no step (a stray writer's step must not stand for the allocator's)
}

bool SensingNode::on_setpoint(const vtol_msg_ControlSetpoint& s) {
  if (auto sp = vtol::from_message(s)) {
    commanded_ = sp;
  } else {
    ++rejected_setpoints_;
    host_.log().warn("ControlSetpoint of step " + std::to_string(s.header.step) +
                     " rejected: non-finite value, attitude outside its range or unknown phase");
  }
  return true;  // held either way: it still releases the next step, which keeps the last good setpoint
}

void SensingNode::step(const bus::StepContext& ctx) {
  const std::uint64_t rejected_before = model_.rejected_inputs();
  const vtol_msg_ActuatorState& actuator_truth = *actuator_state_.at(ctx.step);
  const SensorSample& sample = model_.update(plant::from_message(*vehicle_state_.at(ctx.step)), plant::from_message(actuator_truth));
  const bool rejected = model_.rejected_inputs() > rejected_before;
  if (rejected && truth_rejected_logged_++ < 10) {
    host_.log().warn("truth of step " + std::to_string(ctx.step) +
                     " rejected (non-finite or wrong actuator count): holding the last good sample");
  }
  // Acknowledged even without an output: a plant with nothing valid to measure must not stall here.
  if (rejected && !have_output_) return;
  const vtol_msg_ActuatorCommand* in_force = bus::command_in_force(commands_, bus::applied_command_step(actuator_truth), ctx.step);
  if (in_force != nullptr) actuators_.command.assign(in_force->command, in_force->command + in_force->count);
  write_signal_frame(commanded_ ? &*commanded_ : nullptr, sample, frame_, &actuators_);
  frame_.stamp_ns = ctx.stamp_ns;  // the step's stamp, exactly
  const std::string& id = host_.options().id;
  to_message(sample, last_data_);
  last_data_.applied_command_known = actuator_truth.applied_command_known;
  last_data_.applied_command_step = actuator_truth.applied_command_step;
  bus::stamp(last_data_, ctx.step, ctx.stamp_ns, id);
  to_message(frame_, ctx.step, id, last_frame_);
  sensor_data_.write(last_data_);
  signal_frame_.write(last_frame_);
  have_output_ = true;
}

void SensingNode::resend(const bus::StepContext& ctx) {
  if (!have_output_ || last_data_.header.step != ctx.step) return;
  sensor_data_.write(last_data_);
  signal_frame_.write(last_frame_);
}

bus::ComponentHealth SensingNode::health() const {
  bus::ComponentHealth h;
  const std::uint64_t rejected_truth = model_.rejected_inputs();
  h.rejected_samples = rejected_truth + rejected_setpoints_ + rejected_commands_;
  h.deadline_misses = host_.counters().skipped;
  h.degraded = h.rejected_samples > 0;
  char text[200];
  std::snprintf(text, sizeof text, "rejected %" PRIu64 " truth, %" PRIu64 " setpoints, %" PRIu64 " commands; %" PRIu64 " steps skipped",
                rejected_truth, rejected_setpoints_, rejected_commands_, host_.counters().skipped);
  h.message = text;
  return h;
}

}  // namespace vtol::sensing
