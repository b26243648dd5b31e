// The velocity through the air, in NED, from what the controller measures: the GNSS ground
// velocity and the pitot's airspeed (a magnitude), assuming no vertical wind.
//
// The vertical part is the ground velocity's. The horizontal part takes what the airspeed
// leaves beside it, along the ground track, or along the nose below 0.5 m/s over the ground
// (hover). Scaling the whole ground velocity to the airspeed instead turns a climb into a
// headwind into a flow from far above: 3 m/s over the ground into a 3 m/s wind, climbing at
// 2 m/s, is 34 deg of incidence that way against the true 18, and the aero estimate's
// phantom downforce asked for more thrust, which climbed faster (1.9 m over a 6 m leg).
//
// The horizontal direction is not corrected by the wind estimate: that estimate assumes no
// sideslip (wind_estimate.hpp), so taking it out would also take out every sideslip the
// airframe really holds (a stuck rudder's).
#pragma once

#include <Eigen/Core>

namespace vtol::control {

Eigen::Vector3d air_velocity_ned_mps(const Eigen::Vector3d& ground_velocity_ned_mps, const Eigen::Vector3d& nose_ned,
                                     double airspeed_mps);

}  // namespace vtol::control
