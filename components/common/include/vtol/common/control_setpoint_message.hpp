// The edge between the ControlSetpoint topic (idl/control.idl) and the core's
// ControlSetpoint (control_setpoint.hpp), the one codec of the topic: the controller
// fills the sample with to_message, sensing and the judge read it back with from_message.
//
// from_message refuses a sample no core may see: an unknown phase, a non-finite velocity,
// attitude, rate or airspeed, or an attitude outside its convention's range (see
// euler_range.hpp). The position and altitude are not checked: they are waypoints, not
// measurements, and a consumer that uses them checks them itself.
#pragma once

#include <optional>

#include "control.h"
#include "vtol/common/control_setpoint.hpp"

namespace vtol {

std::optional<ControlSetpoint> from_message(const vtol_msg_ControlSetpoint& message);

// Fills every field but the header, which the writer stamps.
void to_message(const ControlSetpoint& setpoint, vtol_msg_ControlSetpoint& out);

}  // namespace vtol
