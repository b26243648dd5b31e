// The commanded motion of one control step, one definition for every component: the
// controller writes it, sensing pairs it with measurements for the detectors, the judge
// scores the flight against it. The core-side twin of ControlSetpoint (idl/control.idl).
#pragma once

#include <Eigen/Core>

#include "vtol/common/flight_phase.hpp"

namespace vtol {

struct ControlSetpoint {
  FlightPhase phase = FlightPhase::kGround;
  Eigen::Vector3d position_ned_m = Eigen::Vector3d::Zero();    // position setpoint (multirotor)
                                                               // or active waypoint (fixed wing)
  Eigen::Vector3d velocity_ned_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d euler_rpy_rad = Eigen::Vector3d::Zero();
  Eigen::Vector3d body_rate_radps = Eigen::Vector3d::Zero();
  double airspeed_mps = 0.0;     // 0 in multirotor phases
  double altitude_m = 0.0;       // height above the origin, up positive
};

}  // namespace vtol
