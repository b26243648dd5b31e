// The flight controller's per-step pipeline (see flight_controller.hpp).
#include "vtol/control/flight_controller.hpp"

#include <algorithm>
#include <cmath>

#include "vtol/common/euler_range.hpp"
#include "vtol/control/air_velocity.hpp"
#include "vtol/control/rotation.hpp"

namespace vtol::control {

FlightController::FlightController(const ControllerConfig& config, const vehicle::VehicleDescription& vehicle,
                                   Mission mission)
    : config_(config),
      gravity_mps2_(vehicle.gravity_mps2),
      aero_(vehicle, config.aero_estimate),
      navigation_(config.navigation),
      attitude_estimate_(config.attitude_time_constant_s),
      wind_(config.wind),
      tracker_(std::move(mission), config, vehicle),
      rotor_borne_(config, vehicle, aero_),
      wing_borne_(config, vehicle, aero_),
      attitude_(vehicle.inertia_kgm2),
      latency_(config.latency_compensation),
      inertia_kgm2_(vehicle.inertia_kgm2),
      inertia_inverse_kgm2_(vehicle.inertia_kgm2.inverse()),
      tilt_(config.transition, vehicle) {}

void FlightController::derive_state(const SensorEstimate& sample, double dt_s) {
  FlightState& s = state_;
  s.attitude = attitude_estimate_.update(quaternion_from_wxyz(sample.attitude_q_wxyz), sample.gyro_body_radps, dt_s);
  s.body_to_ned = s.attitude.toRotationMatrix();
  s.euler_rpy_rad = euler_rpy_from_quaternion(s.attitude);
  s.rate_body_radps = sample.gyro_body_radps;
  // The accelerometer measures specific force: kinematic acceleration = R f + g.
  const Eigen::Vector3d accel_ned_mps2 = s.body_to_ned * sample.accel_body_mps2 + Eigen::Vector3d(0.0, 0.0, gravity_mps2_);
  double airspeed_mps = sample.airspeed_mps;
  if (!sample.airspeed_valid) {
    airspeed_mps = sample.velocity_ned_mps.norm();  // no wind assumed
    ++status_.airspeed_substituted;
  }
  navigation_.update(sample.position_ned_m, sample.velocity_ned_mps, accel_ned_mps2, airspeed_mps, dt_s);
  s.position_ned_m = navigation_.position_ned_m();
  s.velocity_ned_mps = navigation_.velocity_ned_mps();
  s.accel_ned_mps2 = navigation_.acceleration_ned_mps2();
  s.airspeed_mps = navigation_.airspeed_mps();
  if (sample.airspeed_valid) wind_.update(s.velocity_ned_mps, s.body_to_ned.col(0), s.airspeed_mps, dt_s);
  s.wind_ne_mps = wind_.wind_ne_mps();
  s.air_velocity_ned_mps = air_velocity_ned_mps(s.velocity_ned_mps, s.body_to_ned.col(0), s.airspeed_mps);
  s.aero = aero_.estimate(s.body_to_ned.transpose() * s.air_velocity_ned_mps, s.airspeed_mps, s.rate_body_radps);
}

void FlightController::on_phase_change(FlightPhase from, FlightPhase to, const MissionTarget& target) {
  if (to != FlightPhase::kMultirotor && to != FlightPhase::kLanding) hover_entry_.cancel();  // only the rotor-borne law blends
  switch (to) {
    case FlightPhase::kGround:
      rotor_borne_.reset(state_);
      attitude_.reset();
      tilt_.reset(0.0);
      break;
    case FlightPhase::kMultirotor:
    case FlightPhase::kLanding:
      if (from == FlightPhase::kGround) {  // take-off or air start: fresh integrals
        rotor_borne_.reset(state_);
        attitude_.reset();
      }
      // Into the rotor-borne law from the back-transition: blend from its attitude. A blend
      // under way runs on from hover into landing (the same law).
      if (from == FlightPhase::kTransitionToMultirotor) {
        hover_entry_.start(last_attitude_setpoint_, config_.transition.hover_entry_blend_s);
      }
      break;
    case FlightPhase::kTransitionToFixedWing:
      rotor_borne_.engage_transition(state_, target);
      break;
    case FlightPhase::kFixedWing: {
      // From the transition, continue from its body-x force; an air start begins at the
      // estimated drag with the rotors already forward.
      const bool air_start = from == FlightPhase::kGround;
      if (air_start) tilt_.reset(config_.transition.tilt_fixed_wing_rad);
      const double thrust_n = air_start ? -state_.aero.force_body_n.x() : output_.wrench.force_body_n.x();
      wing_borne_.engage(state_, target, thrust_n);
      break;
    }
    case FlightPhase::kTransitionToMultirotor:
      if (from == FlightPhase::kGround) tilt_.reset(config_.transition.tilt_fixed_wing_rad);
      rotor_borne_.reset(state_);
      rotor_borne_.engage_transition(state_, target);
      break;
  }
}

void FlightController::restore_memory(const ControllerMemory& memory, double age_s) {
  navigation_.resume(memory.navigation, age_s);
  restored_memory_ = memory;
}

ControllerMemory FlightController::memory() const {
  ControllerMemory i;
  i.navigation = navigation_.estimate();
  i.rate_radps2 = attitude_.integral_radps2();
  i.velocity_ned_mps2 = rotor_borne_.velocity_integral_ned_mps2();
  wing_borne_.integrals_into(i);
  return i;
}

void FlightController::set_unallocated_moment(const Eigen::Vector3d& unallocated_moment_body_nm) {
  if (unallocated_moment_body_nm.allFinite()) unallocated_moment_body_nm_ = unallocated_moment_body_nm;
}

double FlightController::step_time_s(double sample_time_s) const {
  // Whole control steps since the last sample taken (at least one: a first sample, a clock
  // that stands or runs back), so the mission's clock and the integrators do not fall
  // behind the vehicle when the network loses or overtakes a sample.
  if (status_.samples_accepted <= 1) return config_.dt_s;
  const double steps = std::round((sample_time_s - last_sample_time_s_) / config_.dt_s);
  const double max_steps = std::max(1.0, std::floor(config_.max_sample_gap_s / config_.dt_s + 1e-9));
  return std::clamp(steps, 1.0, max_steps) * config_.dt_s;
}

const ControllerOutput& FlightController::step(const SensorEstimate& sample) {
  const SampleVerdict verdict = check_sample(sample, config_.quaternion_norm_tolerance);
  if (verdict != SampleVerdict::kGood) {
    ++status_.samples_rejected;
    ++status_.rejected_by_verdict[static_cast<std::size_t>(verdict)];
    ++status_.consecutive_rejections;
    status_.last_rejection = verdict;
    return output_;  // hold the last good output; internal state does not advance
  }
  status_.consecutive_rejections = 0;
  ++status_.samples_accepted;
  const double dt = step_time_s(sample.time_s);
  last_sample_time_s_ = sample.time_s;
  derive_state(sample, dt);
  latency_.observe(state_.rate_body_radps, sample.commands_in_flight, dt);

  const MissionTarget& target = tracker_.update(state_, tilt_.tilt_rad(), tilt_.target_rad(phase_, state_.airspeed_mps), dt);
  if (target.phase != phase_ || !started_) {
    on_phase_change(started_ ? phase_ : FlightPhase::kGround, target.phase, target);
    phase_ = target.phase;
    started_ = true;
    if (restored_memory_) {
      attitude_.set_integral(restored_memory_->rate_radps2);
      rotor_borne_.set_velocity_integral(restored_memory_->velocity_ned_mps2);
      wing_borne_.restore(*restored_memory_);
      restored_memory_.reset();
    }
  }

  ControllerOutput next;
  PhaseCommand command;
  switch (phase_) {
    case FlightPhase::kGround:
      command.position_setpoint_ned_m = state_.position_ned_m;
      command.attitude_setpoint = state_.attitude;
      command.altitude_setpoint_m = -state_.position_ned_m.z();
      break;
    case FlightPhase::kMultirotor:
    case FlightPhase::kLanding:
      command = rotor_borne_.multirotor(state_, target, dt);
      command.attitude_setpoint = hover_entry_.apply(command.attitude_setpoint, dt);
      break;
    case FlightPhase::kTransitionToFixedWing:
    case FlightPhase::kTransitionToMultirotor:
      command = rotor_borne_.transition(state_, target, dt);
      break;
    case FlightPhase::kFixedWing:
      command = wing_borne_.update(state_, target, dt);
      break;
  }

  last_attitude_setpoint_ = command.attitude_setpoint;
  next.wrench.phase = phase_;
  next.setpoint.phase = phase_;
  if (phase_ != FlightPhase::kGround) {
    const AttitudeGains& gains =
        phase_ == FlightPhase::kFixedWing ? config_.attitude_fixed_wing : config_.attitude_multirotor;
    const double tolerance = config_.moment_saturation_tolerance_nm;
    const Eigen::Vector3d short_positive = (unallocated_moment_body_nm_.array() > tolerance).cast<double>();
    const Eigen::Vector3d short_negative = (unallocated_moment_body_nm_.array() < -tolerance).cast<double>();
    attitude_.set_saturation(short_positive.cwiseMax(clamped_positive_), short_negative.cwiseMax(clamped_negative_));
    // Each command in flight acts for one control period, whatever this step covered.
    const PredictedAttitude ahead = latency_.predict(state_.attitude, state_.rate_body_radps, config_.dt_s);
    const AttitudeCommand att = attitude_.update(gains, ahead.attitude, ahead.rate_body_radps,
                                                 command.attitude_setpoint, command.rate_feedforward_body_radps, dt);
    // The airframe makes its own aerodynamic moment: the actuators add only the rest. It is
    // evaluated at the commanded attitude and the guidance's rate feedforward (e.g. a
    // coordinated turn's yaw rate), not the measured ones: cancelling the measured one
    // would also cancel the airframe's own static stability and damping, and through
    // actuator lag turn them into a destabilising feedback. Nor at the full rate setpoint:
    // its attitude-correction part is a transient the rate loop flies against the real
    // damping; feeding the estimated damping forward there doubles the roll rate response
    // at cruise (the wing's roll damping is as large as J K_rate) and, where the estimate
    // overrates the damping, overshoots the commanded rate.
    const Eigen::Vector3d airflow_setpoint_body =
        command.attitude_setpoint.conjugate() * state_.air_velocity_ned_mps;
    const Eigen::Vector3d aero_moment =
        aero_.estimate(airflow_setpoint_body, state_.airspeed_mps, command.rate_feedforward_body_radps).moment_body_nm;
    const Eigen::Vector3d moment = att.moment_body_nm - aero_moment;
    next.wrench.force_body_n = command.force_body_n;
    next.wrench.moment_body_nm = moment.cwiseMax(-config_.max_moment_body_nm).cwiseMin(config_.max_moment_body_nm);
    clamped_positive_ = (moment.array() > config_.max_moment_body_nm.array()).cast<double>();
    clamped_negative_ = (moment.array() < -config_.max_moment_body_nm.array()).cast<double>();
    next.setpoint.body_rate_radps = att.rate_setpoint_body_radps;
    // What this command asks of the body: the airframe's own moment is the estimate's.
    const Eigen::Vector3d& w = ahead.rate_body_radps;
    latency_.record(inertia_inverse_kgm2_ * (next.wrench.moment_body_nm + aero_moment - w.cross(inertia_kgm2_ * w)));
  } else {
    latency_.record(Eigen::Vector3d::Zero());  // on the ground nothing is asked of the attitude
  }
  next.wrench.tilt_trim_rad = tilt_.update(phase_, state_.airspeed_mps, dt);
  next.setpoint.position_ned_m = command.position_setpoint_ned_m;
  next.setpoint.velocity_ned_mps = command.velocity_setpoint_ned_mps;
  next.setpoint.euler_rpy_rad = euler_rpy_from_quaternion(command.attitude_setpoint);
  next.setpoint.airspeed_mps = command.airspeed_setpoint_mps;
  next.setpoint.altitude_m = command.altitude_setpoint_m;

  status_.phase = phase_;
  status_.waypoint_index = target.waypoint_index;
  status_.mission_complete = tracker_.complete();

  // A control law must never publish a non-finite command or an attitude outside its
  // range, whatever slipped past the input check: withhold it, count it, keep the last good
  // output.
  const bool finite = next.wrench.force_body_n.allFinite() && next.wrench.moment_body_nm.allFinite() &&
                      std::isfinite(next.wrench.tilt_trim_rad) && next.setpoint.position_ned_m.allFinite() &&
                      next.setpoint.velocity_ned_mps.allFinite() && next.setpoint.euler_rpy_rad.allFinite() &&
                      next.setpoint.body_rate_radps.allFinite() && std::isfinite(next.setpoint.airspeed_mps) &&
                      std::isfinite(next.setpoint.altitude_m);
  if (!finite || !euler_rpy_in_range(next.setpoint.euler_rpy_rad)) {
    ++status_.outputs_withheld;
    return output_;
  }
  output_ = next;
  return output_;
}

}  // namespace vtol::control
