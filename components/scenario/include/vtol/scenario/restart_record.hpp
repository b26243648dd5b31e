// What the judge learns of component restarts during a flight, for summary.json's
// `restarts`: which component came back, when it died and how long the plant went without
// what it gave.
//
// A restart is a ComponentStatus of a component from a new writer (a new instance; its
// STARTING may be lost in discovery, the writer keeps only its newest status for a late
// reader). Its gap, in plant time:
// - when the plant is without fresh ActuatorCommands as the restart is heard, or the commands
//   go stale after it is heard and before the new instance's first output (a control-path
//   component died: allocator, controller, sensing; a supervisor may restart it before the
//   commands are stale), the command gap it ends: from the plant's last fresh command before
//   (time_s, the death within one control period) to its first one after; a gap that
//   closed before the restart was heard (the new instance's first status came after its
//   first command) is its own too when it began after that component's last status;
// - otherwise (identifier, detector) the gap in that component's own ComponentStatus
//   stamps, from its last status before to its first RUNNING status after (resolution: the
//   status period); a component that died before its first step had no output: from 0.
// A gap still open at the end runs to the end. "Fresh" is the plant's own account, the
// command age it reports with each VehicleState (how long since it last applied a fresh
// command), within `gap_threshold_s` (the command topic's deadline): the judge measures the
// gap the plant flew through, not its own sampling of the command stamps (which a late
// wake-up of the judge, or commands that arrive late, make disagree with the plant).
//
// Not a process monitor: a component that dies and is not restarted is no entry here (the
// plant's command-loss log and the supervisor's log say so).
#pragma once

#include <map>
#include <optional>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace vtol::scenario {

struct RestartEntry {
  std::string component;
  double time_s = 0.0;               // plant time of the death (its last output)
  std::optional<double> gap_s;       // plant time without its outputs; nothing until measured
  bool command_gap = false;          // the gap is the plant's ActuatorCommand gap
};

class RestartRecord {
 public:
  explicit RestartRecord(double gap_threshold_s) : gap_threshold_s_(gap_threshold_s) {}

  // The plant is at `plant_time_s` and last applied a fresh ActuatorCommand
  // `command_age_s` before (its VehicleState's; 0 before the first command and in lockstep).
  void on_plant_time(double plant_time_s, double command_age_s);
  // A ComponentStatus of `component` from writer `writer` (its publication handle), stamped
  // `stamp_s`; `starting` when its state is STARTING (stamped 0: not an output).
  void on_status(const std::string& component, std::uint64_t writer, bool starting, double stamp_s);
  // The flight ended (at the last plant time given): gaps still open run to it.
  void finish();

  const std::vector<RestartEntry>& restarts() const { return restarts_; }
  std::string json() const;  // [{"component": ..., "time_s": ..., "gap_s": ...}, ...]

 private:
  double gap_threshold_s_;
  double plant_time_s_ = 0.0;
  std::optional<double> command_gap_from_s_;           // open command gap: the plant's last fresh command
  std::map<std::string, std::uint64_t> writer_of_;      // per component: the writer last heard
  std::map<std::string, double> last_status_s_;         // per component: its newest status stamp
  std::vector<RestartEntry> restarts_;
  std::vector<std::size_t> open_command_gaps_;          // entries waiting for the commands to return
  struct ClosedGap {
    double from_s, to_s;
  };
  std::optional<ClosedGap> unclaimed_gap_;              // the latest closed command gap no restart was heard for
  std::map<std::string, std::size_t> open_status_gaps_; // entries waiting for the component's RUNNING
};

}  // namespace vtol::scenario
