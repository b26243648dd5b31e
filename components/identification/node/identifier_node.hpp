// The fault identifier bound to its topics. Per step k it needs SensorData k and the
// ActuatorCommand the actuators followed up to it (step k-1); it feeds the core
// (FaultIdentifier) and, whenever the identified set changes, writes a FaultReport (the
// complete set; report_id increases). In lockstep it also waits for ActuatorCommand k
// before it writes and acknowledges k: the allocator has then solved step k without this
// report, and applies it from step k+1 on, every run alike (the in-process ClosedLoop does
// the same). At step 0 the actuators are taken to rest at sample 0's feedback where valid,
// else at command 0; sample 0 is not judged. A repeated step is acknowledged again without feeding the core twice.
// Stops on SimStep.final_step or SIGTERM. It does not use the detectors' alarms.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>

#include "vtol/common/lockstep.hpp"
#include "vtol/common/log.hpp"
#include "vtol/identification/fault_identifier.hpp"

namespace vtol::identification {

struct IdentifierNodeOptions {
  std::string id = "identifier";
  bool acknowledge_steps = true;
};

// Edge conversions (public for tests): SensorData into the core's sample; the identified
// set into a FaultReport body (header and report_id are the node's).
sensing::SensorSample to_sample(const vtol_msg_SensorData& message);
void to_message(const IdentifiedFaultSet& faults, vtol_msg_FaultReport& out);

class IdentifierNode {
 public:
  IdentifierNode(bus::Participant& participant, const vehicle::VehicleDescription& vehicle,
                 const IdentificationConfig& config, double dt_s, IdentifierNodeOptions options);
  int run();

 private:
  void on_command(const vtol_msg_ActuatorCommand& command);
  void try_step();
  void publish_report(uint64_t step, int64_t stamp_ns);

  bus::Participant& participant_;
  const vehicle::VehicleDescription& vehicle_;
  IdentifierNodeOptions options_;
  Log log_;
  vehicle::EffectivenessModel model_;
  FaultIdentifier identifier_;
  bus::Reader<vtol_msg_SensorData> sensor_reader_;
  bus::Reader<vtol_msg_ActuatorCommand> command_reader_;
  bus::Reader<vtol_msg_SimStep> step_reader_;
  bus::Writer<vtol_msg_FaultReport> fault_writer_;
  std::unique_ptr<bus::StepAcknowledger> ack_;

  // The two newest commands by step: k-1 is the input of step k, k its release.
  std::array<std::optional<vtol_msg_ActuatorCommand>, 2> commands_{};
  std::optional<vtol_msg_SensorData> pending_sensors_;
  bool started_ = false;        // actuators taken to rest at step 0
  bool have_step_ = false;
  uint64_t last_step_ = 0;
  unsigned published_revision_ = 0;
  uint64_t report_id_ = 0;
  uint64_t rejected_commands_ = 0;
  bus::FinalStepWatch final_step_;
};

}  // namespace vtol::identification
