// Fault schedule of a scenario from its sim file (see fault_schedule.hpp).
#include "vtol/scenario/fault_schedule.hpp"

#include <algorithm>
#include <limits>

namespace vtol::scenario {

FaultSchedule fault_schedule_of(const sim::Scenario& scenario, const vehicle::VehicleDescription& vehicle) {
  FaultSchedule schedule;
  for (const sim::ActuatorFault& f : scenario.faults) {
    schedule.push_back({vehicle.actuators[f.actuator].name, f.actuator, f.kind, f.value, f.at_time_s});
  }
  std::stable_sort(schedule.begin(), schedule.end(),
                   [](const ScheduledFault& a, const ScheduledFault& b) { return a.at_time_s < b.at_time_s; });
  return schedule;
}

FaultSchedule read_fault_schedule(const std::string& sim_file, const vehicle::VehicleDescription& vehicle) {
  return fault_schedule_of(sim::load_scenario(sim_file, vehicle), vehicle);
}

int known_fault_count(const FaultSchedule& schedule, double time_s, double control_dt_s) {
  int count = 0;
  while (count < static_cast<int>(schedule.size()) && schedule[count].at_time_s <= time_s + 0.5 * control_dt_s) ++count;
  return count;
}

double first_fault_time_s(const FaultSchedule& schedule) {
  return schedule.empty() ? std::numeric_limits<double>::quiet_NaN() : schedule.front().at_time_s;
}

std::uint32_t failed_actuator_mask(const FaultSchedule& schedule) {
  std::uint32_t mask = 0;
  for (const ScheduledFault& f : schedule) mask |= 1u << f.actuator;
  return mask;
}

}  // namespace vtol::scenario
