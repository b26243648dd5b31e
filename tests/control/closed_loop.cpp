// Test-only closed loop (see closed_loop.hpp).
#include "closed_loop.hpp"

#include "vtol/control/rotation.hpp"

namespace vtol::control::test {

const vehicle::VehicleDescription& repository_vehicle() {
  static const vehicle::VehicleDescription vehicle = vehicle::load_vehicle(vehicle::kDefaultVehicleFile);
  return vehicle;
}

ControllerConfig repository_controller_config() {
  return load_controller_config(kDefaultControllerFile, repository_vehicle());
}

PlantState state_at(const Eigen::Vector3d& position_ned_m, double yaw_rad, double speed_mps) {
  PlantState s;
  s.position_ned_m = position_ned_m;
  s.attitude = quaternion_from_euler_rpy(Eigen::Vector3d(0.0, 0.0, yaw_rad));
  s.velocity_ned_mps = speed_mps * Eigen::Vector3d(std::cos(yaw_rad), std::sin(yaw_rad), 0.0);
  return s;
}

ClosedLoop::ClosedLoop(const ControllerConfig& config, Mission mission, const TestAeroModel& aero,
                       const PlantState& initial)
    : dt_s_(config.dt_s),
      plant_(repository_vehicle(), aero),
      controller_(std::make_unique<FlightController>(config, repository_vehicle(), std::move(mission))) {
  plant_.set_state(initial);
  log_.reserve(200000);
}

const LoopSample& ClosedLoop::step() {
  SensorEstimate sample = plant_.sense();
  sample.time_s = time_s();
  if (corrupt) corrupt(sample);
  sample.commands_in_flight = static_cast<int>(in_flight_.size());
  const ControllerOutput& out = lost && lost(sample.time_s) ? controller_->output() : controller_->step(sample);
  in_flight_.push_back(out.wrench);
  const WrenchSetpoint applied = in_flight_.front();
  if (static_cast<int>(in_flight_.size()) > command_delay_steps) in_flight_.pop_front();
  plant_.step(applied, dt_s_);
  LoopSample row;
  row.time_s = time_s() + dt_s_;
  row.truth = plant_.state();
  row.output = out;
  row.waypoint_index = controller_->status().waypoint_index;
  log_.push_back(row);
  return log_.back();
}

bool ClosedLoop::run_until(const std::function<bool(const LoopSample&)>& done, double max_s) {
  const double end_s = time_s() + max_s;
  while (time_s() < end_s) {
    if (done(step())) return true;
  }
  return false;
}

void ClosedLoop::run_for(double seconds) {
  run_until([](const LoopSample&) { return false; }, seconds);
}

Mission mission_from_yaml(const std::string& text) { return parse_mission(ConfigNode::parse(text, "<test mission>")); }

Mission hover_leg(const Eigen::Vector3d& from_ned_m, double hold_s, const Eigen::Vector3d& to_ned_m, double acceptance_radius_m) {
  Mission m;
  for (const auto& [position, hold] : {std::pair{from_ned_m, hold_s}, std::pair{to_ned_m, 600.0}}) {
    Waypoint w;
    w.action = WaypointAction::kHover;
    w.position_ned_m = position;
    w.acceptance_radius_m = acceptance_radius_m;
    w.hold_s = hold;
    m.waypoints.push_back(w);
  }
  return m;
}

}  // namespace vtol::control::test
