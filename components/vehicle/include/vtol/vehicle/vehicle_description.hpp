// The vehicle description: geometry, mass properties, actuators and their limits, rotor and
// aerodynamic coefficients, read once from config/vehicle/*.yaml.
//
// Shared by the flight code (control, allocation, identification) and the plant. It holds
// numbers only; physics lives in the effectiveness model (flight code) and in sim/ (truth).
// Frames: body FRD with origin at the centre of gravity. Units SI, angles rad.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "vtol/common/config.hpp"

namespace vtol::vehicle {

enum class SpinDirection { kCounterClockwise, kClockwise };  // seen from above

struct RotorDescription {
  std::string name;
  Eigen::Vector3d position_body_m;
  SpinDirection spin;
  double thrust_coefficient_n_per_radps2;   // T = k omega^2
  double max_speed_radps;
  double max_thrust_n;                      // k * max_speed^2
  double drag_torque_coefficient_m;         // reaction torque = c * T
  double time_constant_up_s;
  double time_constant_down_s;
  // Tilt servo of this rotor's arm (axis body y; 0 = thrust up, positive = forward).
  double tilt_min_rad;
  double tilt_max_rad;
  double tilt_rate_limit_radps;
  double tilt_time_constant_s;

  // +1 for counter-clockwise seen from above, -1 for clockwise. The reaction torque on the
  // body is -spin_sign * c * T * thrust_direction (opposite to the rotor's spin vector).
  double spin_sign() const { return spin == SpinDirection::kCounterClockwise ? 1.0 : -1.0; }
  // Unit thrust direction in body for a tilt angle: (sin t, 0, -cos t).
  static Eigen::Vector3d thrust_direction_body(double tilt_rad);
};

struct SurfaceDescription {
  std::string name;
  std::string plate;                        // the aerodynamic plate it modifies
  double area_m2;
  Eigen::Vector3d centre_of_pressure_body_m;
  Eigen::Vector3d force_axis_body;          // unit direction of force for positive deflection
  double lift_slope_per_rad;                // dC/d(deflection)
  double min_rad;
  double max_rad;
  double rate_limit_radps;
  double time_constant_s;
};

struct PlateDescription {
  std::string name;
  double area_m2;
  Eigen::Vector3d centre_of_pressure_body_m;
  Eigen::Vector3d normal_body;              // unit lift normal at zero incidence
  Eigen::Vector3d span_axis_body;           // unit; flow along it produces no lift
  double lift_slope_per_rad;
  double zero_lift_alpha_rad;
  double stall_alpha_rad;
  double post_stall_lift_slope_per_rad;
  double drag_zero;
  double induced_drag_factor;
};

enum class ActuatorKind { kRotorThrust, kTilt, kSurface };

// One entry of the actuator vector every topic uses.
struct ActuatorInfo {
  std::string name;                         // e.g. "rotor_front_right", "tilt_front_right", "elevator"
  ActuatorKind kind;
  int component;                            // rotor index (thrust, tilt) or surface index
  double min;                               // N for thrust, rad otherwise
  double max;
  double rate_limit_per_s;                  // N/s or rad/s; infinity when none
};

struct GroundDescription {
  std::vector<Eigen::Vector3d> gear_points_body_m;
  double crash_vertical_speed_mps;
  double crash_tilt_rad;
};

struct EnvelopeDescription {
  double cruise_airspeed_mps;
  double stall_airspeed_mps;
  double transition_airspeed_mps;
  double max_tilt_rate_schedule_radps;
};

struct VehicleDescription {
  std::string name;
  std::string source_file;
  double mass_kg;
  double gravity_mps2;
  double air_density_kgpm3;
  Eigen::Matrix3d inertia_kgm2;
  std::vector<RotorDescription> rotors;
  std::vector<SurfaceDescription> surfaces;
  std::vector<PlateDescription> plates;
  double fuselage_drag_area_m2;
  Eigen::Vector3d damping_nm_per_radps_per_pa;
  EnvelopeDescription envelope;
  GroundDescription ground;
  std::vector<ActuatorInfo> actuators;      // rotors, then tilts, then surfaces

  double weight_n() const { return mass_kg * gravity_mps2; }
  int actuator_count() const { return static_cast<int>(actuators.size()); }
  int rotor_count() const { return static_cast<int>(rotors.size()); }
  int thrust_index(int rotor) const { return rotor; }
  int tilt_index(int rotor) const { return rotor_count() + rotor; }
  int surface_index(int surface) const { return 2 * rotor_count() + surface; }
  // Index of a named actuator, -1 when there is none.
  int actuator_index(const std::string& name) const;
  double wing_area_m2() const;              // plates whose name starts with "wing"
};

// Loads and validates a vehicle file. Any missing, malformed or inconsistent field is a
// ConfigError naming file, line and field.
VehicleDescription load_vehicle(const std::string& path);
VehicleDescription parse_vehicle(const ConfigNode& root);
// The index of the actuator `node[key]` names; a ConfigError at that key naming the vehicle
// when it has none of that name (fault entries of scenarios and of kept state).
int actuator_named(const ConfigNode& node, const std::string& key, const VehicleDescription& vehicle);

// The default vehicle file of the repository, relative to the source root.
constexpr const char* kDefaultVehicleFile = "config/vehicle/tiltrotor.yaml";

}  // namespace vtol::vehicle
