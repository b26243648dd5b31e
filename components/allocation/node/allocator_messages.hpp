// The allocator node's edge: received topic samples (idl/fault.idl FaultReport,
// idl/control.idl WrenchSetpoint) into the allocation core's types; SensorData comes in
// through sensing's codec (sensing_messages.hpp) and allocation::StepAllocator. Nothing here touches DDS entities, only the generated C structs, so the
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
#include "vtol/allocation/allocation_types.hpp"

namespace vtol::allocation {

std::optional<FaultSet> to_fault_set(const vtol_msg_FaultReport& report, std::string& reason);
// Wrench, phase and tilt trim of the request; the operating point is StepAllocator's.
AllocationRequest request_of(const vtol_msg_WrenchSetpoint& setpoint);

}  // namespace vtol::allocation
