// Shared set-up of the scenario tests: the repository's vehicle, and hand-made flight
// samples (truth, setpoint, command) for the judge.
#pragma once

#include <initializer_list>

#include "vtol/control/controller_io.hpp"
#include "vtol/control/mission.hpp"
#include "vtol/plant/truth.hpp"
#include "vtol/vehicle/vehicle_description.hpp"

namespace vtol::scenario::test {

inline const vehicle::VehicleDescription& tiltrotor() {
  static const vehicle::VehicleDescription v = vehicle::load_vehicle(vehicle::kDefaultVehicleFile);
  return v;
}

// Rotor-borne hover waypoints, 1 m acceptance radius.
inline control::Mission hover_mission(std::initializer_list<Eigen::Vector3d> points) {
  control::Mission m;
  for (const Eigen::Vector3d& p : points) {
    control::Waypoint w;
    w.action = control::WaypointAction::kHover;
    w.position_ned_m = p;
    w.acceptance_radius_m = 1.0;
    m.waypoints.push_back(w);
  }
  return m;
}

inline plant::VehicleTruth hover_truth(const Eigen::Vector3d& position_ned_m, const Eigen::Vector3d& euler_rpy_rad = Eigen::Vector3d::Zero()) {
  plant::VehicleTruth t;
  t.position_ned_m = position_ned_m;
  t.euler_rpy_rad = euler_rpy_rad;
  t.attitude_body_to_ned = plant::attitude_from_euler_rpy(euler_rpy_rad);
  return t;
}

inline control::ControlSetpoint hover_setpoint(double altitude_m) {
  control::ControlSetpoint s;
  s.phase = control::FlightPhase::kMultirotor;
  s.altitude_m = altitude_m;
  return s;
}

// Four rotors sharing the weight, tilts and surfaces at zero.
inline plant::ActuatorValues hover_command() {
  plant::ActuatorValues u = plant::ActuatorValues::Zero();
  for (int r = 0; r < tiltrotor().rotor_count(); ++r) u[tiltrotor().thrust_index(r)] = tiltrotor().weight_n() / 4.0;
  return u;
}

}  // namespace vtol::scenario::test
