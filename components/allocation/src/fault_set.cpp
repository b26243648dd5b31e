// Fault set validation and effect (see fault_set.hpp).
#include "vtol/allocation/fault_set.hpp"

#include <algorithm>
#include <cmath>

namespace vtol::allocation {

bool FaultSet::operator==(const FaultSet& other) const {
  if (count != other.count) return false;
  for (int k = 0; k < count; ++k) {
    const ActuatorFault& a = faults[k];
    const ActuatorFault& b = other.faults[k];
    if (a.actuator != b.actuator || a.kind != b.kind || a.value != b.value) return false;
  }
  return true;
}

namespace {

FaultValidation invalid(int entry, std::string reason) { return {false, entry, std::move(reason)}; }

}  // namespace

FaultValidation validate_fault_set(const vehicle::VehicleDescription& vehicle, const FaultSet& faults) {
  using vehicle::ActuatorKind;
  if (faults.count < 0 || faults.count > kMaxFaults) {
    return invalid(-1, "fault count " + std::to_string(faults.count) + " outside 0.." + std::to_string(kMaxFaults));
  }
  std::uint32_t seen = 0;
  for (int k = 0; k < faults.count; ++k) {
    const ActuatorFault& f = faults.faults[k];
    if (f.actuator < 0 || f.actuator >= vehicle.actuator_count()) {
      return invalid(k, "unknown actuator " + std::to_string(f.actuator) + " (the vehicle has " +
                            std::to_string(vehicle.actuator_count()) + ")");
    }
    const vehicle::ActuatorInfo& a = vehicle.actuators[f.actuator];
    if (f.kind == FaultKind::kNone) continue;
    if (!std::isfinite(f.value)) return invalid(k, a.name + ": fault value is not finite");
    if (seen & (1u << f.actuator)) return invalid(k, a.name + ": more than one fault for this actuator");
    seen |= 1u << f.actuator;
    if (f.kind == FaultKind::kLoss) {
      if (a.kind == ActuatorKind::kTilt) return invalid(k, a.name + ": a tilt servo cannot lose efficiency; a stuck servo is a LOCK");
      if (f.value < 0.0 || f.value > 1.0) {
        return invalid(k, a.name + ": remaining efficiency " + std::to_string(f.value) + " outside [0, 1]");
      }
    } else if (f.kind == FaultKind::kLock) {
      if (a.kind == ActuatorKind::kRotorThrust) return invalid(k, a.name + ": a rotor cannot lock; a failed motor is a LOSS");
      if (f.value < a.min || f.value > a.max) {
        return invalid(k, a.name + ": stuck angle " + std::to_string(f.value) + " rad outside the actuator range [" +
                              std::to_string(a.min) + ", " + std::to_string(a.max) + "]");
      }
    } else {
      return invalid(k, a.name + ": unknown fault kind");
    }
  }
  return {};
}

FaultEffect fault_effect(const vehicle::VehicleDescription& vehicle, const FaultSet& faults, double lost_rotor_tilt_rad,
                         double surface_trim_rad) {
  FaultEffect e;
  for (int k = 0; k < faults.count; ++k) {
    const ActuatorFault& f = faults.faults[k];
    if (f.kind == FaultKind::kNone) continue;
    const vehicle::ActuatorInfo& a = vehicle.actuators[f.actuator];
    const std::uint32_t bit = 1u << f.actuator;
    if (f.kind == FaultKind::kLock) {
      e.removed_mask |= bit;
      e.fixed_value[f.actuator] = f.value;
      e.park_command[f.actuator] = f.value;
    } else if (a.kind == vehicle::ActuatorKind::kRotorThrust) {
      e.efficiency.rotor[a.component] = f.value;
    } else {
      e.efficiency.surface[a.component] = f.value;
    }
  }
  // A lost motor takes its tilt with it (unless the tilt is locked, which keeps the lock).
  for (int r = 0; r < kRotorCount; ++r) {
    if (e.efficiency.rotor[r] > 0.0) continue;
    const int thrust = vehicle.thrust_index(r), tilt = vehicle.tilt_index(r);
    e.removed_mask |= 1u << thrust;
    e.fixed_value[thrust] = 0.0;
    e.park_command[thrust] = 0.0;
    if (!(e.removed_mask & (1u << tilt))) {
      e.removed_mask |= 1u << tilt;
      const double park = std::clamp(lost_rotor_tilt_rad, vehicle.actuators[tilt].min, vehicle.actuators[tilt].max);
      e.fixed_value[tilt] = park;
      e.park_command[tilt] = park;
    }
  }
  for (int s = 0; s < kSurfaceCount; ++s) {
    const int index = vehicle.surface_index(s);
    if (e.efficiency.surface[s] > 0.0 || (e.removed_mask & (1u << index))) continue;
    e.removed_mask |= 1u << index;
    const double park = std::clamp(surface_trim_rad, vehicle.actuators[index].min, vehicle.actuators[index].max);
    e.fixed_value[index] = park;
    e.park_command[index] = park;
  }
  return e;
}

}  // namespace vtol::allocation
