// Shared set-up of the sim tests: the repository's vehicle and plant config, and scenarios
// from inline YAML.
#pragma once

#include <cmath>
#include <string>

#include "vtol/common/config.hpp"
#include "vtol/sim/plant_config.hpp"
#include "vtol/sim/scenario.hpp"
#include "vtol/sim/tiltrotor_plant.hpp"
#include "vtol/vehicle/vehicle_description.hpp"

namespace vtol::sim::test {

inline const vehicle::VehicleDescription& tiltrotor() {
  static const vehicle::VehicleDescription v = vehicle::load_vehicle(vehicle::kDefaultVehicleFile);
  return v;
}

inline const PlantConfig& plant_config() {
  static const PlantConfig c = load_plant_config(kDefaultPlantFile, tiltrotor());
  return c;
}

inline Scenario scenario_from(const std::string& yaml) { return parse_scenario(ConfigNode::parse(yaml, "<test scenario>"), tiltrotor()); }

// Still air, motors stopped, level, at the given height above ground (m).
inline Scenario resting_in_air(double height_m) {
  return scenario_from("name: t\nseed: 1\nduration_s: 1\ninitial:\n  position_ned_m: [0, 0, " + std::to_string(-height_m) + "]\n");
}

inline Scenario hover_at(double height_m) {
  return scenario_from("name: t\nseed: 1\nduration_s: 1\ninitial:\n  trim: hover\n  position_ned_m: [0, 0, " + std::to_string(-height_m) + "]\n");
}

// Steps the plant for `duration_s` holding its current command.
inline void run_for(TiltrotorPlant& plant, double duration_s) {
  const int steps = static_cast<int>(std::lround(duration_s / plant.physics_dt_s()));
  for (int i = 0; i < steps; ++i) plant.step_physics();
}

}  // namespace vtol::sim::test
