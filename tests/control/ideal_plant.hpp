// Test-only plant for the controller's closed-loop tests: an ideal rigid body in 6 DoF
// that receives the commanded actuator wrench directly (ideal allocation: no rotor, servo
// or surface dynamics, no limits), plus gravity, an optional constant disturbance force,
// a flat ground at z = 0 and, optionally, a simple airframe aerodynamic model and a
// first-order lag on the wrench.
//
// The aerodynamic model is deliberately NOT the controller's estimate: one lumped wing
// with its own (lower) lift slope, higher drag, a lift coefficient that saturates at
// cl_max, a vertical-tail side force against sideslip and rotational damping. The
// controller must cope with the mismatch through its integrators, as it will in the real
// plant. It is no substitute for the DART plant in sim/.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "vtol/control/controller_io.hpp"
#include "vtol/vehicle/vehicle_description.hpp"

namespace vtol::control::test {

struct TestAeroModel {
  bool enabled = false;
  double air_density_kgpm3 = 1.225;
  double wing_area_m2 = 1.0;
  double lift_slope_per_rad = 4.3;          // the vehicle file says 4.75
  double zero_lift_alpha_rad = -0.06;
  double cl_max = 1.2;
  double drag_zero = 0.03;                  // the vehicle file says 0.02
  double induced_drag_factor = 0.09;
  double fuselage_drag_area_m2 = 0.03;      // the vehicle file says 0.02
  Eigen::Vector3d wing_centre_of_pressure_body_m = Eigen::Vector3d(-0.03, 0.0, -0.05);
  double side_force_area_slope_m2 = 0.12;   // vertical tail: area x lift slope per rad
  Eigen::Vector3d tail_centre_of_pressure_body_m = Eigen::Vector3d(-0.6, 0.0, -0.1);
  Eigen::Vector3d damping_nm_per_radps_per_pa = Eigen::Vector3d(0.0015, 0.002, 0.001);
};

struct PlantState {
  Eigen::Vector3d position_ned_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_ned_mps = Eigen::Vector3d::Zero();
  Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();   // body -> NED
  Eigen::Vector3d rate_body_radps = Eigen::Vector3d::Zero();
};

class IdealPlant {
 public:
  IdealPlant(const vehicle::VehicleDescription& vehicle, const TestAeroModel& aero);

  // Holds `wrench` (body, at the CG) for dt_s, integrated with RK4 at <= 1 ms substeps.
  void step(const WrenchSetpoint& wrench, double dt_s);

  void set_state(const PlantState& state) { state_ = state; }
  const PlantState& state() const { return state_; }
  void set_disturbance_force_ned(const Eigen::Vector3d& force_n) { disturbance_ned_n_ = force_n; }
  // First-order lag between the commanded and the applied wrench (0: ideal), a stand-in for
  // rotor spin-up and servo lag when probing robustness.
  void set_wrench_time_constant(double tau_s) { wrench_time_constant_s_ = tau_s; }
  // Perfect sensing: truth, with the specific force of the last step.
  SensorEstimate sense() const;
  bool on_ground() const { return on_ground_; }
  double touchdown_speed_mps() const { return touchdown_speed_mps_; }  // largest at ground contact
  // The test model's aerodynamic force and moment on the airframe (body), for checks.
  void aero_wrench(const PlantState& s, Eigen::Vector3d& force_body_n, Eigen::Vector3d& moment_body_nm) const;

 private:
  struct Derivative {
    Eigen::Vector3d dp, dv;
    Eigen::Vector4d dq;
    Eigen::Vector3d dw;
  };
  Derivative derivative(const PlantState& s, const WrenchSetpoint& wrench) const;
  static PlantState advance(const PlantState& s, const Derivative& d, double h);
  void contact_ground();

  double mass_kg_;
  double gravity_mps2_;
  Eigen::Matrix3d inertia_kgm2_;
  Eigen::Matrix3d inertia_inverse_;
  TestAeroModel aero_;
  PlantState state_;
  Eigen::Vector3d disturbance_ned_n_ = Eigen::Vector3d::Zero();
  double wrench_time_constant_s_ = 0.0;
  WrenchSetpoint applied_;
  Eigen::Vector3d specific_force_body_ = Eigen::Vector3d::Zero();
  bool on_ground_ = false;
  double touchdown_speed_mps_ = 0.0;
};

}  // namespace vtol::control::test
