// The fault identifier (see fault_identifier.hpp).
#include "vtol/identification/fault_identifier.hpp"

#include <cmath>

namespace vtol::identification {

FaultIdentifier::FaultIdentifier(const vehicle::VehicleDescription& vehicle, const IdentificationConfig& config, double dt_s)
    : vehicle_(vehicle),
      config_(config),
      model_(vehicle),
      dt_s_(dt_s),
      lag_(vehicle, dt_s),
      feedback_(vehicle, config_, dt_s),
      residual_(vehicle, model_, config_, dt_s),
      trigger_(config_, dt_s),
      fit_(vehicle, config_) {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) throw InputError(config.source_file, 0, "control period must be positive");
}

void FaultIdentifier::start(const sensing::SensorSample& first, const ActuatorVector& first_command) {
  ActuatorVector u = first_command;
  for (int i = 0; i < kActuatorCount && i < first.actuator_count; ++i) {
    if (first.actuator_feedback_valid[static_cast<std::size_t>(i)] && std::isfinite(first.actuator_feedback[i])) {
      u[i] = first.actuator_feedback[i];
    }
  }
  reset(u);
}

const IdentifiedFaultSet& FaultIdentifier::update(const sensing::SensorSample& sample, const ActuatorVector& applied_command) {
  IdentifierInput in;
  in.sample = &sample;
  in.applied_command = applied_command;
  const double airspeed_mps = sample.airspeed_valid ? sample.airspeed_mps : sample.velocity_ned_mps.norm();
  in.dynamic_pressure_pa = model_.dynamic_pressure_pa(airspeed_mps);
  return update(in);
}

void FaultIdentifier::reset(const ActuatorVector& position) {
  lag_.reset(position);
  state_ = position;
  feedback_.reset();
  sleep_residual_path();
  hold_until_s_ = -1.0;
  faults_ = IdentifiedFaultSet();
  diagnostics_ = IdentifierDiagnostics();
}

bool FaultIdentifier::finite(const IdentifierInput& in) {
  const sensing::SensorSample& s = *in.sample;
  return s.accel_body_mps2.allFinite() && s.gyro_body_radps.allFinite() && s.attitude_body_to_ned.coeffs().allFinite() &&
         s.velocity_ned_mps.allFinite() && (!s.airspeed_valid || std::isfinite(s.airspeed_mps)) &&
         in.applied_command.allFinite() && std::isfinite(in.dynamic_pressure_pa);
}

void FaultIdentifier::record(int actuator, FaultKind kind, double value, double confidence, double time_s, Evidence evidence) {
  for (int i = 0; i < faults_.count; ++i) {
    IdentifiedFault& f = faults_.faults[static_cast<std::size_t>(i)];
    if (f.actuator != actuator) continue;
    if (f.value != value) {
      f.value = value;
      ++faults_.revision;
    }
    return;
  }
  if (faults_.count >= kMaxIdentifiedFaults) return;
  faults_.faults[static_cast<std::size_t>(faults_.count++)] = {actuator, kind, value, confidence, time_s, evidence};
  ++faults_.revision;
}

const IdentifiedFaultSet& FaultIdentifier::update(const IdentifierInput& input) {
  if (input.sample == nullptr || !finite(input)) {
    ++diagnostics_.rejected_samples;
    return faults_;
  }
  const sensing::SensorSample& s = *input.sample;
  const ActuatorVector& expected = lag_.step(input.applied_command);

  feedback_.update(s.time_s, expected, s);
  for (int i = 0; i < kActuatorCount; ++i) {
    const FeedbackVerdict& v = feedback_.verdict(i);
    if (v.faulted) record(i, v.kind, v.value, v.confidence, s.time_s, Evidence::kFeedback);
  }

  // The state the residual explains: measured where fed back, identified where failed,
  // expected from the command otherwise.
  for (int i = 0; i < kActuatorCount; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const IdentifiedFault* f = faults_.find(i);
    if (s.actuator_feedback_valid[k] && std::isfinite(s.actuator_feedback[i])) {
      state_[i] = s.actuator_feedback[i];
    } else if (f != nullptr) {
      state_[i] = f->kind == FaultKind::kLock ? f->value : f->value * expected[i];
    } else {
      state_[i] = expected[i];
    }
  }
  update_residual_path(input, s.time_s);
  return faults_;
}

void FaultIdentifier::sleep_residual_path() {
  residual_.reset();
  trigger_.restart();
  residual_awake_ = false;
  diagnostics_.residual_active = false;
  diagnostics_.fitting = false;
  diagnostics_.change_norm = 0.0;
}

std::uint32_t FaultIdentifier::residual_candidates(const sensing::SensorSample& s) const {
  std::uint32_t mask = 0;
  for (int i = 0; i < kActuatorCount; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (s.actuator_feedback_valid[k] || faults_.find(i) != nullptr) continue;
    const vehicle::ActuatorInfo& a = vehicle_.actuators[k];
    // A tilt moves nothing while its rotor is (almost) idle: no signature to fit.
    if (a.kind == vehicle::ActuatorKind::kTilt &&
        state_[vehicle_.thrust_index(a.component)] < config_.rotor_loss.min_expected_thrust_n) {
      continue;
    }
    mask |= 1u << i;
  }
  return mask;
}

void FaultIdentifier::update_residual_path(const IdentifierInput& input, double time_s) {
  const sensing::SensorSample& s = *input.sample;
  const bool wing_borne = s.airspeed_valid && s.airspeed_mps >= config_.residual.min_airspeed_mps;
  if (!wing_borne) {
    if (residual_awake_) sleep_residual_path();
    return;
  }
  residual_awake_ = true;
  if (!residual_.update(s, state_, input.dynamic_pressure_pa)) return;
  diagnostics_.residual_active = true;
  if (time_s < hold_until_s_) {
    trigger_.restart();
    return;
  }
  const Wrench& r = residual_.residual();
  if (trigger_.update(r)) {
    ++diagnostics_.triggers;
    fit_.start(residual_candidates(s));
    fit_start_s_ = time_s;
    diagnostics_.fitting = true;
  }
  diagnostics_.change_norm = trigger_.change_norm();
  if (!diagnostics_.fitting) return;

  fit_.add(trigger_.change(r), model_.matrix(state_, input.dynamic_pressure_pa), state_, trigger_.weights());
  const double elapsed_s = time_s - fit_start_s_;
  if (elapsed_s + 0.5 * dt_s_ < config_.residual.fit_window_s) return;
  const FitDecision d = fit_.decide();
  const bool out_of_time = elapsed_s + 0.5 * dt_s_ >= config_.residual.max_fit_window_s;
  if (!d.accepted && !out_of_time) return;
  diagnostics_.last_decision = d;
  diagnostics_.fitting = false;
  if (d.accepted) {
    // As from feedback: a rotor left with almost nothing is lost (the allocator removes it).
    const bool lost = d.kind == FaultKind::kLoss && d.value < config_.rotor_loss.lost_below_ratio;
    record(d.actuator, d.kind, lost ? 0.0 : d.value, d.confidence, time_s, Evidence::kWrenchResidual);
  } else {
    ++diagnostics_.dropped_fits;
  }
  hold_until_s_ = time_s + config_.residual.rearm_hold_s;
  trigger_.restart();
}

}  // namespace vtol::identification
