// Translational loops of the rotor-borne phases (take-off, hover, waypoints, landing, and
// the along-track/vertical channels of the transitions), in NED:
//
//   v_sp = v_ff + K_p (p_sp - p)          horizontal |v_sp| and vertical speed limited, and
//                                         at most sqrt(2 a_sp |p_sp - p|) per channel; then
//                                         slewed at a_sp, the slew being fed forward
//   a_sp = a_ff + K_v (v_sp - v) + I      I' = K_i (v_sp - v), clamped; frozen while the
//                                         channel (horizontal or vertical) saturates
//
// a_sp is the kinematic acceleration the vehicle should have (gravity not included): the
// flight controller turns it into a force m (a_sp - g) minus the airframe aerodynamics. The
// integral removes steady disturbances (wind force, thrust or mass error) with zero
// position error at rest. Gains differ between the horizontal and vertical channels.
#pragma once

#include <Eigen/Core>

#include "vtol/control/controller_config.hpp"

namespace vtol::control {

struct AccelerationLimits {
  double horizontal_mps2;
  double up_mps2;
  double down_mps2;
};

struct SpeedLimits {
  double horizontal_mps;
  double climb_mps;
  double descent_mps;
};

// The position loop: a velocity setpoint towards `position_setpoint_ned_m`.
Eigen::Vector3d velocity_setpoint_ned(const MultirotorConfig& config, const Eigen::Vector3d& position_setpoint_ned_m,
                                      const Eigen::Vector3d& position_ned_m, const Eigen::Vector3d& velocity_ff_ned_mps,
                                      const SpeedLimits& limits);

// A velocity setpoint that moves from `previous` towards `target` at most at
// `accel_mps2` (horizontal magnitude and vertical separately): a trapezoidal speed profile
// instead of steps. `accel_ff_ned_mps2` receives the slew, to feed forward.
Eigen::Vector3d slew_velocity_setpoint(const Eigen::Vector3d& previous_ned_mps, const Eigen::Vector3d& target_ned_mps,
                                       double accel_mps2, double dt_s, Eigen::Vector3d& accel_ff_ned_mps2);

class VelocityController {
 public:
  explicit VelocityController(const MultirotorConfig& config);

  Eigen::Vector3d update(const Eigen::Vector3d& velocity_setpoint_ned_mps, const Eigen::Vector3d& velocity_ned_mps,
                         const Eigen::Vector3d& accel_ff_ned_mps2, const AccelerationLimits& limits, double dt_s);
  // Zeroes the integral, or sets it (bumpless hand-over from another law).
  void reset(const Eigen::Vector3d& integral_ned_mps2 = Eigen::Vector3d::Zero());
  const Eigen::Vector3d& integral_ned_mps2() const { return integral_ned_mps2_; }

 private:
  MultirotorConfig config_;
  Eigen::Vector3d integral_ned_mps2_ = Eigen::Vector3d::Zero();
};

}  // namespace vtol::control
