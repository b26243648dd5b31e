// Edge conversions of the plant node: ActuatorCommand (idl/allocation.idl) and
// FaultInjection (idl/fault.idl) into the plant core's types. No checks beyond keeping
// array bounds: the plant core rejects, clamps and counts.
#pragma once

#include "allocation.h"
#include "fault.h"
#include "vtol/sim/plant_types.hpp"

namespace vtol::sim {

// A count outside 0..MAX_ACTUATORS is kept (the plant rejects the command whole); only
// values within the array are copied.
ActuatorCommand from_message(const vtol_msg_ActuatorCommand& message);
// An unknown kind becomes FaultKind::kNone, which the plant refuses as a kind mismatch.
ActuatorFault from_message(const vtol_msg_FaultInjection& message);

}  // namespace vtol::sim
