#include "vtol/sim/plant_config.hpp"

#include <algorithm>
#include <cmath>

namespace vtol::sim {

int PlantConfig::substeps_per_control_period() const {
  return static_cast<int>(std::lround(physics_rate_hz / control_rate_hz));
}

PlantConfig parse_plant_config(const ConfigNode& root, const vehicle::VehicleDescription& vehicle) {
  // `node:` is the plant node's block (its lockstep timing), read there; `command_loss:` is
  // read by parse_command_loss_config.
  root.allow_only({"physics_rate_hz", "control_rate_hz", "arms", "rotor_drag_coefficient", "contact", "node", "command_loss"});
  PlantConfig c;
  c.source_file = root.file();
  c.physics_rate_hz = root.get_double_in("physics_rate_hz", 100.0, 100000.0);
  c.control_rate_hz = root.get_double_in("control_rate_hz", 1.0, c.physics_rate_hz);
  const double ratio = c.physics_rate_hz / c.control_rate_hz;
  if (std::abs(ratio - std::round(ratio)) > 1e-9) root.fail("control_rate_hz", "physics_rate_hz must be an integer multiple of it");

  const ConfigNode arms = root["arms"];
  arms.allow_only({"mass_kg", "inertia_kgm2"});
  c.arm_mass_kg = arms.get_positive("mass_kg");
  c.arm_inertia_kgm2 = arms.get_positive("inertia_kgm2");
  if (c.arm_mass_kg * vehicle.rotor_count() >= vehicle.mass_kg) arms.fail("mass_kg", "the arms weigh as much as the whole vehicle");

  c.rotor_drag_coefficient = root.get_double_in("rotor_drag_coefficient", 0.0, 1.0);

  const ConfigNode contact = root["contact"];
  contact.allow_only({"gear_radius_m", "friction_coefficient", "restitution", "airframe_boxes"});
  c.gear_radius_m = contact.get_double_in("gear_radius_m", 0.001, 0.5);
  c.friction_coefficient = contact.get_double_in("friction_coefficient", 0.0, 5.0);
  c.restitution = contact.get_double_in("restitution", 0.0, 1.0);
  // Body z points down: the gear point nearest the airframe has the smallest z.
  double highest_gear_z = 1e9;
  for (const auto& p : vehicle.ground.gear_points_body_m) highest_gear_z = std::min(highest_gear_z, p.z());
  const ConfigNode boxes = contact["airframe_boxes"];
  if (!boxes.is_sequence()) boxes.fail("must be a list");
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const ConfigNode b = boxes.at(i);
    b.allow_only({"size_m", "centre_body_m"});
    CollisionBox box;
    box.size_m = b.get_vector3("size_m");
    if (box.size_m.minCoeff() <= 0.0) b.fail("size_m", "every side must be > 0");
    box.centre_body_m = b.get_vector3("centre_body_m");
    // Standing level, only the gear may touch: the airframe sits above the gear's spheres.
    if (box.centre_body_m.z() + 0.5 * box.size_m.z() >= highest_gear_z) {
      b.fail("centre_body_m", "box reaches down to the gear points: a level landing would touch it");
    }
    c.airframe_boxes.push_back(box);
  }
  return c;
}

PlantConfig load_plant_config(const std::string& path, const vehicle::VehicleDescription& vehicle) {
  return parse_plant_config(ConfigNode::load_file(path), vehicle);
}

}  // namespace vtol::sim
