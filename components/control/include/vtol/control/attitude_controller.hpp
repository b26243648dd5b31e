// Quaternion attitude loop and body-rate PI loop: attitude setpoint -> body-rate setpoint
// -> total body moment the vehicle needs (before subtracting the airframe's own
// aerodynamic moment, which the flight controller does).
//
//   q_e = q^-1 q_sp (error in body axes, sign chosen for the short way round)
//   omega_sp = sat(K_att . 2 vec(q_e) + omega_ff, max_rate)
//   M = J (K_rate . (omega_sp - omega) + I) + omega x J omega,  I' = K_i . (omega_sp - omega)
//
// (the tilt-prioritised quaternion law of Brescianini, Hehn, D'Andrea 2013 without the
// split, and the rigid-body Euler equation). The integral I is clamped per axis and frozen
// on saturated axes: where the rate setpoint saturates, and, in the direction the
// actuators could not deliver, where the moment did not get allocated (set_saturation:
// the allocator's unallocated moment of the previous step, as PX4's rate controller takes
// it from its control allocator), so an axis the damaged vehicle cannot drive does not
// wind up. Gains are per body axis; there are two gain sets (rotor- and
// wing-borne) chosen per call. It does not allocate or know any actuator.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/Geometry>

#include "vtol/control/controller_config.hpp"

namespace vtol::control {

struct AttitudeCommand {
  Eigen::Vector3d rate_setpoint_body_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment_body_nm = Eigen::Vector3d::Zero();
};

class AttitudeController {
 public:
  explicit AttitudeController(const Eigen::Matrix3d& inertia_kgm2);

  AttitudeCommand update(const AttitudeGains& gains, const Eigen::Quaterniond& attitude,
                         const Eigen::Vector3d& rate_body_radps, const Eigen::Quaterniond& attitude_setpoint,
                         const Eigen::Vector3d& rate_feedforward_body_radps, double dt_s);
  void reset() {
    integral_radps2_.setZero();
    saturated_positive_.setZero();
    saturated_negative_.setZero();
  }
  // Per axis: 1 where more positive (negative) moment was asked than delivered.
  void set_saturation(const Eigen::Vector3d& positive, const Eigen::Vector3d& negative) {
    saturated_positive_ = positive;
    saturated_negative_ = negative;
  }
  const Eigen::Vector3d& integral_radps2() const { return integral_radps2_; }
  void set_integral(const Eigen::Vector3d& integral_radps2) { integral_radps2_ = integral_radps2; }  // a restart's

 private:
  Eigen::Matrix3d inertia_kgm2_;
  Eigen::Vector3d integral_radps2_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d saturated_positive_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d saturated_negative_ = Eigen::Vector3d::Zero();
};

}  // namespace vtol::control
