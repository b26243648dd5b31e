// Test-only closed loop: IdealPlant -> perfect sensing -> FlightController -> commanded
// wrench applied directly to the plant (ideal allocation), one control step at a time,
// with a log of every step for the assertions. Also loads the repository's vehicle and
// controller configuration, as every closed-loop test uses them.
#pragma once

#include <deque>
#include <functional>
#include <memory>
#include <vector>

#include "ideal_plant.hpp"
#include "vtol/control/controller_config.hpp"
#include "vtol/control/flight_controller.hpp"
#include "vtol/control/mission.hpp"
#include "vtol/vehicle/vehicle_description.hpp"

namespace vtol::control::test {

const vehicle::VehicleDescription& repository_vehicle();
ControllerConfig repository_controller_config();

// A level state at rest at `position_ned_m`, heading `yaw_rad`; or in level flight along
// the heading at `speed_mps`.
PlantState state_at(const Eigen::Vector3d& position_ned_m, double yaw_rad = 0.0, double speed_mps = 0.0);

struct LoopSample {
  double time_s = 0.0;
  PlantState truth;
  ControllerOutput output;
  int waypoint_index = -1;
};

class ClosedLoop {
 public:
  ClosedLoop(const ControllerConfig& config, Mission mission, const TestAeroModel& aero, const PlantState& initial);

  // One control step. `corrupt` may alter the sensed sample before the controller sees it.
  const LoopSample& step();
  // Steps until `done(sample)` is true or `max_s` elapse; true when `done` was reached.
  bool run_until(const std::function<bool(const LoopSample&)>& done, double max_s);
  void run_for(double seconds);

  IdealPlant& plant() { return plant_; }
  FlightController& controller() { return *controller_; }
  const std::vector<LoopSample>& log() const { return log_; }
  double time_s() const { return log_.empty() ? 0.0 : log_.back().time_s; }
  std::function<void(SensorEstimate&)> corrupt;
  // Whether the sample of a step is lost on its way (the controller never sees it; the
  // plant flies on with the last output, as a realtime plant holds the last command).
  std::function<bool(double time_s)> lost;
  // Steps between the controller's output and the plant applying it, beyond the one step of
  // lockstep (a slow link); the samples say how many outputs are in flight, as SensorData's
  // applied_command_step does.
  int command_delay_steps = 0;

 private:
  double dt_s_;
  IdealPlant plant_;
  std::unique_ptr<FlightController> controller_;
  std::vector<LoopSample> log_;
  std::deque<WrenchSetpoint> in_flight_;  // outputs computed and not yet applied
};

// Mission from YAML text (a `mission:` block's contents).
Mission mission_from_yaml(const std::string& text);
// A hover hold of `hold_s` at `from`, then a hover at `to` held for good.
Mission hover_leg(const Eigen::Vector3d& from_ned_m, double hold_s, const Eigen::Vector3d& to_ned_m, double acceptance_radius_m);

}  // namespace vtol::control::test
