// The allocator as the step graph runs it, one rule for the allocator node and the
// in-process loop: step k's request is the controller's wrench, phase and tilt trim,
// linearised about what sensor sample k measures (vtol/allocation/measured_operating_point.hpp)
// and, for actuators without feedback, about where the commands sent have taken them, at the
// dynamic pressure of the filtered airspeed (sensing::AirspeedFilter, as the controller's),
// continuing from the last command; the first step (a run's start, an air start, a restart)
// continues from allocation::startup_command instead, because the plant's initial command
// is on no topic.
#pragma once

#include <optional>

#include "vtol/allocation/allocator.hpp"
#include "vtol/allocation/measured_operating_point.hpp"
#include "vtol/sensing/airspeed_filter.hpp"
#include "vtol/sensing/sensor_types.hpp"
#include "vtol/vehicle/actuator_lag.hpp"

namespace vtol::allocation {

// The feedback and air data the allocator reads from a sensor sample.
ActuatorFeedback actuator_feedback(const sensing::SensorSample& sample);
MeasuredAir measured_air(const sensing::SensorSample& sample);

class StepAllocator {
 public:
  StepAllocator(const vehicle::VehicleDescription& vehicle, const AllocationConfig& config, const SolveClock& clock,
                SolverKind solver);

  const AllocationResult& step(const Wrench& desired_wrench_body, FlightPhase phase, double tilt_trim_rad,
                               const sensing::SensorSample& sample, const FaultSet& faults);

  // Before the first step of a restarted allocator: the command its predecessor last sent,
  // the start for every actuator without feedback (startup_command).
  void resume_from(const ActuatorVector& last_command) { resumed_from_ = last_command; }
  bool started() const { return started_; }
  // The command of the last step: in force until the next one is applied.
  const ActuatorVector& last_command() const { return last_.command; }
  const AllocationResult& last() const { return last_; }
  const Allocator& allocator() const { return allocator_; }

 private:
  const vehicle::VehicleDescription& vehicle_;
  Allocator allocator_;
  vehicle::ActuatorLagModel lag_;  // where the commands sent have taken the actuators
  AllocationResult last_;
  bool started_ = false;
  sensing::AirspeedFilter airspeed_;
  std::optional<ActuatorVector> resumed_from_;
};

}  // namespace vtol::allocation
