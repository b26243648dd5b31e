// What sensing produces and consumes, as plain C++ types: the sensor sample a flight
// computer sees (idl/sensing.idl SensorData), the controller's commanded motion it pairs
// with measurements (idl/control.idl ControlSetpoint), and the commanded/measured pairs
// for the detectors (idl/sensing.idl SignalFrame). Headers of the topics are the node's.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>

#include "vtol/common/control_setpoint.hpp"
#include "vtol/common/flight_phase.hpp"
#include "vtol/plant/truth.hpp"

namespace vtol::sensing {

using plant::ActuatorValues;
using plant::kMaxActuators;

// As SensorData: body FRD, world NED, SI units.
struct SensorSample {
  std::uint64_t physics_step = 0;       // of the truth it was made from
  double time_s = 0.0;
  Eigen::Vector3d accel_body_mps2 = Eigen::Vector3d::Zero();  // specific force
  Eigen::Vector3d gyro_body_radps = Eigen::Vector3d::Zero();
  Eigen::Quaterniond attitude_body_to_ned = Eigen::Quaterniond::Identity();
  Eigen::Vector3d euler_rpy_rad = Eigen::Vector3d::Zero();
  bool airspeed_valid = false;
  double airspeed_mps = 0.0;
  bool gnss_valid = false;
  Eigen::Vector3d position_ned_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_ned_mps = Eigen::Vector3d::Zero();
  int actuator_count = 0;
  std::array<bool, kMaxActuators> actuator_feedback_valid{};
  ActuatorValues actuator_feedback = ActuatorValues::Zero();  // rotor thrust estimate N, angles rad
};

using vtol::FlightPhase;

// What the controller commands, as the ControlSetpoint topic carries it.
using vtol::ControlSetpoint;

}  // namespace vtol::sensing
