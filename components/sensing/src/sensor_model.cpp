#include "vtol/sensing/sensor_model.hpp"

#include <cmath>

namespace vtol::sensing {

namespace {

enum ChannelId { kImu = 1, kAttitude, kAirspeed, kGnss, kFeedback };

// Every field a sensor measures (the attitude sensor reads the Euler angles).
bool finite(const plant::VehicleTruth& t) {
  return t.position_ned_m.allFinite() && t.euler_rpy_rad.allFinite() && t.velocity_ned_mps.allFinite() && t.attitude_body_to_ned.coeffs().allFinite() &&
         t.angular_velocity_body_radps.allFinite() && t.specific_force_body_mps2.allFinite() && std::isfinite(t.airspeed_mps) &&
         std::isfinite(t.time_s);
}

bool finite(const plant::ActuatorTruth& a) {
  return a.count >= 0 && a.count <= plant::kMaxActuators && a.value.head(a.count).allFinite() &&
         a.rotor_speed_radps.head(a.count).allFinite();
}

}  // namespace

SensorModel::Channel::Channel(std::uint64_t seed, int channel_id, double rate_hz) : period_s_(1.0 / rate_hz) {
  std::seed_seq sequence{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32), static_cast<std::uint32_t>(channel_id)};
  engine_.seed(sequence);
}

bool SensorModel::Channel::due(double time_s) {
  // A small tolerance so that t = k / rate computed by the plant counts as on time.
  constexpr double kTolerance_s = 1e-9;
  // Missed samples are skipped one period at a time, but only this many: a stamp far ahead
  // (a corrupted sample, 1e9 s is 2.5e11 periods at 250 Hz; past 2^53 periods an addition
  // no longer moves the schedule at all) restarts the schedule from that time instead.
  constexpr int kMaxCatchUpPeriods = 1000;
  const double t = time_s + kTolerance_s;
  // Time back before this channel's last sample (a new run, or the return from such a
  // stamp): the schedule starts again from now rather than waiting for the old time.
  if (t < next_time_s_ - period_s_) next_time_s_ = time_s;
  if (t < next_time_s_) return false;
  for (int skipped = 0; next_time_s_ <= t; ++skipped) {
    if (skipped == kMaxCatchUpPeriods) {
      next_time_s_ = time_s + period_s_;
      break;
    }
    next_time_s_ += period_s_;
  }
  return true;
}

SensorModel::SensorModel(const SensorConfig& config, const vehicle::VehicleDescription& vehicle)
    : config_(config),
      vehicle_(vehicle),
      imu_(config.seed, kImu, config.imu.rate_hz),
      attitude_(config.seed, kAttitude, config.attitude.rate_hz),
      airspeed_(config.seed, kAirspeed, config.airspeed.rate_hz),
      gnss_(config.seed, kGnss, config.gnss.rate_hz),
      feedback_(config.seed, kFeedback, config.actuator_feedback.rate_hz) {
  accel_bias_ = imu_.gaussian3(config_.imu.accel_bias_initial_std_mps2);
  gyro_bias_ = imu_.gaussian3(config_.imu.gyro_bias_initial_std_radps);
  sample_.actuator_count = vehicle_.actuator_count();
}

void SensorModel::sample_imu(const plant::VehicleTruth& t) {
  const ImuConfig& c = config_.imu;
  accel_bias_ += imu_.gaussian3(c.accel_bias_walk_std_mps2);
  gyro_bias_ += imu_.gaussian3(c.gyro_bias_walk_std_radps);
  sample_.accel_body_mps2 = t.specific_force_body_mps2 + accel_bias_ + imu_.gaussian3(c.accel_noise_std_mps2);
  sample_.gyro_body_radps = t.angular_velocity_body_radps + gyro_bias_ + imu_.gaussian3(c.gyro_noise_std_radps);
}

void SensorModel::sample_attitude(const plant::VehicleTruth& t) {
  const AttitudeConfig& c = config_.attitude;
  Eigen::Vector3d rpy = t.euler_rpy_rad;
  rpy.x() += attitude_.gaussian(c.roll_pitch_noise_std_rad);
  rpy.y() += attitude_.gaussian(c.roll_pitch_noise_std_rad);
  rpy.z() += attitude_.gaussian(c.yaw_noise_std_rad);
  sample_.attitude_body_to_ned = plant::attitude_from_euler_rpy(rpy);
  // Report the angles of the estimated rotation, wrapped as the truth's are.
  sample_.euler_rpy_rad = plant::euler_rpy_from_attitude(sample_.attitude_body_to_ned);
}

void SensorModel::sample_feedback(const plant::ActuatorTruth& a) {
  const ActuatorFeedbackConfig& c = config_.actuator_feedback;
  for (int i = 0; i < vehicle_.actuator_count(); ++i) {
    const auto& info = vehicle_.actuators[i];
    bool valid = false;
    double value = 0.0;
    if (info.kind == vehicle::ActuatorKind::kRotorThrust && c.rotor_speed.enabled) {
      // ESC speed -> thrust estimate with the rotor's coefficient, T = k w^2.
      const double speed = std::max(0.0, a.rotor_speed_radps[i] + feedback_.gaussian(c.rotor_speed.noise_std));
      value = vehicle_.rotors[info.component].thrust_coefficient_n_per_radps2 * speed * speed;
      valid = true;
    } else if (info.kind == vehicle::ActuatorKind::kTilt && c.tilt_position.enabled) {
      value = a.value[i] + feedback_.gaussian(c.tilt_position.noise_std);
      valid = true;
    } else if (info.kind == vehicle::ActuatorKind::kSurface && c.surface_position.enabled) {
      value = a.value[i] + feedback_.gaussian(c.surface_position.noise_std);
      valid = true;
    }
    sample_.actuator_feedback_valid[i] = valid;
    sample_.actuator_feedback[i] = value;
  }
}

const SensorSample& SensorModel::update(const plant::VehicleTruth& t, const plant::ActuatorTruth& a) {
  if (!finite(t) || !finite(a) || a.count != vehicle_.actuator_count()) {
    ++rejected_inputs_;
    return sample_;
  }
  sample_.physics_step = t.physics_step;
  sample_.time_s = t.time_s;
  if (imu_.due(t.time_s)) sample_imu(t);
  if (attitude_.due(t.time_s)) sample_attitude(t);
  sample_.airspeed_valid = config_.airspeed.enabled;
  if (config_.airspeed.enabled && airspeed_.due(t.time_s)) {
    sample_.airspeed_mps = std::max(0.0, t.airspeed_mps + airspeed_.gaussian(config_.airspeed.noise_std_mps));
  }
  sample_.gnss_valid = config_.gnss.enabled;
  if (config_.gnss.enabled && gnss_.due(t.time_s)) {
    const GnssConfig& c = config_.gnss;
    sample_.position_ned_m =
        t.position_ned_m + gnss_.gaussian3(Eigen::Vector3d(c.horizontal_noise_std_m, c.horizontal_noise_std_m, c.vertical_noise_std_m));
    sample_.velocity_ned_mps = t.velocity_ned_mps + gnss_.gaussian3(c.velocity_noise_std_mps);
  }
  if (feedback_.due(t.time_s)) sample_feedback(a);
  return sample_;
}

}  // namespace vtol::sensing
