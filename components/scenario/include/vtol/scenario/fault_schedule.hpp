// The failure knowledge of a scenario: the faults its sim file injects, with their onset
// times, read from the sim file's `faults:` block (config/sim/README.md) by the plant's own
// reader (vtol/sim/scenario.hpp), so that what the plant breaks and what a "known" run
// tells the allocator are one list read one way.
//
// A scenario process publishes a FaultReport holding the first known_fault_count(t) entries
// whenever that count changes (at each onset); an "unaware" run never does. The reader
// needs no DART and checks names, kinds and values against the vehicle; nothing here
// detects or identifies anything.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vtol/plant/truth.hpp"
#include "vtol/sim/scenario.hpp"
#include "vtol/vehicle/vehicle_description.hpp"

namespace vtol::scenario {

struct ScheduledFault {
  std::string actuator_name;
  int actuator = -1;                          // index into the vehicle's actuator list
  plant::FaultKind kind = plant::FaultKind::kNone;
  double value = 0.0;                         // LOSS: remaining efficiency 0..1; LOCK: angle rad
  double at_time_s = 0.0;
};

// In onset order (stable for equal times).
using FaultSchedule = std::vector<ScheduledFault>;

FaultSchedule read_fault_schedule(const std::string& sim_file, const vehicle::VehicleDescription& vehicle);
// The same from a scenario already read.
FaultSchedule fault_schedule_of(const sim::Scenario& scenario, const vehicle::VehicleDescription& vehicle);

// How many faults (a prefix of the schedule) have their onset at or before `time_s`, with
// half a control step of tolerance as the plant's own half physics step, so a fault at
// t = k dt is known at control step k, the step the plant starts it in.
int known_fault_count(const FaultSchedule& schedule, double time_s, double control_dt_s);

// Bit i set for every actuator i the schedule fails.
std::uint32_t failed_actuator_mask(const FaultSchedule& schedule);

// Onset of the first fault, or nothing when the scenario injects none.
double first_fault_time_s(const FaultSchedule& schedule);  // NaN when empty

}  // namespace vtol::scenario
