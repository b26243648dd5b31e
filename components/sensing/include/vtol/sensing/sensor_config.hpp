// Sensor suite settings: rates, noise, biases, and which optional sensors are fitted,
// read from config/sensing/*.yaml. Noise figures are standard deviations per sample at the
// sensor's own rate; bias random-walk figures are the increment per sample.
#pragma once

#include <cstdint>
#include <string>

#include "vtol/common/config.hpp"

namespace vtol::sensing {

struct ImuConfig {
  double rate_hz = 250.0;
  double accel_noise_std_mps2 = 0.0;
  double accel_bias_initial_std_mps2 = 0.0;  // each axis, drawn once per run
  double accel_bias_walk_std_mps2 = 0.0;
  double gyro_noise_std_radps = 0.0;
  double gyro_bias_initial_std_radps = 0.0;
  double gyro_bias_walk_std_radps = 0.0;
};

struct AttitudeConfig {
  double rate_hz = 250.0;
  double roll_pitch_noise_std_rad = 0.0;
  double yaw_noise_std_rad = 0.0;
};

struct AirspeedConfig {
  bool enabled = true;
  double rate_hz = 50.0;
  double noise_std_mps = 0.0;
};

struct GnssConfig {
  bool enabled = true;
  double rate_hz = 10.0;
  double horizontal_noise_std_m = 0.0;
  double vertical_noise_std_m = 0.0;
  double velocity_noise_std_mps = 0.0;
};

// Actuator feedback, each kind fitted or not: ESC speed (turned into a thrust estimate with
// the rotor's thrust coefficient), tilt servo and surface position.
struct FeedbackChannelConfig {
  bool enabled = false;
  double noise_std = 0.0;                    // rad/s for rotor speed, rad for positions
};
struct ActuatorFeedbackConfig {
  double rate_hz = 250.0;
  FeedbackChannelConfig rotor_speed;
  FeedbackChannelConfig tilt_position;
  FeedbackChannelConfig surface_position;
};

struct SensorConfig {
  std::string source_file;
  std::uint64_t seed = 1;
  ImuConfig imu;
  AttitudeConfig attitude;
  AirspeedConfig airspeed;
  GnssConfig gnss;
  ActuatorFeedbackConfig actuator_feedback;
};

SensorConfig parse_sensor_config(const ConfigNode& root);
SensorConfig load_sensor_config(const std::string& path);

constexpr const char* kDefaultSensorFile = "config/sensing/sensors.yaml";

}  // namespace vtol::sensing
