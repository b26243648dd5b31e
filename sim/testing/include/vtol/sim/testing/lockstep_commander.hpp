// A lockstep peer for the plant's tests and benchmarks: it stands in for the control chain
// (sensing -> controller -> allocator), writes an ActuatorCommand for each step the plant
// announces and acknowledges the step, and keeps the truth it saw.
//
// Not a controller: the command is whatever the caller passes (a trim, a NaN to be
// rejected). VehicleState and ActuatorState are best effort, so a kept sample may be
// missing; each carries its step.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "vtol/common/endpoint.hpp"
#include "vtol/common/lockstep.hpp"
#include "vtol/common/waitset.hpp"

namespace vtol::sim::testing {

class LockstepCommander {
 public:
  // `keep_truth` false: truth samples are taken and dropped (benchmarks).
  explicit LockstepCommander(bus::Participant& participant, std::string component = "commander", bool keep_truth = true);

  // Waits until the plant's SimStep, VehicleState and ActuatorState writers are matched,
  // then makes the StepAck writer: the plant waits for that writer before step 0, so by
  // then this peer hears the plant. False on timeout.
  bool wait_for_plant(double timeout_s);

  struct Step {
    std::uint64_t step = 0;
    bool final_step = false;
    bool repeated = false;   // the plant re-sent a step already announced
  };
  // The next SimStep; nullopt on timeout or shutdown.
  std::optional<Step> next_step(double timeout_s);

  // ActuatorCommand for `step` (header.source = the component name), then StepAck `step`.
  void command_and_ack(std::uint64_t step, const std::vector<double>& values);
  void write_command(std::uint64_t step, const std::vector<double>& values);
  void ack(std::uint64_t step);

  // Takes truth samples that have arrived; next_step does this too.
  void drain_truth();
  const std::vector<vtol_msg_VehicleState>& vehicle_states() const { return vehicle_states_; }
  const std::vector<vtol_msg_ActuatorState>& actuator_states() const { return actuator_states_; }
  const std::string& component() const { return component_; }

 private:
  bus::Participant& participant_;
  std::string component_;
  bool keep_truth_;
  bus::Reader<vtol_msg_SimStep> sim_step_;
  bus::Reader<vtol_msg_VehicleState> vehicle_state_;
  bus::Reader<vtol_msg_ActuatorState> actuator_state_;
  bus::Writer<vtol_msg_ActuatorCommand> command_;
  std::optional<bus::StepAcknowledger> ack_;
  bus::WaitSet waitset_;
  std::optional<std::uint64_t> last_step_;
  std::vector<vtol_msg_VehicleState> vehicle_states_;
  std::vector<vtol_msg_ActuatorState> actuator_states_;
  vtol_msg_ActuatorCommand command_msg_{};
};

}  // namespace vtol::sim::testing
