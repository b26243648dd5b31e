// Mission progress as text (see mission_progress.hpp).
#include "vtol/control/mission_progress.hpp"

#include <cstdio>

namespace vtol::control {

std::string to_yaml(const MissionProgress& p) {
  char text[256];
  std::snprintf(text, sizeof text,
                "time_s: %.6f\nwaypoint_index: %zu\nactive: %s\ntimer_s: %.6f\ncomplete: %s\nyaw_hold_rad: %.9f\n", p.time_s,
                p.waypoint_index, p.active ? "true" : "false", p.timer_s, p.complete ? "true" : "false", p.yaw_hold_rad);
  return text;
}

MissionProgress parse_mission_progress(const ConfigNode& root, std::size_t waypoint_count) {
  root.allow_only({"time_s", "waypoint_index", "active", "timer_s", "complete", "yaw_hold_rad"});
  MissionProgress p;
  p.time_s = root.get_double_in("time_s", 0.0, 1e9);
  if (waypoint_count == 0) root.fail("waypoint_index", "the mission has no waypoints");
  p.waypoint_index = static_cast<std::size_t>(root.get_int_in("waypoint_index", 0, static_cast<long>(waypoint_count) - 1));
  p.active = root.get_bool("active");
  p.timer_s = root.get_double_in("timer_s", 0.0, 1e9);
  p.complete = root.get_bool("complete");
  p.yaw_hold_rad = root.get_double_in("yaw_hold_rad", -4.0, 4.0);
  return p;
}

}  // namespace vtol::control
