// The flight controller's inputs and outputs: plain structs that mirror the IDL topics
// (idl/sensing.idl SensorData, idl/control.idl WrenchSetpoint and ControlSetpoint), so the
// node converts at the edge and the core never sees a DDS type. No logic lives here.
//
// Contract (one call of FlightController::step per control step, dt_s from config):
//
//   in : SensorEstimate  the flight computer's estimate of the vehicle's motion
//   out: WrenchSetpoint  the body wrench the ACTUATORS (rotors, tilts, surfaces) must make
//        ControlSetpoint the commanded motion, paired by sensing with measurements
//
// Frames and units: world NED (x north, y east, z down, origin = mission origin, metres),
// body FRD (x forward, y right, z down) with origin at the centre of gravity. SI units,
// angles in rad. The attitude quaternion rotates body vectors into NED: v_ned = R(q) v_body.
//
// What the wrench means. force_body_n / moment_body_nm are the force and moment, at the CG
// in body FRD, that the actuators must add to what the airframe already gets from gravity
// and from its own aerodynamics (wing and tail lift, drag, pitching moment, damping). The
// controller estimates that airframe aerodynamic wrench with a plate model
// (AirframeAeroEstimate) and subtracts it, so the allocator never has to make wing lift
// (forces: estimate at the measured state; moments: estimate at the commanded attitude and
// rates, a trim feedforward that leaves the airframe's own stability and damping alone):
//
//   PHASE_GROUND            zero wrench, tilt_trim 0: motors idle (before take-off, after
//                           touchdown, and before the first valid sensor sample).
//   PHASE_MULTIROTOR,       force (0, 0, -T): the collective rotor thrust T >= 0 along -z
//   PHASE_LANDING           body; lateral acceleration comes from tilting the whole body, as
//                           a multirotor does. tilt_trim 0. Moments: attitude/rate control.
//                           Level hover at rest: T = m g, moments 0.
//   PHASE_TRANSITION_TO_FW, force (Fx, 0, Fz): the body-x force accelerates (or brakes) the
//   PHASE_TRANSITION_TO_MC  vehicle along its track, body-z carries whatever part of the
//                           weight the wing does not yet lift, so rotor lift fades as wing
//                           lift builds (and returns as it decays). tilt_trim follows the
//                           airspeed schedule (0 -> tilt_fixed_wing_rad around the envelope's
//                           transition airspeed), rate limited; the allocator uses it as
//                           the tilt trim around which it allocates. The body stays near
//                           level (pitch from the wing's trim angle of attack, clamped);
//                           lateral corrections by roll.
//   PHASE_FIXED_WING        force (T, 0, 0): thrust along body x for the total energy rate
//                           (it covers estimated drag); no actuator lift, the wing carries
//                           the vehicle by the commanded pitch. Moments: attitude/rate loops
//                           minus the estimated airframe moment, i.e. control moments only.
//                           tilt_trim = tilt_fixed_wing_rad.
//
// Bad input: a sample with a NaN/inf, a non-unit quaternion, a negative airspeed, or no
// GNSS fix is rejected and counted (ControllerStatus) and the last good output is held; the
// controller's internal state does not advance on a rejected sample.
#pragma once

#include <Eigen/Core>

#include "vtol/common/control_setpoint.hpp"
#include "vtol/common/flight_phase.hpp"

namespace vtol::control {

using vtol::FlightPhase;

const char* to_string(FlightPhase phase);

// Mirror of SensorData without the actuator feedback, which the controller does not use.
struct SensorEstimate {
  double time_s = 0.0;           // of the measurement: the controller steps by the time since
                                 // the last sample it took (a lost sample is time that passed)
  int commands_in_flight = 0;    // this controller's outputs computed before the sample and not
                                 // yet in force when it was taken (0 in lockstep; latency_predictor.hpp)
  Eigen::Vector3d accel_body_mps2 = Eigen::Vector3d::Zero();   // specific force, FRD
  Eigen::Vector3d gyro_body_radps = Eigen::Vector3d::Zero();   // FRD
  Eigen::Vector4d attitude_q_wxyz = Eigen::Vector4d(1.0, 0.0, 0.0, 0.0);  // body -> NED
  Eigen::Vector3d euler_rpy_rad = Eigen::Vector3d::Zero();     // checked, not used
  bool airspeed_valid = false;
  double airspeed_mps = 0.0;     // when invalid, the ground speed stands in (no wind)
  bool gnss_valid = false;
  Eigen::Vector3d position_ned_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_ned_mps = Eigen::Vector3d::Zero();
};

// Mirror of WrenchSetpoint (see the contract above for its meaning per phase).
struct WrenchSetpoint {
  FlightPhase phase = FlightPhase::kGround;
  Eigen::Vector3d force_body_n = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment_body_nm = Eigen::Vector3d::Zero();
  double tilt_trim_rad = 0.0;    // scheduled collective tilt, 0 = thrust up
};

// The commanded motion of this step, shared with sensing and the judge.
using vtol::ControlSetpoint;

struct ControllerOutput {
  WrenchSetpoint wrench;
  ControlSetpoint setpoint;
};

}  // namespace vtol::control
