// Fault evidence from actuator feedback (see feedback_monitor.hpp).
#include "vtol/identification/feedback_monitor.hpp"

#include <algorithm>
#include <cmath>

namespace vtol::identification {

namespace {
int steps_for(double duration_s, double dt_s) { return std::max(1, static_cast<int>(std::lround(duration_s / dt_s))); }
}  // namespace

FeedbackMonitor::FeedbackMonitor(const vehicle::VehicleDescription& vehicle, const IdentificationConfig& config, double dt_s)
    : rotor_(config.rotor_loss),
      servo_(config.servo_lock),
      rotor_persistence_steps_(steps_for(config.rotor_loss.persistence_s, dt_s)),
      servo_persistence_steps_(steps_for(config.servo_lock.persistence_s, dt_s)),
      servo_value_alpha_(1.0 - std::exp(-dt_s / config.servo_lock.value_time_constant_s)) {
  for (int i = 0; i < kActuatorCount; ++i) kinds_[static_cast<std::size_t>(i)] = vehicle.actuators.at(static_cast<std::size_t>(i)).kind;
}

void FeedbackMonitor::reset() {
  evidence_steps_.fill(0);
  evidence_sum_.fill(0.0);
  verdicts_.fill(FeedbackVerdict());
}

void FeedbackMonitor::update(double time_s, const ActuatorVector& command, const ActuatorVector& expected,
                             const sensing::SensorSample& sample) {
  for (int i = 0; i < kActuatorCount; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (!sample.actuator_feedback_valid[k] || !std::isfinite(sample.actuator_feedback[i])) {
      // Without a value there is no evidence either way; a latched verdict stays.
      clear_evidence(k);
      continue;
    }
    if (kinds_[k] == vehicle::ActuatorKind::kRotorThrust) {
      update_rotor(i, time_s, command[i], expected[i], sample.actuator_feedback[i]);
    } else {
      update_servo(i, time_s, expected[i], sample.actuator_feedback[i]);
    }
  }
}

void FeedbackMonitor::clear_evidence(std::size_t k) {
  evidence_steps_[k] = 0;
  evidence_sum_[k] = 0.0;
}

bool FeedbackMonitor::persisted(std::size_t k, double time_s, bool evidence, double amount, int steps) {
  if (!evidence) {
    clear_evidence(k);
    return false;
  }
  if (evidence_steps_[k] == 0) evidence_start_s_[k] = time_s;
  ++evidence_steps_[k];
  evidence_sum_[k] += amount;
  return evidence_steps_[k] >= steps;
}

void FeedbackMonitor::update_rotor(int i, double time_s, double command_n, double expected_n, double feedback_n) {
  const auto k = static_cast<std::size_t>(i);
  FeedbackVerdict& v = verdicts_[k];
  if (expected_n < rotor_.min_expected_thrust_n) {
    // A rotor asked for (almost) nothing says nothing about its efficiency.
    clear_evidence(k);
    return;
  }
  const double measured = std::clamp(feedback_n / expected_n, 0.0, 1.0);
  const double ratio = measured < rotor_.lost_below_ratio ? 0.0 : measured;
  if (v.faulted) {
    // Refresh the efficiency while the rotor spins down to what it has left: downwards only,
    // so noise and the lag model's transients do not make the report churn.
    if (v.value - ratio >= rotor_.value_update) v.value = ratio;
    return;
  }
  if (expected_n < rotor_.max_thrust_ratio * std::max(0.0, command_n)) {
    // Still spinning up to a command far above it: no judgement yet (see the header).
    clear_evidence(k);
    return;
  }
  if (!persisted(k, time_s, ratio <= rotor_.max_thrust_ratio, ratio, rotor_persistence_steps_)) return;
  v.faulted = true;
  v.kind = FaultKind::kLoss;
  v.value = ratio;  // the latest: the thrust is still falling during the persistence window
  // How far below the loss threshold the mean ratio lies, as a fraction of that threshold.
  v.confidence = std::clamp(1.0 - (evidence_sum_[k] / evidence_steps_[k]) / rotor_.max_thrust_ratio, 0.0, 1.0);
  // The sum holds the reported ratios (0 below lost_below_ratio): a total loss is certain.
  v.first_evidence_time_s = evidence_start_s_[k];
}

void FeedbackMonitor::update_servo(int i, double time_s, double expected_rad, double feedback_rad) {
  const auto k = static_cast<std::size_t>(i);
  FeedbackVerdict& v = verdicts_[k];
  if (v.faulted) {
    // A stuck servo still slewing to where it stuck: follow its filtered position (the
    // potentiometer's noise alone must not make the report churn).
    filtered_[k] += servo_value_alpha_ * (feedback_rad - filtered_[k]);
    if (std::abs(filtered_[k] - v.value) >= servo_.value_update_rad) v.value = filtered_[k];
    return;
  }
  const double disagreement = std::abs(feedback_rad - expected_rad);
  if (!persisted(k, time_s, disagreement >= servo_.min_disagreement_rad, disagreement, servo_persistence_steps_)) return;
  v.faulted = true;
  v.kind = FaultKind::kLock;
  v.value = feedback_rad;
  filtered_[k] = feedback_rad;
  v.confidence = std::clamp(1.0 - servo_.min_disagreement_rad / (evidence_sum_[k] / evidence_steps_[k]), 0.0, 1.0);
  v.first_evidence_time_s = evidence_start_s_[k];
}

}  // namespace vtol::identification
