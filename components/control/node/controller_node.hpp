// The flight controller bound to its topics. Data-triggered: each SensorData of a new step k
// is converted at the edge, fed to FlightController::step, and WrenchSetpoint k and
// ControlSetpoint k are written, then k is acknowledged (lockstep). A repeated step (the
// plant re-sends after a lost handshake) re-publishes the outputs of k without stepping the
// controller again. Stops on SimStep.final_step or SIGTERM.
//
// Saturation feedback (option allocation_feedback): the moment the allocator could not
// deliver (AllocationStatus desired minus achieved) reaches the controller before its next
// step, as in the in-process loop (vtol/scenario/closed_loop.hpp). In lockstep, step k waits
// for AllocationStatus k-1, so a run does not depend on which of the two samples the network
// delivers first; without lockstep, and whenever a step was skipped (realtime pacing), the
// newest status is used and nothing waits. A status with a non-finite
// moment is not applied (the controller keeps the previous one) and is counted.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "vtol/common/lockstep.hpp"
#include "vtol/common/log.hpp"
#include "vtol/control/flight_controller.hpp"

namespace vtol::control {

struct ControllerNodeOptions {
  std::string id = "controller";        // header.source and the lockstep component name
  bool acknowledge_steps = true;        // take part in the lockstep handshake
  double status_period_s = 1.0;         // ComponentStatus period, simulation time
  bool allocation_feedback = false;     // use AllocationStatus as saturation feedback
};

class ControllerNode {
 public:
  ControllerNode(bus::Participant& participant, std::unique_ptr<FlightController> controller,
                 ControllerNodeOptions options);
  // Runs until the final step or a shutdown request. Returns the exit code.
  int run();

 private:
  void note_final_step(const vtol_msg_SimStep& s) { final_step_.note(s); }
  bool final_step_done() const { return final_step_.done(have_step_, last_step_); }

  void on_sensor(const vtol_msg_SensorData& sample);
  void on_allocation_status(const vtol_msg_AllocationStatus& status);
  // Lockstep with feedback: a new step may run once the allocation of the step before it is known.
  bool feedback_ready_for(uint64_t step) const;
  void publish(uint64_t step, int64_t stamp_ns);
  void publish_status(uint64_t step, int64_t stamp_ns, vtol_msg_ComponentState state);

  bus::Participant& participant_;
  std::unique_ptr<FlightController> controller_;
  ControllerNodeOptions options_;
  Log log_;
  bus::Reader<vtol_msg_SensorData> sensors_;
  bus::Reader<vtol_msg_SimStep> steps_;
  std::unique_ptr<bus::Reader<vtol_msg_AllocationStatus>> allocation_status_;
  bus::Writer<vtol_msg_WrenchSetpoint> wrench_writer_;
  bus::Writer<vtol_msg_ControlSetpoint> setpoint_writer_;
  bus::Writer<vtol_msg_ComponentStatus> status_writer_;
  std::unique_ptr<bus::StepAcknowledger> ack_;
  bool have_step_ = false;
  uint64_t last_step_ = 0;
  uint64_t rejected_reported_ = 0;
  double last_status_time_s_ = -1e9;
  bus::FinalStepWatch final_step_;
  bool have_feedback_ = false;
  uint64_t feedback_step_ = 0;            // step of the newest AllocationStatus applied
  uint64_t rejected_feedback_ = 0;
  std::optional<vtol_msg_SensorData> waiting_sensor_;  // a new step waiting for its feedback
};

// Edge conversions (public for tests).
SensorEstimate to_estimate(const vtol_msg_SensorData& s);
void to_message(const WrenchSetpoint& w, vtol_msg_WrenchSetpoint& out);
void to_message(const ControlSetpoint& c, vtol_msg_ControlSetpoint& out);

}  // namespace vtol::control
