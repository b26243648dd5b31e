// Inputs of the plant and what it says about them: actuator commands in physical units,
// fault injections, and the counts of rejected or clamped values.
//
// Mirrors idl/allocation.idl ActuatorCommand and idl/fault.idl FaultInjection without the
// DDS header; the plant node converts at the edge. Truth outputs are in vtol/plant/truth.hpp.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "vtol/plant/truth.hpp"

namespace vtol::sim {

using plant::ActuatorValues;
using plant::FaultKind;
using plant::kMaxActuators;

// Commanded actuator values in the vehicle's actuator order: rotor thrust N, tilt rad,
// surface deflection rad. `count` must equal the vehicle's actuator count.
struct ActuatorCommand {
  int count = 0;
  ActuatorValues value = ActuatorValues::Zero();
};

// What apply_command did with one command. Rejected values keep the previous command of
// that actuator; clamped values are limited to the actuator's range.
struct CommandReport {
  bool accepted = true;        // false: wrong actuator count, nothing applied
  int rejected_nonfinite = 0;  // NaN or Inf values
  int clamped = 0;             // finite values outside the actuator's range
};

// An actuator failure with its onset time (simulation time).
//  LOSS (rotors): `value` is the remaining efficiency 0..1 of thrust at a given command;
//                 0 is total loss and the rotor spins down with its motor time constant.
//  LOCK (tilts, surfaces): the servo drives to `value` (rad) with its own lag and rate
//                 limit and stays there whatever it is commanded.
struct ActuatorFault {
  int actuator = -1;
  FaultKind kind = FaultKind::kNone;
  double value = 0.0;
  double at_time_s = 0.0;
};

enum class InjectResult {
  kAccepted,
  kUnknownActuator,   // index outside the actuator list
  kKindMismatch,      // LOSS on a servo, LOCK on a rotor, or NONE
  kValueOutOfRange,   // efficiency outside 0..1, lock angle outside the actuator's range, not finite
  kTooManyFaults,     // the plant's fault table is full
};

// Running totals since construction, for ComponentStatus.
struct PlantCounters {
  std::uint64_t commands = 0;
  std::uint64_t commands_rejected = 0;    // whole commands with the wrong count
  std::uint64_t values_rejected = 0;      // NaN/Inf values
  std::uint64_t values_clamped = 0;
  std::uint64_t faults_accepted = 0;
  std::uint64_t faults_rejected = 0;
};

// A force and moment in body FRD about the centre of gravity.
struct BodyWrench {
  Eigen::Vector3d force_body_n = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment_body_nm = Eigen::Vector3d::Zero();

  BodyWrench& operator+=(const BodyWrench& other) {
    force_body_n += other.force_body_n;
    moment_body_nm += other.moment_body_nm;
    return *this;
  }
};

}  // namespace vtol::sim
