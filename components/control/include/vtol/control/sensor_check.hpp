// Input validation of one SensorEstimate before the controller uses it: every number
// finite, the attitude quaternion of unit norm (within tolerance), a valid airspeed not
// negative, and a GNSS fix (position and velocity are needed in every phase). It only
// classifies: the flight controller counts and rejects.
#pragma once

#include <cstddef>

#include "vtol/control/controller_io.hpp"

namespace vtol::control {

enum class SampleVerdict { kGood, kNonFinite, kBadQuaternion, kBadAirspeed, kNoGnss };
constexpr std::size_t kSampleVerdictCount = 5;

const char* to_string(SampleVerdict verdict);

SampleVerdict check_sample(const SensorEstimate& sample, double quaternion_norm_tolerance);

}  // namespace vtol::control
