// The sensing node: the sensor suite (SensorModel) and the signal pairing on the component
// host.
//
//   VehicleState k + ActuatorState k (+ ControlSetpoint k-1, ActuatorCommand k-1)
//                                                    ->  SensorData k, SignalFrame k, StepAck k
// A step is computed once, when the plant's truth of that step is complete and, with
// `expect_setpoints`, the controller's setpoint of the step before has arrived (not needed
// at the first step); with `expect_commands` also the allocator's ActuatorCommand of the step
// before. The frame carries the command in force while the sample was taken: the one the
// plant says it applied (ActuatorState.applied_command_step, which SensorData carries on;
// in realtime a step or more before k-1), else the newest up to k-1. A
// repeated step (the plant re-sends on a barrier timeout) re-sends the outputs and the ack
// without touching the noise streams. If a newer truth arrives while a step waits (realtime
// mode, a dropped sample), the waiting step is skipped and counted, so plant, sensing and
// controller never wait on each other in a circle.
//
// Pairs come from the newest ControlSetpoint; before the first one every pair is marked
// invalid. Non-finite truth is rejected and counted (the last good sample is held and
// re-stamped; nothing is published while there is none); a setpoint with non-finite values
// or an attitude out of range is rejected and counted, and so is an ActuatorCommand with the
// wrong actuator count (not held, so it releases no step; a non-finite entry is an invalid
// signal).
#pragma once

#include <optional>

#include "allocation.h"
#include "vtol/common/component_host.hpp"
#include "vtol/sensing/sensor_config.hpp"
#include "vtol/sensing/sensor_model.hpp"
#include "vtol/sensing/signal_pairing.hpp"
#include "vtol/vehicle/vehicle_description.hpp"

namespace vtol::sensing {

class SensingNode final : public bus::StepComponent {
 public:
  // expect_setpoints / expect_commands: in lockstep, wait for ControlSetpoint / ActuatorCommand
  // k-1 before step k.
  SensingNode(bus::Participant& participant, const SensorConfig& config, const vehicle::VehicleDescription& vehicle,
              bus::HostOptions options, bool expect_setpoints, bool expect_commands);
  int run() { return host_.run(*this); }

  void step(const bus::StepContext& ctx) override;
  void resend(const bus::StepContext& ctx) override;
  bus::ComponentHealth health() const override;

 private:
  bool on_setpoint(const vtol_msg_ControlSetpoint& s);
  bool on_command(const vtol_msg_ActuatorCommand& c);

  bus::ComponentHost host_;
  SensorModel model_;
  bus::StepInput<vtol_msg_VehicleState>& vehicle_state_;
  bus::StepInput<vtol_msg_ActuatorState>& actuator_state_;
  bus::StepInput<vtol_msg_ActuatorCommand>& commands_;
  bus::Writer<vtol_msg_SensorData> sensor_data_;
  bus::Writer<vtol_msg_SignalFrame> signal_frame_;

  bool have_output_ = false;                // false until a first good truth
  vtol_msg_SensorData last_data_{};
  SignalFrame frame_;  // reused step to step
  vtol_msg_SignalFrame last_frame_{};
  std::optional<ControlSetpoint> commanded_;
  CommandedActuators actuators_;            // names, and the command in force (the plant's applied one)
  std::uint64_t rejected_setpoints_ = 0;
  std::uint64_t rejected_commands_ = 0;
  std::uint64_t truth_rejected_logged_ = 0;
};

}  // namespace vtol::sensing
