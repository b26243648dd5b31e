// Tilt trim schedule against airspeed (see tilt_schedule.hpp).
#include "vtol/control/tilt_schedule.hpp"

#include <algorithm>
#include <limits>

namespace vtol::control {

TiltSchedule::TiltSchedule(const TransitionConfig& config, const vehicle::VehicleDescription& vehicle)
    : start_airspeed_mps_(config.tilt_schedule_start_airspeed_mps),
      end_airspeed_mps_(vehicle.envelope.transition_airspeed_mps),
      fixed_wing_tilt_rad_(config.tilt_fixed_wing_rad),
      rate_limit_radps_(vehicle.envelope.max_tilt_rate_schedule_radps),
      min_tilt_rad_(-std::numeric_limits<double>::infinity()),
      max_tilt_rad_(std::numeric_limits<double>::infinity()) {
  for (const auto& r : vehicle.rotors) {
    min_tilt_rad_ = std::max(min_tilt_rad_, r.tilt_min_rad);
    max_tilt_rad_ = std::min(max_tilt_rad_, r.tilt_max_rad);
  }
  reset(0.0);
}

double TiltSchedule::target_rad(FlightPhase phase, double airspeed_mps) const {
  switch (phase) {
    case FlightPhase::kFixedWing: return fixed_wing_tilt_rad_;
    case FlightPhase::kTransitionToFixedWing:
    case FlightPhase::kTransitionToMultirotor: {
      const double s = (airspeed_mps - start_airspeed_mps_) / (end_airspeed_mps_ - start_airspeed_mps_);
      return std::clamp(s, 0.0, 1.0) * fixed_wing_tilt_rad_;
    }
    default: return 0.0;
  }
}

double TiltSchedule::update(FlightPhase phase, double airspeed_mps, double dt_s) {
  const double step = rate_limit_radps_ * dt_s;
  const double target = std::clamp(target_rad(phase, airspeed_mps), min_tilt_rad_, max_tilt_rad_);
  tilt_rad_ += std::clamp(target - tilt_rad_, -step, step);
  return tilt_rad_;
}

void TiltSchedule::reset(double tilt_rad) { tilt_rad_ = std::clamp(tilt_rad, min_tilt_rad_, max_tilt_rad_); }

}  // namespace vtol::control
