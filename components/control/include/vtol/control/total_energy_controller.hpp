// Total-energy speed and height control for wing-borne flight (after Lambregts' TECS):
// thrust changes the total energy, pitch trades potential against kinetic energy.
//
// With flight-path angle gamma ~ h'/V and specific rates normalised by g,
//   E'  = gamma + V'/g   (total energy rate: thrust minus drag, E' = (T - D)/(m g))
//   B'  = gamma - V'/g   (energy balance rate: moved by pitch)
// setpoints  h'_sp = K_h (h_sp - h),  V'_sp = K_V (V_sp - V)  (both limited), and
//   T     = D_est + m g (E'_sp + K_E (E'_sp - E') + I_E)
//   theta = alpha_trim + gamma_sp + K_B (B'_sp - B') + I_B
// where D_est is the estimated airframe drag along the flight path and alpha_trim the
// wing's trim angle of attack for the required lift, both from the airframe estimate. The
// integrals absorb model error; they freeze while their output saturates. The pitch setpoint
// slews at most a_max / V (config max_vertical_accel_mps2). It outputs the thrust magnitude
// along body x and the pitch setpoint, nothing lateral.
#pragma once

#include <optional>

#include "vtol/control/controller_config.hpp"

namespace vtol::control {

struct EnergyInputs {
  double altitude_setpoint_m = 0.0;
  double altitude_m = 0.0;
  double climb_rate_mps = 0.0;            // up positive
  double airspeed_setpoint_mps = 0.0;
  double airspeed_mps = 0.0;
  double airspeed_rate_mps2 = 0.0;
  double drag_n = 0.0;                    // estimated, positive against the motion
  double trim_alpha_rad = 0.0;
};

struct EnergyCommand {
  double thrust_n = 0.0;
  double pitch_setpoint_rad = 0.0;
  double climb_rate_setpoint_mps = 0.0;
};

class TotalEnergyController {
 public:
  TotalEnergyController(const FixedWingConfig& config, double mass_kg, double gravity_mps2, double max_thrust_n);

  EnergyCommand update(const EnergyInputs& in, double dt_s);
  // Bumpless start: sets the integrals so that, at zero tracking error, the outputs equal
  // the present thrust and pitch, and the slew starts from the present pitch. Without it
  // (a restart) the first setpoint is unslewed.
  void engage(const EnergyInputs& in, double thrust_n, double pitch_rad);
  // The integrals themselves (a restart takes them over).
  double energy_integral() const { return energy_integral_; }
  double balance_integral_rad() const { return balance_integral_rad_; }
  void set_integrals(double energy, double balance_rad) {
    energy_integral_ = energy;
    balance_integral_rad_ = balance_rad;
  }

 private:
  struct Rates {
    double climb_rate_setpoint_mps, gamma_sp, energy_sp, energy, balance_sp, balance;
  };
  Rates rates(const EnergyInputs& in) const;

  FixedWingConfig config_;
  double mass_kg_;
  double gravity_mps2_;
  double max_thrust_n_;
  double energy_integral_ = 0.0;
  double balance_integral_rad_ = 0.0;
  std::optional<double> pitch_setpoint_rad_;  // the last one, where the slew starts
};

}  // namespace vtol::control
