// The sensor suite: turns plant truth into what a flight computer sees. IMU (white noise
// plus a bias drawn once and random-walking per sample), attitude and heading estimate
// (truth Euler angles with white noise, as a filtered estimate would deliver), airspeed,
// GNSS position and velocity, and optional actuator feedback.
//
// Each sensor samples at its own rate on the truth's clock and holds its last output in
// between; a rate above the update rate gives one sample per update. Every sensor draws
// from its own seeded stream, so switching one off does not change the others' noise.
// Not modelled: IMU scale factor, misalignment, vibration; GNSS latency and correlated
// error; pitot lag; estimator dynamics. Truth with NaN/Inf is rejected and counted.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>

#include "vtol/plant/truth.hpp"
#include "vtol/sensing/sensor_config.hpp"
#include "vtol/sensing/sensor_types.hpp"
#include "vtol/vehicle/vehicle_description.hpp"

namespace vtol::sensing {

class SensorModel {
 public:
  SensorModel(const SensorConfig& config, const vehicle::VehicleDescription& vehicle);

  // The sample for this truth (time from truth.time_s). Rejected truth returns the
  // previous sample unchanged.
  const SensorSample& update(const plant::VehicleTruth& truth, const plant::ActuatorTruth& actuators);
  const SensorSample& sample() const { return sample_; }

  std::uint64_t rejected_inputs() const { return rejected_inputs_; }
  const Eigen::Vector3d& accel_bias_mps2() const { return accel_bias_; }
  const Eigen::Vector3d& gyro_bias_radps() const { return gyro_bias_; }

 private:
  // One sensor's clock and noise stream.
  class Channel {
   public:
    Channel(std::uint64_t seed, int channel_id, double rate_hz);
    bool due(double time_s);
    double gaussian(double std) { return std * normal_(engine_); }
    // Draws x, y, z in that order (argument evaluation order is unspecified in C++).
    Eigen::Vector3d gaussian3(const Eigen::Vector3d& std) {
      Eigen::Vector3d v;
      for (int i = 0; i < 3; ++i) v[i] = gaussian(std[i]);
      return v;
    }
    Eigen::Vector3d gaussian3(double std) { return gaussian3(Eigen::Vector3d::Constant(std)); }

   private:
    std::mt19937_64 engine_;
    std::normal_distribution<double> normal_{0.0, 1.0};
    double period_s_;
    double next_time_s_ = 0.0;
  };

  void sample_imu(const plant::VehicleTruth& truth);
  void sample_attitude(const plant::VehicleTruth& truth);
  void sample_feedback(const plant::ActuatorTruth& actuators);

  SensorConfig config_;
  vehicle::VehicleDescription vehicle_;
  Channel imu_, attitude_, airspeed_, gnss_, feedback_;
  Eigen::Vector3d accel_bias_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_bias_ = Eigen::Vector3d::Zero();
  SensorSample sample_;
  std::uint64_t rejected_inputs_ = 0;
};

}  // namespace vtol::sensing
