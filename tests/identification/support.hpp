// Shared set-up of the identification tests: the repository's vehicle and identification
// configuration, a control period, and sensor samples made by hand.
#pragma once

#include "vtol/identification/fault_identifier.hpp"
#include "vtol/vehicle/vehicle_description.hpp"

namespace vtol::identification::test {

constexpr double kDtS = 0.004;  // the controller's 250 Hz

inline const vehicle::VehicleDescription& tiltrotor() {
  static const vehicle::VehicleDescription v = vehicle::load_vehicle(vehicle::kDefaultVehicleFile);
  return v;
}

inline const IdentificationConfig& repository_config() {
  static const IdentificationConfig c = load_identification_config(kDefaultIdentificationFile);
  return c;
}

// Four rotors sharing the weight, tilts and surfaces at zero.
inline ActuatorVector hover_command() {
  ActuatorVector u = ActuatorVector::Zero();
  for (int r = 0; r < tiltrotor().rotor_count(); ++r) u[tiltrotor().thrust_index(r)] = tiltrotor().weight_n() / 4.0;
  return u;
}

// A level hover sample at time t with rotor and tilt feedback equal to `feedback`.
inline sensing::SensorSample hover_sample(double time_s, const ActuatorVector& feedback) {
  sensing::SensorSample s;
  s.time_s = time_s;
  s.accel_body_mps2 = Eigen::Vector3d(0.0, 0.0, -tiltrotor().gravity_mps2);
  s.actuator_count = tiltrotor().actuator_count();
  for (int i = 0; i < 8; ++i) {
    s.actuator_feedback_valid[static_cast<std::size_t>(i)] = true;
    s.actuator_feedback[i] = feedback[i];
  }
  return s;
}

}  // namespace vtol::identification::test
