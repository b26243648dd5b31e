// What the plant does when ActuatorCommands stop: the rule of a realtime run, where the
// plant paces on the wall clock and waits for nobody (in lockstep it waits for every
// command, so commands never go stale there).
//
// The last command is held for `hold_s` of plant time, as an ESC and a servo keep their
// last PWM value. Then the declared failsafe: `hold` keeps holding it; `stop_rotors` cuts
// every rotor's thrust to its minimum (the ESC's signal-loss shutdown) while the tilt
// servos and surfaces keep their last position. Either way the stale time is counted and
// the node logs the loss, the failsafe and the recovery. A fresh command ends both at once.
//
// Not a flight-mode failsafe (no attempt to land or level): the plant is the airframe, and
// an airframe has no autopilot of its own.
#pragma once

#include <optional>
#include <vector>

#include "vtol/common/config.hpp"
#include "vtol/sim/plant_types.hpp"
#include "vtol/vehicle/vehicle_description.hpp"

namespace vtol::sim {

enum class CommandLossFailsafe { kHold, kStopRotors };

struct CommandLossConfig {
  double hold_s = 1.0;                                      // plant time the last command is held
  double report_after_s = 0.1;                              // older than this: a loss (logged, counted)
  CommandLossFailsafe failsafe = CommandLossFailsafe::kStopRotors;
};

// The `command_loss:` block of config/sim/plant.yaml.
CommandLossConfig parse_command_loss_config(const ConfigNode& plant_root);
const char* to_string(CommandLossFailsafe f);

// Tracks command freshness in plant time and says when the failsafe takes over.
class CommandLossGuard {
 public:
  CommandLossGuard(CommandLossConfig config, const vehicle::VehicleDescription& vehicle);

  // A fresh command was applied at plant time `time_s`. Returns how long the loss it ends
  // lasted (plant time from the last fresh command), nothing when it ends none.
  std::optional<double> fresh(double time_s);
  // No fresh command at the control step at `time_s`. Returns the failsafe command once
  // the hold is over (on that call only: it stays applied until a fresh command), nothing
  // while the last command is held. `loss_began()` says whether this call began a loss.
  std::optional<ActuatorCommand> stale(double time_s, const ActuatorCommand& held);
  bool loss_began() const { return loss_began_; }

  bool failsafe_active() const { return failsafe_active_; }
  bool in_loss() const { return in_loss_; }
  double stale_time_s() const;                                   // plant time without fresh commands, summed
  // Plant time at `time_s` since the last fresh command was applied; 0 before the first
  // (the start holds the trim, no loss) and whenever no command was ever taken as fresh.
  double command_age_s(double time_s) const { return last_fresh_s_ ? time_s - *last_fresh_s_ : 0.0; }
  double longest_loss_s() const { return longest_loss_s_; }
  int losses() const { return losses_; }
  const CommandLossConfig& config() const { return config_; }

 private:
  CommandLossConfig config_;
  std::vector<double> rotor_min_;                                // per actuator: rotor thrust minimum, NaN otherwise
  std::optional<double> stale_since_s_;                          // the last fresh command's time, while stale
  double last_stale_s_ = 0.0;
  double stale_closed_s_ = 0.0;                                  // stale time of the stretches that ended
  double longest_loss_s_ = 0.0;
  int losses_ = 0;
  bool in_loss_ = false;
  bool loss_began_ = false;
  bool failsafe_active_ = false;
  std::optional<double> last_fresh_s_;
};

}  // namespace vtol::sim
