// The allocator node's edge: received topic samples (idl/fault.idl FaultReport,
// idl/control.idl WrenchSetpoint, idl/sensing.idl SensorData) into the allocation core's
// types. Nothing here touches DDS entities, only the generated C structs, so the
// conversions are tested and fuzzed without a bus (tests/fuzz/fuzz_topic_*).
//
// to_fault_set refuses what cannot be a fault set at all (a count outside 0..MAX_FAULTS,
// an unknown kind, a non-finite value) with its reason; whether the set fits the vehicle is
// validate_fault_set's (fault_set.hpp). request_of copies the wrench and phase as sent: the
// core's Allocator rejects and counts a request with a non-finite number or an unknown phase.
#pragma once

#include <optional>
#include <string>

#include "control.h"
#include "fault.h"
#include "sensing.h"
#include "vtol/allocation/allocation_types.hpp"
#include "vtol/allocation/measured_operating_point.hpp"

namespace vtol::allocation {

std::optional<FaultSet> to_fault_set(const vtol_msg_FaultReport& report, std::string& reason);
ActuatorFeedback feedback_of(const vtol_msg_SensorData& sensors);
MeasuredAir air_of(const vtol_msg_SensorData& sensors);
// Wrench, phase and tilt trim of the request; the operating point is the caller's.
AllocationRequest request_of(const vtol_msg_WrenchSetpoint& setpoint);

}  // namespace vtol::allocation
