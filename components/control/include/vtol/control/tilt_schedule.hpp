// The collective rotor tilt trim against airspeed, for the transitions.
//
// Target: 0 below tilt_schedule_start_airspeed_mps, rising linearly to tilt_fixed_wing_rad
// at the vehicle envelope's transition airspeed, held above it; in multirotor phases the
// target is 0, in fixed-wing flight tilt_fixed_wing_rad. The output follows the target at
// most at the envelope's max_tilt_rate_schedule_radps (both directions) and stays within
// every rotor's tilt range. It schedules the trim only: the allocator may move individual
// tilts around it.
#pragma once

#include "vtol/control/controller_config.hpp"
#include "vtol/control/controller_io.hpp"
#include "vtol/vehicle/vehicle_description.hpp"

namespace vtol::control {

class TiltSchedule {
 public:
  TiltSchedule(const TransitionConfig& config, const vehicle::VehicleDescription& vehicle);

  // The unlimited target for a phase and airspeed.
  double target_rad(FlightPhase phase, double airspeed_mps) const;
  // Moves the trim towards the target by at most rate x dt; returns the new trim.
  double update(FlightPhase phase, double airspeed_mps, double dt_s);
  void reset(double tilt_rad);
  double tilt_rad() const { return tilt_rad_; }

 private:
  double start_airspeed_mps_;
  double end_airspeed_mps_;
  double fixed_wing_tilt_rad_;
  double rate_limit_radps_;
  double min_tilt_rad_;
  double max_tilt_rad_;
  double tilt_rad_ = 0.0;
};

}  // namespace vtol::control
