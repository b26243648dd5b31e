// Per-rotor tilt trims that replace the scheduled one (the aim of an idle rotor's tilt,
// idle_tilt_aim.hpp), as the problem builder takes them.
#pragma once

#include <array>

#include "vtol/allocation/allocation_types.hpp"

namespace vtol::allocation {

struct TiltTrimOverride {
  std::array<bool, kRotorCount> aimed{};
  std::array<double, kRotorCount> tilt_rad{};
};

}  // namespace vtol::allocation
