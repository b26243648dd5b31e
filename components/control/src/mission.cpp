// Parses and checks a mission block (see mission.hpp).
#include "vtol/control/mission.hpp"

#include <cmath>
#include <string>


namespace vtol::control {

const char* to_string(WaypointAction action) {
  switch (action) {
    case WaypointAction::kTakeoff: return "takeoff";
    case WaypointAction::kHover: return "hover";
    case WaypointAction::kTransition: return "transition";
    case WaypointAction::kCruise: return "cruise";
    case WaypointAction::kBackTransition: return "back_transition";
    case WaypointAction::kLand: return "land";
  }
  return "unknown";
}

namespace {

WaypointAction parse_action(const ConfigNode& wp) {
  const std::string name = wp.get_string("action");
  for (WaypointAction a : {WaypointAction::kTakeoff, WaypointAction::kHover, WaypointAction::kTransition,
                           WaypointAction::kCruise, WaypointAction::kBackTransition, WaypointAction::kLand}) {
    if (name == to_string(a)) return a;
  }
  wp.fail("action", "unknown action '" + name + "' (takeoff, hover, transition, cruise, back_transition, land)");
}

// The lift regime the vehicle is in after a waypoint: the state machine that decides which
// actions may follow which.
enum class Regime { kGround, kRotorBorne, kWingBorne };

Regime regime_before(WaypointAction first) {
  switch (first) {
    case WaypointAction::kTakeoff: return Regime::kGround;
    case WaypointAction::kCruise:
    case WaypointAction::kBackTransition: return Regime::kWingBorne;
    default: return Regime::kRotorBorne;
  }
}

Regime check_and_advance(const ConfigNode& wp, WaypointAction action, Regime regime, bool first, bool last) {
  const auto need = [&](Regime wanted, const char* what) {
    if (regime != wanted) wp.fail("action", std::string(to_string(action)) + " needs " + what + " flight before it");
  };
  switch (action) {
    case WaypointAction::kTakeoff:
      if (!first) wp.fail("action", "takeoff may only be the first waypoint");
      return Regime::kRotorBorne;
    case WaypointAction::kHover:
      need(Regime::kRotorBorne, "rotor-borne");
      return Regime::kRotorBorne;
    case WaypointAction::kTransition:
      need(Regime::kRotorBorne, "rotor-borne");
      if (last) wp.fail("action", "transition must be followed by a cruise waypoint");
      return Regime::kWingBorne;
    case WaypointAction::kCruise:
      need(Regime::kWingBorne, "wing-borne (a transition)");
      return Regime::kWingBorne;
    case WaypointAction::kBackTransition:
      need(Regime::kWingBorne, "wing-borne");
      return Regime::kRotorBorne;
    case WaypointAction::kLand:
      need(Regime::kRotorBorne, "rotor-borne (a back_transition)");
      if (!last) wp.fail("action", "land must be the last waypoint");
      return Regime::kGround;
  }
  return regime;
}

std::optional<double> optional_positive(const ConfigNode& wp, const std::string& key) {
  if (!wp.has(key)) return std::nullopt;
  return wp.get_positive(key);
}

}  // namespace

Mission parse_mission(const ConfigNode& mission) {
  mission.allow_only({"acceptance_radius_m", "cruise_acceptance_radius_m", "waypoints"});
  const double default_radius_m = mission.get_positive("acceptance_radius_m");
  const double cruise_radius_m = mission.get_positive("cruise_acceptance_radius_m");
  const ConfigNode list = mission["waypoints"];
  if (!list.is_sequence() || list.size() == 0) list.fail("must be a non-empty list");

  Mission out;
  out.waypoints.reserve(list.size());
  Regime regime = Regime::kGround;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const ConfigNode wp = list.at(i);
    if (!wp.is_map()) wp.fail("expected a map with action and position_ned_m");
    wp.allow_only({"action", "position_ned_m", "acceptance_radius_m", "hold_s", "speed_mps",
                                     "airspeed_mps", "yaw_rad"});
    Waypoint w;
    w.action = parse_action(wp);
    w.position_ned_m = wp.get_vector3("position_ned_m");
    const double radius_m = w.action == WaypointAction::kCruise ? cruise_radius_m : default_radius_m;
    w.acceptance_radius_m = wp.has("acceptance_radius_m") ? wp.get_positive("acceptance_radius_m") : radius_m;
    w.hold_s = wp.has("hold_s") ? wp.get_double_in("hold_s", 0.0, 3600.0) : 0.0;
    w.speed_mps = optional_positive(wp, "speed_mps");
    w.airspeed_mps = optional_positive(wp, "airspeed_mps");
    if (wp.has("yaw_rad")) w.yaw_rad = wp.get_double_in("yaw_rad", -2.0 * M_PI, 2.0 * M_PI);

    if (i == 0) regime = regime_before(w.action);
    regime = check_and_advance(wp, w.action, regime, i == 0, i + 1 == list.size());
    // A transition flies the line from the previous waypoint through this one: it needs
    // a direction.
    const bool needs_line = w.action == WaypointAction::kTransition || w.action == WaypointAction::kBackTransition;
    if (needs_line && i > 0 && (w.position_ned_m - out.waypoints.back().position_ned_m).head<2>().norm() < 1.0) {
      wp.fail("position_ned_m", "must lie at least 1 m (horizontally) from the previous waypoint: it sets the direction");
    }
    out.waypoints.push_back(w);
  }
  return out;
}

}  // namespace vtol::control
