// Pairs the controller's commanded motion with the matching measurement, one named pair per
// signal, for the per-pair anomaly detectors (idl/sensing.idl SignalFrame). ALFA replay
// publishes the same names, so a detector cannot tell simulation from a flight log.
//
// Pairs, in this order (rad, m/s, rad/s):
//   roll, pitch, yaw            commanded Euler angles vs the attitude estimate; measured
//                               yaw is unwrapped to within pi of the commanded yaw
//   velocity_x, _y, _z          commanded NED velocity vs GNSS velocity (valid with GNSS)
//   airspeed                    commanded vs measured airspeed, valid only with a fitted
//                               airspeed sensor in the phases that command airspeed
//                               (transitions and fixed-wing)
//   roll_rate, pitch_rate, yaw_rate  commanded body rates vs gyro
//   height                      commanded altitude vs GNSS height above the origin (up
//                               positive, valid with GNSS); also the detectors' airborne gate
//   accel_x, _y, _z             measured only (`commanded` 0): the accelerometer's body FRD
//                               specific force, m/s^2 (the names the ALFA bank gives the
//                               IMU's), the force the rotors and the air produce per unit
//                               mass; pairs model it from the actuator commands (a tilt that
//                               does not follow its command turns its rotor's thrust where
//                               no command put it)
// then commanded-only signals (value in `commanded`, `measured` 0):
//   phase                       the controller's flight phase (FlightPhase's number), the
//                               scheduling variable of pairs that hold in one phase only
//   one per actuator, named as in the vehicle file (rotor thrust N, tilt and surface angle
//                               rad): the command in force while the sample was taken (the
//                               allocator's previous one), the inputs of pairs that model
//                               the motion from what the actuators were told to do
// and last one pair per actuator, named `<actuator>_fb`: that command beside the actuator's
//                               feedback (ESC thrust estimate N, servo position rad), valid
//                               only where that feedback is fitted; the pair of a command
//                               the actuator itself does not follow
// A pair with a non-finite commanded or measured value is marked invalid, never passed on.
#pragma once

#include <string>
#include <vector>

#include "vtol/common/signal_frame.hpp"
#include "vtol/sensing/sensor_types.hpp"
#include "vtol/vehicle/vehicle_description.hpp"

namespace vtol::sensing {

constexpr int kSignalPairCount = 14;
// Names in frame order.
extern const char* const kSignalPairNames[kSignalPairCount];

// The actuator commands a frame carries: names in actuator order and the command in force;
// `command` empty until the allocator has sent one (the signals are then invalid). Build it
// with commanded_actuators_of: a frame is refused without a feedback name per actuator.
struct CommandedActuators {
  std::vector<std::string> names;
  std::vector<std::string> feedback_names;  // `<name>_fb`, the feedback pairs' names
  std::vector<double> command;
};
// The names of `vehicle`'s actuators, no command yet.
CommandedActuators commanded_actuators_of(const vehicle::VehicleDescription& vehicle);

// The frame of `sample` paired with `setpoint`, written into `frame` in place (its storage
// is reused: the per-step path of sensing and the in-process loop allocates nothing after the
// first frame). Without a setpoint (no commanded motion yet) every pair is named and none
// valid: a commanded value equal to the measurement would look like perfect tracking.
// With `actuators`, the phase, actuator and actuator-feedback signals follow the pairs.
void write_signal_frame(const ControlSetpoint* setpoint, const SensorSample& sample, SignalFrame& frame,
                        const CommandedActuators* actuators = nullptr);

// The same, as new frames.
SignalFrame pair_signals(const ControlSetpoint& setpoint, const SensorSample& sample);
SignalFrame frame_without_setpoint(const SensorSample& sample);

}  // namespace vtol::sensing
