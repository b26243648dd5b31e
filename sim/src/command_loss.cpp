// What the plant does when commands stop (see command_loss.hpp).
#include "vtol/sim/command_loss.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vtol::sim {

CommandLossConfig parse_command_loss_config(const ConfigNode& plant_root) {
  const ConfigNode n = plant_root["command_loss"];
  n.allow_only({"hold_s", "failsafe", "report_after_s"});
  CommandLossConfig c;
  c.hold_s = n.get_double_in("hold_s", 0.0, 3600.0);
  c.report_after_s = n.get_double_in("report_after_s", 0.0, 60.0);
  const std::string failsafe = n.get_string("failsafe");
  if (failsafe == "hold") {
    c.failsafe = CommandLossFailsafe::kHold;
  } else if (failsafe == "stop_rotors") {
    c.failsafe = CommandLossFailsafe::kStopRotors;
  } else {
    n.fail("failsafe", "must be hold or stop_rotors, got '" + failsafe + "'");
  }
  return c;
}

const char* to_string(CommandLossFailsafe f) { return f == CommandLossFailsafe::kHold ? "hold" : "stop_rotors"; }

CommandLossGuard::CommandLossGuard(CommandLossConfig config, const vehicle::VehicleDescription& vehicle)
    : config_(config), rotor_min_(vehicle.actuators.size(), std::numeric_limits<double>::quiet_NaN()) {
  for (std::size_t i = 0; i < vehicle.actuators.size(); ++i) {
    if (vehicle.actuators[i].kind == vehicle::ActuatorKind::kRotorThrust) rotor_min_[i] = vehicle.actuators[i].min;
  }
}

std::optional<double> CommandLossGuard::fresh(double time_s) {
  std::optional<double> ended;
  if (stale_since_s_) {
    const double stale_s = time_s - *stale_since_s_;
    stale_closed_s_ += stale_s;
    if (in_loss_) {
      longest_loss_s_ = std::max(longest_loss_s_, stale_s);
      ended = stale_s;
    }
  }
  stale_since_s_.reset();
  in_loss_ = false;
  loss_began_ = false;
  failsafe_active_ = false;
  last_fresh_s_ = time_s;
  return ended;
}

std::optional<ActuatorCommand> CommandLossGuard::stale(double time_s, const ActuatorCommand& held) {
  // Before the first command the plant holds its initial (trim) command: that is the start,
  // not a loss.
  loss_began_ = false;
  if (!last_fresh_s_) return std::nullopt;
  if (!stale_since_s_) stale_since_s_ = *last_fresh_s_;
  last_stale_s_ = time_s;
  const double age_s = time_s - *stale_since_s_;
  if (!in_loss_ && age_s > config_.report_after_s) {
    in_loss_ = true;
    loss_began_ = true;
    ++losses_;
  }
  if (failsafe_active_ || age_s < config_.hold_s) return std::nullopt;
  failsafe_active_ = true;
  if (config_.failsafe == CommandLossFailsafe::kHold) return std::nullopt;
  ActuatorCommand failsafe = held;
  for (int i = 0; i < failsafe.count && i < static_cast<int>(rotor_min_.size()); ++i) {
    if (!std::isnan(rotor_min_[static_cast<std::size_t>(i)])) failsafe.value[i] = rotor_min_[static_cast<std::size_t>(i)];
  }
  return failsafe;
}

double CommandLossGuard::stale_time_s() const {
  return stale_closed_s_ + (stale_since_s_ ? last_stale_s_ - *stale_since_s_ : 0.0);
}

}  // namespace vtol::sim
