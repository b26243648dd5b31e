// Actuator dynamics of the plant: rotor motors (first-order speed response with separate
// spin-up and spin-down time constants) and servos (tilt arms and control surfaces: lag,
// rate limit, travel limits), each with its failure state.
//
// Fixed step: both are discretised for one physics step `dt_s` given at construction.
// They do not validate commands (the plant clamps and counts before they get here).
#pragma once

namespace vtol::sim {

// Rotor: thrust T = k w^2; the speed follows its command w_c = sqrt(e T_c / k) as
// dw/dt = (w_c - w) / tau, tau = tau_up when speeding up, tau_down when slowing down.
// A loss fault sets the efficiency e (< 1): the motor can only reach sqrt(e) of the speed
// it is asked for, so its thrust settles at e T_c, and a total loss (e = 0) spins it down
// with tau_down. Discretised exactly for piecewise-constant commands.
class MotorModel {
 public:
  MotorModel(double thrust_coefficient_n_per_radps2, double time_constant_up_s, double time_constant_down_s, double dt_s);

  void command_thrust(double thrust_n) { command_thrust_n_ = thrust_n; }
  void set_efficiency(double efficiency) { efficiency_ = efficiency; }
  // Sets the rotor to a steady state at `thrust_n` (initial conditions).
  void reset_to_thrust(double thrust_n);
  void step();

  double speed_radps() const { return speed_radps_; }
  double thrust_n() const { return thrust_coefficient_ * speed_radps_ * speed_radps_; }
  double commanded_thrust_n() const { return command_thrust_n_; }
  double efficiency() const { return efficiency_; }

 private:
  double thrust_coefficient_;
  double decay_up_;    // exp(-dt / tau_up)
  double decay_down_;  // exp(-dt / tau_down)
  double command_thrust_n_ = 0.0;
  double efficiency_ = 1.0;
  double speed_radps_ = 0.0;
};

// Servo: first-order lag towards its command, d(pos)/dt = (cmd - pos) / tau, with the rate
// limited to +-rate_limit and the position to [min, max]. A lock fault replaces the command
// with the lock angle for good: the servo drives there with its own dynamics and stays.
class ServoModel {
 public:
  ServoModel(double min_rad, double max_rad, double rate_limit_radps, double time_constant_s, double dt_s);

  void command(double position_rad) { command_rad_ = position_rad; }
  void lock_at(double position_rad);
  void reset_to(double position_rad);
  // Advances one step; returns the new position.
  double step();

  double position_rad() const { return position_rad_; }
  double rate_radps() const { return rate_radps_; }
  bool locked() const { return locked_; }

 private:
  double min_rad_, max_rad_, rate_limit_radps_, dt_s_;
  double approach_;  // 1 - exp(-dt / tau)
  double command_rad_ = 0.0;
  double position_rad_ = 0.0;
  double rate_radps_ = 0.0;
  bool locked_ = false;
  double lock_rad_ = 0.0;
};

}  // namespace vtol::sim
