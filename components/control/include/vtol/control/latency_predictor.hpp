// Prediction over the commands in flight (a Smith predictor for the attitude loops).
//
// When the link between the flight computer and the vehicle is slow (two hosts, a lossy
// network), a command computed from sample k is applied several control steps after k;
// the commands computed before it and not yet applied will act first. The sample says
// which command was in force when it was taken (SensorData.applied_command_step), so the
// controller knows how many of its own commands are in flight without a shared clock.
// The attitude loops then act on where the body will be when their command applies: the
// measured rate and attitude carried forward over the in-flight commands' demanded angular
// accelerations and the disturbance the body shows now:
//
//   omega_(n+1) = omega_n + (alpha_n + delta) dt,   theta = sum omega_n dt,
//   q_predicted = q (x) exp(theta)
//
// delta, low-passed, is the measured angular acceleration less the demand of the command in
// force while it was measured: what the demands do not account for (a rotor that failed,
// an allocation short of its demand, the airframe's moment beyond the estimate's). A trim
// held against a steady moment then predicts no motion; without delta a failure's moment
// would be left out of the prediction for as long as the link is slow. With no command in
// flight (lockstep, the in-process loop) the prediction is the measurement.
#pragma once

#include <Eigen/Geometry>
#include <vector>

namespace vtol::control {

struct LatencyCompensationConfig {
  int max_steps = 0;                          // longest horizon predicted over; 0 switches the prediction off
  double disturbance_time_constant_s = 0.03;  // delta's low-pass (the gyro's difference is noisy)
};

struct PredictedAttitude {
  Eigen::Quaterniond attitude;
  Eigen::Vector3d rate_body_radps;
};

class LatencyPredictor {
 public:
  explicit LatencyPredictor(const LatencyCompensationConfig& config);

  // Each step, first: the measured body rate `dt_s` after the last one, and how many of the
  // recorded commands were not yet in force when it was measured.
  void observe(const Eigen::Vector3d& rate_body_radps, int in_flight, double dt_s);
  // The attitude and rate when a command computed now applies, the observed in-flight
  // commands acting first (capped at max_steps and at the commands recorded).
  PredictedAttitude predict(const Eigen::Quaterniond& attitude, const Eigen::Vector3d& rate_body_radps, double dt_s) const;
  // Each step, last: this step's command, as the body angular acceleration it demands.
  void record(const Eigen::Vector3d& demanded_accel_body_radps2);
  const Eigen::Vector3d& disturbance_radps2() const { return disturbance_radps2_; }

 private:
  // The demand `back` commands before the newest recorded (0: the newest), if recorded.
  const Eigen::Vector3d* recorded(int back) const;

  LatencyCompensationConfig config_;
  std::vector<Eigen::Vector3d> demands_;  // ring of the last max_steps + 1 demands
  int next_ = 0;
  int count_ = 0;
  int in_flight_ = 0;
  bool observed_ = false;
  Eigen::Vector3d last_rate_body_radps_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d disturbance_radps2_ = Eigen::Vector3d::Zero();
};

}  // namespace vtol::control
