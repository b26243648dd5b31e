// Total-energy speed and height control (see total_energy_controller.hpp).
#include "vtol/control/total_energy_controller.hpp"

#include <algorithm>
#include <cmath>

namespace vtol::control {

TotalEnergyController::TotalEnergyController(const FixedWingConfig& config, double mass_kg, double gravity_mps2,
                                             double max_thrust_n)
    : config_(config), mass_kg_(mass_kg), gravity_mps2_(gravity_mps2), max_thrust_n_(max_thrust_n) {}

TotalEnergyController::Rates TotalEnergyController::rates(const EnergyInputs& in) const {
  Rates r;
  r.climb_rate_setpoint_mps = std::clamp(config_.altitude_gain_per_s * (in.altitude_setpoint_m - in.altitude_m),
                                         -config_.max_sink_rate_mps, config_.max_climb_rate_mps);
  const double accel_sp = std::clamp(config_.airspeed_gain_per_s * (in.airspeed_setpoint_mps - in.airspeed_mps),
                                     -config_.max_airspeed_rate_mps2, config_.max_airspeed_rate_mps2);
  const double v = std::max(in.airspeed_mps, 1.0);
  r.gamma_sp = std::clamp(r.climb_rate_setpoint_mps / v, -1.0, 1.0);
  const double gamma = std::clamp(in.climb_rate_mps / v, -1.0, 1.0);
  r.energy_sp = r.gamma_sp + accel_sp / gravity_mps2_;
  r.energy = gamma + in.airspeed_rate_mps2 / gravity_mps2_;
  r.balance_sp = r.gamma_sp - accel_sp / gravity_mps2_;
  r.balance = gamma - in.airspeed_rate_mps2 / gravity_mps2_;
  return r;
}

EnergyCommand TotalEnergyController::update(const EnergyInputs& in, double dt_s) {
  const Rates r = rates(in);
  EnergyCommand out;
  out.climb_rate_setpoint_mps = r.climb_rate_setpoint_mps;
  const double weight_n = mass_kg_ * gravity_mps2_;

  const double energy_error = r.energy_sp - r.energy;
  const double thrust = in.drag_n + weight_n * (r.energy_sp + config_.energy_rate_gain * energy_error + energy_integral_);
  out.thrust_n = std::clamp(thrust, 0.0, max_thrust_n_);
  // Integrate only when that does not push further into a saturated thrust.
  if (!(thrust >= max_thrust_n_ && energy_error > 0.0) && !(thrust <= 0.0 && energy_error < 0.0)) {
    energy_integral_ = std::clamp(energy_integral_ + config_.energy_rate_integral_gain_per_s * energy_error * dt_s,
                                  -config_.energy_rate_integral_limit, config_.energy_rate_integral_limit);
  }

  const double balance_error = r.balance_sp - r.balance;
  const double pitch = in.trim_alpha_rad + r.gamma_sp + config_.balance_rate_gain_rad * balance_error + balance_integral_rad_;
  // Slewed: an acceleration the airframe did not ask for (a failed actuator's force, a gust)
  // moves the balance at once, and an unlimited setpoint turned it into a pitch step.
  const double max_step_rad = config_.max_vertical_accel_mps2 / std::max(in.airspeed_mps, 1.0) * dt_s;
  double limited = std::clamp(pitch, config_.min_pitch_rad, config_.max_pitch_rad);
  if (pitch_setpoint_rad_) limited = std::clamp(limited, *pitch_setpoint_rad_ - max_step_rad, *pitch_setpoint_rad_ + max_step_rad);
  pitch_setpoint_rad_ = out.pitch_setpoint_rad = limited;
  if (!(pitch > limited && balance_error > 0.0) && !(pitch < limited && balance_error < 0.0)) {
    balance_integral_rad_ = std::clamp(balance_integral_rad_ + config_.balance_rate_integral_gain_per_s * balance_error * dt_s,
                                       -config_.balance_rate_integral_limit_rad, config_.balance_rate_integral_limit_rad);
  }
  return out;
}

void TotalEnergyController::engage(const EnergyInputs& in, double thrust_n, double pitch_rad) {
  const Rates r = rates(in);
  const double weight_n = mass_kg_ * gravity_mps2_;
  energy_integral_ = std::clamp((thrust_n - in.drag_n) / weight_n - r.energy_sp, -config_.energy_rate_integral_limit,
                                config_.energy_rate_integral_limit);
  balance_integral_rad_ = std::clamp(pitch_rad - in.trim_alpha_rad - r.gamma_sp, -config_.balance_rate_integral_limit_rad,
                                     config_.balance_rate_integral_limit_rad);
  pitch_setpoint_rad_ = std::clamp(pitch_rad, config_.min_pitch_rad, config_.max_pitch_rad);
}

}  // namespace vtol::control
