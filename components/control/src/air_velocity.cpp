// Velocity through the air (see air_velocity.hpp).
#include "vtol/control/air_velocity.hpp"

#include <algorithm>
#include <cmath>

namespace vtol::control {

namespace {
constexpr double kMinGroundSpeedMps = 0.5;  // below it the direction is the nose's
}

Eigen::Vector3d air_velocity_ned_mps(const Eigen::Vector3d& ground_velocity_ned_mps, const Eigen::Vector3d& nose_ned,
                                     double airspeed_mps) {
  const double down_mps = ground_velocity_ned_mps.z();
  Eigen::Vector2d direction = ground_velocity_ned_mps.head<2>();
  if (direction.norm() < kMinGroundSpeedMps) direction = nose_ned.head<2>();
  // A nose straight up or down leaves no horizontal direction: north, by convention.
  direction = direction.norm() > 1e-6 ? Eigen::Vector2d(direction.normalized()) : Eigen::Vector2d::UnitX();
  const double horizontal_mps = std::sqrt(std::max(0.0, airspeed_mps * airspeed_mps - down_mps * down_mps));
  return Eigen::Vector3d(horizontal_mps * direction.x(), horizontal_mps * direction.y(), down_mps);
}

}  // namespace vtol::control
