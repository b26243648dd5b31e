// Position and velocity estimate of the controller: a second-order complementary filter
// per NED axis that propagates with the accelerometer (kinematic acceleration R f + g) and
// is pulled towards the GNSS position and velocity through the velocity state only:
//
//   p+ = p + v dt + a dt^2 / 2
//   v+ = v + (a + w^2 (p_gnss - p) + (v_gnss - v) / tau_v) dt,     w = 1 / tau_p
//
// Why: a raw 10 Hz GNSS fix with 0.5-0.8 m of noise, fed through the position gain, makes
// a step in the attitude and thrust setpoints at every fix; a first-order correction of
// the position itself still steps the position's rate, which the multirotor law's
// setpoint feedforward differentiates. Correcting through the velocity keeps the position
// estimate smooth (its rate is the velocity estimate). The error dynamics are
// e'' + e' / tau_v + w^2 e = 0 (critically damped for tau_v = tau_p / 2).
// A position time constant of 0 passes the GNSS position through, likewise for velocity.
// It also low-passes (first order) the kinematic acceleration, and filters the airspeed
// (sensing::AirspeedFilter: the pitot completed by the acceleration along the velocity
// estimate), for the laws that act on them directly (the total-energy rates, the aero
// estimate, the tilt schedule): raw, the accelerometer's and pitot's sample noise reaches
// the moment command at every step, faster than the surfaces' rate limit can follow.
// Not a Kalman filter: no covariance, no bias state (an accelerometer bias b leaves a
// position offset b tau_p^2), no GNSS latency.
#pragma once

#include <Eigen/Core>

#include "vtol/sensing/airspeed_filter.hpp"

namespace vtol::control {

// The filter's state: its smoothed position and velocity, filtered acceleration and
// airspeed.
struct NavigationEstimate {
  Eigen::Vector3d position_ned_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_ned_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration_ned_mps2 = Eigen::Vector3d::Zero();
  double airspeed_mps = 0.0;
};

struct NavigationConfig {
  double position_time_constant_s = 0.0;
  double velocity_time_constant_s = 0.0;
  double acceleration_time_constant_s = 0.0;
  double airspeed_time_constant_s = 0.0;
};

class NavigationFilter {
 public:
  explicit NavigationFilter(const NavigationConfig& config) : config_(config), airspeed_(config.airspeed_time_constant_s) {}

  // One step; the first call starts from the measured values.
  void update(const Eigen::Vector3d& gnss_position_ned_m, const Eigen::Vector3d& gnss_velocity_ned_mps,
              const Eigen::Vector3d& accel_ned_mps2, double airspeed_mps, double dt_s);

  const Eigen::Vector3d& position_ned_m() const { return position_ned_m_; }
  const Eigen::Vector3d& velocity_ned_mps() const { return velocity_ned_mps_; }
  const Eigen::Vector3d& acceleration_ned_mps2() const { return acceleration_ned_mps2_; }
  double airspeed_mps() const { return airspeed_.airspeed_mps(); }
  NavigationEstimate estimate() const {
    return {position_ned_m_, velocity_ned_mps_, acceleration_ned_mps2_, airspeed_.airspeed_mps()};
  }
  // A restart: continue from another filter's estimate of `age_s` ago (carried along its
  // velocity) instead of from the next raw fix.
  void resume(const NavigationEstimate& e, double age_s) {
    position_ned_m_ = e.position_ned_m + e.velocity_ned_mps * age_s;
    velocity_ned_mps_ = e.velocity_ned_mps;
    acceleration_ned_mps2_ = e.acceleration_ned_mps2;
    airspeed_.resume(e.airspeed_mps);
    started_ = true;
  }

 private:
  NavigationConfig config_;
  bool started_ = false;
  Eigen::Vector3d position_ned_m_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_ned_mps_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration_ned_mps2_ = Eigen::Vector3d::Zero();
  sensing::AirspeedFilter airspeed_;
};

}  // namespace vtol::control
