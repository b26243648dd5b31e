// Plant truth as plain C++ types: what the plant publishes (idl/plant.idl VehicleState and
// ActuatorState, without the header) and what the sensing core consumes.
//
// It lives beside the sensing core because the plant (sim/, built only with VTOL_BUILD_SIM)
// is optional while sensing is not; both link the header-only target vtol_plant_truth.
// Nothing here is DDS: nodes convert to and from the IDL structs at the edge.
// Frames: body FRD, world NED; the attitude rotates body vectors into NED.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "vtol/common/fault_kind.hpp"

namespace vtol::plant {

// Bound on actuators per vehicle, as MAX_ACTUATORS of idl/common.idl.
constexpr int kMaxActuators = 16;
using ActuatorValues = Eigen::Matrix<double, kMaxActuators, 1>;

using vtol::FaultKind;

// Rigid-body truth of the airframe (VehicleState).
struct VehicleTruth {
  std::uint64_t physics_step = 0;
  double time_s = 0.0;
  Eigen::Vector3d position_ned_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_ned_mps = Eigen::Vector3d::Zero();
  // Accelerations are over the last physics step (contact impulses included), the linear
  // ones over the whole control period after step_control_period() (an accelerometer
  // integrates between its samples: a gear's impact in any physics step shows); zero in the
  // initial state, before any step.
  Eigen::Vector3d acceleration_ned_mps2 = Eigen::Vector3d::Zero();  // kinematic, gravity included
  Eigen::Quaterniond attitude_body_to_ned = Eigen::Quaterniond::Identity();
  Eigen::Vector3d euler_rpy_rad = Eigen::Vector3d::Zero();          // ZYX roll, pitch, yaw
  Eigen::Vector3d angular_velocity_body_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_acceleration_body_radps2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d specific_force_body_mps2 = Eigen::Vector3d::Zero();  // ideal accelerometer
  Eigen::Vector3d wind_ned_mps = Eigen::Vector3d::Zero();
  double airspeed_mps = 0.0;           // norm of the air-relative velocity at the centre of gravity
  double angle_of_attack_rad = 0.0;    // atan2(w, u) of the air-relative body velocity
  double sideslip_rad = 0.0;           // asin(v / airspeed)
  bool on_ground = false;              // in contact with the ground this step
  bool crashed = false;                // latched: impact above the vehicle's limit, flipped, airframe contact
};

// Actual actuator outputs after dynamics, limits and failures (ActuatorState).
struct ActuatorTruth {
  int count = 0;
  ActuatorValues value = ActuatorValues::Zero();              // thrust N, tilt and surface rad
  ActuatorValues rotor_speed_radps = ActuatorValues::Zero();  // rotors only, 0 elsewhere
  std::array<FaultKind, kMaxActuators> injected{};            // active faults (truth)
};

// ZYX (yaw-pitch-roll) Euler angles of a body-to-NED rotation, roll and yaw in (-pi, pi],
// pitch in [-pi/2, pi/2].
inline Eigen::Vector3d euler_rpy_from_attitude(const Eigen::Quaterniond& q) {
  const double w = q.w(), x = q.x(), y = q.y(), z = q.z();
  const double roll = std::atan2(2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y));
  const double sin_pitch = std::max(-1.0, std::min(1.0, 2.0 * (w * y - z * x)));
  const double yaw = std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
  return Eigen::Vector3d(roll, std::asin(sin_pitch), yaw);
}

// Body-to-NED rotation from ZYX Euler angles (inverse of euler_rpy_from_attitude).
inline Eigen::Quaterniond attitude_from_euler_rpy(const Eigen::Vector3d& rpy) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()));
}

}  // namespace vtol::plant
