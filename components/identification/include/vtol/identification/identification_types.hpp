// What the fault identifier consumes and produces, as plain C++ types: one control step's
// evidence in (the sensor sample, the actuator command in force since the previous sample,
// the dynamic pressure of the measured airspeed), the identified fault set out
// (idl/fault.idl FaultReport without its header). No DDS, no allocation.
#pragma once

#include <array>

#include "vtol/common/fault_evidence.hpp"
#include "vtol/common/fault_kind.hpp"
#include "vtol/sensing/sensor_types.hpp"
#include "vtol/vehicle/effectiveness.hpp"

namespace vtol::identification {

using vehicle::ActuatorVector;
using vehicle::kActuatorCount;
using vehicle::Wrench;

using vtol::FaultKind;


struct IdentifiedFault {
  int actuator = -1;             // index into the vehicle's actuator list
  FaultKind kind = FaultKind::kNone;
  double value = 0.0;            // LOSS: remaining efficiency 0..1; LOCK: stuck angle, rad
  double confidence = 0.0;       // 0..1
  double detected_time_s = 0.0;  // when the identifier first reported it
  std::uint32_t evidence = kEvidenceNone;  // what named it: bits of vtol::FaultEvidence
};

constexpr int kMaxIdentifiedFaults = 8;  // IDL MAX_FAULTS

// The complete current fault set; `revision` increases whenever an entry is added or its
// value is refreshed, so a publisher knows when to send a new FaultReport.
struct IdentifiedFaultSet {
  std::array<IdentifiedFault, kMaxIdentifiedFaults> faults{};
  int count = 0;
  unsigned revision = 0;

  // The entry of an actuator, nullptr when it is healthy.
  const IdentifiedFault* find(int actuator) const {
    for (int i = 0; i < count; ++i) {
      if (faults[i].actuator == actuator) return &faults[i];
    }
    return nullptr;
  }
};

// One control step's evidence. `applied_command` is the command the actuators have been
// following since the previous sample (what the allocator sent after the previous sample):
// the motion the sample shows is its effect.
struct IdentifierInput {
  const sensing::SensorSample* sample = nullptr;
  ActuatorVector applied_command = ActuatorVector::Zero();
  double dynamic_pressure_pa = 0.0;
};

}  // namespace vtol::identification
