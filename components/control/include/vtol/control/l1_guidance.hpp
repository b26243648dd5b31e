// L1 lateral guidance for wing-borne line following (Park, Deyst, How 2004; in the form of
// PX4's ECL L1 controller): the lateral acceleration that steers the ground velocity onto
// the line from A to B,
//
//   a_lat = K V^2 / L1 sin(eta),   L1 = zeta T V / pi,   K = 4 zeta^2,
//   eta = asin(cross_track / L1) + (angle from the ground velocity to the line), |eta| <= pi/2
//
// (when far behind A it flies to A first). Positive a_lat turns right. Horizontal (north,
// east) only; altitude is the energy controller's. Period T and damping zeta from config.
#pragma once

#include <Eigen/Core>

#include "vtol/control/controller_config.hpp"

namespace vtol::control {

struct LateralGuidance {
  double lateral_accel_mps2 = 0.0;
  double cross_track_m = 0.0;         // positive: vehicle right of the line
};

LateralGuidance l1_lateral_guidance(const FixedWingConfig& config, const Eigen::Vector3d& line_start_ned_m,
                                    const Eigen::Vector3d& line_end_ned_m, const Eigen::Vector3d& position_ned_m,
                                    const Eigen::Vector3d& velocity_ned_mps);

}  // namespace vtol::control
