#include "vtol/sim/actuator_dynamics.hpp"

#include <algorithm>
#include <cmath>

namespace vtol::sim {

MotorModel::MotorModel(double thrust_coefficient_n_per_radps2, double time_constant_up_s, double time_constant_down_s, double dt_s)
    : thrust_coefficient_(thrust_coefficient_n_per_radps2),
      decay_up_(std::exp(-dt_s / time_constant_up_s)),
      decay_down_(std::exp(-dt_s / time_constant_down_s)) {}

void MotorModel::reset_to_thrust(double thrust_n) {
  command_thrust_n_ = thrust_n;
  speed_radps_ = std::sqrt(std::max(0.0, efficiency_ * thrust_n) / thrust_coefficient_);
}

void MotorModel::step() {
  const double target = std::sqrt(std::max(0.0, efficiency_ * command_thrust_n_) / thrust_coefficient_);
  // Exact solution of the first-order lag over one step with a constant target.
  const double decay = target > speed_radps_ ? decay_up_ : decay_down_;
  speed_radps_ = target + (speed_radps_ - target) * decay;
}

ServoModel::ServoModel(double min_rad, double max_rad, double rate_limit_radps, double time_constant_s, double dt_s)
    : min_rad_(min_rad), max_rad_(max_rad), rate_limit_radps_(rate_limit_radps), dt_s_(dt_s),
      approach_(1.0 - std::exp(-dt_s / time_constant_s)) {}

void ServoModel::lock_at(double position_rad) {
  locked_ = true;
  lock_rad_ = std::clamp(position_rad, min_rad_, max_rad_);
}

void ServoModel::reset_to(double position_rad) {
  position_rad_ = std::clamp(position_rad, min_rad_, max_rad_);
  command_rad_ = position_rad_;
  rate_radps_ = 0.0;
}

double ServoModel::step() {
  const double target = locked_ ? lock_rad_ : std::clamp(command_rad_, min_rad_, max_rad_);
  // Exact first-order step towards a constant target, then the slew limit on its rate.
  const double unlimited_rate = (target - position_rad_) * approach_ / dt_s_;
  const double rate = std::clamp(unlimited_rate, -rate_limit_radps_, rate_limit_radps_);
  position_rad_ = std::clamp(position_rad_ + rate * dt_s_, min_rad_, max_rad_);
  rate_radps_ = rate;
  return position_rad_;
}

}  // namespace vtol::sim
