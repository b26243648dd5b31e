// What the control laws see of the vehicle each step (derived once from a validated
// SensorEstimate), and what a phase law asks of the common attitude/wrench stage. Plain
// data, no logic.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

#include "vtol/control/airframe_aero_estimate.hpp"

namespace vtol::control {

struct FlightState {
  Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();   // body -> NED
  Eigen::Matrix3d body_to_ned = Eigen::Matrix3d::Identity();
  Eigen::Vector3d euler_rpy_rad = Eigen::Vector3d::Zero();
  Eigen::Vector3d rate_body_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d position_ned_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_ned_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_ned_mps2 = Eigen::Vector3d::Zero();       // kinematic (gravity removed)
  double airspeed_mps = 0.0;
  Eigen::Vector2d wind_ne_mps = Eigen::Vector2d::Zero();           // horizontal estimate
  Eigen::Vector3d air_velocity_ned_mps = Eigen::Vector3d::Zero();  // through the air (air_velocity.hpp)
  AeroWrench aero;                                                 // airframe estimate, body

  double yaw_rad() const { return euler_rpy_rad.z(); }
  double ground_speed_mps() const { return velocity_ned_mps.head<2>().norm(); }
  // The heading of the ground velocity, or `fallback_rad` below 1 m/s.
  double ground_course_rad(double fallback_rad) const {
    return ground_speed_mps() > 1.0 ? std::atan2(velocity_ned_mps.y(), velocity_ned_mps.x()) : fallback_rad;
  }
  // The heading of the velocity through the air (ground velocity less the wind estimate),
  // or `fallback_rad` below 1 m/s.
  double air_course_rad(double fallback_rad) const {
    const Eigen::Vector2d air = velocity_ned_mps.head<2>() - wind_ne_mps;
    return air.norm() > 1.0 ? std::atan2(air.y(), air.x()) : fallback_rad;
  }
};

// The output of one phase law for one step.
struct PhaseCommand {
  Eigen::Vector3d force_body_n = Eigen::Vector3d::Zero();          // actuator force (airframe
                                                                   // aerodynamics subtracted)
  Eigen::Quaterniond attitude_setpoint = Eigen::Quaterniond::Identity();
  Eigen::Vector3d rate_feedforward_body_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d position_setpoint_ned_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_setpoint_ned_mps = Eigen::Vector3d::Zero();
  double airspeed_setpoint_mps = 0.0;
  double altitude_setpoint_m = 0.0;
};

}  // namespace vtol::control
