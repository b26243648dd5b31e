// Angle wrap-around for signals such as yaw (heading) that jump between +180 and -180 deg.
// wrap_angle maps a difference into [-period/2, period/2); AngleUnwrapper turns a wrapped
// measurement into a continuous one by accumulating wrapped increments, so a model never
// sees a 360 deg step. The period is a parameter: 360 for degrees, 2 pi for radians.
#pragma once

#include <cmath>

namespace vtol::detection {

inline double wrap_angle(double angle, double period) {
  const double half = 0.5 * period;
  double wrapped = std::fmod(angle + half, period);
  if (wrapped < 0.0) wrapped += period;
  return wrapped - half;
}

class AngleUnwrapper {
 public:
  explicit AngleUnwrapper(double period) : period_(period) {}
  // Continuous angle for a new wrapped sample: the previous continuous value plus the
  // shortest signed increment from the previous wrapped value.
  double update(double wrapped) {
    if (!started_) {
      started_ = true;
      continuous_ = wrapped;
    } else {
      continuous_ += wrap_angle(wrapped - last_wrapped_, period_);
    }
    last_wrapped_ = wrapped;
    return continuous_;
  }
  double period() const { return period_; }

 private:
  double period_;
  bool started_ = false;
  double last_wrapped_ = 0.0;
  double continuous_ = 0.0;
};

}  // namespace vtol::detection
