// The effectiveness model of the flight code: the body wrench the 12 actuators of the
// tiltrotor produce, exactly (nonlinear in tilt) and linearised about an operating point.
//
// Rotor i at thrust T and tilt t, position r, spin sign s, drag torque coefficient c:
//   force  = e T d(t),                     d(t) = (sin t, 0, -cos t) body FRD
//   moment = e T (r x d(t) - s c d(t))     (reaction torque opposes the spin vector)
// Surface j at deflection delta, dynamic pressure q:
//   force  = e q S a delta f,  moment = cp x force   (f: force_axis_body, a: lift slope)
// e is the remaining efficiency of a damaged actuator (1 healthy, 0 lost).
//
// The tilt column of the linearisation is the true Jacobian e T (d'(t); r x d'(t) - s c d'(t)),
// d'(t) = (cos t, 0, sin t): PX4 gives tilts no effectiveness; thrust vectoring needs it.
// This model does not include the airframe's own aerodynamics (wing lift, drag, damping):
// it is what the actuators add, the quantity the allocator distributes. It knows nothing of
// limits, faults or solvers (allocation does). Wrench order: Fx Fy Fz (N), Mx My Mz (N m),
// body FRD about the centre of gravity.
#pragma once

#include <Eigen/Core>

#include "vtol/vehicle/vehicle_description.hpp"

namespace vtol::vehicle {

constexpr int kRotorCount = 4;
constexpr int kSurfaceCount = 4;
constexpr int kActuatorCount = 2 * kRotorCount + kSurfaceCount;  // thrusts, tilts, surfaces
constexpr int kWrenchSize = 6;

using Wrench = Eigen::Matrix<double, kWrenchSize, 1>;
using ActuatorVector = Eigen::Matrix<double, kActuatorCount, 1>;
using EffectivenessMatrix = Eigen::Matrix<double, kWrenchSize, kActuatorCount>;

// Remaining efficiency of each rotor (thrust and everything it carries) and each surface.
struct ActuatorEfficiency {
  Eigen::Matrix<double, kRotorCount, 1> rotor = Eigen::Matrix<double, kRotorCount, 1>::Ones();
  Eigen::Matrix<double, kSurfaceCount, 1> surface = Eigen::Matrix<double, kSurfaceCount, 1>::Ones();
};

class EffectivenessModel {
 public:
  // Needs exactly 4 rotors and 4 surfaces (actuator order of the description); anything else
  // is a ConfigError naming the vehicle file.
  explicit EffectivenessModel(const VehicleDescription& vehicle);

  // Exact wrench of a command (thrusts N, tilts rad, surfaces rad) at dynamic pressure q.
  Wrench wrench(const ActuatorVector& command, double dynamic_pressure_pa,
                const ActuatorEfficiency& efficiency = ActuatorEfficiency()) const;

  // d wrench / d command at an operating point (thrusts, tilts; surfaces enter linearly).
  EffectivenessMatrix matrix(const ActuatorVector& operating_point, double dynamic_pressure_pa,
                             const ActuatorEfficiency& efficiency = ActuatorEfficiency()) const;

  // Wrench of rotor i per newton of thrust at a tilt, g(t), and its derivative g'(t).
  // Since d'' = -d, g'' = -g: what an exact Hessian of the nonlinear formulation needs.
  Wrench rotor_unit_wrench(int rotor, double tilt_rad) const;
  Wrench rotor_unit_wrench_tilt_derivative(int rotor, double tilt_rad) const;
  // Wrench of surface j per rad of deflection at dynamic pressure q.
  Wrench surface_unit_wrench(int surface, double dynamic_pressure_pa) const;

  // q = rho V^2 / 2 with the vehicle's air density.
  double dynamic_pressure_pa(double airspeed_mps) const;

 private:
  struct Rotor {
    Eigen::Vector3d position_body_m;
    double reaction_torque_m;  // -spin_sign * drag_torque_coefficient
  };
  struct Surface {
    Eigen::Vector3d force_per_pa_rad_body;  // f S a
    Eigen::Vector3d centre_of_pressure_body_m;
  };
  Wrench rotor_wrench_along(int rotor, const Eigen::Vector3d& direction_body) const;

  Rotor rotors_[kRotorCount];
  Surface surfaces_[kSurfaceCount];
  double air_density_kgpm3_;
};

}  // namespace vtol::vehicle
