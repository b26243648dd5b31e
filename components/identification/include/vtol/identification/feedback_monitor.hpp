// Fault evidence from actuator feedback (ESC thrust estimate, servo position), where the
// sensor sample marks it valid: the feedback against the command through the actuator's
// own lag (ActuatorLagModel). It names the actuator directly:
//   - a rotor whose thrust estimate stays below max_thrust_ratio x the expected thrust for
//     persistence_s (expected above min_expected_thrust_n) has lost efficiency: LOSS at the
//     ratio of feedback to expected thrust (refreshed downwards while it spins down), 0 below
//     lost_below_ratio (a stopping rotor; LOSS 0 makes the allocator remove it and its tilt);
//   - a servo whose position stays more than min_disagreement_rad from the expected angle
//     for persistence_s is stuck: LOCK at its measured position (refreshed, from the position
//     low-passed with value_time_constant_s, while a locked servo still slews to where it
//     stuck).
// A rotor is judged only while its expected thrust has settled near its command (within
// the loss ratio): spinning up from standstill to several times its thrust, a healthy rotor
// lags any expectation that is a step or two early by more than the loss ratio for longer
// than the persistence, and over DDS in realtime the command paired with a sample need not
// be the one the plant applied then (seen: healthy rotors named lost at 0.71-0.74 in
// realtime hover_tilt_lock and cruise_elevator_lock). A rotor lost in steady flight is
// seen as before; one lost during a large command step, once the step has settled.
// A verdict is latched: a servo that follows again after a lock, or a rotor whose command
// happens to match its remaining thrust, does not clear it (no evidence of repair can be
// told from a command that stopped asking). It sees nothing of surfaces without feedback.
#pragma once

#include <array>

#include "vtol/identification/identification_config.hpp"
#include "vtol/identification/identification_types.hpp"
#include "vtol/vehicle/vehicle_description.hpp"

namespace vtol::identification {

struct FeedbackVerdict {
  bool faulted = false;
  FaultKind kind = FaultKind::kNone;
  double value = 0.0;
  double confidence = 0.0;
  double first_evidence_time_s = 0.0;
};

class FeedbackMonitor {
 public:
  FeedbackMonitor(const vehicle::VehicleDescription& vehicle, const IdentificationConfig& config, double dt_s);

  // One sample: `expected` from the lag model (healthy actuators) for `command`, feedback
  // from the sample.
  void update(double time_s, const ActuatorVector& command, const ActuatorVector& expected, const sensing::SensorSample& sample);
  const FeedbackVerdict& verdict(int actuator) const { return verdicts_[static_cast<std::size_t>(actuator)]; }
  void reset();

 private:
  void update_rotor(int i, double time_s, double command_n, double expected_n, double feedback_n);
  void update_servo(int i, double time_s, double expected_rad, double feedback_rad);
  // Counts consecutive samples of evidence for actuator k (and sums `amount` over them);
  // true once there have been `steps` in a row. A sample without evidence starts over.
  bool persisted(std::size_t k, double time_s, bool evidence, double amount, int steps);
  void clear_evidence(std::size_t k);  // no run of evidence for actuator k any more

  RotorLossConfig rotor_;
  ServoLockConfig servo_;
  std::array<vehicle::ActuatorKind, kActuatorCount> kinds_{};
  int rotor_persistence_steps_ = 1;
  int servo_persistence_steps_ = 1;
  double servo_value_alpha_ = 1.0;                      // of the stuck servo's position filter
  std::array<double, kActuatorCount> filtered_{};
  std::array<int, kActuatorCount> evidence_steps_{};
  std::array<double, kActuatorCount> evidence_sum_{};   // of the ratio or the position
  std::array<double, kActuatorCount> evidence_start_s_{};
  std::array<FeedbackVerdict, kActuatorCount> verdicts_{};
};

}  // namespace vtol::identification
