// What the allocator linearises about and where it continues from, built from what the
// vehicle measures. One rule serves the allocator node and the in-process loop: the two once
// differed on a missing airspeed and on where a run starts, and a cruise start flown as
// processes began with every tilt commanded upright.
#pragma once

#include <array>

#include "vtol/allocation/allocation_config.hpp"
#include "vtol/allocation/allocation_types.hpp"
#include "vtol/vehicle/effectiveness.hpp"
#include "vtol/vehicle/vehicle_description.hpp"

namespace vtol::allocation {

// Per actuator, what its feedback says (ESC thrust estimate N, servo angle rad), where one
// is fitted and the sample is valid.
struct ActuatorFeedback {
  std::array<bool, kActuatorCount> valid{};
  ActuatorVector value = ActuatorVector::Zero();

  bool has(int actuator) const;  // valid and finite
};

struct MeasuredAir {
  bool airspeed_valid = false;
  double airspeed_mps = 0.0;
  double ground_speed_mps = 0.0;  // stands in for a missing airspeed (no wind assumed, as the controller does)
};

// Rotor thrusts and tilts from feedback where fitted, else where the commands sent have
// taken them (`expected_state`: vehicle::ActuatorLagModel; a rotor spins up in 50-100 ms,
// so the previous command would put the tilt columns' thrust where the rotor is not yet);
// the dynamic pressure from the airspeed; the change penalty from the previous command.
OperatingPoint measured_operating_point(const vehicle::VehicleDescription& vehicle,
                                        const vehicle::EffectivenessModel& model, const ActuatorFeedback& feedback,
                                        const MeasuredAir& air, const ActuatorVector& previous_command,
                                        const ActuatorVector& expected_state);

// The phase's collective thrust trim per rotor, shared by what the rotors still produce
// (not limited to a rotor's range).
double thrust_trim_n(const vehicle::VehicleDescription& vehicle, const AllocationConfig& config, FlightPhase phase,
                     const vehicle::ActuatorEfficiency& efficiency);

// Below this thrust a rotor is idle (config `weak_actuators.idle_thrust_fraction` of the
// phase's thrust trim; 0 where either is 0): its tilt is held or aimed (allocation_config.hpp).
double idle_thrust_n(const vehicle::VehicleDescription& vehicle, const AllocationConfig& config, FlightPhase phase,
                     const vehicle::ActuatorEfficiency& efficiency);

// The trim of Eq. 1 (u_trim): the phase's collective thrust shared by what the rotors still
// produce, the scheduled tilt, the configured surface trim; within the actuators' limits.
ActuatorVector trim_command(const vehicle::VehicleDescription& vehicle, const AllocationConfig& config, FlightPhase phase,
                            double tilt_trim_rad, const vehicle::ActuatorEfficiency& efficiency);

// The command an allocator without history continues from at its first step (a run's
// start, an air start, a restart): where feedback says an actuator is, else where the last
// command before a restart left it (`last_known`, when given), else its trim. The rate
// limits and the change penalty of that step are measured from it.
ActuatorVector startup_command(const vehicle::VehicleDescription& vehicle, const AllocationConfig& config,
                               FlightPhase phase, double tilt_trim_rad, const ActuatorFeedback& feedback,
                               const ActuatorVector* last_known = nullptr);

}  // namespace vtol::allocation
