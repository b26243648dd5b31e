// The one check every reader of the ActuatorCommand topic (idl/allocation.idl) makes of a
// sample's actuator count: a command sized for another airframe, or with a corrupt count, is
// refused whole and never applied in part. What a reader does instead is its own: sensing
// holds the last good command, the identifier ignores the sample, the plant rejects it and
// keeps flying on the last one. Nothing here touches DDS entities.
#pragma once

#include <optional>
#include <string>

#include "allocation.h"

namespace vtol {

// Empty when `command` carries `expected` actuators; otherwise the reason, for the reader's
// log ("ActuatorCommand of step 7 from 'allocator' has 3 actuators, expected 12").
std::optional<std::string> actuator_count_mismatch(const vtol_msg_ActuatorCommand& command, int expected);

}  // namespace vtol
