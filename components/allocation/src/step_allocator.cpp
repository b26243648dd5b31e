#include "vtol/allocation/step_allocator.hpp"

#include <cmath>

namespace vtol::allocation {

ActuatorFeedback actuator_feedback(const sensing::SensorSample& sample) {
  ActuatorFeedback f;
  for (int i = 0; i < kActuatorCount; ++i) {
    f.valid[static_cast<std::size_t>(i)] = sample.actuator_feedback_valid[static_cast<std::size_t>(i)];
    f.value[i] = sample.actuator_feedback[i];
  }
  return f;
}

MeasuredAir measured_air(const sensing::SensorSample& sample) {
  MeasuredAir air;
  air.airspeed_valid = sample.airspeed_valid;
  air.airspeed_mps = sample.airspeed_mps;
  air.ground_speed_mps = sample.velocity_ned_mps.norm();
  return air;
}

StepAllocator::StepAllocator(const vehicle::VehicleDescription& vehicle, const AllocationConfig& config, const SolveClock& clock,
                             SolverKind solver)
    : vehicle_(vehicle),
      allocator_(vehicle, config, clock, solver),
      lag_(vehicle, config.control_period_s),
      airspeed_(config.airspeed_time_constant_s) {}

const AllocationResult& StepAllocator::step(const Wrench& desired_wrench_body, FlightPhase phase, double tilt_trim_rad,
                                            const sensing::SensorSample& sample, const FaultSet& faults) {
  AllocationRequest request;
  request.desired_wrench_body = desired_wrench_body;
  request.phase = phase;
  request.tilt_trim_rad = tilt_trim_rad;
  const ActuatorFeedback feedback = actuator_feedback(sample);
  ActuatorVector previous;
  if (started_) {
    previous = last_.command;
    lag_.step(previous);  // in force since the last step
  } else {
    previous = startup_command(vehicle_, allocator_.config(), phase, tilt_trim_rad, feedback,
                               resumed_from_ ? &*resumed_from_ : nullptr);
    lag_.reset(previous);
  }
  MeasuredAir air = measured_air(sample);
  if (air.airspeed_valid && std::isfinite(air.airspeed_mps)) {
    const Eigen::Vector3d accel_ned_mps2 =
        sample.attitude_body_to_ned * sample.accel_body_mps2 + Eigen::Vector3d(0.0, 0.0, vehicle_.gravity_mps2);
    air.airspeed_mps = airspeed_.update(air.airspeed_mps, accel_ned_mps2, sample.velocity_ned_mps,
                                        allocator_.config().control_period_s);
  } else {
    airspeed_.reset();  // starts again at the next reading
  }
  request.operating_point =
      measured_operating_point(vehicle_, allocator_.model(), feedback, air, previous, lag_.expected());
  last_ = allocator_.allocate(request, faults);
  started_ = true;
  return last_;
}

}  // namespace vtol::allocation
