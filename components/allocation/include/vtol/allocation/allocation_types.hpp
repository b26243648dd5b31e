// What one control step of the allocator takes and gives, in core types.
//
// In:  desired body wrench (FRD), flight phase, operating point (actuator state to linearise
//      about, dynamic pressure, previous command), the current fault set.
// Out: 12 actuator commands and a status (outcome, solve time, iterations, achieved wrench,
//      residual, active-bounds and failed masks).
// These mirror the IDL topics (WrenchSetpoint, SensorData, FaultReport, ActuatorCommand,
// AllocationStatus) without depending on them: the node converts at its edge. Fixed-size
// throughout so a control step allocates nothing.
#pragma once

#include <array>
#include <cstdint>

#include "vtol/common/fault_kind.hpp"
#include "vtol/common/flight_phase.hpp"
#include "vtol/vehicle/effectiveness.hpp"

namespace vtol::allocation {

using vehicle::ActuatorVector;
using vehicle::kActuatorCount;
using vehicle::kRotorCount;
using vehicle::kSurfaceCount;
using vehicle::Wrench;

using vtol::FaultKind;
using vtol::FlightPhase;
using vtol::kFlightPhaseCount;

struct ActuatorFault {
  int actuator = 0;  // index into the actuator vector
  FaultKind kind = FaultKind::kNone;
  double value = 0.0;
};

// The complete current fault set (a FaultReport replaces the previous set).
constexpr int kMaxFaults = 8;  // IDL MAX_FAULTS
struct FaultSet {
  std::array<ActuatorFault, kMaxFaults> faults{};
  int count = 0;

  void add(const ActuatorFault& f) { faults[count++] = f; }  // caller keeps count < kMaxFaults
  bool operator==(const FaultSet& other) const;
  bool operator!=(const FaultSet& other) const { return !(*this == other); }
};

// Where the vehicle is: the effectiveness is linearised here.
struct OperatingPoint {
  Eigen::Matrix<double, kRotorCount, 1> rotor_thrust_n = Eigen::Matrix<double, kRotorCount, 1>::Zero();
  Eigen::Matrix<double, kRotorCount, 1> tilt_rad = Eigen::Matrix<double, kRotorCount, 1>::Zero();
  double dynamic_pressure_pa = 0.0;
  ActuatorVector previous_command = ActuatorVector::Zero();  // rate limits and change penalty
};

struct AllocationRequest {
  Wrench desired_wrench_body = Wrench::Zero();  // Fx Fy Fz N, Mx My Mz N m, FRD, about the CG
  FlightPhase phase = FlightPhase::kMultirotor;
  double tilt_trim_rad = 0.0;  // scheduled collective tilt (WrenchSetpoint.tilt_trim_rad)
  OperatingPoint operating_point;
};

// Same order and meaning as the IDL SolverOutcome.
enum class SolveOutcome {
  kOptimal,    // converged, wrench achieved
  kSaturated,  // converged, wrench not achievable: tracked by axis priority
  kDeadline,   // over the time or iteration budget: best feasible iterate returned
  kFailed,     // solver failed or input rejected: previous (feasible) command held
};

enum class SolverKind { kIpopt, kIpoptDefault, kIpoptNlp, kActiveSet, kPseudoInverse, kLeastNorm };
const char* solver_name(SolverKind kind);  // "ipopt", "ipopt_default", "ipopt_nlp", ...

struct AllocationStatus {
  SolverKind solver = SolverKind::kIpopt;
  SolveOutcome outcome = SolveOutcome::kFailed;
  double solve_time_us = 0.0;
  int iterations = 0;                       // summed over the step's solves
  int linearisations = 0;                   // problems solved this step (1 + re-linearisations)
  Wrench desired_wrench = Wrench::Zero();
  Wrench achieved_wrench = Wrench::Zero();  // the solver's model (linearised, or exact for NLP) x command
  double residual_norm = 0.0;               // |desired - achieved|
  std::uint32_t active_bounds_mask = 0;     // bit i: actuator i at a position or rate limit
  std::uint32_t failed_mask = 0;            // bit i: actuator i removed by a fault
  std::uint64_t deadline_misses = 0;        // running count
  std::uint64_t rejected_requests = 0;      // running count of non-finite or impossible inputs
};

struct AllocationResult {
  ActuatorVector command = ActuatorVector::Zero();  // thrust N, tilt and surface angle rad
  AllocationStatus status;
};

}  // namespace vtol::allocation
