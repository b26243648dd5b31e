// Operating point, trim and startup command from measurements (see measured_operating_point.hpp).
#include "vtol/allocation/measured_operating_point.hpp"

#include <algorithm>
#include <cmath>

namespace vtol::allocation {

bool ActuatorFeedback::has(int actuator) const {
  return valid[static_cast<std::size_t>(actuator)] && std::isfinite(value[actuator]);
}

OperatingPoint measured_operating_point(const vehicle::VehicleDescription& vehicle,
                                        const vehicle::EffectivenessModel& model, const ActuatorFeedback& feedback,
                                        const MeasuredAir& air, const ActuatorVector& previous_command,
                                        const ActuatorVector& expected_state) {
  OperatingPoint op;
  op.previous_command = previous_command;
  for (int r = 0; r < kRotorCount; ++r) {
    // Linearise about what the actuators do (feedback, where fitted), else what they are
    // expected to do.
    const int thrust = vehicle.thrust_index(r), tilt = vehicle.tilt_index(r);
    op.rotor_thrust_n[r] = feedback.has(thrust) ? feedback.value[thrust] : expected_state[thrust];
    op.tilt_rad[r] = feedback.has(tilt) ? feedback.value[tilt] : expected_state[tilt];
  }
  const double airspeed_mps =
      air.airspeed_valid && std::isfinite(air.airspeed_mps) ? air.airspeed_mps : air.ground_speed_mps;
  op.dynamic_pressure_pa = model.dynamic_pressure_pa(std::isfinite(airspeed_mps) ? std::max(0.0, airspeed_mps) : 0.0);
  return op;
}

double thrust_trim_n(const vehicle::VehicleDescription& vehicle, const AllocationConfig& config, FlightPhase phase,
                     const vehicle::ActuatorEfficiency& efficiency) {
  const double efficiency_sum = efficiency.rotor.sum();
  const double fraction = config.thrust_trim_weight_fraction[static_cast<std::size_t>(phase)];
  return efficiency_sum > 0.0 ? fraction * vehicle.weight_n() / efficiency_sum : 0.0;
}

double idle_thrust_n(const vehicle::VehicleDescription& vehicle, const AllocationConfig& config, FlightPhase phase,
                     const vehicle::ActuatorEfficiency& efficiency) {
  return config.idle_thrust_fraction * thrust_trim_n(vehicle, config, phase, efficiency);
}

ActuatorVector trim_command(const vehicle::VehicleDescription& vehicle, const AllocationConfig& config, FlightPhase phase,
                            double tilt_trim_rad, const vehicle::ActuatorEfficiency& efficiency) {
  const double thrust_n = thrust_trim_n(vehicle, config, phase, efficiency);
  ActuatorVector u;
  for (int r = 0; r < kRotorCount; ++r) {
    u[vehicle.thrust_index(r)] = thrust_n;
    u[vehicle.tilt_index(r)] = tilt_trim_rad;
  }
  for (int s = 0; s < kSurfaceCount; ++s) u[vehicle.surface_index(s)] = config.surface_trim_rad;
  for (int i = 0; i < kActuatorCount; ++i) u[i] = std::clamp(u[i], vehicle.actuators[i].min, vehicle.actuators[i].max);
  return u;
}

ActuatorVector startup_command(const vehicle::VehicleDescription& vehicle, const AllocationConfig& config,
                               FlightPhase phase, double tilt_trim_rad, const ActuatorFeedback& feedback,
                               const ActuatorVector* last_known) {
  ActuatorVector u = trim_command(vehicle, config, phase, tilt_trim_rad, vehicle::ActuatorEfficiency());
  for (int i = 0; i < kActuatorCount; ++i) {
    if (feedback.has(i)) {
      u[i] = std::clamp(feedback.value[i], vehicle.actuators[i].min, vehicle.actuators[i].max);
    } else if (last_known != nullptr && std::isfinite((*last_known)[i])) {
      u[i] = std::clamp((*last_known)[i], vehicle.actuators[i].min, vehicle.actuators[i].max);
    }
  }
  return u;
}

}  // namespace vtol::allocation
