// Horizontal wind estimate (see wind_estimate.hpp).
#include "vtol/control/wind_estimate.hpp"

#include "vtol/common/low_pass.hpp"

namespace vtol::control {

void WindEstimate::update(const Eigen::Vector3d& velocity_ned_mps, const Eigen::Vector3d& nose_ned, double airspeed_mps,
                          double dt_s) {
  if (!(config_.time_constant_s > 0.0) || airspeed_mps < config_.min_airspeed_mps) return;
  const Eigen::Vector2d measured = velocity_ned_mps.head<2>() - airspeed_mps * nose_ned.head<2>();
  if (!measured.allFinite()) return;
  if (!started_) {
    wind_ne_mps_ = measured;  // an air start in wind: from the first sample, no transient
    started_ = true;
    return;
  }
  wind_ne_mps_ += low_pass_gain(config_.time_constant_s, dt_s) * (measured - wind_ne_mps_);
}

}  // namespace vtol::control
