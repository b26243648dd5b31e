// The fixed-wing phase law: L1 line following gives a bank angle (coordinated turn,
// bank = atan(a_lat / g)), the total-energy controller gives thrust along body x and pitch,
// heading follows the ground course (no sideslip, no wind) with the turn's yaw rate as
// feedforward. The actuator force is (T, 0, 0): the wing carries the vehicle; T covers the
// estimated drag plus the energy rate. Lift required in a level turn, m g / cos(bank),
// sets the trim angle of attack.
#pragma once

#include "vtol/control/airframe_aero_estimate.hpp"
#include "vtol/control/controller_config.hpp"
#include "vtol/control/flight_state.hpp"
#include "vtol/control/mission_tracker.hpp"
#include "vtol/control/total_energy_controller.hpp"
#include "vtol/vehicle/vehicle_description.hpp"

namespace vtol::control {

class WingBorneLaw {
 public:
  WingBorneLaw(const ControllerConfig& config, const vehicle::VehicleDescription& vehicle,
               const AirframeAeroEstimate& aero);

  PhaseCommand update(const FlightState& state, const MissionTarget& target, double dt_s);
  // Bumpless hand-over from the transition: continue from the present thrust and pitch.
  void engage(const FlightState& state, const MissionTarget& target, double thrust_n);

 private:
  EnergyInputs energy_inputs(const FlightState& state, const MissionTarget& target, double bank_rad) const;

  FixedWingConfig config_;
  const AirframeAeroEstimate& aero_;
  double mass_kg_;
  double gravity_mps2_;
  TotalEnergyController energy_;
};

}  // namespace vtol::control
