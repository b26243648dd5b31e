// Plant truth samples through the sensing node's edge (plant::from_message) and its sensor
// model (config/sensing/sensors.yaml), as SensingNode computes a step: shared by the
// VehicleState and ActuatorState targets, each fuzzing one with the other nominal.
#pragma once

#include <cstdlib>

#include "fuzz_support.hpp"
#include "sensing_messages.hpp"
#include "truth_messages.hpp"
#include "vtol/sensing/sensor_config.hpp"
#include "vtol/sensing/sensor_model.hpp"

namespace vtol::fuzz {

class SensingStep {
 public:
  SensingStep() : model_(config(), tiltrotor()) {}

  void step(const vtol_msg_VehicleState& vehicle, const vtol_msg_ActuatorState& actuators) {
    const sensing::SensorSample& s = model_.update(plant::from_message(vehicle), plant::from_message(actuators));
    vtol_msg_SensorData out;
    sensing::to_message(s, out);
    // What sensing publishes is what it measured: finite, or the previous sample.
    if (!s.accel_body_mps2.allFinite() || !s.gyro_body_radps.allFinite() || !s.euler_rpy_rad.allFinite()) std::abort();
  }

  // A vehicle at rest, level, 1 m up; actuators as many as the vehicle's, at zero.
  static vtol_msg_VehicleState nominal_vehicle(std::uint64_t step) {
    vtol_msg_VehicleState m{};
    m.header.step = step;
    m.header.stamp_ns = static_cast<std::int64_t>(step) * 4'000'000;
    m.attitude_q_wxyz[0] = 1.0;
    m.position_ned_m[2] = -1.0;
    return m;
  }
  static vtol_msg_ActuatorState nominal_actuators(std::uint64_t step) {
    vtol_msg_ActuatorState m{};
    m.header.step = step;
    m.count = tiltrotor().actuator_count();
    return m;
  }

 private:
  static const sensing::SensorConfig& config() {
    static const sensing::SensorConfig c = sensing::load_sensor_config(repo_path("config/sensing/sensors.yaml"));
    return c;
  }
  sensing::SensorModel model_;
};

// Every sample of type T in a fuzz input (for_each_sample), with the step it arrives at.
template <typename T, typename Step>
void for_each_truth(const std::uint8_t* data, std::size_t size, const dds_topic_descriptor_t& type, Step&& step) {
  std::uint64_t k = 0;
  for_each_sample(data, size, [&](const std::uint8_t* bytes, std::size_t n) {
    T sample;
    if (sample_from_cdr(bytes, n, type, sample)) step(sample, k++);
  });
}

}  // namespace vtol::fuzz
