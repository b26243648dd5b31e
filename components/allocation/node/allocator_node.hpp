// The allocator bound to its topics. Per step k it needs WrenchSetpoint k and SensorData k,
// and runs the step graph's StepAllocator on them
// (the operating point of vtol/allocation/measured_operating_point.hpp: actuator feedback
// where fitted, else the previous command, and the dynamic pressure from airspeed). Before
// solving k it applies every FaultReport stamped before k, in order: each report replaces
// the fault set; one that names an unknown actuator or an impossible value is rejected with
// its reason and not applied. A report stamped s applies from s+1 because its writer (the
// identifier after ActuatorCommand s, the scenario one step before an onset) has sent it by
// then in every run: which step first knows a fault never depends on which sample the
// network delivers first. It writes ActuatorCommand k and AllocationStatus k, then
// acknowledges k. A repeated step is answered again without solving twice. With a state
// file (deploy/component.sh: the run's state/allocator_state.yaml) every step's command and
// fault set are kept there; a restarted allocator applies that fault set from its first
// step and continues from that command wherever no feedback says where an actuator is
// (allocator_state.hpp); a file of a later plant time than its first step (an earlier run's)
// is ignored. Stops on the final step (SimEnd) or SIGTERM.
#pragma once

#include <optional>
#include <string>

#include "vtol/allocation/allocator_state.hpp"
#include "vtol/allocation/step_allocator.hpp"
#include "vtol/common/component_host.hpp"
#include "vtol/common/kept_state.hpp"
#include "vtol/common/source_tally.hpp"

namespace vtol::allocation {

class AllocatorNode final : public bus::StepComponent {
 public:
  AllocatorNode(bus::Participant& participant, const vehicle::VehicleDescription& vehicle,
                const AllocationConfig& config, SolverKind solver, bus::HostOptions options,
                std::string state_file = "");
  int run() { return host_.run(*this); }

  void step(const bus::StepContext& ctx) override;
  void resend(const bus::StepContext& ctx) override { publish(ctx.step, ctx.stamp_ns); }
  bus::ComponentHealth health() const override;
  int finish() override;

 private:
  void on_fault_report(const vtol_msg_FaultReport& report);
  void apply_reports_before(uint64_t step);
  void publish(uint64_t step, int64_t stamp_ns);
  void resume_if_restarted(double time_s);

  const vehicle::VehicleDescription& vehicle_;
  bus::ComponentHost host_;
  SteadySolveClock clock_;
  StepAllocator allocator_;       // holds the result answered for the last step
  bus::StepInput<vtol_msg_WrenchSetpoint>& wrench_;
  bus::StepInput<vtol_msg_SensorData>& sensors_;
  bus::Writer<vtol_msg_ActuatorCommand> command_writer_;
  bus::Writer<vtol_msg_AllocationStatus> status_writer_;

  bus::HeldEvents<vtol_msg_FaultReport> waiting_reports_;  // received, not yet due
  FaultSet faults_;
  uint64_t rejected_reports_ = 0;
  bus::SourceTally report_sources_;  // every FaultReport heard, by header.source
  KeptState<AllocatorState> kept_;  // command and fault set, written after every step
};

}  // namespace vtol::allocation
