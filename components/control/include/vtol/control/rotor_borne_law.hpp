// The phase laws that fly on rotor thrust: multirotor (take-off, hover, waypoints,
// landing) and the two transitions. Both run the same NED velocity loop, so its integral
// carries over between them without a bump.
//
// Multirotor: position -> velocity (braking profile, slewed) -> acceleration a_sp, with the
// slew's acceleration as a feedforward through a first-order low-pass (a raw feedforward
// steps at every start and end of a slew: a step of the attitude setpoint, which a vehicle
// with little moment authority left, e.g. after a motor loss, cannot follow);
// actuator force in NED
//   F = m (a_sp - g) - R F_aero          (gravity compensation, airframe aero removed)
// then the thrust-vector law: the whole body tilts, force_body = (0, 0, -T).
//
// Transition (forward and back): along the line from the previous waypoint through the
// target, the along-track speed setpoint ramps up at forward_accel_mps2 towards the target
// airspeed (forward) or down at decel_mps2 to rest (back), with that acceleration as
// feedforward; a cross-track P loop and the vertical position loop complete v_sp. The same
// F = m (a_sp - g) - R F_aero is expressed in body axes and split: x (rotors tilted,
// accelerating or braking) and z (the weight the wing does not carry yet) go to the
// actuators; the lateral part is flown by rolling (roll = atan(a_lat / g)), since the
// rotors tilt only about body y. Pitch follows the wing's trim angle of attack for lift =
// weight (from the aero estimate) plus, in the forward transition once the wing has
// flow, an integral of the weight fraction the rotors still carry (so an overrated
// estimate does not leave the rotors lifting at the hand-over to wing-borne flight),
// clamped to [min_pitch_rad, max_pitch_rad]; heading is the line's.
#pragma once

#include <Eigen/Core>

#include "vtol/control/controller_config.hpp"
#include "vtol/control/flight_state.hpp"
#include "vtol/control/mission_tracker.hpp"
#include "vtol/control/velocity_controller.hpp"
#include "vtol/vehicle/vehicle_description.hpp"

namespace vtol::control {

class RotorBorneLaw {
 public:
  RotorBorneLaw(const ControllerConfig& config, const vehicle::VehicleDescription& vehicle,
                const AirframeAeroEstimate& aero);

  PhaseCommand multirotor(const FlightState& state, const MissionTarget& target, double dt_s);
  PhaseCommand transition(const FlightState& state, const MissionTarget& target, double dt_s);

  // Starts a transition's along-track ramp from the present along-track speed.
  void engage_transition(const FlightState& state, const MissionTarget& target);
  // Fresh start (take-off, after wing-borne flight): no integral, setpoint at the present
  // velocity.
  void reset(const FlightState& state);
  // The velocity loop's integral (a restart takes it over).
  const Eigen::Vector3d& velocity_integral_ned_mps2() const { return velocity_.integral_ned_mps2(); }
  void set_velocity_integral(const Eigen::Vector3d& integral_ned_mps2) { velocity_.reset(integral_ned_mps2); }

 private:
  // The actuators' force that makes `accel_ned_mps2` beside the airframe's own force.
  Eigen::Vector3d actuator_force_ned(const Eigen::Vector3d& accel_ned_mps2, const Eigen::Vector3d& aero_force_ned_n) const;
  // The airframe force the multirotor law subtracts. Its attitude is the force's direction,
  // so the force is taken at the level attitude of the present heading and at the
  // commanded vertical speed, a feedforward. At the measured attitude, a pitch-up into the
  // air adds wing lift, which tilts the wanted force further, which pitches up more: past a
  // loop gain of one once the wing carries much of the weight (braking at 7 m/s of airspeed,
  // the pitch setpoint swung 0.47 -> -0.03 rad within 0.1 s). At the measured vertical speed
  // it would cancel the wing's own heave damping. What pitch and heave add to the airframe's
  // force is a disturbance the velocity loop and its integral take, as for any multirotor,
  // but for the downforce of the present attitude (nose down into the air), whose loop
  // through the law is stable: it is added. (The transition law takes the state's estimate:
  // its pitch is the wing trim's, not the force's direction.)
  Eigen::Vector3d multirotor_aero_force_ned(const FlightState& state, const Eigen::Vector3d& velocity_setpoint_ned_mps) const;
  // The setpoint's acceleration feedforward, low-passed (multirotor.feedforward_time_constant_s).
  Eigen::Vector3d smooth_feedforward(const Eigen::Vector3d& accel_ff_ned_mps2, double dt_s);

  MultirotorConfig multirotor_;
  LandingConfig landing_;
  TransitionConfig transition_;
  const AirframeAeroEstimate& aero_;
  double mass_kg_;
  double gravity_mps2_;
  double min_thrust_n_;
  double max_thrust_n_;
  VelocityController velocity_;
  double along_speed_setpoint_mps_ = 0.0;
  double lift_share_pitch_rad_ = 0.0;
  Eigen::Vector3d velocity_setpoint_ned_mps_ = Eigen::Vector3d::Zero();  // last, for the slew
  Eigen::Vector3d accel_feedforward_ned_mps2_ = Eigen::Vector3d::Zero();
};

// Unit horizontal direction of the track line (north when degenerate).
Eigen::Vector3d track_direction_ned(const Eigen::Vector3d& line_start_ned_m, const Eigen::Vector3d& line_end_ned_m);

}  // namespace vtol::control
