// Edge conversions of the sensing node: the sensor sample and signal frame of the core
// into their topics (idl/sensing.idl), and the controller's ControlSetpoint
// (idl/control.idl) into the core's CommandedSetpoint. Headers are the node's.
#pragma once

#include <optional>

#include "control.h"
#include "sensing.h"
#include "vtol/sensing/sensor_types.hpp"

namespace vtol::sensing {

void to_message(const SensorSample& sample, vtol_msg_SensorData& out);
void to_message(const SignalFrame& frame, vtol_msg_SignalFrame& out);

// A frame for a step without any commanded motion yet: every pair named, none valid
// (a commanded value equal to the measurement would look like perfect tracking).
SignalFrame frame_without_setpoint(const SensorSample& sample);

// The setpoint, or nothing when a field the pairs use is not finite or the phase is not
// one of FlightPhase.
std::optional<CommandedSetpoint> from_message(const vtol_msg_ControlSetpoint& message);

}  // namespace vtol::sensing
