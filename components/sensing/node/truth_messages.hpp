// Conversions between the plant truth types (vtol/plant/truth.hpp) and their topics
// (idl/plant.idl VehicleState and ActuatorState). The plant node writes with them, the
// sensing node reads with them, so both ends agree field by field.
//
// Bodies only: the header (step, stamp, source) is the caller's. Nothing is validated here;
// consumers check what they read (SensorModel rejects non-finite truth).
#pragma once

#include "plant.h"
#include "vtol/plant/truth.hpp"

namespace vtol::plant {

void to_message(const VehicleTruth& truth, vtol_msg_VehicleState& out);
void to_message(const ActuatorTruth& actuators, vtol_msg_ActuatorState& out);

// `physics_step` of the result is the sample's header.step (the control step it was
// published at) and `time_s` its header.stamp_ns: the topic carries no other clock.
VehicleTruth from_message(const vtol_msg_VehicleState& message);
// Counts outside 0..MAX_ACTUATORS are kept as sent, for the consumer to reject.
ActuatorTruth from_message(const vtol_msg_ActuatorState& message);

}  // namespace vtol::plant
