// Input validation of a sensor estimate (see sensor_check.hpp).
#include "vtol/control/sensor_check.hpp"

#include <cmath>

namespace vtol::control {

const char* to_string(SampleVerdict verdict) {
  switch (verdict) {
    case SampleVerdict::kGood: return "good";
    case SampleVerdict::kNonFinite: return "non-finite value";
    case SampleVerdict::kBadQuaternion: return "attitude quaternion not of unit norm";
    case SampleVerdict::kBadAirspeed: return "negative airspeed";
    case SampleVerdict::kNoGnss: return "no GNSS fix";
  }
  return "unknown";
}

SampleVerdict check_sample(const SensorEstimate& s, double quaternion_norm_tolerance) {
  const bool finite = s.accel_body_mps2.allFinite() && s.gyro_body_radps.allFinite() && s.attitude_q_wxyz.allFinite() &&
                      s.euler_rpy_rad.allFinite() && s.position_ned_m.allFinite() && s.velocity_ned_mps.allFinite() &&
                      (!s.airspeed_valid || std::isfinite(s.airspeed_mps));
  if (!finite) return SampleVerdict::kNonFinite;
  if (std::abs(s.attitude_q_wxyz.norm() - 1.0) > quaternion_norm_tolerance) return SampleVerdict::kBadQuaternion;
  if (s.airspeed_valid && s.airspeed_mps < 0.0) return SampleVerdict::kBadAirspeed;
  if (!s.gnss_valid) return SampleVerdict::kNoGnss;
  return SampleVerdict::kGood;
}

}  // namespace vtol::control
