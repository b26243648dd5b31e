#include "controller_node.hpp"

#include "sensing_messages.hpp"
#include "vtol/common/command_in_force.hpp"
#include "vtol/common/control_setpoint_message.hpp"
#include "vtol/common/message_arrays.hpp"
#include "vtol/control/sensor_estimate.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>

namespace vtol::control {


void to_message(const WrenchSetpoint& w, vtol_msg_WrenchSetpoint& out) {
  out.phase = static_cast<vtol_msg_FlightPhase>(w.phase);
  detail::put3(w.force_body_n, out.force_body_n);
  detail::put3(w.moment_body_nm, out.moment_body_nm);
  out.tilt_trim_rad = w.tilt_trim_rad;
}

ControllerNode::ControllerNode(bus::Participant& participant, std::unique_ptr<FlightController> controller,
                               bus::HostOptions options, bool allocation_feedback, std::string progress_file)
    : controller_(std::move(controller)),
      host_(participant, std::move(options)),
      sensors_(host_.trigger<vtol_msg_SensorData>("SensorData")),
      wrench_writer_(participant, "WrenchSetpoint"),
      setpoint_writer_(participant, "ControlSetpoint"),
      allocation_feedback_(allocation_feedback),
      kept_(std::move(progress_file), [this](const ConfigNode& root) {
        root.allow_only({"mission", "memory"});
        Progress p{parse_mission_progress(root["mission"], controller_->mission().mission().waypoints.size()),
                   parse_controller_memory(root["memory"])};
        p.time_s = p.mission.time_s;
        return p;
      }) {
  if (allocation_feedback_) {
    // Applied as it arrives: the allocation of step k-1 applies to step k. In lockstep step k
    // waits for it, so a run does not depend on which sample the network delivers first.
    auto& status = host_.input<vtol_msg_AllocationStatus>(
        "AllocationStatus", [this](const vtol_msg_AllocationStatus& a) {
          on_allocation_status(a);
          return true;  // held even when unusable: it still releases the next step
        });
    host_.join(status, -1, bus::Await::kLockstepOnly);
  }
  host_.log().info("mission of " + std::to_string(controller_->mission().mission().waypoints.size()) + " waypoints");
}

void ControllerNode::on_allocation_status(const vtol_msg_AllocationStatus& status) {
  Eigen::Vector3d unallocated_body_nm;
  for (int i = 0; i < 3; ++i) unallocated_body_nm[i] = status.desired_wrench[3 + i] - status.achieved_wrench[3 + i];
  if (!unallocated_body_nm.allFinite()) {
    ++rejected_feedback_;
    host_.log().warn("AllocationStatus of step " + std::to_string(status.header.step) +
                     " has a non-finite wrench; keeping the previous saturation feedback (" + std::to_string(rejected_feedback_) +
                     " rejected so far)");
    return;
  }
  controller_->set_unallocated_moment(unallocated_body_nm);
}

void ControllerNode::publish(uint64_t step, int64_t stamp_ns) {
  const ControllerOutput& out = controller_->output();
  const std::string& id = host_.options().id;
  vtol_msg_WrenchSetpoint w{};
  bus::stamp(w, step, stamp_ns, id);
  to_message(out.wrench, w);
  vtol_msg_ControlSetpoint c{};
  bus::stamp(c, step, stamp_ns, id);
  vtol::to_message(out.setpoint, c);
  wrench_writer_.write(w);
  setpoint_writer_.write(c);
}

bus::ComponentHealth ControllerNode::health() const {
  const ControllerStatus& st = controller_->status();
  bus::ComponentHealth h;
  h.degraded = st.consecutive_rejections > 0;
  h.rejected_samples = st.samples_rejected + rejected_feedback_;
  h.message = std::string("phase ") + to_string(st.phase) + ", waypoint " + std::to_string(st.waypoint_index) +
              (st.mission_complete ? ", mission complete" : "");
  return h;
}

void ControllerNode::resume_if_restarted(double time_s) {
  const std::optional<Progress> kept = kept_.take(time_s, host_.log(), "the mission starts from its first waypoint");
  if (!kept) return;
  const MissionProgress& p = kept->mission;
  controller_->resume_mission(p);
  controller_->restore_memory(kept->memory, time_s - p.time_s);
  host_.log().info("restarted: mission resumed from " + kept_.path() + " of t=" + std::to_string(p.time_s) + " s: waypoint " +
                   std::to_string(p.waypoint_index) + (p.active ? " active" : " approaching") + ", timer " + std::to_string(p.timer_s) +
                   " s" + (p.complete ? ", complete" : "") + "; its integrators and navigation estimate taken over");
}

namespace {
// A flat YAML map as the value of a key: every line two spaces in.
std::string indented(const std::string& yaml) {
  std::string out;
  std::size_t start = 0;
  while (start < yaml.size()) {
    const std::size_t end = yaml.find('\n', start);
    const std::size_t stop = end == std::string::npos ? yaml.size() : end + 1;
    out += "  " + yaml.substr(start, stop - start);
    start = stop;
  }
  return out;
}
}  // namespace

void ControllerNode::keep_progress(double time_s) {
  if (!kept_.enabled()) return;
  kept_.write("mission:\n" + indented(to_yaml(controller_->mission().progress(time_s))) + "memory:\n" +
                                       indented(to_yaml(controller_->memory())));
}

void ControllerNode::step(const bus::StepContext& ctx) {
  const double time_s = static_cast<double>(ctx.stamp_ns) * 1e-9;
  resume_if_restarted(time_s);
  const vtol_msg_SensorData& data = *sensors_.at(ctx.step);
  SensorEstimate estimate = estimate_from(sensing::from_message(data));
  // Our commands computed before this sample and not yet in force when it was taken (the
  // command of step k-1 is in force over the period before sample k: none in lockstep).
  const std::optional<std::uint64_t> applied = bus::applied_command_step(data);
  if (applied && *applied < ctx.step) estimate.commands_in_flight = static_cast<int>(std::min<std::uint64_t>(ctx.step - *applied - 1, 1000));
  controller_->step(estimate);
  const ControllerStatus& st = controller_->status();
  if (st.samples_rejected > rejected_reported_) {
    rejected_reported_ = st.samples_rejected;
    host_.log().warn("sensor sample of step " + std::to_string(ctx.step) + " rejected; holding the last good output (" +
                     std::to_string(st.samples_rejected) + " rejected so far)");
  }
  publish(ctx.step, ctx.stamp_ns);
  keep_progress(time_s);
}

int ControllerNode::finish() {
  const ControllerStatus& st = controller_->status();
  host_.log().info(std::to_string(st.samples_accepted) + " samples accepted, " + std::to_string(st.samples_rejected) +
                   " rejected; phase " + to_string(st.phase) +
                   (allocation_feedback_ ? "; " + std::to_string(rejected_feedback_) + " allocation statuses rejected" : ""));
  return 0;
}

}  // namespace vtol::control
