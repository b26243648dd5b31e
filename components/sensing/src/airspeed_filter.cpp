// The airspeed filter (see airspeed_filter.hpp).
#include "vtol/sensing/airspeed_filter.hpp"

#include <algorithm>

#include "vtol/common/low_pass.hpp"

namespace vtol::sensing {

namespace {
constexpr double kMinPathSpeedMps = 1.0;  // below it the velocity has no useful direction
}

double AirspeedFilter::update(double pitot_mps, const Eigen::Vector3d& accel_ned_mps2, const Eigen::Vector3d& velocity_ned_mps,
                              double dt_s) {
  if (!started_ || time_constant_s_ <= 0.0) {
    started_ = true;
    airspeed_mps_ = pitot_mps;
    return airspeed_mps_;
  }
  const double speed_mps = velocity_ned_mps.norm();
  if (speed_mps >= kMinPathSpeedMps) airspeed_mps_ += accel_ned_mps2.dot(velocity_ned_mps) / speed_mps * dt_s;
  airspeed_mps_ += low_pass_gain(time_constant_s_, dt_s) * (pitot_mps - airspeed_mps_);
  airspeed_mps_ = std::max(airspeed_mps_, 0.0);
  return airspeed_mps_;
}

}  // namespace vtol::sensing
