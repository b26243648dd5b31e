// The airspeed the control laws and the allocator use: the pitot completed by the
// acceleration along the flight path. Between two pitot corrections the airspeed changes as
// the vehicle accelerates along its velocity (the wind changes slowly against that), and
// the pitot pulls the estimate back over `time_constant_s`:
//
//   V' = V + (a . v / |v|) dt          (no prediction below 1 m/s: hover, no flight path)
//   V+ = V' + g (pitot - V'),          g = low_pass_gain(tau, dt) = dt / max(tau, dt)
//
// Why: raw, the pitot's sample noise (0.3 m/s at 50 Hz) steps the dynamic pressure, and with
// it every moment a surface makes; where a surface is locked, the rotors answer each step
// (the locked elevator's rotors moved 4x as much after the failure as before). A first-order
// low-pass of the pitot alone would lag a real acceleration by tau; the prediction carries
// it. A time constant of 0 passes the pitot through.
#pragma once

#include <Eigen/Core>

namespace vtol::sensing {

class AirspeedFilter {
 public:
  explicit AirspeedFilter(double time_constant_s = 0.0) : time_constant_s_(time_constant_s) {}

  // One step: the latest pitot reading, the kinematic acceleration (NED, gravity removed as
  // R f + g) and the ground velocity. The first call starts from the pitot.
  double update(double pitot_mps, const Eigen::Vector3d& accel_ned_mps2, const Eigen::Vector3d& velocity_ned_mps, double dt_s);

  double airspeed_mps() const { return airspeed_mps_; }
  bool started() const { return started_; }
  // Continue from a kept estimate (a restart) instead of the next reading.
  void resume(double airspeed_mps) {
    airspeed_mps_ = airspeed_mps;
    started_ = true;
  }
  // Start again from the next reading (the pitot was lost).
  void reset() { started_ = false; }

 private:
  double time_constant_s_;
  bool started_ = false;
  double airspeed_mps_ = 0.0;
};

}  // namespace vtol::sensing
