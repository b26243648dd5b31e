// Reference operating points, fault cases and setpoint sequences of the tiltrotor, derived
// from the loaded vehicle description, for tests and the benchmark (not used in flight).
//
// Operating points: hover (tilts 0, thrust = weight / 4, no airspeed), transition (tilts
// 45 deg, rotors carry half the weight, transition airspeed) and cruise (tilts 90 deg, a
// tenth of the weight as thrust, cruise airspeed). Fault cases: healthy and every single
// failure (each motor lost, each tilt servo and each surface locked away from its operating
// value). Sequences: "tracking" setpoints are the exact wrench of a command that moves
// within the rate limits around the operating point (achievable step to step); "saturated"
// setpoints exceed what the actuators can give in several axes at once.
#pragma once

#include <string>
#include <vector>

#include "vtol/allocation/allocation_types.hpp"
#include "vtol/allocation/fault_set.hpp"
#include "vtol/vehicle/effectiveness.hpp"
#include "vtol/vehicle/vehicle_description.hpp"

namespace vtol::allocation {

struct ReferenceOperatingPoint {
  std::string name;  // "hover", "transition", "cruise"
  FlightPhase phase = FlightPhase::kMultirotor;
  ActuatorVector command = ActuatorVector::Zero();
  double tilt_rad = 0.0;
  double dynamic_pressure_pa = 0.0;
};

struct FaultCase {
  std::string name;  // "healthy", "lost rotor_front_right", "locked tilt_rear_left", ...
  FaultSet faults;
};

enum class SequenceKind { kTracking, kSaturated };

std::vector<ReferenceOperatingPoint> reference_operating_points(const vehicle::VehicleDescription& vehicle);

// Healthy plus every single failure at this operating point.
std::vector<FaultCase> single_failure_cases(const vehicle::VehicleDescription& vehicle,
                                            const ReferenceOperatingPoint& point);

// The request of step k of a sequence; `previous_command` is the allocator's last output
// (also the operating point it linearises about), `control_period_s` the step.
AllocationRequest sequence_request(const vehicle::VehicleDescription& vehicle, const vehicle::EffectivenessModel& model,
                                   const ReferenceOperatingPoint& point, const FaultCase& fault_case,
                                   SequenceKind kind, int step, double control_period_s,
                                   const ActuatorVector& previous_command);

// The operating point as a request's operating point, linearised about `command`.
OperatingPoint operating_point_at(const ActuatorVector& command, double dynamic_pressure_pa);

}  // namespace vtol::allocation
