// The fault identifier (see fault_identifier.hpp).
#include "vtol/identification/fault_identifier.hpp"

#include <algorithm>
#include <cmath>

namespace vtol::identification {

namespace {
control::WindEstimateConfig wind_config(const ResidualConfig& c) {
  return control::WindEstimateConfig{c.wind_time_constant_s, c.min_airspeed_mps};
}
}  // namespace

FaultIdentifier::ResidualPath::ResidualPath(const vehicle::VehicleDescription& vehicle,
                                            const vehicle::EffectivenessModel& model, const ResidualConfig& c,
                                            const std::string& source_file, double dt_s)
    : config(c), residual(vehicle, model, c, source_file, dt_s), trigger(c, source_file, dt_s), fit(vehicle, c, dt_s) {}

FaultIdentifier::FaultIdentifier(const vehicle::VehicleDescription& vehicle, const IdentificationConfig& config, double dt_s)
    : vehicle_(vehicle),
      config_(config),
      model_(vehicle),
      dt_s_(dt_s),
      lag_(vehicle, dt_s),
      feedback_(vehicle, config_, dt_s),
      alarms_(config_.alarms),
      wing_(vehicle, model_, config_.residual, config_.source_file, dt_s),
      hover_(vehicle, model_, config_.hover_residual, config_.source_file, dt_s),
      tilts_(vehicle),
      wind_(wind_config(config_.residual)) {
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
  alarms_.reset();
  sleep_residual_paths();
  wing_.hold_until_s = hover_.hold_until_s = -1.0;
  altitude_seen_ = ground_seen_ = false;
  wind_ = control::WindEstimate(wind_config(config_.residual));
  faults_ = IdentifiedFaultSet();
  diagnostics_ = IdentifierDiagnostics();
}

void FaultIdentifier::take_over(const IdentifiedFaultSet& faults) {
  const unsigned revision = faults_.revision;
  faults_ = faults;
  faults_.revision = revision + 1;
}

void FaultIdentifier::on_alarm(const std::string& pair, bool raised, double onset_s) {
  if (!config_.alarms.enabled) return;
  alarms_.on_alarm(pair, raised, onset_s);
  if (!raised) return;
  // The detectors answer after the residual (their holds): an alarm soon after a fault was
  // named corroborates it.
  for (int i = 0; i < faults_.count; ++i) {
    IdentifiedFault& f = faults_.faults[static_cast<std::size_t>(i)];
    if (std::abs(onset_s - f.detected_time_s) > config_.alarms.window_s || (f.evidence & kEvidenceDetectorAlarm)) continue;
    f.evidence |= kEvidenceDetectorAlarm;
    ++faults_.revision;
  }
}

bool FaultIdentifier::finite(const IdentifierInput& in) {
  const sensing::SensorSample& s = *in.sample;
  return s.accel_body_mps2.allFinite() && s.gyro_body_radps.allFinite() && s.attitude_body_to_ned.coeffs().allFinite() &&
         s.velocity_ned_mps.allFinite() && (!s.airspeed_valid || std::isfinite(s.airspeed_mps)) &&
         in.applied_command.allFinite() && std::isfinite(in.dynamic_pressure_pa);
}

void FaultIdentifier::record(int actuator, FaultKind kind, double value, double confidence, double time_s, std::uint32_t evidence) {
  for (int i = 0; i < faults_.count; ++i) {
    IdentifiedFault& f = faults_.faults[static_cast<std::size_t>(i)];
    if (f.actuator != actuator) continue;
    if (f.value != value || (f.evidence | evidence) != f.evidence) {
      f.value = value;
      f.evidence |= evidence;
      ++faults_.revision;
    }
    return;
  }
  if (faults_.count >= kMaxIdentifiedFaults) return;
  if (alarms_.corroborates(time_s)) evidence |= kEvidenceDetectorAlarm;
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

  feedback_.update(s.time_s, input.applied_command, expected, s);
  for (int i = 0; i < kActuatorCount; ++i) {
    const FeedbackVerdict& v = feedback_.verdict(i);
    if (v.faulted) record(i, v.kind, v.value, v.confidence, s.time_s, kEvidenceFeedback);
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

void FaultIdentifier::sleep(ResidualPath& p) {
  if (&p == &hover_) follow_ = Follow();
  if (!p.awake) return;
  p.residual.reset();
  p.trigger.restart();
  p.awake = false;
  p.fitting = false;
}

void FaultIdentifier::sleep_residual_paths() {
  sleep(wing_);
  sleep(hover_);
  latest_residual_ = nullptr;
  diagnostics_.residual_active = false;
  diagnostics_.hover_active = false;
  diagnostics_.fitting = false;
  diagnostics_.change_norm = 0.0;
}

bool FaultIdentifier::rotor_idle(int rotor) const {
  return state_[vehicle_.thrust_index(rotor)] < config_.rotor_loss.min_expected_thrust_n;
}

std::uint32_t FaultIdentifier::residual_candidates(const sensing::SensorSample& s, bool rotor_borne) const {
  std::uint32_t mask = 0;
  for (int i = 0; i < kActuatorCount; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (s.actuator_feedback_valid[k] || faults_.find(i) != nullptr) continue;
    const vehicle::ActuatorInfo& a = vehicle_.actuators[k];
    // Rotor-borne the surfaces move (almost) no air: no signature to fit.
    if (rotor_borne && a.kind == vehicle::ActuatorKind::kSurface) continue;
    // A tilt moves nothing while its rotor is (almost) idle: no signature to fit.
    if (a.kind == vehicle::ActuatorKind::kTilt && rotor_idle(a.component)) continue;
    mask |= 1u << i;
  }
  return mask;
}

FaultIdentifier::Regime FaultIdentifier::regime(const sensing::SensorSample& s) {
  if (s.airspeed_valid && s.airspeed_mps >= config_.residual.min_airspeed_mps) return Regime::kWingBorne;
  // Rotor-borne: slow and away from the ground the vehicle stood on (a ground contact is a
  // wrench no actuator explains). On the ground: the rotors (as expected) carry less than
  // min_thrust_to_weight of the weight while the specific force says something holds it
  // (in the air that little thrust is a fall, and the residual still holds).
  double vertical_thrust_n = 0.0;
  for (int r = 0; r < vehicle_.rotor_count(); ++r) {
    vertical_thrust_n += state_[vehicle_.thrust_index(r)] * std::cos(state_[vehicle_.tilt_index(r)]);
  }
  const HoverGateConfig& g = config_.hover;
  // Standing on the ground, the vehicle does not move over it: in a transition the wing
  // carries what the rotors do not, and that is no ground (taken for one, it set the ground
  // level at the cruise altitude and the rotor-borne path never ran after the back-transition).
  const bool slow = s.gnss_valid && s.velocity_ned_mps.head<2>().norm() <= g.max_ground_speed_mps;
  const double specific_force_mps2 = s.accel_body_mps2.norm();
  const bool idle_held = vertical_thrust_n < g.min_thrust_to_weight * vehicle_.weight_n() &&
                         specific_force_mps2 >= g.ground_min_specific_force_ratio * vehicle_.gravity_mps2;
  // A touchdown with the rotors still carrying the vehicle (the controller lands before it
  // spools down): the gear's impact is a push far above what any rotor or the slow wing makes.
  const bool contact = vehicle_.mass_kg * specific_force_mps2 - vertical_thrust_n >=
                       g.contact_min_support_to_weight * vehicle_.weight_n();
  const bool held = slow && (idle_held || contact);
  if (s.gnss_valid) {
    const double alpha = 1.0 - std::exp(-dt_s_ / g.height_time_constant_s);
    altitude_down_m_ = altitude_seen_ ? altitude_down_m_ + alpha * (s.position_ned_m.z() - altitude_down_m_) : s.position_ned_m.z();
    altitude_seen_ = true;
    if (held) {
      ground_down_m_ = altitude_down_m_;
      ground_seen_ = true;
    }
  }
  const bool off_ground = !held && (!ground_seen_ || ground_down_m_ - altitude_down_m_ >= g.min_height_m);
  return off_ground && slow ? Regime::kRotorBorne : Regime::kNone;
}

void FaultIdentifier::update_residual_path(const IdentifierInput& input, double time_s) {
  const sensing::SensorSample& s = *input.sample;
  const Regime now = regime(s);
  if (now != Regime::kWingBorne) sleep(wing_);
  const std::uint32_t hover_candidates = now == Regime::kRotorBorne ? residual_candidates(s, true) : 0u;
  // With rotor and tilt feedback nothing is left to find rotor-borne: the path sleeps.
  if (hover_candidates == 0) sleep(hover_);
  if (!wing_.awake && !hover_.awake) latest_residual_ = nullptr;
  diagnostics_.residual_active = diagnostics_.hover_active = false;
  if (now == Regime::kWingBorne) {
    run_path(wing_, input, time_s, residual_candidates(s, false));
  } else if (hover_candidates != 0) {
    run_path(hover_, input, time_s, hover_candidates);
    diagnostics_.hover_active = diagnostics_.residual_active;
    follow(hover_, time_s);
  } else {
    diagnostics_.fitting = false;
    diagnostics_.change_norm = 0.0;
  }
}

void FaultIdentifier::run_path(ResidualPath& p, const IdentifierInput& input, double time_s, std::uint32_t candidates) {
  const sensing::SensorSample& s = *input.sample;
  p.awake = true;
  diagnostics_.fitting = p.fitting;
  if (&p == &wing_ && !p.fitting && time_s >= p.hold_until_s) learn_wind(s);
  if (!p.residual.update(s, wind_.wind_ne_mps(), state_, input.dynamic_pressure_pa)) return;
  latest_residual_ = &p.residual.residual();
  diagnostics_.residual_active = true;
  if (time_s < p.hold_until_s) {
    p.trigger.restart();
    return;
  }
  const Wrench& r = p.residual.residual();
  bool fire = p.trigger.update(r);
  bool by_alarm = false;
  // A raise no fit has used starts one on a smaller change than the trigger's own.
  if (!fire && !p.fitting && p.trigger.armed() && alarms_.unused_raise(time_s) &&
      p.trigger.change_norm() >= config_.alarms.start_fraction * p.config.trigger_threshold) {
    p.trigger.fire_now();
    fire = by_alarm = true;
    ++diagnostics_.alarm_starts;
  }
  if (fire) {
    ++diagnostics_.triggers;
    p.fit.start(candidates);
    p.fit_start_s = time_s;
    p.fit_by_alarm = by_alarm;
    p.further_held = false;
    p.fitting = true;
    alarms_.use_raises();
  }
  diagnostics_.change_norm = p.trigger.change_norm();
  diagnostics_.fitting = p.fitting;
  if (!p.fitting) return;

  const ActuatorVector& fit_state = p.residual.window_state();
  p.fit.add(p.trigger.change(r), model_.matrix(fit_state, input.dynamic_pressure_pa), fit_state, p.trigger.weights(),
            p.fit.wind_hypotheses() ? p.residual.wind_columns(s, wind_.wind_ne_mps()) : WindColumns::Zero());
  const double elapsed_s = time_s - p.fit_start_s;
  if (elapsed_s + 0.5 * dt_s_ < p.config.fit_window_s) return;
  // A corroborated fit is accepted on the path's own thresholds: accepted on lower ones
  // (0.6 / 0.15), a gusty hover named a healthy tilt (docs/IDENTIFICATION.md).
  const FitDecision d = p.fit.decide();
  const bool accepted = accepts(p, d, elapsed_s);
  p.further_held = p.further_held || (d.accepted && !accepted);
  const bool corroborated = p.fit_by_alarm || alarms_.corroborates(time_s);
  const bool out_of_time = elapsed_s + 0.5 * dt_s_ >= p.config.max_fit_window_s;
  // A change an unseen gust explains best is dropped at once: fitted on, a healthy surface
  // the controller drives against the gust takes the gust's time course and looks stuck.
  if (!accepted && !out_of_time && !d.wind_explained) return;
  diagnostics_.last_decision = d;
  diagnostics_.last_decision.accepted = accepted;
  p.fitting = false;
  diagnostics_.fitting = false;
  if (accepted) {
    const std::uint32_t evidence = kEvidenceWrenchResidual | (corroborated ? kEvidenceDetectorAlarm : 0u);
    // Rotor-borne the fit decides within the spin-down: the efficiency is the latest
    // sample's (the follow below refits it as it settles).
    const double value = &p == &hover_ && d.kind == FaultKind::kLoss ? p.fit.latest_efficiency(d.actuator) : d.value;
    // As from feedback: a rotor left with almost nothing is lost (the allocator removes it).
    const bool lost = d.kind == FaultKind::kLoss && value < config_.rotor_loss.lost_below_ratio;
    record(d.actuator, d.kind, lost ? 0.0 : value, d.confidence, time_s, evidence);
    if (&p == &hover_ && !lost) {
      follow_ = Follow();
      follow_.actuator = d.actuator;
      follow_.until_s = time_s + config_.hover.follow_duration_s;
      follow_.baseline = p.trigger.baseline();
    }
  } else {
    ++diagnostics_.dropped_fits;
    if (d.wind_explained) ++diagnostics_.wind_explained_fits;
    if (p.further_held) ++diagnostics_.further_fault_drops;
    if (p.config.resume_after_dropped_fit) {
      p.trigger.resume();  // no fault: listen again at once, from the residual as it is now
      return;
    }
  }
  p.hold_until_s = time_s + p.config.rearm_hold_s;
  p.trigger.restart();
}

// The block's thresholds name a first fault and refit a named one; another actuator needs
// the further-fault bar (identification_config.hpp).
bool FaultIdentifier::accepts(const ResidualPath& p, const FitDecision& d, double elapsed_s) const {
  if (!d.accepted) return false;
  if (faults_.count == 0 || faults_.find(d.actuator) != nullptr) return true;  // a first fault, or a value update
  const ResidualConfig::FurtherFault& f = p.config.further_fault;
  return elapsed_s + 0.5 * dt_s_ >= f.fit_window_s && d.explained_fraction >= f.min_explained_fraction &&
         d.confidence >= f.min_confidence;
}

void FaultIdentifier::learn_wind(const sensing::SensorSample& s) {
  if (!s.airspeed_valid || !s.gnss_valid) return;
  wind_.update(s.velocity_ned_mps, s.attitude_body_to_ned * Eigen::Vector3d::UnitX(), s.airspeed_mps, dt_s_);
}

bool FaultIdentifier::still_moving(double value, double threshold) {
  // A stuck servo slews to where it stuck and stays, a rotor spins down and stays: once the
  // followed value has moved less than the update threshold over follow_settle_s, it has
  // arrived, and what the residual says afterwards is the recovery's model error. The time
  // is the time it was seen (followed samples): a pause (its rotor idle, the vehicle out of
  // the rotor-borne regime for a moment) holds the value without its having arrived.
  const double seen_s = follow_.samples * dt_s_;
  if (follow_.reference_seen_s < 0.0) {
    follow_.reference_seen_s = seen_s;
    follow_.reference = value;
    return true;
  }
  if (seen_s - follow_.reference_seen_s + 0.5 * dt_s_ < config_.hover.follow_settle_s) return true;
  const bool moved = std::abs(value - follow_.reference) >= threshold;
  follow_.reference_seen_s = seen_s;
  follow_.reference = value;
  return moved;
}

void FaultIdentifier::follow(const ResidualPath& p, double time_s) {
  if (follow_.actuator < 0 || latest_residual_ == nullptr) return;
  if (time_s > follow_.until_s) {
    follow_ = Follow();
    return;
  }
  const IdentifiedFault* f = faults_.find(follow_.actuator);
  if (f == nullptr) return;
  const int i = follow_.actuator;
  const vehicle::ActuatorInfo& a = vehicle_.actuators[static_cast<std::size_t>(i)];
  const int rotor = a.component;
  // A tilt moves nothing while its rotor is (almost) idle (the candidates' rule): its angle
  // cannot be seen, so the follow pauses, its fit kept, and the angle stays where it was
  // last seen (fitted on, the fit lost what it knew and the angle ran at the slew rate to
  // the stop; reported ahead, it kept the rate of a servo that may have arrived).
  if (a.kind == vehicle::ActuatorKind::kTilt && rotor_idle(rotor)) {
    follow_.rate_radps = 0.0;
    if (follow_.samples > 0 && follow_.arrived_samples == 0 && std::abs(follow_.angle_rad - f->value) >= config_.hover.follow_update_rad) {
      record(i, FaultKind::kLock, follow_.angle_rad, f->confidence, time_s, kEvidenceWrenchResidual);
    }
    return;
  }
  const Wrench change = *latest_residual_ - follow_.baseline;
  const Eigen::Matrix<double, 6, 1>& w = p.trigger.weights();
  const double alpha = 1.0 - std::exp(-dt_s_ / config_.hover.follow_time_constant_s);
  const bool settled = ++follow_.samples * dt_s_ >= config_.hover.follow_time_constant_s;
  // The residual is measured against the reported value (state_ holds it): y is the
  // hypothesis' own variable, the stuck angle's or the remaining efficiency's wrench.
  if (a.kind == vehicle::ActuatorKind::kTilt) {
    Wrench pv, qv, y;
    tilts_.terms(rotor, state_[vehicle_.thrust_index(rotor)], state_[i], change, pv, qv, y);
    follow_.tilt.scale(1.0 - alpha);
    follow_.tilt.add(pv, qv, y, w, alpha);
    // A stuck servo still slewing moves no faster than its slew limit: neither does the
    // followed angle (a manoeuvre's model error is no jump of the servo).
    if (follow_.samples == 1) follow_.angle_rad = follow_.start_rad = f->value;
    const double slew_radps = vehicle_.rotors[static_cast<std::size_t>(rotor)].tilt_rate_limit_radps;
    const double max_step_rad = slew_radps * dt_s_;
    const double fitted = std::clamp(follow_.tilt.best_angle(a.min, a.max), a.min, a.max);
    // The fit lags the servo by half the residual window plus the follow's time constant:
    // while it still slews, the servo is that much further (its rate, the fit's own step).
    const double lag_s = 0.5 * p.config.window_s + config_.hover.follow_time_constant_s;
    if (follow_.arrived_samples > 0) {
      // Arrived: the servo stands still, so every fit from here on measures the same angle;
      // their mean is the estimate (one fit scatters by several degrees with the recovery's
      // model error), said once it has averaged over follow_settle_s and whenever it moved.
      // The arrived angle may be off by one lead of the slewing servo (its slew limit over
      // the lag); a mean further off is no servo standing still (a wrong actuator named,
      // the recovery's model error): the follow ends on what was said.
      follow_.arrived_sum_rad += fitted;
      const double mean_rad = follow_.arrived_sum_rad / ++follow_.arrived_samples;
      if (follow_.arrived_samples * dt_s_ + 0.5 * dt_s_ < config_.hover.follow_settle_s) return;
      if (std::abs(mean_rad - follow_.angle_rad) > slew_radps * lag_s) {
        // Further on in the slew's direction: the servo had paused in the fits (the
        // recovery's transient held them for 20-30 ms), not arrived; it is followed on from
        // the mean. Elsewhere: no servo standing still, and the follow ends on what was said.
        const double onward_rad = (mean_rad - follow_.angle_rad) * (follow_.angle_rad >= follow_.start_rad ? 1.0 : -1.0);
        if (onward_rad > 0.0) {
          follow_.angle_rad = mean_rad;
          follow_.rate_radps = 0.0;
          follow_.arrived_samples = 0;
          follow_.reference_seen_s = -1.0;
          return;
        }
        follow_ = Follow();
        return;
      }
      if (std::abs(mean_rad - f->value) >= config_.hover.follow_update_rad) {
        record(i, FaultKind::kLock, mean_rad, f->confidence, time_s, kEvidenceWrenchResidual);
      }
      return;
    }
    const double step_rad = std::clamp(fitted - follow_.angle_rad, -max_step_rad, max_step_rad);
    follow_.angle_rad += step_rad;
    follow_.rate_radps += alpha * (step_rad / dt_s_ - follow_.rate_radps);
    const double ahead_rad = std::clamp(follow_.angle_rad + follow_.rate_radps * lag_s, a.min, a.max);
    if (!settled) return;
    if (std::abs(ahead_rad - f->value) >= config_.hover.follow_update_rad) {
      record(i, FaultKind::kLock, ahead_rad, f->confidence, time_s, kEvidenceWrenchResidual);
    }
    if (still_moving(follow_.angle_rad, config_.hover.follow_update_rad)) return;
    // Arrived: it stands where the followed angle is, not the lead ahead of it (after a
    // pause the angle catches up at the slew rate, and the lead runs past a servo that
    // stopped while unseen); the fits from here on are averaged until follow_duration_s.
    if (std::abs(follow_.angle_rad - f->value) >= config_.hover.follow_update_rad) {
      record(i, FaultKind::kLock, follow_.angle_rad, f->confidence, time_s, kEvidenceWrenchResidual);
    }
    follow_.arrived_samples = 1;
    follow_.arrived_sum_rad = follow_.angle_rad;
    return;
  }
  if (a.kind != vehicle::ActuatorKind::kRotorThrust) return;
  // The healthy rotor's wrench g (the lag model's thrust); the residual is y - value g.
  const Wrench g = lag_.expected()[i] * model_.rotor_unit_wrench(rotor, state_[vehicle_.tilt_index(rotor)]);
  const Wrench y = change + f->value * g;
  follow_.gg = (1.0 - alpha) * follow_.gg + alpha * g.cwiseProduct(w).dot(g);
  follow_.gy = (1.0 - alpha) * follow_.gy + alpha * g.cwiseProduct(w).dot(y);
  if (!settled || follow_.gg <= 0.0) return;
  double efficiency = std::clamp(follow_.gy / follow_.gg, 0.0, 1.0);
  if (!still_moving(efficiency, config_.hover.follow_update_efficiency)) {
    follow_ = Follow();
    return;
  }
  if (std::abs(efficiency - f->value) < config_.hover.follow_update_efficiency) return;
  if (efficiency < config_.rotor_loss.lost_below_ratio) {
    efficiency = 0.0;
    follow_ = Follow();  // lost: nothing left to follow
  }
  record(i, FaultKind::kLoss, efficiency, f->confidence, time_s, kEvidenceWrenchResidual);
}

}  // namespace vtol::identification
