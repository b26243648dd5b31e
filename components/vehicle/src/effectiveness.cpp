// Effectiveness model: exact actuator wrench and its Jacobian (see effectiveness.hpp).
#include "vtol/vehicle/effectiveness.hpp"

#include <Eigen/Geometry>  // cross products
#include <cmath>
#include <string>

namespace vtol::vehicle {

EffectivenessModel::EffectivenessModel(const VehicleDescription& vehicle)
    : air_density_kgpm3_(vehicle.air_density_kgpm3) {
  if (vehicle.rotor_count() != kRotorCount) {
    throw ConfigError(vehicle.source_file, 0, "rotors",
                      "the effectiveness model needs " + std::to_string(kRotorCount) + " rotors, got " +
                          std::to_string(vehicle.rotor_count()));
  }
  if (static_cast<int>(vehicle.surfaces.size()) != kSurfaceCount) {
    throw ConfigError(vehicle.source_file, 0, "surfaces",
                      "the effectiveness model needs " + std::to_string(kSurfaceCount) + " surfaces, got " +
                          std::to_string(vehicle.surfaces.size()));
  }
  for (int i = 0; i < kRotorCount; ++i) {
    const RotorDescription& r = vehicle.rotors[i];
    rotors_[i].position_body_m = r.position_body_m;
    rotors_[i].reaction_torque_m = -r.spin_sign() * r.drag_torque_coefficient_m;
  }
  for (int j = 0; j < kSurfaceCount; ++j) {
    const SurfaceDescription& s = vehicle.surfaces[j];
    surfaces_[j].force_per_pa_rad_body = s.force_axis_body * s.area_m2 * s.lift_slope_per_rad;
    surfaces_[j].centre_of_pressure_body_m = s.centre_of_pressure_body_m;
  }
}

// Force along a unit-thrust direction and its moment: arm cross force plus reaction torque.
Wrench EffectivenessModel::rotor_wrench_along(int rotor, const Eigen::Vector3d& direction_body) const {
  const Rotor& r = rotors_[rotor];
  Wrench w;
  w.head<3>() = direction_body;
  w.tail<3>() = r.position_body_m.cross(direction_body) + r.reaction_torque_m * direction_body;
  return w;
}

Wrench EffectivenessModel::rotor_unit_wrench(int rotor, double tilt_rad) const {
  return rotor_wrench_along(rotor, Eigen::Vector3d(std::sin(tilt_rad), 0.0, -std::cos(tilt_rad)));
}

Wrench EffectivenessModel::rotor_unit_wrench_tilt_derivative(int rotor, double tilt_rad) const {
  // The wrench is linear in the direction, so g'(t) is the wrench along d'(t).
  return rotor_wrench_along(rotor, Eigen::Vector3d(std::cos(tilt_rad), 0.0, std::sin(tilt_rad)));
}

Wrench EffectivenessModel::surface_unit_wrench(int surface, double dynamic_pressure_pa) const {
  const Surface& s = surfaces_[surface];
  Wrench w;
  w.head<3>() = dynamic_pressure_pa * s.force_per_pa_rad_body;
  w.tail<3>() = s.centre_of_pressure_body_m.cross(w.head<3>());
  return w;
}

Wrench EffectivenessModel::wrench(const ActuatorVector& command, double dynamic_pressure_pa,
                                  const ActuatorEfficiency& efficiency) const {
  Wrench w = Wrench::Zero();
  for (int i = 0; i < kRotorCount; ++i) {
    w += efficiency.rotor[i] * command[i] * rotor_unit_wrench(i, command[kRotorCount + i]);
  }
  for (int j = 0; j < kSurfaceCount; ++j) {
    w += efficiency.surface[j] * command[2 * kRotorCount + j] * surface_unit_wrench(j, dynamic_pressure_pa);
  }
  return w;
}

EffectivenessMatrix EffectivenessModel::matrix(const ActuatorVector& operating_point, double dynamic_pressure_pa,
                                               const ActuatorEfficiency& efficiency) const {
  EffectivenessMatrix b;
  for (int i = 0; i < kRotorCount; ++i) {
    const double tilt_rad = operating_point[kRotorCount + i];
    b.col(i) = efficiency.rotor[i] * rotor_unit_wrench(i, tilt_rad);
    b.col(kRotorCount + i) =
        efficiency.rotor[i] * operating_point[i] * rotor_unit_wrench_tilt_derivative(i, tilt_rad);
  }
  for (int j = 0; j < kSurfaceCount; ++j) {
    b.col(2 * kRotorCount + j) = efficiency.surface[j] * surface_unit_wrench(j, dynamic_pressure_pa);
  }
  return b;
}

double EffectivenessModel::dynamic_pressure_pa(double airspeed_mps) const {
  return 0.5 * air_density_kgpm3_ * airspeed_mps * airspeed_mps;
}

}  // namespace vtol::vehicle
