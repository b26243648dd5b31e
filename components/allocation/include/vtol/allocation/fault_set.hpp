// Fault sets: validation (which a node uses to reject a report with a reason) and their
// effect on the allocation problem.
//
// A lost motor (LOSS 0) removes its thrust and its tilt column: a tilt without thrust does
// nothing, and its command is driven to the configured park angle (zero in the paper). A
// partial LOSS scales the actuator's column by the remaining efficiency; the actuator stays
// allocated. A LOCK removes the actuator and keeps its wrench at the stuck value, which the
// problem subtracts from the setpoint. It does not detect or identify faults.
#pragma once

#include <cstdint>
#include <string>

#include "vtol/allocation/allocation_types.hpp"
#include "vtol/vehicle/vehicle_description.hpp"

namespace vtol::allocation {

struct FaultValidation {
  bool valid = true;
  int entry = -1;       // index of the offending entry, -1 for the set as a whole
  std::string reason;   // empty when valid
};

// Checks every entry: known actuator, a kind that applies to it (LOSS: rotor thrust or
// surface; LOCK: tilt or surface), a possible value (efficiency in [0, 1], stuck angle
// within the actuator's range), at most one fault per actuator.
FaultValidation validate_fault_set(const vehicle::VehicleDescription& vehicle, const FaultSet& faults);

struct FaultEffect {
  vehicle::ActuatorEfficiency efficiency;           // what each rotor and surface still produces
  std::uint32_t removed_mask = 0;                   // bit i: actuator i is not allocated
  ActuatorVector fixed_value = ActuatorVector::Zero();  // physical value of a removed actuator
  ActuatorVector park_command = ActuatorVector::Zero(); // where its command is driven
};

// The effect of a valid fault set (see validate_fault_set).
FaultEffect fault_effect(const vehicle::VehicleDescription& vehicle, const FaultSet& faults,
                         double lost_rotor_tilt_rad, double surface_trim_rad);

}  // namespace vtol::allocation
