// The plant node: binds the DART plant (TiltrotorPlant) to topics and is the clock of the
// lockstep protocol (docs/ARCHITECTURE.md, "Time and lockstep").
//
//   FaultInjection --+                      +--> VehicleState k, ActuatorState k, SimStep k
//   ActuatorCommand k --> TiltrotorPlant ----+--> ComponentStatus (each simulated second, exit)
//                               ^  step_control_period (k -> k+1)
//                               +-- LockstepBarrier: StepAck k of every listed component
//
// Lockstep: before step 0 it waits for the StepAck writer of every listed component and for
// an ActuatorCommand writer (and, in either mode, for `wait_readers` readers of its truth). Per step k it writes the truth of k and SimStep k, waits for
// the acks of k of every component due at k (each StepAck names the next step its component
// is due at; every component at the final step), then for the ActuatorCommand whose header.step is k, applies it and
// integrates one control period. Whenever the acks or the command are missing after
// `resend_after_s` it logs who is missing and writes step k's samples again (components
// answer a repeated step idempotently); after `give_up_after_s` on one step it stops with
// exit code 1 naming them. With no listed components there is no barrier: it runs as fast
// as it can and applies the newest command.
// Realtime: paced on the wall clock, never waits, applies the newest command; before the
// first command it holds the scenario's initial (trim) command. When commands stop it holds
// the last one for `command_loss.hold_s`, then applies the declared failsafe
// (CommandLossGuard); the loss, the failsafe and the recovery are logged and the stale time
// is in ComponentStatus.
//
// The last step is the one at the scenario's duration, or `end_after_crash_s` after a
// crash; it carries SimStep.final_step, is written again alone on SimEnd (what hosted
// components end on) and is not integrated further. Commands pass the
// plant's own checks (NaN/Inf rejected, out of range clamped, both counted); a
// FaultInjection is scheduled at its at_time_s or refused with a logged reason. Scenario
// faults are the plant's already.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "vtol/common/config.hpp"
#include "vtol/common/participant.hpp"
#include "vtol/sim/command_loss.hpp"
#include "vtol/sim/tiltrotor_plant.hpp"

namespace vtol::sim {

enum class ClockMode { kLockstep, kRealtime };

// The node's own settings, the `node:` section of config/sim/plant.yaml.
struct PlantNodeConfig {
  double resend_after_s = 1.0;      // a step's barrier or command missing this long: re-send
  double give_up_after_s = 30.0;    // ... this long (also for discovery before step 0): exit 1
  double end_after_crash_s = 1.0;   // simulated time after a crash until the final step
  double status_period_s = 1.0;     // simulated time between ComponentStatus samples
  // Discovery is asymmetric: the plant may see an observer's reader before that reader knows
  // the plant's writer, and a volatile reader that matches late loses what came before. With
  // `wait_readers`, step 0 waits this long (wall clock) more for the observers to match back.
  double observer_settle_s = 0.5;
};
PlantNodeConfig parse_plant_node_config(const ConfigNode& plant_root);

struct PlantNodeOptions {
  std::string id = "plant";                     // header.source, ComponentStatus.component
  ClockMode mode = ClockMode::kLockstep;
  std::vector<std::string> lockstep_components;  // StepAck.component names to wait for
  std::vector<std::string> lockstep_observers;   // waited for while alive (bus::LockstepBarrier)
  // Before step 0 (either mode): VehicleState, and SimStep and SimEnd together, have this many matched
  // readers, so observers such as a recorder miss nothing of the run.
  int wait_readers = 0;
  double duration_s = 10.0;                     // simulated time of the last step
  PlantNodeConfig config;
  CommandLossConfig command_loss;               // when commands stop (realtime, free-running)
};

class PlantNode {
 public:
  // Creates every endpoint; `plant` must outlive the node.
  PlantNode(bus::Participant& participant, TiltrotorPlant& plant, PlantNodeOptions options);
  ~PlantNode();
  PlantNode(const PlantNode&) = delete;
  PlantNode& operator=(const PlantNode&) = delete;

  // Runs the scenario. 0 at its end or on shutdown; 1 when lockstep components or the
  // command for a step stay missing for give_up_after_s.
  int run();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vtol::sim
