// Multirotor and transition laws (see rotor_borne_law.hpp).
#include "vtol/control/rotor_borne_law.hpp"

#include <algorithm>
#include <cmath>

#include "vtol/common/low_pass.hpp"
#include "vtol/control/air_velocity.hpp"
#include "vtol/control/rotation.hpp"
#include "vtol/control/thrust_vector.hpp"

namespace vtol::control {

Eigen::Vector3d track_direction_ned(const Eigen::Vector3d& line_start_ned_m, const Eigen::Vector3d& line_end_ned_m) {
  Eigen::Vector3d d = line_end_ned_m - line_start_ned_m;
  d.z() = 0.0;
  return d.norm() > 1e-6 ? Eigen::Vector3d(d.normalized()) : Eigen::Vector3d::UnitX();
}

RotorBorneLaw::RotorBorneLaw(const ControllerConfig& config, const vehicle::VehicleDescription& vehicle,
                             const AirframeAeroEstimate& aero)
    : multirotor_(config.multirotor),
      landing_(config.landing),
      transition_(config.transition),
      aero_(aero),
      mass_kg_(vehicle.mass_kg),
      gravity_mps2_(vehicle.gravity_mps2),
      velocity_(config.multirotor) {
  min_thrust_n_ = config.multirotor.min_thrust_fraction * rotors_total_max_thrust_n(vehicle);
  max_thrust_n_ = config.multirotor.max_thrust_fraction * rotors_total_max_thrust_n(vehicle);
}

Eigen::Vector3d RotorBorneLaw::actuator_force_ned(const Eigen::Vector3d& accel_ned_mps2, const Eigen::Vector3d& aero_force_ned_n) const {
  // m a = F_act + F_aero + m g  =>  F_act = m (a - g) - F_aero.
  return mass_kg_ * (accel_ned_mps2 - Eigen::Vector3d(0.0, 0.0, gravity_mps2_)) - aero_force_ned_n;
}

Eigen::Vector3d RotorBorneLaw::multirotor_aero_force_ned(const FlightState& s, const Eigen::Vector3d& velocity_setpoint_ned_mps) const {
  Eigen::Vector3d commanded_ground_velocity_ned_mps = s.velocity_ned_mps;
  commanded_ground_velocity_ned_mps.z() = velocity_setpoint_ned_mps.z();
  const Eigen::Vector3d air_ned_mps = air_velocity_ned_mps(commanded_ground_velocity_ned_mps, s.body_to_ned.col(0), s.airspeed_mps);
  const auto force_at = [&](const Eigen::Matrix3d& body_to_ned) -> Eigen::Vector3d {
    return body_to_ned * aero_.estimate(body_to_ned.transpose() * air_ned_mps, s.airspeed_mps, Eigen::Vector3d::Zero()).force_body_n;
  };
  Eigen::Vector3d aero_ned_n = force_at(quaternion_from_euler_rpy(Eigen::Vector3d(0.0, 0.0, s.yaw_rad())).toRotationMatrix());
  // The downforce the present attitude adds is taken too, its lift never: through the
  // thrust-vector law a downforce asks for a steeper force, which levels the body and
  // takes the downforce away (a stable loop); a lift would tilt the force further.
  aero_ned_n.z() += std::max(0.0, force_at(s.body_to_ned).z() - aero_ned_n.z());
  return aero_ned_n;
}

PhaseCommand RotorBorneLaw::multirotor(const FlightState& s, const MissionTarget& target, double dt_s) {
  PhaseCommand out;
  const SpeedLimits speed{target.max_horizontal_speed_mps, multirotor_.max_climb_speed_mps,
                          multirotor_.max_descent_speed_mps};
  Eigen::Vector3d v_target = velocity_setpoint_ned(multirotor_, target.position_ned_m, s.position_ned_m,
                                                   Eigen::Vector3d::Zero(), speed);
  out.position_setpoint_ned_m = target.position_ned_m;
  if (target.descend) {
    v_target.z() = landing_.descent_speed_mps;  // vertical velocity mode down to touchdown
    out.position_setpoint_ned_m.z() = s.position_ned_m.z();
  }
  Eigen::Vector3d a_ff;
  const Eigen::Vector3d v_sp =
      slew_velocity_setpoint(velocity_setpoint_ned_mps_, v_target, multirotor_.setpoint_accel_mps2, dt_s, a_ff);
  velocity_setpoint_ned_mps_ = v_sp;
  const AccelerationLimits accel{multirotor_.max_horizontal_accel_mps2, multirotor_.max_up_accel_mps2,
                                 multirotor_.max_down_accel_mps2};
  const Eigen::Vector3d a_sp = velocity_.update(v_sp, s.velocity_ned_mps, smooth_feedforward(a_ff, dt_s), accel, dt_s);

  // Descending to land, the thrust nears its minimum and any horizontal correction tilts
  // the body far (the tilt is the force's direction); at ground contact the accelerometer's
  // impulse would ask for a tilt the gear then fights. Land near level.
  const double max_tilt_rad = target.descend ? std::min(multirotor_.max_tilt_rad, landing_.max_tilt_rad) : multirotor_.max_tilt_rad;
  const ThrustVectorCommand tv = thrust_vector_command(actuator_force_ned(a_sp, multirotor_aero_force_ned(s, v_sp)), target.yaw_rad, s.attitude,
                                                       {max_tilt_rad, min_thrust_n_, max_thrust_n_});
  out.force_body_n = Eigen::Vector3d(0.0, 0.0, -tv.thrust_n);
  out.attitude_setpoint = tv.attitude_setpoint;
  out.velocity_setpoint_ned_mps = v_sp;
  out.altitude_setpoint_m = -out.position_setpoint_ned_m.z();
  return out;
}

void RotorBorneLaw::reset(const FlightState& state) {
  velocity_.reset();
  velocity_setpoint_ned_mps_ = state.velocity_ned_mps;
  accel_feedforward_ned_mps2_.setZero();
}

Eigen::Vector3d RotorBorneLaw::smooth_feedforward(const Eigen::Vector3d& accel_ff_ned_mps2, double dt_s) {
  accel_feedforward_ned_mps2_ +=
      low_pass_gain(multirotor_.feedforward_time_constant_s, dt_s) * (accel_ff_ned_mps2 - accel_feedforward_ned_mps2_);
  return accel_feedforward_ned_mps2_;
}

void RotorBorneLaw::engage_transition(const FlightState& s, const MissionTarget& target) {
  const Eigen::Vector3d d = track_direction_ned(target.line_start_ned_m, target.position_ned_m);
  along_speed_setpoint_mps_ = std::max(0.0, s.velocity_ned_mps.dot(d));
  lift_share_pitch_rad_ = 0.0;
}

PhaseCommand RotorBorneLaw::transition(const FlightState& s, const MissionTarget& target, double dt_s) {
  PhaseCommand out;
  const bool forward = target.phase == FlightPhase::kTransitionToFixedWing;
  const Eigen::Vector3d d = track_direction_ned(target.line_start_ned_m, target.position_ned_m);
  const Eigen::Vector3d right(-d.y(), d.x(), 0.0);  // NED: right of the track

  // Along-track speed ramp with its acceleration as feedforward while it moves.
  Eigen::Vector3d a_ff = Eigen::Vector3d::Zero();
  if (forward && along_speed_setpoint_mps_ < target.airspeed_mps) {
    along_speed_setpoint_mps_ = std::min(target.airspeed_mps, along_speed_setpoint_mps_ + transition_.forward_accel_mps2 * dt_s);
    a_ff = transition_.forward_accel_mps2 * d;
  } else if (!forward && along_speed_setpoint_mps_ > 0.0) {
    along_speed_setpoint_mps_ = std::max(0.0, along_speed_setpoint_mps_ - transition_.decel_mps2 * dt_s);
    a_ff = -transition_.decel_mps2 * d;
  }
  const double cross_track_m = (s.position_ned_m - target.line_start_ned_m).dot(right);
  const double lateral_mps = std::clamp(-transition_.cross_track_gain_per_s * cross_track_m,
                                        -transition_.max_lateral_speed_mps, transition_.max_lateral_speed_mps);
  const double vertical_mps = std::clamp(multirotor_.position_gain_vertical_per_s * (target.position_ned_m.z() - s.position_ned_m.z()),
                                         -multirotor_.max_climb_speed_mps, multirotor_.max_descent_speed_mps);
  const Eigen::Vector3d v_sp = along_speed_setpoint_mps_ * d + lateral_mps * right + Eigen::Vector3d(0.0, 0.0, vertical_mps);

  const AccelerationLimits accel{transition_.max_horizontal_accel_mps2, multirotor_.max_up_accel_mps2,
                                 multirotor_.max_down_accel_mps2};
  const Eigen::Vector3d a_sp = velocity_.update(v_sp, s.velocity_ned_mps, smooth_feedforward(a_ff, dt_s), accel, dt_s);
  velocity_setpoint_ned_mps_ = v_sp;  // a following multirotor phase slews on from here

  // Body attitude: line heading turned by the crab into the wind (faded with the airspeed),
  // roll for the lateral part, pitch from the wing trim.
  const double weight_n = mass_kg_ * gravity_mps2_;
  const double roll = std::clamp(std::atan2(a_sp.dot(right), gravity_mps2_), -transition_.max_roll_rad, transition_.max_roll_rad);
  const double trim_pitch = aero_.trim_alpha_rad(weight_n, s.airspeed_mps);
  const double pitch = std::clamp(trim_pitch + lift_share_pitch_rad_, transition_.min_pitch_rad, transition_.max_pitch_rad);
  const double line_heading = std::atan2(d.y(), d.x());
  double crab = 0.0;  // none while the ground course is undefined (below 1 m/s)
  if (s.ground_speed_mps() > 1.0) {
    const double ground_course = s.ground_course_rad(line_heading);
    crab = std::remainder(s.air_course_rad(ground_course) - ground_course, 2.0 * M_PI);
  }
  const double fade = std::clamp((s.airspeed_mps - transition_.crab_zero_airspeed_mps) /
                                     (transition_.crab_full_airspeed_mps - transition_.crab_zero_airspeed_mps),
                                 0.0, 1.0);
  const double yaw = line_heading + fade * crab;
  out.attitude_setpoint = quaternion_from_euler_rpy(Eigen::Vector3d(roll, pitch, yaw));

  // Actuator force in body axes: x and z to the rotors, y flown by the roll above. Rotors
  // cannot push the vehicle down, and together make at most max_thrust.
  Eigen::Vector3d f = s.body_to_ned.transpose() * actuator_force_ned(a_sp, s.body_to_ned * s.aero.force_body_n);
  f.y() = 0.0;
  f.z() = std::min(f.z(), 0.0);
  if (f.norm() > max_thrust_n_) f *= max_thrust_n_ / f.norm();

  // Lift sharing: while the wing has flow and pitch authority is left, pitch up in
  // proportion to the weight the rotors still carry.
  if (forward && s.airspeed_mps >= transition_.tilt_schedule_start_airspeed_mps && trim_pitch < transition_.max_pitch_rad) {
    lift_share_pitch_rad_ = std::clamp(lift_share_pitch_rad_ + transition_.lift_share_gain_per_s * (-f.z() / weight_n) * dt_s, 0.0,
                                       transition_.max_pitch_rad - transition_.min_pitch_rad);
  }
  out.force_body_n = f;
  out.position_setpoint_ned_m = target.position_ned_m;
  out.velocity_setpoint_ned_mps = v_sp;
  out.airspeed_setpoint_mps = along_speed_setpoint_mps_;
  out.altitude_setpoint_m = -target.position_ned_m.z();
  return out;
}

}  // namespace vtol::control
