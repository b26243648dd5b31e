// Sensor suite: noise statistics match the configuration, rates hold samples, optional
// sensors switch off, seeds reproduce, bad truth is rejected.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "vtol/sensing/sensor_model.hpp"

namespace vtol::sensing {
namespace {

const vehicle::VehicleDescription& tiltrotor() {
  static const auto v = vehicle::load_vehicle(vehicle::kDefaultVehicleFile);
  return v;
}

SensorConfig default_config() { return load_sensor_config(kDefaultSensorFile); }

// A vehicle in steady flight: level-ish, moving, rotating slowly, rotors spinning.
plant::VehicleTruth steady_truth(double time_s, std::uint64_t step) {
  plant::VehicleTruth t;
  t.physics_step = step;
  t.time_s = time_s;
  t.position_ned_m = Eigen::Vector3d(10.0, -5.0, -30.0);
  t.velocity_ned_mps = Eigen::Vector3d(15.0, 2.0, -0.5);
  t.euler_rpy_rad = Eigen::Vector3d(0.1, -0.05, 1.0);
  t.attitude_body_to_ned = plant::attitude_from_euler_rpy(t.euler_rpy_rad);
  t.angular_velocity_body_radps = Eigen::Vector3d(0.02, -0.01, 0.05);
  t.specific_force_body_mps2 = Eigen::Vector3d(0.3, 0.1, -9.7);
  t.airspeed_mps = 16.0;
  return t;
}

plant::ActuatorTruth spinning_rotors() {
  plant::ActuatorTruth a;
  a.count = tiltrotor().actuator_count();
  for (int r = 0; r < tiltrotor().rotor_count(); ++r) {
    a.rotor_speed_radps[r] = 800.0;
    a.value[r] = tiltrotor().rotors[r].thrust_coefficient_n_per_radps2 * 800.0 * 800.0;
    a.value[tiltrotor().tilt_index(r)] = 0.3;
  }
  return a;
}

struct Stats {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sum_sq = Eigen::Vector3d::Zero();
  int n = 0;
  void add(const Eigen::Vector3d& x) {
    sum += x;
    sum_sq += x.cwiseProduct(x);
    ++n;
  }
  Eigen::Vector3d mean() const { return sum / n; }
  Eigen::Vector3d stddev() const { return (sum_sq / n - mean().cwiseProduct(mean())).cwiseSqrt(); }
};

TEST(SensorModel, NoiseStatisticsMatchTheConfiguration) {
  SensorConfig c = default_config();
  c.imu.accel_bias_walk_std_mps2 = 0.0;  // a fixed bias separates bias from white noise
  c.imu.gyro_bias_walk_std_radps = 0.0;
  SensorModel sensors(c, tiltrotor());
  const plant::ActuatorTruth actuators = spinning_rotors();
  const double dt = 1.0 / 250.0;
  Stats accel, gyro, gnss_pos, gnss_vel, attitude, airspeed, rotor_speed;
  double last_gnss_time = -1.0, last_air_time = -1.0;
  const int n = 100000;  // 400 s: 4000 GNSS fixes, 20000 airspeed samples
  for (int k = 0; k < n; ++k) {
    const plant::VehicleTruth t = steady_truth(k * dt, 4u * k);
    const SensorSample& s = sensors.update(t, actuators);
    accel.add(s.accel_body_mps2 - t.specific_force_body_mps2);
    gyro.add(s.gyro_body_radps - t.angular_velocity_body_radps);
    attitude.add(s.euler_rpy_rad - t.euler_rpy_rad);
    if (k % 25 == 0) {  // 10 Hz fixes at 250 Hz updates
      EXPECT_NE(s.position_ned_m, t.position_ned_m);
      last_gnss_time = t.time_s;
      gnss_pos.add(s.position_ned_m - t.position_ned_m);
      gnss_vel.add(s.velocity_ned_mps - t.velocity_ned_mps);
    }
    if (k % 5 == 0) {
      last_air_time = t.time_s;
      airspeed.add(Eigen::Vector3d(s.airspeed_mps - t.airspeed_mps, 0.0, 0.0));
    }
    const double speed = std::sqrt(s.actuator_feedback[0] / tiltrotor().rotors[0].thrust_coefficient_n_per_radps2);
    rotor_speed.add(Eigen::Vector3d(speed - 800.0, 0.0, 0.0));
  }
  ASSERT_GT(last_gnss_time, 0.0);
  ASSERT_GT(last_air_time, 0.0);
  const double tol = 0.03;  // 3 %: far above the sampling error of these counts
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(accel.stddev()[i], c.imu.accel_noise_std_mps2, tol * c.imu.accel_noise_std_mps2);
    // Mean = the run's bias, to within 4 standard errors of the mean.
    EXPECT_NEAR(accel.mean()[i], sensors.accel_bias_mps2()[i], 4.0 * c.imu.accel_noise_std_mps2 / std::sqrt(n));
    EXPECT_NEAR(gyro.stddev()[i], c.imu.gyro_noise_std_radps, tol * c.imu.gyro_noise_std_radps);
    EXPECT_NEAR(gyro.mean()[i], sensors.gyro_bias_radps()[i], 4.0 * c.imu.gyro_noise_std_radps / std::sqrt(n));
    EXPECT_NEAR(gnss_vel.stddev()[i], c.gnss.velocity_noise_std_mps, 0.05 * c.gnss.velocity_noise_std_mps);
  }
  EXPECT_NEAR(gnss_pos.stddev().x(), c.gnss.horizontal_noise_std_m, 0.05 * c.gnss.horizontal_noise_std_m);
  EXPECT_NEAR(gnss_pos.stddev().y(), c.gnss.horizontal_noise_std_m, 0.05 * c.gnss.horizontal_noise_std_m);
  EXPECT_NEAR(gnss_pos.stddev().z(), c.gnss.vertical_noise_std_m, 0.05 * c.gnss.vertical_noise_std_m);
  EXPECT_NEAR(attitude.stddev().x(), c.attitude.roll_pitch_noise_std_rad, tol * c.attitude.roll_pitch_noise_std_rad);
  EXPECT_NEAR(attitude.stddev().y(), c.attitude.roll_pitch_noise_std_rad, tol * c.attitude.roll_pitch_noise_std_rad);
  EXPECT_NEAR(attitude.stddev().z(), c.attitude.yaw_noise_std_rad, tol * c.attitude.yaw_noise_std_rad);
  EXPECT_NEAR(airspeed.stddev().x(), c.airspeed.noise_std_mps, tol * c.airspeed.noise_std_mps);
  EXPECT_NEAR(rotor_speed.stddev().x(), c.actuator_feedback.rotor_speed.noise_std, tol * c.actuator_feedback.rotor_speed.noise_std);
  // Zero-mean white noise around the truth (GNSS, attitude, airspeed).
  EXPECT_LT(gnss_pos.mean().norm(), 0.05);
  EXPECT_LT(std::abs(airspeed.mean().x()), 0.01);
}

TEST(SensorModel, BiasesAreDrawnWithTheConfiguredSpreadAndRandomWalk) {
  SensorConfig c = default_config();
  c.imu.accel_bias_walk_std_mps2 = 0.01;
  const int runs = 400, steps = 100;
  Stats initial, walked;
  for (int run = 0; run < runs; ++run) {
    c.seed = 1000 + run;
    SensorModel sensors(c, tiltrotor());
    const Eigen::Vector3d b0 = sensors.accel_bias_mps2();
    initial.add(b0);
    for (int k = 0; k < steps; ++k) sensors.update(steady_truth(k / 250.0, k), spinning_rotors());
    walked.add(sensors.accel_bias_mps2() - b0);
  }
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(initial.stddev()[i], c.imu.accel_bias_initial_std_mps2, 0.12 * c.imu.accel_bias_initial_std_mps2);
    // A random walk of `steps` increments spreads as sqrt(steps) x the increment.
    EXPECT_NEAR(walked.stddev()[i], std::sqrt(steps) * c.imu.accel_bias_walk_std_mps2, 0.12 * std::sqrt(steps) * c.imu.accel_bias_walk_std_mps2);
  }
}

TEST(SensorModel, SlowSensorsHoldTheirLastSampleBetweenFixes) {
  SensorModel sensors(default_config(), tiltrotor());
  const SensorSample first = sensors.update(steady_truth(0.0, 0), spinning_rotors());
  for (int k = 1; k < 25; ++k) {
    const SensorSample& s = sensors.update(steady_truth(k / 250.0, k), spinning_rotors());
    EXPECT_EQ(s.position_ned_m, first.position_ned_m) << k;  // GNSS at 10 Hz: held
    EXPECT_NE(s.gyro_body_radps, first.gyro_body_radps) << k;  // IMU at 250 Hz: new
  }
  EXPECT_NE(sensors.update(steady_truth(0.1, 25), spinning_rotors()).position_ned_m, first.position_ned_m);
}

TEST(SensorModel, OptionalSensorsSwitchOff) {
  SensorModel sensors(load_sensor_config("config/sensing/no_actuator_feedback.yaml"), tiltrotor());
  const SensorSample& s = sensors.update(steady_truth(0.0, 0), spinning_rotors());
  for (int i = 0; i < tiltrotor().actuator_count(); ++i) EXPECT_FALSE(s.actuator_feedback_valid[i]) << i;
  SensorConfig c = default_config();
  c.gnss.enabled = false;
  c.airspeed.enabled = false;
  SensorModel bare(c, tiltrotor());
  const SensorSample& b = bare.update(steady_truth(0.0, 0), spinning_rotors());
  EXPECT_FALSE(b.gnss_valid);
  EXPECT_FALSE(b.airspeed_valid);
  // The default suite: ESC speed and tilt position fitted, surface position not.
  SensorModel full(default_config(), tiltrotor());
  const SensorSample& f = full.update(steady_truth(0.0, 0), spinning_rotors());
  const auto& v = tiltrotor();
  EXPECT_TRUE(f.actuator_feedback_valid[v.thrust_index(0)]);
  EXPECT_TRUE(f.actuator_feedback_valid[v.tilt_index(0)]);
  EXPECT_FALSE(f.actuator_feedback_valid[v.surface_index(0)]);
  EXPECT_NEAR(f.actuator_feedback[v.tilt_index(0)], 0.3, 0.05);
}

TEST(SensorModel, SwitchingOneSensorOffLeavesTheOthersNoiseUnchanged) {
  SensorConfig c = default_config();
  SensorModel with_gnss(c, tiltrotor());
  c.gnss.enabled = false;
  SensorModel without_gnss(c, tiltrotor());
  for (int k = 0; k < 50; ++k) {
    const auto t = steady_truth(k / 250.0, k);
    EXPECT_EQ(with_gnss.update(t, spinning_rotors()).gyro_body_radps, without_gnss.update(t, spinning_rotors()).gyro_body_radps);
  }
}

TEST(SensorModel, SameSeedSameSamplesOtherSeedOtherSamples) {
  SensorConfig c = default_config();
  SensorModel a(c, tiltrotor()), b(c, tiltrotor());
  c.seed += 1;
  SensorModel other(c, tiltrotor());
  for (int k = 0; k < 100; ++k) {
    const auto t = steady_truth(k / 250.0, k);
    const SensorSample& sa = a.update(t, spinning_rotors());
    const SensorSample& sb = b.update(t, spinning_rotors());
    ASSERT_EQ(sa.accel_body_mps2, sb.accel_body_mps2);
    ASSERT_EQ(sa.position_ned_m, sb.position_ned_m);
    ASSERT_EQ(sa.actuator_feedback, sb.actuator_feedback);
  }
  EXPECT_NE(a.sample().accel_body_mps2, other.update(steady_truth(99 / 250.0, 99), spinning_rotors()).accel_body_mps2);
}

TEST(SensorModel, NonFiniteTruthIsRejectedAndCounted) {
  SensorModel sensors(default_config(), tiltrotor());
  const SensorSample good = sensors.update(steady_truth(0.0, 0), spinning_rotors());
  plant::VehicleTruth bad = steady_truth(0.004, 1);
  bad.velocity_ned_mps.x() = std::numeric_limits<double>::quiet_NaN();
  const SensorSample& after = sensors.update(bad, spinning_rotors());
  EXPECT_EQ(sensors.rejected_inputs(), 1u);
  EXPECT_EQ(after.physics_step, good.physics_step);
  EXPECT_TRUE(after.velocity_ned_mps.allFinite());
  plant::ActuatorTruth bad_actuators = spinning_rotors();
  bad_actuators.rotor_speed_radps[1] = std::numeric_limits<double>::infinity();
  sensors.update(steady_truth(0.008, 2), bad_actuators);
  EXPECT_EQ(sensors.rejected_inputs(), 2u);
  // Found by tests/fuzz/fuzz_topic_vehicle_state: the check left out the Euler angles, the
  // field the attitude sensor reads, so a NaN angle became a NaN attitude in SensorData.
  plant::VehicleTruth bad_attitude = steady_truth(0.012, 3);
  bad_attitude.euler_rpy_rad.y() = std::numeric_limits<double>::quiet_NaN();
  const SensorSample& kept = sensors.update(bad_attitude, spinning_rotors());
  EXPECT_EQ(sensors.rejected_inputs(), 3u);
  EXPECT_TRUE(kept.euler_rpy_rad.allFinite());
  EXPECT_TRUE(kept.attitude_body_to_ned.coeffs().allFinite());
}

// Found by tests/fuzz/fuzz_topic_vehicle_state: a VehicleState stamped 1e9 s ahead made
// every sensor channel add one period per missed sample (2.5e11 additions at 250 Hz), and
// sensing hung. A stamp far ahead is measured at once, and the sensors go on sampling when
// the plant's time returns.
TEST(SensorModel, AStampFarAheadNeitherHangsNorStopsTheSensors) {
  SensorModel sensors(default_config(), tiltrotor());
  sensors.update(steady_truth(0.0, 0), spinning_rotors());
  for (const double far_s : {1e9, 1e18, 1e300}) {
    const SensorSample far = sensors.update(steady_truth(far_s, 1), spinning_rotors());
    EXPECT_EQ(far.time_s, far_s);
    EXPECT_TRUE(far.gyro_body_radps.allFinite());
  }
  SensorSample previous = sensors.update(steady_truth(0.004, 2), spinning_rotors());
  for (int k = 3; k < 10; ++k) {
    const SensorSample& s = sensors.update(steady_truth(k / 250.0, k), spinning_rotors());
    EXPECT_NE(s.gyro_body_radps, previous.gyro_body_radps) << k;  // IMU at 250 Hz: a new sample every step
    previous = s;
  }
  EXPECT_EQ(sensors.rejected_inputs(), 0u);
}

TEST(SensorConfigFile, BadFileNamesTheField) {
  auto field_of = [](const std::string& yaml) {
    try {
      parse_sensor_config(ConfigNode::parse(yaml, "<test sensors>"));
    } catch (const ConfigError& e) {
      return e.field();
    }
    return std::string("<no error>");
  };
  YAML::Node root = YAML::LoadFile(kDefaultSensorFile);
  root["imu"]["gyro_noise_std_radps"] = -1.0;
  EXPECT_EQ(field_of(YAML::Dump(root)), "imu.gyro_noise_std_radps");
  root = YAML::LoadFile(kDefaultSensorFile);
  root["gnss"].remove("enabled");
  EXPECT_EQ(field_of(YAML::Dump(root)), "gnss.enabled");
  root = YAML::LoadFile(kDefaultSensorFile);
  root["actuator_feedback"]["rotor_speed"]["enabled"] = "maybe";
  EXPECT_EQ(field_of(YAML::Dump(root)), "actuator_feedback.rotor_speed.enabled");
}

}  // namespace
}  // namespace vtol::sensing
