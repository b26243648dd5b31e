// The fault identifier bound to its topics. Per step k it needs SensorData k and the
// ActuatorCommand the actuators followed up to it (step k-1); it feeds the core
// (FaultIdentifier) and, whenever the identified set changes, writes a FaultReport (the
// complete set; report_id increases). In lockstep it also waits for ActuatorCommand k
// before it writes and acknowledges k: the allocator has then solved step k without this
// report, and applies it from step k+1 on, every run alike (the in-process ClosedLoop does
// the same). At step 0 the actuators are taken to rest at sample 0's feedback where valid,
// else at command 0; sample 0 is not judged. A repeated step is acknowledged again without feeding the core twice.
// The detectors' Alarms are evidence too (FaultIdentifier::on_alarm): an Alarm of frame j
// counts from step j+1 on, the same in every run (the in-process loop does the same); one
// heard after that step was computed counts at once and is logged as late.
// With a state file (deploy/component.sh: the run's state/identifier_faults.yaml) the
// reported set is kept there after the first step and after every report, and a restarted
// instance takes it over at its first step and reports it again (identifier_state.hpp); a
// file of a later plant time than that step (an earlier run's) is ignored.
// Stops on the final step (SimEnd) or SIGTERM.
#pragma once

#include <optional>
#include <string>

#include "vtol/common/component_host.hpp"
#include "vtol/common/kept_state.hpp"
#include "vtol/identification/fault_identifier.hpp"
#include "vtol/identification/identifier_state.hpp"

namespace vtol::identification {

// Edge conversion (public for tests): the identified set into a FaultReport body (header
// and report_id are the node's). SensorData comes in through sensing's codec.
void to_message(const IdentifiedFaultSet& faults, vtol_msg_FaultReport& out);

class IdentifierNode final : public bus::StepComponent {
 public:
  IdentifierNode(bus::Participant& participant, const vehicle::VehicleDescription& vehicle,
                 const IdentificationConfig& config, double dt_s, bus::HostOptions options,
                 std::string state_file = "");
  int run() { return host_.run(*this); }

  void step(const bus::StepContext& ctx) override;
  // FaultReports are reliable and kept for late joiners: a repeated step needs no resend.
  void resend(const bus::StepContext&) override {}
  bus::ComponentHealth health() const override;
  int finish() override;

 private:
  bool accept_command(const vtol_msg_ActuatorCommand& command);
  void hold_alarm(const vtol_msg_Alarm& alarm);
  bool publish_report(uint64_t step, int64_t stamp_ns);  // true when a report was sent
  void take_over_if_restarted(double time_s);
  void keep_state(double time_s);

  const vehicle::VehicleDescription& vehicle_;
  bus::ComponentHost host_;
  FaultIdentifier identifier_;
  bus::StepInput<vtol_msg_SensorData>& sensors_;
  bus::StepInput<vtol_msg_ActuatorCommand>& commands_;   // k-1 is the input of step k, k its release
  bus::Writer<vtol_msg_FaultReport> fault_writer_;

  bus::HeldEvents<vtol_msg_Alarm> held_alarms_;  // heard, not yet applied (their step not yet passed)
  uint64_t computed_step_ = 0;  // the latest step computed (alarms of earlier frames are late)
  uint64_t late_alarms_ = 0;
  uint64_t rejected_alarms_ = 0;
  bool started_ = false;        // actuators taken to rest at the first step
  // The command last paired with a sample: the plant still drives with it when the one it
  // says it applied is older than any held (realtime, the allocator a few periods late).
  ActuatorVector in_force_ = ActuatorVector::Zero();
  unsigned published_revision_ = 0;
  uint64_t report_id_ = 0;
  uint64_t rejected_commands_ = 0;
  KeptState<IdentifierState> kept_;  // the reported set, written after the first step and every report
};

}  // namespace vtol::identification
