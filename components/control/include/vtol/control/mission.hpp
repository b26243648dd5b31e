// A mission: an ordered list of waypoints, each with the flight-phase intent of the leg
// that ends at it, read from the `mission:` block of a scenario file.
//
// Schema (positions NED in metres from the mission origin, so altitude 20 m is z = -20):
//
//   mission:
//     acceptance_radius_m: 1.0          # default for rotor-borne waypoints
//     cruise_acceptance_radius_m: 20.0  # default for cruise waypoints
//     waypoints:
//       - action: takeoff               # climb to the waypoint (first waypoint only)
//         position_ned_m: [0, 0, -20]
//       - action: hover                 # fly there on rotors, then hold for hold_s
//         position_ned_m: [20, 0, -20]
//         hold_s: 2.0                   # optional, default 0
//         speed_mps: 4.0                # optional: max horizontal speed of the leg
//         yaw_rad: 0.0                  # optional: heading to hold; default keeps heading
//       - action: transition            # turn to the line from the previous waypoint through
//         position_ned_m: [200, 0, -25] # this one, accelerate along it (holding this height)
//                                       # and tilt to wing-borne flight; it ends where the
//                                       # airspeed and tilt are reached, not at the waypoint
//         airspeed_mps: 18.0            # optional: target airspeed (default: envelope cruise)
//       - action: cruise                # wing-borne flight along the line from the previous
//                                       # waypoint (or from the start, if first)
//         position_ned_m: [400, 0, -30]
//         airspeed_mps: 18.0            # optional
//         acceptance_radius_m: 25.0     # optional, any waypoint
//       - action: back_transition       # decelerate along the line from the previous waypoint
//         position_ned_m: [600, 0, -30] # through this one, tilt up, then hold where the
//                                       # vehicle stopped
//       - action: land                  # fly above the waypoint, descend to its height
//         position_ned_m: [620, 0, 0]   # (z = ground height), touchdown ends the mission
//
// Phase consistency is checked when parsing: cruise and back_transition need wing-borne
// flight, hover/transition/land need rotor-borne flight, takeoff only as the first waypoint
// and land only as the last. A mission that starts with hover or cruise is an air start.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "vtol/common/config.hpp"

namespace vtol::control {

enum class WaypointAction { kTakeoff, kHover, kTransition, kCruise, kBackTransition, kLand };

const char* to_string(WaypointAction action);

struct Waypoint {
  WaypointAction action = WaypointAction::kHover;
  Eigen::Vector3d position_ned_m = Eigen::Vector3d::Zero();
  double acceptance_radius_m = 1.0;
  double hold_s = 0.0;
  std::optional<double> speed_mps;      // rotor-borne legs: max horizontal speed
  std::optional<double> airspeed_mps;   // transition and cruise: target airspeed
  std::optional<double> yaw_rad;        // rotor-borne legs: heading to hold
};

struct Mission {
  std::vector<Waypoint> waypoints;
  bool starts_on_ground() const { return !waypoints.empty() && waypoints.front().action == WaypointAction::kTakeoff; }
};

// Parses a `mission:` block (pass the block itself, e.g. scenario["mission"]). Any missing,
// malformed or phase-inconsistent field is a ConfigError naming file, line and field.
Mission parse_mission(const ConfigNode& mission);

}  // namespace vtol::control
