// Expected actuator state from commands (see actuator_lag.hpp).
#include "vtol/vehicle/actuator_lag.hpp"

#include <algorithm>
#include <cmath>

namespace vtol::vehicle {

ActuatorLagModel::ActuatorLagModel(const VehicleDescription& v, double dt_s) {
  for (int i = 0; i < kActuatorCount; ++i) {
    const ActuatorInfo& info = v.actuators.at(static_cast<std::size_t>(i));
    if (info.kind == ActuatorKind::kRotorThrust) {
      const RotorDescription& r = v.rotors[static_cast<std::size_t>(info.component)];
      motors_[static_cast<std::size_t>(info.component)] = {r.thrust_coefficient_n_per_radps2, std::exp(-dt_s / r.time_constant_up_s),
                                                           std::exp(-dt_s / r.time_constant_down_s), r.max_thrust_n};
      continue;
    }
    double tau_s = 0.0, rate = 0.0;
    if (info.kind == ActuatorKind::kTilt) {
      tau_s = v.rotors[static_cast<std::size_t>(info.component)].tilt_time_constant_s;
      rate = v.rotors[static_cast<std::size_t>(info.component)].tilt_rate_limit_radps;
    } else {
      tau_s = v.surfaces[static_cast<std::size_t>(info.component)].time_constant_s;
      rate = v.surfaces[static_cast<std::size_t>(info.component)].rate_limit_radps;
    }
    servos_[static_cast<std::size_t>(i)] = {info.min, info.max, rate * dt_s, 1.0 - std::exp(-dt_s / tau_s)};
  }
}

void ActuatorLagModel::reset(const ActuatorVector& position) {
  expected_ = position;
  for (int r = 0; r < kRotorCount; ++r) {
    speed_or_angle_[r] = std::sqrt(std::max(0.0, position[r]) / motors_[static_cast<std::size_t>(r)].thrust_coefficient);
  }
  speed_or_angle_.tail<kActuatorCount - kRotorCount>() = position.tail<kActuatorCount - kRotorCount>();
}

const ActuatorVector& ActuatorLagModel::step(const ActuatorVector& command) {
  for (int r = 0; r < kRotorCount; ++r) {
    const Motor& m = motors_[static_cast<std::size_t>(r)];
    const double target = std::sqrt(std::clamp(command[r], 0.0, m.max_thrust_n) / m.thrust_coefficient);
    const double decay = target > speed_or_angle_[r] ? m.decay_up : m.decay_down;
    speed_or_angle_[r] = target + (speed_or_angle_[r] - target) * decay;
    expected_[r] = m.thrust_coefficient * speed_or_angle_[r] * speed_or_angle_[r];
  }
  for (int i = kRotorCount; i < kActuatorCount; ++i) {
    const Servo& s = servos_[static_cast<std::size_t>(i)];
    const double target = std::clamp(command[i], s.min_rad, s.max_rad);
    const double move = std::clamp((target - speed_or_angle_[i]) * s.approach, -s.max_step_rad, s.max_step_rad);
    speed_or_angle_[i] = std::clamp(speed_or_angle_[i] + move, s.min_rad, s.max_rad);
    expected_[i] = speed_or_angle_[i];
  }
  return expected_;
}

}  // namespace vtol::vehicle
