// The controller's input from a sensor sample: the step graph's edge into the controller,
// the same for the controller node (after SensorData's codec) and the in-process loop. The
// controller does not use the actuator feedback.
#pragma once

#include "vtol/control/controller_io.hpp"
#include "vtol/sensing/sensor_types.hpp"

namespace vtol::control {

SensorEstimate estimate_from(const sensing::SensorSample& sample);

}  // namespace vtol::control
