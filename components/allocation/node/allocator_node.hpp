// The allocator bound to its topics. Per step k it needs WrenchSetpoint k and SensorData k
// (the operating point of vtol/allocation/measured_operating_point.hpp: actuator feedback
// where fitted, else the previous command, and the dynamic pressure from airspeed). Before
// solving k it applies every FaultReport stamped before k, in order: each report replaces
// the fault set; one that names an unknown actuator or an impossible value is rejected with
// its reason and not applied. A report stamped s applies from s+1 because its writer (the
// identifier after ActuatorCommand s, the scenario one step before an onset) has sent it by
// then in every run: which step first knows a fault never depends on which sample the
// network delivers first. It writes ActuatorCommand k and AllocationStatus k, then
// acknowledges k. A repeated step is answered again without solving twice. Stops on
// SimStep.final_step or SIGTERM.
#pragma once

#include <deque>
#include <memory>
#include <optional>
#include <string>

#include "vtol/allocation/allocator.hpp"
#include "vtol/allocation/measured_operating_point.hpp"
#include "vtol/common/lockstep.hpp"
#include "vtol/common/log.hpp"

namespace vtol::allocation {

struct AllocatorNodeOptions {
  std::string id = "allocator";
  bool acknowledge_steps = true;
  double status_period_s = 1.0;   // ComponentStatus period, simulation time
};

class AllocatorNode {
 public:
  AllocatorNode(bus::Participant& participant, const vehicle::VehicleDescription& vehicle,
                const AllocationConfig& config, SolverKind solver, AllocatorNodeOptions options);
  int run();

 private:
  void note_final_step(const vtol_msg_SimStep& s) { final_step_.note(s); }
  bool final_step_done() const { return final_step_.done(have_step_, last_step_); }

  // Edge conversions and checks (public for tests).
  static std::optional<FaultSet> to_fault_set(const vtol_msg_FaultReport& report, std::string& reason);
  static ActuatorFeedback feedback_of(const vtol_msg_SensorData& sensors);
  static MeasuredAir air_of(const vtol_msg_SensorData& sensors);

  void on_fault_report(const vtol_msg_FaultReport& report);
  void apply_reports_before(uint64_t step);
  void try_solve();
  void publish(uint64_t step, int64_t stamp_ns);
  void publish_component_status(uint64_t step, int64_t stamp_ns, vtol_msg_ComponentState state);

  bus::Participant& participant_;
  const vehicle::VehicleDescription& vehicle_;
  AllocatorNodeOptions options_;
  Log log_;
  SteadySolveClock clock_;
  Allocator allocator_;
  AllocationResult last_;         // the result answered for last_step_
  bus::Reader<vtol_msg_WrenchSetpoint> wrench_reader_;
  bus::Reader<vtol_msg_SensorData> sensor_reader_;
  bus::Reader<vtol_msg_FaultReport> fault_reader_;
  bus::Reader<vtol_msg_SimStep> step_reader_;
  bus::Writer<vtol_msg_ActuatorCommand> command_writer_;
  bus::Writer<vtol_msg_AllocationStatus> status_writer_;
  bus::Writer<vtol_msg_ComponentStatus> component_writer_;
  std::unique_ptr<bus::StepAcknowledger> ack_;

  std::optional<vtol_msg_WrenchSetpoint> pending_wrench_;
  std::optional<vtol_msg_SensorData> pending_sensors_;
  std::deque<vtol_msg_FaultReport> waiting_reports_;  // received, in order, not yet due
  FaultSet faults_;
  uint64_t rejected_reports_ = 0;
  bool have_step_ = false;
  uint64_t last_step_ = 0;
  double last_status_time_s_ = -1e9;
  bus::FinalStepWatch final_step_;
};

}  // namespace vtol::allocation
