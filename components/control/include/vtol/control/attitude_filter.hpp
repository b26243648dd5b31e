// Attitude estimate of the controller: the sensor's attitude (an estimator's output, with
// sample noise of its own) fused with the gyro, a first-order complementary filter on the
// rotation group:
//
//   q- = q (x) exp(omega dt)                          carried along the body rates
//   q+ = slerp(q-, q_sensor, low_pass_gain(tau, dt))  pulled towards the sensor's attitude
//
// Why: the attitude and rate loops chain the attitude into the moment command (yaw: Izz 0.63
// x rate gain 10 x attitude gain 3 per radian), so a heading with 0.005 rad of white noise
// per sample asked about 0.1 N m of yaw moment noise at every 250 Hz step. With a tilt
// servo stuck, the remaining tilts could not follow that at their rate limit and the
// allocator met it with the rotors' drag torque, 1 N steps of thrust (docs/SCENARIOS.md).
// The gyro carries the motion, so the estimate does not lag it; a gyro bias b leaves an
// attitude offset of b tau. A time constant at or below the step passes the sensor through.
#pragma once

#include <Eigen/Geometry>

namespace vtol::control {

class AttitudeFilter {
 public:
  explicit AttitudeFilter(double time_constant_s) : time_constant_s_(time_constant_s) {}

  // One step: the sensor's body-to-NED attitude and the body rates over the step; returns
  // the estimate. The first call starts from the sensor's attitude.
  const Eigen::Quaterniond& update(const Eigen::Quaterniond& sensor_body_to_ned, const Eigen::Vector3d& gyro_body_radps, double dt_s);

 private:
  double time_constant_s_;
  bool started_ = false;
  Eigen::Quaterniond body_to_ned_ = Eigen::Quaterniond::Identity();
};

}  // namespace vtol::control
