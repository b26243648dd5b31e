#include "vtol/sensing/signal_pairing.hpp"

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string_view>

namespace vtol::sensing {

const char* const kSignalPairNames[kSignalPairCount] = {"roll",       "pitch",      "yaw",      "velocity_x", "velocity_y",
                                                        "velocity_z", "airspeed",   "roll_rate", "pitch_rate", "yaw_rate",
                                                        "height",     "accel_x",    "accel_y",  "accel_z"};

namespace {

bool commands_airspeed(FlightPhase phase) {
  return phase == FlightPhase::kTransitionToFixedWing || phase == FlightPhase::kFixedWing ||
         phase == FlightPhase::kTransitionToMultirotor;
}

}  // namespace

CommandedActuators commanded_actuators_of(const vehicle::VehicleDescription& vehicle) {
  CommandedActuators out;
  for (const vehicle::ActuatorInfo& a : vehicle.actuators) {
    out.names.push_back(a.name);
    out.feedback_names.push_back(a.name + "_fb");
  }
  return out;
}

static std::int64_t stamp_of(const SensorSample& s) { return static_cast<std::int64_t>(std::llround(s.time_s * 1e9)); }

// A named signal, valid when present and both values are finite; an invalid one carries
// zeros, never a NaN.
static void write_signal(SignalSample& signal, std::string_view name, bool present, double commanded, double measured) {
  if (signal.name != name) signal.name = name;
  signal.valid = present && std::isfinite(commanded) && std::isfinite(measured);
  signal.commanded = signal.valid ? commanded : 0.0;
  signal.measured = signal.valid ? measured : 0.0;
}

static void write_commanded_actuators(const ControlSetpoint* setpoint, const CommandedActuators& actuators, const SensorSample& s,
                                      SignalFrame& frame) {
  // Commanded-only signals: the value in `commanded`, `measured` 0.
  write_signal(frame.signals[kSignalPairCount], "phase", setpoint != nullptr,
               setpoint ? static_cast<double>(static_cast<int>(setpoint->phase)) : 0.0, 0.0);
  const std::size_t n = actuators.names.size();
  if (actuators.feedback_names.size() != n) throw std::invalid_argument("CommandedActuators: a feedback name per actuator");
  const bool commanded = actuators.command.size() == n;
  for (std::size_t i = 0; i < n; ++i) {
    const double command = commanded ? actuators.command[i] : 0.0;
    write_signal(frame.signals[kSignalPairCount + 1 + i], actuators.names[i], commanded, command, 0.0);
    // The feedback pair: no pair without both the command and a fitted sensor's reading.
    const bool fitted = i < static_cast<std::size_t>(kMaxActuators) && s.actuator_feedback_valid[i];
    write_signal(frame.signals[kSignalPairCount + 1 + n + i], actuators.feedback_names[i], commanded && fitted, command,
                 fitted ? s.actuator_feedback[static_cast<Eigen::Index>(i)] : 0.0);
  }
}

void write_signal_frame(const ControlSetpoint* setpoint, const SensorSample& s, SignalFrame& frame, const CommandedActuators* actuators) {
  frame.stamp_ns = stamp_of(s);
  frame.signals.resize(kSignalPairCount + (actuators ? 1 + 2 * actuators->names.size() : 0));
  if (actuators) write_commanded_actuators(setpoint, *actuators, s, frame);
  if (!setpoint) {
    for (int i = 0; i < kSignalPairCount; ++i) write_signal(frame.signals[static_cast<std::size_t>(i)], kSignalPairNames[i], false, 0.0, 0.0);
    return;
  }
  const ControlSetpoint& sp = *setpoint;
  const double yaw_measured = sp.euler_rpy_rad.z() + std::remainder(s.euler_rpy_rad.z() - sp.euler_rpy_rad.z(), 2.0 * M_PI);
  const double commanded[kSignalPairCount] = {sp.euler_rpy_rad.x(),   sp.euler_rpy_rad.y(),   sp.euler_rpy_rad.z(),   sp.velocity_ned_mps.x(),
                                              sp.velocity_ned_mps.y(), sp.velocity_ned_mps.z(), sp.airspeed_mps,        sp.body_rate_radps.x(),
                                              sp.body_rate_radps.y(),  sp.body_rate_radps.z(),  sp.altitude_m,
                                              0.0,                     0.0,                     0.0};
  const double measured[kSignalPairCount] = {s.euler_rpy_rad.x(),   s.euler_rpy_rad.y(),   yaw_measured,          s.velocity_ned_mps.x(),
                                             s.velocity_ned_mps.y(), s.velocity_ned_mps.z(), s.airspeed_mps,        s.gyro_body_radps.x(),
                                             s.gyro_body_radps.y(),  s.gyro_body_radps.z(),  -s.position_ned_m.z(),
                                             s.accel_body_mps2.x(),  s.accel_body_mps2.y(),  s.accel_body_mps2.z()};
  const bool available[kSignalPairCount] = {true,         true,         true,
                                            s.gnss_valid, s.gnss_valid, s.gnss_valid,
                                            s.airspeed_valid && commands_airspeed(sp.phase),
                                            true,         true,         true,
                                            s.gnss_valid,
                                            true,         true,         true};
  for (int i = 0; i < kSignalPairCount; ++i) {
    write_signal(frame.signals[static_cast<std::size_t>(i)], kSignalPairNames[i], available[i], commanded[i], measured[i]);
  }
}

SignalFrame pair_signals(const ControlSetpoint& setpoint, const SensorSample& sample) {
  SignalFrame frame;
  write_signal_frame(&setpoint, sample, frame);
  return frame;
}

SignalFrame frame_without_setpoint(const SensorSample& sample) {
  SignalFrame frame;
  write_signal_frame(nullptr, sample, frame);
  return frame;
}

}  // namespace vtol::sensing
