// The shape in which a channel's input enters its model. Linear is the classic ARX input; a
// hinge (only the part above, or below, a knee) makes a model that stays linear in its
// parameters bend where the physics does: an autopilot loop that saturates beyond a command
// (full or idle throttle past the pitch limit) is a different slope there, learnt by RLS
// like any other, instead of a regime in which the channel must go blind. `magnitude` is
// |x - knee| (a response that is even in its input, such as drag in sideslip).
#pragma once

#include <algorithm>
#include <cmath>

namespace vtol::detection {

enum class InputShape { linear, above, below, magnitude };

struct InputTransform {
  InputShape shape = InputShape::linear;
  double knee = 0.0;   // unit of the input

  double apply(double x) const {
    switch (shape) {
      case InputShape::above: return std::max(x - knee, 0.0);
      case InputShape::below: return std::min(x - knee, 0.0);
      case InputShape::magnitude: return std::abs(x - knee);
      case InputShape::linear: break;
    }
    return x;
  }
};

}  // namespace vtol::detection
