// A phase switch that changes the law computing the attitude setpoint (the back-transition's
// wing-trim pitch to the multirotor's thrust-vector attitude) would step the setpoint. The
// blend starts from the last setpoint of the old law and reaches the new law's own in
// `duration_s`, along the shortest rotation with a weight that falls linearly, so the rate
// loop sees a ramp instead of a step.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>

namespace vtol::control {

class AttitudeBlend {
 public:
  // From `from`, over duration_s (0: no blend).
  void start(const Eigen::Quaterniond& from, double duration_s) {
    from_ = from;
    duration_s_ = duration_s;
    left_s_ = duration_s;
  }
  // The setpoint to fly this step instead of the new law's `to`; advances by dt_s.
  Eigen::Quaterniond apply(const Eigen::Quaterniond& to, double dt_s) {
    if (!(left_s_ > 0.0)) return to;
    const double weight_from = std::clamp(left_s_ / duration_s_, 0.0, 1.0);
    left_s_ -= dt_s;
    return to.slerp(weight_from, from_).normalized();
  }
  bool active() const { return left_s_ > 0.0; }
  void cancel() { left_s_ = 0.0; }

 private:
  Eigen::Quaterniond from_ = Eigen::Quaterniond::Identity();
  double duration_s_ = 0.0;
  double left_s_ = 0.0;
};

}  // namespace vtol::control
