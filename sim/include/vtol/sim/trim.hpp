// Trim of the plant's own force models (the same rotor and aerodynamic functions the DART
// plant applies every step): hover with all rotors or with one lost, level cruise with the
// rotors tilted forward, and a power-off glide. Used to start scenarios in trim and to
// check that the vehicle description is physically consistent.
//
// Static equilibrium only (no rates, no wind, wings level, no sideslip). Not a controller.
#pragma once

#include <vector>

#include "vtol/sim/aerodynamics.hpp"
#include "vtol/sim/plant_types.hpp"
#include "vtol/vehicle/vehicle_description.hpp"

namespace vtol::sim {

struct TrimResult {
  bool converged = false;
  double residual_norm = 0.0;            // |net force| + |net moment| left, N and N m
  ActuatorValues actuators = ActuatorValues::Zero();
  double pitch_rad = 0.0;
  double angle_of_attack_rad = 0.0;
  double flight_path_angle_rad = 0.0;    // positive climbing
  double airspeed_mps = 0.0;
  double max_thrust_fraction = 0.0;      // largest rotor thrust over its maximum
  BodyWrench aerodynamic;                // aerodynamic part of the balance (body)
};

// The plant's steady force models at one operating point, gravity included: body wrench
// about the centre of gravity for a body attitude (ZYX roll, pitch, yaw), an air-relative
// body velocity, zero angular velocity and the given actuator values (rotors at the steady
// speed of their thrust).
class StaticForceModel {
 public:
  StaticForceModel(const vehicle::VehicleDescription& vehicle, double rotor_drag_coefficient);

  BodyWrench wrench(const Eigen::Vector3d& euler_rpy_rad, const Eigen::Vector3d& air_velocity_body_mps,
                    const ActuatorValues& actuators) const;
  const AerodynamicModel& aerodynamics() const { return aero_; }
  const vehicle::VehicleDescription& vehicle() const { return vehicle_; }

 private:
  const vehicle::VehicleDescription& vehicle_;
  AerodynamicModel aero_;
  double rotor_drag_coefficient_;
};

// Hover at rest, body level: rotor thrusts and tilts nearest to equal thrust with tilts
// at zero. `lost_rotor` >= 0 removes that rotor (thrust 0); the others and all tilts
// compensate within their limits.
TrimResult solve_hover_trim(const StaticForceModel& model, int lost_rotor = -1);

// Full six-axis trim with failures, wings level and no sideslip: hover at rest when
// `airspeed_mps` is 0, else level flight at that airspeed with the angle of attack solved
// too. All twelve actuators are free within their ranges and the solution is the one
// nearest to `reference` (scaled by each actuator's range): a LOSS fault caps a rotor's
// thrust at efficiency x maximum, a LOCK fault fixes a servo at its angle.
struct TrimCondition {
  double airspeed_mps = 0.0;
  double reference_alpha_rad = 0.0;
  ActuatorValues reference = ActuatorValues::Zero();
  std::vector<ActuatorFault> faults;
};
TrimResult solve_trim(const StaticForceModel& model, const TrimCondition& condition);

// Level flight at `airspeed_mps`, all tilts at `tilt_rad`: angle of attack (= pitch),
// one collective thrust and the elevator balancing lift, drag and pitch moment.
TrimResult solve_cruise_trim(const StaticForceModel& model, double airspeed_mps, double tilt_rad);

// Power-off glide at `airspeed_mps`: angle of attack, flight path angle and elevator.
TrimResult solve_glide_trim(const StaticForceModel& model, double airspeed_mps);

// Largest lift coefficient of the wing plates and the level-flight stall speed it gives,
// V_s = sqrt(2 W / (rho S C_Lmax)).
struct StallPoint {
  double max_lift_coefficient = 0.0;
  double alpha_at_max_rad = 0.0;
  double stall_speed_mps = 0.0;
};
StallPoint wing_stall_point(const vehicle::VehicleDescription& vehicle);

}  // namespace vtol::sim
