// Horizontal wind from what the controller has: GNSS ground velocity less the pitot's
// airspeed along the nose (no sideslip assumed), low-passed. Updated only while the airspeed
// is high enough for the pitot to point along the flow (wing-borne and fast transition);
// held below it, zero until the first update.
//
// A sideslip the airframe holds (a stuck rudder) reads as wind across the nose; the heading
// such an estimate gives is then the present one, which is what that trim needs.
#pragma once

#include <Eigen/Core>

namespace vtol::control {

struct WindEstimateConfig {
  double time_constant_s = 0.0;    // 0: no estimate (always zero)
  double min_airspeed_mps = 0.0;   // below this the estimate is held
};

class WindEstimate {
 public:
  explicit WindEstimate(const WindEstimateConfig& config) : config_(config) {}

  void update(const Eigen::Vector3d& velocity_ned_mps, const Eigen::Vector3d& nose_ned, double airspeed_mps, double dt_s);
  const Eigen::Vector2d& wind_ne_mps() const { return wind_ne_mps_; }

 private:
  WindEstimateConfig config_;
  Eigen::Vector2d wind_ne_mps_ = Eigen::Vector2d::Zero();
  bool started_ = false;
};

}  // namespace vtol::control
