// The control laws' slow state as text (see controller_memory.hpp).
#include "vtol/control/controller_memory.hpp"

#include <cmath>
#include <cstdio>

namespace vtol::control {

namespace {
Eigen::Vector3d finite_vector3(const ConfigNode& root, const std::string& key) {
  const Eigen::Vector3d v = root.get_vector3(key);
  if (!v.allFinite()) root.fail(key, "must be finite");
  return v;
}
}  // namespace

std::string to_yaml(const ControllerMemory& i) {
  char text[1024];
  const NavigationEstimate& n = i.navigation;
  // %.17g: the value read back is the value written, bit for bit.
  std::snprintf(text, sizeof text,
                "rate_radps2: [%.17g, %.17g, %.17g]\nvelocity_ned_mps2: [%.17g, %.17g, %.17g]\nenergy_rate: %.17g\n"
                "balance_rad: %.17g\nside_force_mps2: %.17g\nnavigation_position_ned_m: [%.17g, %.17g, %.17g]\n"
                "navigation_velocity_ned_mps: [%.17g, %.17g, %.17g]\nnavigation_acceleration_ned_mps2: [%.17g, %.17g, %.17g]\n"
                "navigation_airspeed_mps: %.17g\n",
                i.rate_radps2.x(), i.rate_radps2.y(), i.rate_radps2.z(), i.velocity_ned_mps2.x(), i.velocity_ned_mps2.y(),
                i.velocity_ned_mps2.z(), i.energy_rate, i.balance_rad, i.side_force_mps2, n.position_ned_m.x(), n.position_ned_m.y(),
                n.position_ned_m.z(), n.velocity_ned_mps.x(), n.velocity_ned_mps.y(), n.velocity_ned_mps.z(),
                n.acceleration_ned_mps2.x(), n.acceleration_ned_mps2.y(), n.acceleration_ned_mps2.z(), n.airspeed_mps);
  return text;
}

ControllerMemory parse_controller_memory(const ConfigNode& root) {
  root.allow_only({"rate_radps2", "velocity_ned_mps2", "energy_rate", "balance_rad", "side_force_mps2", "navigation_position_ned_m",
                   "navigation_velocity_ned_mps", "navigation_acceleration_ned_mps2", "navigation_airspeed_mps"});
  ControllerMemory i;
  i.rate_radps2 = finite_vector3(root, "rate_radps2");
  i.velocity_ned_mps2 = finite_vector3(root, "velocity_ned_mps2");
  i.navigation.position_ned_m = finite_vector3(root, "navigation_position_ned_m");
  i.navigation.velocity_ned_mps = finite_vector3(root, "navigation_velocity_ned_mps");
  i.navigation.acceleration_ned_mps2 = finite_vector3(root, "navigation_acceleration_ned_mps2");
  i.navigation.airspeed_mps = root.get_double_in("navigation_airspeed_mps", 0.0, 1000.0);
  // The laws clamp their own integrals; these bounds only keep garbage out.
  i.energy_rate = root.get_double_in("energy_rate", -100.0, 100.0);
  i.balance_rad = root.get_double_in("balance_rad", -10.0, 10.0);
  i.side_force_mps2 = root.get_double_in("side_force_mps2", -100.0, 100.0);
  return i;
}

}  // namespace vtol::control
