// The in-process control path of a scenario (see closed_loop.hpp).
#include "vtol/scenario/closed_loop.hpp"

#include <cmath>

#include "vtol/allocation/measured_operating_point.hpp"
#include "vtol/control/sensor_estimate.hpp"
#include "vtol/sensing/signal_pairing.hpp"

namespace vtol::scenario {

const char* to_string(FaultKnowledge knowledge) {
  switch (knowledge) {
    case FaultKnowledge::kKnown: return "known";
    case FaultKnowledge::kUnaware: return "unaware";
    case FaultKnowledge::kIdentified: return "identified";
  }
  return "unknown";
}

FaultKnowledge parse_knowledge(const std::string& text) {
  if (text == "known") return FaultKnowledge::kKnown;
  if (text == "unaware") return FaultKnowledge::kUnaware;
  if (text == "identified") return FaultKnowledge::kIdentified;
  throw UsageError("--knowledge must be known, unaware or identified, got '" + text + "'");
}

ClosedLoop::ClosedLoop(const ScenarioSetup& setup, const ClosedLoopOptions& options)
    : setup_(setup),
      options_(options),
      plant_(std::make_unique<sim::TiltrotorPlant>(setup.vehicle, setup.plant, setup.sim)),
      sensors_(setup.sensors, setup.vehicle),
      controller_(std::make_unique<control::FlightController>(setup.controller, setup.vehicle, setup.definition.mission)),
      allocator_(setup.vehicle, setup.allocation, clock_, setup.allocation.solver),
      judge_(setup.definition.criteria, setup.definition.mission, setup.vehicle, first_fault_time_s(setup.faults),
             setup.sim.duration_s, setup.controller.dt_s, failed_actuator_mask(setup.faults)) {
  total_steps_ = static_cast<int>(std::lround(setup.sim.duration_s / setup.controller.dt_s));
  // The plant's initial command is on no topic: like the allocator node, the loop starts
  // from allocation::startup_command at its first step.
  if (options_.knowledge == FaultKnowledge::kIdentified) {
    identifier_ = std::make_unique<identification::FaultIdentifier>(setup.vehicle, setup.identification, setup.controller.dt_s);
  }
  if (options_.detectors) {
    detectors_ = std::make_unique<detection::RateLimitedBank>(setup.detection.bank, setup.detection.frame_rate_hz);
    commanded_ = sensing::commanded_actuators_of(setup.vehicle);
  }
  if (options_.record_trace) trace_.reserve(static_cast<std::size_t>(total_steps_) + 1);
}

ClosedLoop::~ClosedLoop() = default;

double ClosedLoop::time_s() const { return plant_->time_s(); }

void ClosedLoop::update_fault_knowledge(double time_s) {
  if (options_.knowledge != FaultKnowledge::kKnown) return;
  const int count = std::min(known_fault_count(setup_.faults, time_s, setup_.controller.dt_s), allocation::kMaxFaults);
  if (count == known_faults_) return;
  fault_set_ = allocation::FaultSet();
  for (int i = 0; i < count; ++i) {
    const ScheduledFault& f = setup_.faults[i];
    fault_set_.add({f.actuator, f.kind, f.value});
  }
  known_faults_ = count;
}

// The identifier's set as the allocator's (as the allocator node turns a FaultReport into a
// FaultSet); a set the allocator would reject is not given to it.
void ClosedLoop::update_identified_faults(const sensing::SensorSample& sample, const allocation::ActuatorVector& command_in_force) {
  const identification::IdentifiedFaultSet& found = identifier_->update(sample, command_in_force);
  if (found.revision == identified_revision_) return;
  identified_revision_ = found.revision;
  allocation::FaultSet set;
  for (int i = 0; i < std::min(found.count, allocation::kMaxFaults); ++i) {
    const identification::IdentifiedFault& f = found.faults[static_cast<std::size_t>(i)];
    set.add({f.actuator, f.kind, f.value});
  }
  if (!allocation::validate_fault_set(setup_.vehicle, set).valid) return;
  fault_set_ = set;
  known_faults_ = set.count;
}

bool ClosedLoop::step() {
  if (over_) return false;
  const double t = plant_->time_s();
  const plant::VehicleTruth& truth = plant_->vehicle_state();
  const plant::ActuatorTruth& actual = plant_->actuator_state();

  const sensing::SensorSample& sample = sensors_.update(truth, actual);
  // The alarms of frame k-1 reach the identifier before its step k, as vtol-identifier
  // applies the Alarms of the steps before the one it computes.
  if (identifier_) {
    for (const AlarmChange& a : alarm_changes_) identifier_->on_alarm(a.pair, a.raised, a.onset_s);
  }
  watch(sample, t);
  controller_->set_unallocated_moment(unallocated_moment_body_nm_);
  const control::ControllerOutput& out = controller_->step(control::estimate_from(sample));
  last_setpoint_ = out.setpoint;

  update_fault_knowledge(t);
  const bool first_step = steps_ == 0;
  const allocation::ActuatorVector command_in_force = allocator_.last_command();  // the identifier's input (not at step 0)
  allocation::Wrench desired_body;
  desired_body << out.wrench.force_body_n, out.wrench.moment_body_nm;
  const allocation::AllocationResult& allocated =
      allocator_.step(desired_body, out.wrench.phase, out.wrench.tilt_trim_rad, sample, fault_set_);
  ++outcomes_[static_cast<int>(allocated.status.outcome)];
  const int allocated_faults = known_faults_;  // the set this step was solved with
  // After this step's allocation: what sample k shows reaches the allocator at step k+1,
  // as a vtol-identifier's FaultReport k does in lockstep (written after ActuatorCommand k).
  if (identifier_ && first_step) {
    identifier_->start(sample, allocated.command);
  } else if (identifier_) {
    update_identified_faults(sample, command_in_force);
  }
  unallocated_moment_body_nm_ = (allocated.status.desired_wrench - allocated.status.achieved_wrench).tail<3>();

  sim::ActuatorCommand command;
  command.count = setup_.vehicle.actuator_count();
  command.value.head<allocation::kActuatorCount>() = allocated.command;
  judge_.update(t, truth, out.setpoint, command.value);
  if (options_.record_trace) {
    TraceRow row;
    row.time_s = t;
    row.truth = truth;
    row.controller = out;
    row.estimated_position_ned_m = controller_->state().position_ned_m;
    row.estimated_velocity_ned_mps = controller_->state().velocity_ned_mps;
    row.command = command.value;
    row.actual = actual.value;
    row.outcome = allocated.status.outcome;
    row.known_faults = allocated_faults;
    row.attitude_error_deg = judge_.last_attitude_error_deg();
    trace_.push_back(row);
  }

  const bool crashed = truth.crashed;
  plant_->apply_command(command);
  plant_->step_control_period();
  ++steps_;
  over_ = steps_ >= total_steps_ || (crashed && options_.stop_on_crash);
  return !over_;
}

void ClosedLoop::watch(const sensing::SensorSample& sample, double time_s) {
  alarm_changes_.clear();
  if (!detectors_) return;
  if (steps_ > 0) {
    const allocation::ActuatorVector& last = allocator_.last_command();
    commanded_.command.assign(last.data(), last.data() + commanded_.names.size());
  }
  sensing::write_signal_frame(last_setpoint_ ? &*last_setpoint_ : nullptr, sample, frame_, &commanded_);
  frame_.stamp_ns = static_cast<std::int64_t>(std::llround(time_s * 1e9));
  if (detectors_->step(frame_) != detection::FrameOutcome::kStepped) return;
  for (const detection::AlarmEvent& e : detectors_->result().events) {
    alarm_changes_.push_back({detectors_->bank().pair_name(e.pair), e.raised, static_cast<double>(e.stamp_ns) * 1e-9,
                              static_cast<double>(e.onset_stamp_ns) * 1e-9});
  }
}

ClosedLoopResult ClosedLoop::result() const {
  ClosedLoopResult r;
  r.summary = judge_.summary();
  r.controller = controller_->status();
  r.allocation_outcomes = outcomes_;
  r.steps = steps_;
  return r;
}

ClosedLoopResult ClosedLoop::run() {
  while (step()) {
  }
  return result();
}

ClosedLoopResult fly_scenario(const std::string& scenario_file, FaultKnowledge knowledge) {
  const ScenarioSetup setup = load_scenario_setup(scenario_file);
  ClosedLoop loop(setup, {knowledge, false, true});
  return loop.run();
}

}  // namespace vtol::scenario
