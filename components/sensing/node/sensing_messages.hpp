// Edge conversions of the SensorData topic (idl/sensing.idl) and the core's sensor sample.
// The signal frame and the controller's setpoint have their one codec each in
// vtol/common/ (signal_frame_message.hpp, control_setpoint_message.hpp).
#pragma once

#include "sensing.h"
#include "vtol/sensing/sensor_types.hpp"

namespace vtol::sensing {

void to_message(const SensorSample& sample, vtol_msg_SensorData& out);
// SensorData back into the core's sample (controller, allocator and identifier nodes). A
// count outside the topic's bound marks no feedback valid rather than reading past the arrays.
SensorSample from_message(const vtol_msg_SensorData& message);

}  // namespace vtol::sensing
