// The fixed-wing phase law: L1 line following gives a bank angle (coordinated turn,
// bank = atan(a_lat / g)), the total-energy controller gives thrust along body x and pitch,
// heading follows the air-relative course (a crab into the estimated wind) with the turn's
// yaw rate as feedforward. The actuator force is (T, 0, 0): the wing carries the vehicle; T
// covers the estimated drag plus the energy rate. Lift required in a level turn,
// m g / cos(bank), sets the trim angle of attack. The bank also cancels the measured side
// specific force (side_force_time_constant_s), which the line would otherwise be left by.
//
// The published airspeed and velocity setpoints are the reference the energy loop drives
// the vehicle along: the target airspeed approached at most at max_airspeed_rate_mps2 (the
// loop's own acceleration limit), not a step to the target. What the detectors compare the
// measured motion with is then what the loop can follow; control is unchanged.
#pragma once

#include <optional>

#include "vtol/control/airframe_aero_estimate.hpp"
#include "vtol/control/controller_config.hpp"
#include "vtol/control/flight_state.hpp"
#include "vtol/control/controller_memory.hpp"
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
  // Its share of the slow state: the energy integrals and the side-force estimate.
  void integrals_into(ControllerMemory& integrals) const;
  void restore(const ControllerMemory& integrals);

 private:
  EnergyInputs energy_inputs(const FlightState& state, const MissionTarget& target, double bank_rad) const;
  double side_specific_force_mps2(const FlightState& state) const;

  FixedWingConfig config_;
  const AirframeAeroEstimate& aero_;
  double mass_kg_;
  double gravity_mps2_;
  TotalEnergyController energy_;
  std::optional<double> reference_airspeed_mps_;   // from the first update or engage on
  std::optional<double> side_force_mps2_;          // low-passed side specific force, body y
};

}  // namespace vtol::control
