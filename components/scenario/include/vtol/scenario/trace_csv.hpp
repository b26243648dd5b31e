// Writes a ClosedLoop trace as CSV, one row per control step, for plots and for reading a
// run by eye: time, phase, true position/velocity/attitude/airspeed, commanded attitude,
// altitude and airspeed, the attitude error, the wrench setpoint, then every actuator's
// command and actual value by name, the allocation outcome and the known fault count.
#pragma once

#include <ostream>
#include <vector>

#include "vtol/scenario/closed_loop.hpp"

namespace vtol::scenario {

void write_trace_csv(std::ostream& out, const std::vector<TraceRow>& trace, const vehicle::VehicleDescription& vehicle);

}  // namespace vtol::scenario
