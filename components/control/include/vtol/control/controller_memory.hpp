// What a controller has learnt that the sensors do not show again at once: the laws'
// integrators and the side-force estimate (a lost motor's trim in the rate integrator, a
// thrust shortfall in the velocity integrator, the energy balance, a stuck rudder's side
// force) and the navigation filter's smoothed estimate (a raw GNSS fix, where a fresh
// filter starts, is up to a metre off: a step into the position loop). A restarted
// controller takes it over with the mission's progress (FlightController::restore_memory)
// instead of learning it again while the vehicle drifts. As text: a small YAML map (the
// controller node keeps it in its state file; this header does no I/O).
//
// Not kept: the wind estimate (it starts again from the first sample, without a
// transient), the phase laws' filters and slews (they follow the sensors within a second).
#pragma once

#include <Eigen/Core>
#include <string>

#include "vtol/common/config.hpp"
#include "vtol/control/navigation_filter.hpp"

namespace vtol::control {

struct ControllerMemory {
  Eigen::Vector3d rate_radps2 = Eigen::Vector3d::Zero();        // AttitudeController, body FRD
  Eigen::Vector3d velocity_ned_mps2 = Eigen::Vector3d::Zero();  // rotor-borne VelocityController
  double energy_rate = 0.0;                                     // TotalEnergyController, per weight
  double balance_rad = 0.0;
  double side_force_mps2 = 0.0;                                 // wing-borne side-force estimate
  NavigationEstimate navigation;                                // the filter's, at the memory's time
};

std::string to_yaml(const ControllerMemory& i);
// ConfigError (file, field) when a field is missing, unknown or not finite.
ControllerMemory parse_controller_memory(const ConfigNode& root);

}  // namespace vtol::control
