// The velocity through the air the aero estimate is evaluated at (air_velocity.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "vtol/control/air_velocity.hpp"

namespace vtol::control {
namespace {

const Eigen::Vector3d kNoseNorth(1, 0, 0);

TEST(AirVelocity, InStillAirIsTheGroundVelocity) {
  for (const Eigen::Vector3d& v : {Eigen::Vector3d(18, 0, 0), Eigen::Vector3d(3, -2, 1), Eigen::Vector3d(-1, 4, -2)}) {
    const Eigen::Vector3d air = air_velocity_ned_mps(v, kNoseNorth, v.norm());
    EXPECT_NEAR((air - v).norm(), 0.0, 1e-12) << v.transpose();
  }
}

// 3 m/s over the ground into a 3 m/s headwind, climbing at 2 m/s: the air comes 18 deg from
// above, not the 34 deg the ground velocity's direction says.
TEST(AirVelocity, AClimbIntoAHeadwindMeetsTheAirAtItsOwnAngle) {
  const Eigen::Vector3d ground(3, 0, -2);
  const double airspeed = std::hypot(6.0, 2.0);
  const Eigen::Vector3d air = air_velocity_ned_mps(ground, kNoseNorth, airspeed);
  EXPECT_NEAR((air - Eigen::Vector3d(6, 0, -2)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(std::atan2(-air.z(), air.x()), std::atan2(2.0, 6.0), 1e-12);
}

TEST(AirVelocity, TheHorizontalFlowFollowsTheGroundTrackNotTheNose) {
  // Moving east with the nose north (a sidestep): the flow comes from the right.
  const Eigen::Vector3d air = air_velocity_ned_mps({0, 4, 0}, kNoseNorth, 5.0);
  EXPECT_NEAR((air - Eigen::Vector3d(0, 5, 0)).norm(), 0.0, 1e-12);
}

TEST(AirVelocity, HoveringInAWindTheAirComesAlongTheNose) {
  const Eigen::Vector3d nose_east_pitched_down(0, std::cos(0.2), std::sin(0.2));
  const Eigen::Vector3d air = air_velocity_ned_mps({0.1, -0.2, 0.0}, nose_east_pitched_down, 3.0);
  EXPECT_NEAR((air - Eigen::Vector3d(0, 3, 0)).norm(), 0.0, 1e-12);  // horizontal: the pitch does not tilt it
}

TEST(AirVelocity, AnAirspeedBelowTheSinkRateLeavesOnlyTheVerticalFlow) {
  // The pitot lags a fast vertical descent: no horizontal part is made up.
  const Eigen::Vector3d air = air_velocity_ned_mps({0, 0, 2.0}, kNoseNorth, 1.5);
  EXPECT_NEAR((air - Eigen::Vector3d(0, 0, 2.0)).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace vtol::control
