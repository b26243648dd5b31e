// The flight code's expectation of where each actuator is, from its commands: a rotor's
// speed follows sqrt(T_cmd / k) with the spin-up / spin-down time constants of the vehicle
// file (thrust = k speed^2), a servo (tilt, surface) follows its command as a first-order
// lag with its time constant, then its slew limit and travel. The same structure as the
// plant's actuator models but the flight code's own copy, from the vehicle description only.
// It knows nothing of faults: a failed actuator is where the identifier says it is. The
// identifier explains the measured wrench with it; the allocator linearises about it where
// no feedback says where the actuators are.
#pragma once

#include <array>

#include "vtol/vehicle/effectiveness.hpp"
#include "vtol/vehicle/vehicle_description.hpp"

namespace vtol::vehicle {

class ActuatorLagModel {
 public:
  ActuatorLagModel(const VehicleDescription& vehicle, double dt_s);

  // Every actuator at rest at `position` (thrust N, angles rad).
  void reset(const ActuatorVector& position);
  // One control period with `command` held; returns the expected physical values.
  const ActuatorVector& step(const ActuatorVector& command);
  const ActuatorVector& expected() const { return expected_; }

 private:
  struct Servo {
    double min_rad, max_rad, max_step_rad, approach;
  };
  struct Motor {
    double thrust_coefficient, decay_up, decay_down, max_thrust_n;
  };
  std::array<Motor, kRotorCount> motors_{};
  std::array<Servo, kActuatorCount> servos_{};  // tilt and surface entries used
  ActuatorVector speed_or_angle_ = ActuatorVector::Zero();  // rotor speed rad/s, servo angle rad
  ActuatorVector expected_ = ActuatorVector::Zero();
};

}  // namespace vtol::vehicle
