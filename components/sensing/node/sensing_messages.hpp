// Edge conversions of the sensing node: the sensor sample of the core into its topic
// (idl/sensing.idl; the signal frame has its one codec in vtol/common/signal_frame_message.hpp), and the controller's ControlSetpoint
// (idl/control.idl) into the core's CommandedSetpoint. Headers are the node's.
#pragma once

#include <optional>

#include "control.h"
#include "sensing.h"
#include "vtol/sensing/sensor_types.hpp"

namespace vtol::sensing {

void to_message(const SensorSample& sample, vtol_msg_SensorData& out);
// SensorData back into the core's sample (controller, allocator and identifier nodes). A
// count outside the topic's bound marks no feedback valid rather than reading past the arrays.
SensorSample from_message(const vtol_msg_SensorData& message);

// The setpoint, or nothing when a field the pairs use is not finite or the phase is not
// one of FlightPhase.
std::optional<CommandedSetpoint> from_message(const vtol_msg_ControlSetpoint& message);

}  // namespace vtol::sensing
