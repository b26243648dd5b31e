// Where a mission is: the active waypoint, its stage and hold timer, the yaw held, whether
// it is complete, and the plant time this was true. Enough for a restarted controller to
// continue the mission where the dead one was (MissionTracker::resume), instead of flying
// it again from the first waypoint. As text: a small YAML map (the controller node keeps it
// in a file; this header does no I/O).
//
// The estimator's and the control laws' state a restart also needs is ControllerMemory
// (controller_memory.hpp), kept beside it.
#pragma once

#include <cstddef>
#include <string>

#include "vtol/common/config.hpp"

namespace vtol::control {

struct MissionProgress {
  double time_s = 0.0;              // plant time of the step it describes
  std::size_t waypoint_index = 0;
  bool active = false;              // the waypoint's second stage (hover: holding; land: descending; ...)
  double timer_s = 0.0;             // the active stage's timer (hover: held so far)
  bool complete = false;
  double yaw_hold_rad = 0.0;
};

std::string to_yaml(const MissionProgress& p);
// ConfigError (file, field) when a field is missing, unknown or out of range.
MissionProgress parse_mission_progress(const ConfigNode& root, std::size_t waypoint_count);

}  // namespace vtol::control
