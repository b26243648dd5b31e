// The core of the example component (docs/ARCHITECTURE.md, "Write a new component"): counts
// the steps whose measured roll or pitch leaves a bound. Plain C++, no DDS.
#pragma once

#include <cmath>
#include <cstdint>

namespace vtol::examples {

class AttitudeEnvelope {
 public:
  explicit AttitudeEnvelope(double limit_rad) : limit_rad_(limit_rad) {}
  // Returns false for a non-finite attitude, which is counted and not judged.
  bool update(double roll_rad, double pitch_rad) {
    if (!std::isfinite(roll_rad) || !std::isfinite(pitch_rad)) {
      ++rejected_;
      return false;
    }
    ++steps_;
    outside_now_ = std::abs(roll_rad) > limit_rad_ || std::abs(pitch_rad) > limit_rad_;
    if (outside_now_) ++steps_outside_;
    return true;
  }
  std::uint64_t steps() const { return steps_; }
  std::uint64_t steps_outside() const { return steps_outside_; }
  std::uint64_t rejected() const { return rejected_; }
  bool outside_now() const { return outside_now_; }

 private:
  double limit_rad_;
  std::uint64_t steps_ = 0, steps_outside_ = 0, rejected_ = 0;
  bool outside_now_ = false;
};

}  // namespace vtol::examples
