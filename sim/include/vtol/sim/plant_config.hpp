// Physics settings of the plant that are not part of the vehicle description: step rates,
// the tilting arms' mass, rotor in-plane drag, and ground-contact geometry and material.
// Read from config/sim/plant.yaml and checked against the vehicle it will simulate.
//
// It holds numbers only; the plant (tiltrotor_plant.hpp) builds its DART world from them.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "vtol/common/config.hpp"
#include "vtol/vehicle/vehicle_description.hpp"

namespace vtol::sim {

// A box of the airframe (fuselage, wing) for contact. Any contact of one with the ground is
// a crash: landing happens on the gear only.
struct CollisionBox {
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d centre_body_m = Eigen::Vector3d::Zero();
};

struct PlantConfig {
  std::string source_file;
  double physics_rate_hz = 1000.0;
  double control_rate_hz = 250.0;          // physics_rate_hz is an integer multiple of it
  // Each tilting arm (motor, rotor, arm) is its own body with its centre of mass on the
  // tilt axis at the rotor hub; the airframe body carries the rest of the vehicle's mass
  // and inertia so that the assembly matches the vehicle description.
  double arm_mass_kg = 0.0;
  double arm_inertia_kgm2 = 0.0;           // isotropic, about the arm's centre of mass
  double rotor_drag_coefficient = 0.0;     // H-force N per (rad/s * m/s)
  double gear_radius_m = 0.02;             // contact spheres; their lowest point is the gear point
  double friction_coefficient = 0.8;
  double restitution = 0.0;
  std::vector<CollisionBox> airframe_boxes;

  double physics_dt_s() const { return 1.0 / physics_rate_hz; }
  int substeps_per_control_period() const;
};

PlantConfig parse_plant_config(const ConfigNode& root, const vehicle::VehicleDescription& vehicle);
PlantConfig load_plant_config(const std::string& path, const vehicle::VehicleDescription& vehicle);

constexpr const char* kDefaultPlantFile = "config/sim/plant.yaml";

}  // namespace vtol::sim
