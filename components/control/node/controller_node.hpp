// The flight controller bound to its topics. Data-triggered: each SensorData of a new step k
// is converted at the edge, fed to FlightController::step, and WrenchSetpoint k and
// ControlSetpoint k are written, then k is acknowledged (lockstep). A repeated step (the
// plant re-sends after a lost handshake) re-publishes the outputs of k without stepping the
// controller again. Stops on the final step (SimEnd) or SIGTERM.
//
// Saturation feedback (option allocation_feedback): the moment the allocator could not
// deliver (AllocationStatus desired minus achieved) reaches the controller before its next
// step, as in the in-process loop (vtol/scenario/closed_loop.hpp). In lockstep, step k waits
// for AllocationStatus k-1, so a run does not depend on which of the two samples the network
// delivers first; without lockstep, and whenever a step was skipped (realtime pacing), the
// newest status is used and nothing waits. A status with a non-finite
// moment is not applied (the controller keeps the previous one) and is counted.
//
// Mission progress (option progress_file): after every step the node writes where the
// mission is (MissionProgress) to that file, atomically (a temporary file renamed over it).
// A controller started with the file present (the supervisor restarted it) continues the
// mission from it at its first step, unless the file is from a later plant time than that
// step (an earlier run's: ignored, logged).
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "vtol/common/component_host.hpp"
#include "vtol/common/kept_state.hpp"
#include "vtol/control/flight_controller.hpp"

namespace vtol::control {

class ControllerNode final : public bus::StepComponent {
 public:
  // allocation_feedback: use AllocationStatus as saturation feedback (see above).
  // progress_file: where mission progress is kept across restarts ("" = nowhere).
  ControllerNode(bus::Participant& participant, std::unique_ptr<FlightController> controller, bus::HostOptions options,
                 bool allocation_feedback, std::string progress_file = "");
  // Runs until the final step or a shutdown request. Returns the exit code.
  int run() { return host_.run(*this); }

  void step(const bus::StepContext& ctx) override;
  void resend(const bus::StepContext& ctx) override { publish(ctx.step, ctx.stamp_ns); }
  bus::ComponentHealth health() const override;
  int finish() override;

 private:
  void on_allocation_status(const vtol_msg_AllocationStatus& status);
  void publish(uint64_t step, int64_t stamp_ns);
  void resume_if_restarted(double time_s);
  void keep_progress(double time_s);

  std::unique_ptr<FlightController> controller_;
  bus::ComponentHost host_;
  bus::StepInput<vtol_msg_SensorData>& sensors_;
  bus::Writer<vtol_msg_WrenchSetpoint> wrench_writer_;
  bus::Writer<vtol_msg_ControlSetpoint> setpoint_writer_;
  bool allocation_feedback_;
  uint64_t rejected_reported_ = 0;
  uint64_t rejected_feedback_ = 0;
  // Mission progress and what the controller has learnt, written after every step.
  struct Progress {
    MissionProgress mission;
    ControllerMemory memory;
    double time_s = 0.0;  // the mission's
  };
  KeptState<Progress> kept_;
};

// Edge conversions (public for tests); SensorData comes in through sensing's codec.
void to_message(const WrenchSetpoint& w, vtol_msg_WrenchSetpoint& out);

}  // namespace vtol::control
