// The sensing node: binds the sensor suite (SensorModel) and the signal pairing to topics.
//
//   VehicleState k + ActuatorState k (+ ControlSetpoint k-1)  ->  SensorData k, SignalFrame k,
//                                                                 StepAck k
// Data-triggered (the lockstep protocol of docs/ARCHITECTURE.md): a step is computed once,
// when the plant's truth of that step is complete and, with `expect_setpoints`, the
// controller's setpoint of the step before has arrived (not needed at step 0). A repeated
// step (the plant re-sends on a barrier timeout) re-sends the outputs and the ack without
// touching the noise streams. If a newer truth arrives while a step waits for its setpoint
// (realtime mode, a dropped sample), the waiting step is computed with the newest setpoint
// and counted as late rather than dropped, so plant, sensing and controller never wait on
// each other in a circle.
//
// Pairs come from the newest ControlSetpoint; before the first one every pair is marked
// invalid. Non-finite truth is rejected and counted (the last good sample is held and
// re-stamped; nothing is published while there is none); a setpoint with non-finite values
// is rejected and counted. ComponentStatus is published each simulated second and at exit.
#pragma once

#include <memory>
#include <string>

#include "vtol/common/participant.hpp"
#include "vtol/sensing/sensor_config.hpp"
#include "vtol/vehicle/vehicle_description.hpp"

namespace vtol::sensing {

struct SensingNodeOptions {
  std::string id = "sensing";            // header.source and ComponentStatus.component
  std::string lockstep_id = "sensing";   // StepAck.component
  bool expect_setpoints = false;         // wait for ControlSetpoint k-1 before step k
};

class SensingNode {
 public:
  SensingNode(bus::Participant& participant, const SensorConfig& config, const vehicle::VehicleDescription& vehicle,
              SensingNodeOptions options);
  ~SensingNode();
  SensingNode(const SensingNode&) = delete;
  SensingNode& operator=(const SensingNode&) = delete;

  // Runs until the plant's final step is done (or the plant left after announcing it) or
  // shutdown is requested. Returns the exit code (0).
  int run();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vtol::sensing
