#include "vtol/sensing/sensor_config.hpp"

namespace vtol::sensing {

namespace {

constexpr double kMaxRateHz = 10000.0;

double noise(const ConfigNode& n, const std::string& key) { return n.get_double_in(key, 0.0, 1e3); }

FeedbackChannelConfig parse_channel(const ConfigNode& n) {
  n.allow_only({"enabled", "noise_std"});
  return {n.get_bool("enabled"), noise(n, "noise_std")};
}

}  // namespace

SensorConfig parse_sensor_config(const ConfigNode& root) {
  root.allow_only({"seed", "imu", "attitude", "airspeed", "gnss", "actuator_feedback"});
  SensorConfig c;
  c.source_file = root.file();
  const long seed = root.get_int("seed");
  if (seed < 0) root.fail("seed", "must be >= 0");
  c.seed = static_cast<std::uint64_t>(seed);

  const ConfigNode imu = root["imu"];
  imu.allow_only({"rate_hz", "accel_noise_std_mps2", "accel_bias_initial_std_mps2", "accel_bias_walk_std_mps2",
                  "gyro_noise_std_radps", "gyro_bias_initial_std_radps", "gyro_bias_walk_std_radps"});
  c.imu.rate_hz = imu.get_double_in("rate_hz", 1.0, kMaxRateHz);
  c.imu.accel_noise_std_mps2 = noise(imu, "accel_noise_std_mps2");
  c.imu.accel_bias_initial_std_mps2 = noise(imu, "accel_bias_initial_std_mps2");
  c.imu.accel_bias_walk_std_mps2 = noise(imu, "accel_bias_walk_std_mps2");
  c.imu.gyro_noise_std_radps = noise(imu, "gyro_noise_std_radps");
  c.imu.gyro_bias_initial_std_radps = noise(imu, "gyro_bias_initial_std_radps");
  c.imu.gyro_bias_walk_std_radps = noise(imu, "gyro_bias_walk_std_radps");

  const ConfigNode att = root["attitude"];
  att.allow_only({"rate_hz", "roll_pitch_noise_std_rad", "yaw_noise_std_rad"});
  c.attitude.rate_hz = att.get_double_in("rate_hz", 1.0, kMaxRateHz);
  c.attitude.roll_pitch_noise_std_rad = att.get_double_in("roll_pitch_noise_std_rad", 0.0, 0.5);
  c.attitude.yaw_noise_std_rad = att.get_double_in("yaw_noise_std_rad", 0.0, 0.5);

  const ConfigNode air = root["airspeed"];
  air.allow_only({"enabled", "rate_hz", "noise_std_mps"});
  c.airspeed.enabled = air.get_bool("enabled");
  c.airspeed.rate_hz = air.get_double_in("rate_hz", 1.0, kMaxRateHz);
  c.airspeed.noise_std_mps = noise(air, "noise_std_mps");

  const ConfigNode gnss = root["gnss"];
  gnss.allow_only({"enabled", "rate_hz", "horizontal_noise_std_m", "vertical_noise_std_m", "velocity_noise_std_mps"});
  c.gnss.enabled = gnss.get_bool("enabled");
  c.gnss.rate_hz = gnss.get_double_in("rate_hz", 1.0, kMaxRateHz);
  c.gnss.horizontal_noise_std_m = noise(gnss, "horizontal_noise_std_m");
  c.gnss.vertical_noise_std_m = noise(gnss, "vertical_noise_std_m");
  c.gnss.velocity_noise_std_mps = noise(gnss, "velocity_noise_std_mps");

  const ConfigNode fb = root["actuator_feedback"];
  fb.allow_only({"rate_hz", "rotor_speed", "tilt_position", "surface_position"});
  c.actuator_feedback.rate_hz = fb.get_double_in("rate_hz", 1.0, kMaxRateHz);
  c.actuator_feedback.rotor_speed = parse_channel(fb["rotor_speed"]);
  c.actuator_feedback.tilt_position = parse_channel(fb["tilt_position"]);
  c.actuator_feedback.surface_position = parse_channel(fb["surface_position"]);
  return c;
}

SensorConfig load_sensor_config(const std::string& path) { return parse_sensor_config(ConfigNode::load_file(path)); }

}  // namespace vtol::sensing
