// The allocator: one call per control step turns a desired body wrench into 12 actuator
// commands and a status. This is what the vtol-allocator node wraps.
//
//   Allocator allocator(vehicle, config, clock);
//   const AllocationResult& r = allocator.allocate(request, faults);   // every step
//
// Per step: validate the inputs (non-finite or impossible values are rejected and counted;
// the previous command is held), apply the fault set (validate_fault_set first, in the
// node, to log the reason), build the normalised problem about the operating point, solve
// it with the configured solver within the time budget, and judge the result the same way
// for every solver: optimal (wrench achieved), saturated (tracked by axis priority),
// deadline (over budget: the best feasible point found), failed (previous command held).
// The linearised problem is exact only at its linearisation point (the measured rotor
// state); when the solution's rotor thrusts move far from it (a lost motor's three-rotor
// trim, a saturated step) the allocator re-linearises about those thrusts and solves again
// from the solution, a sequential-QP step (config `relinearisation`). Tilts stay at their
// measured values: the command of a stuck servo the allocator does not know about is not
// where the rotor points. Without it the three-rotor hover's
// commands fall into a limit cycle that the exact formulation does not have
// (docs/SCENARIOS.md).
// After a saturated step the tilt of a rotor left idle beside working ones is aimed where
// its thrust would help (idle_tilt_aim.hpp): at zero thrust the linearised problem cannot
// see that turning it and powering it together would.
// The command is always finite and within the position and rate limits.
// It reads no clock of its own (the budget's clock is injected). Its own per-step work
// allocates nothing (fixed-size problem, solvers with fixed-capacity storage); Ipopt, when
// it is the solver, allocates internally on every solve.
#pragma once

#include <memory>

#include "vtol/allocation/allocation_config.hpp"
#include "vtol/allocation/allocation_problem.hpp"
#include "vtol/allocation/allocation_solver.hpp"
#include "vtol/allocation/allocation_types.hpp"
#include "vtol/allocation/fault_set.hpp"
#include "vtol/allocation/idle_tilt_aim.hpp"
#include "vtol/allocation/solve_clock.hpp"
#include "vtol/vehicle/effectiveness.hpp"
#include "vtol/vehicle/vehicle_description.hpp"

namespace vtol::allocation {

class Allocator {
 public:
  // Uses the solver the config names.
  Allocator(const vehicle::VehicleDescription& vehicle, const AllocationConfig& config, const SolveClock& clock);
  // Uses `solver` instead (benchmarks and comparisons run several side by side).
  Allocator(const vehicle::VehicleDescription& vehicle, const AllocationConfig& config, const SolveClock& clock,
            SolverKind solver);

  // Holds references into itself (problem builder, solver state): not copyable or movable.
  Allocator(const Allocator&) = delete;
  Allocator& operator=(const Allocator&) = delete;

  const AllocationResult& allocate(const AllocationRequest& request, const FaultSet& faults);

  // Why a request would be rejected, or an empty string (checked inside allocate as well).
  static const char* request_problem(const AllocationRequest& request);

  const AllocationProblem& last_problem() const { return problem_; }
  const vehicle::EffectivenessModel& model() const { return model_; }
  const vehicle::VehicleDescription& vehicle() const { return vehicle_; }
  const AllocationConfig& config() const { return config_; }
  SolverKind solver_kind() const { return solver_->kind(); }

 private:
  // Re-linearises about x and solves again while x lands far from the linearisation point;
  // keeps the last converged pass (problem_ and x). Returns the passes made.
  int relinearise(const AllocationRequest& request, const SolveBudget& budget, ActuatorVector& x, SolverReport& report);
  void finish(const ActuatorVector& x, SolveOutcome outcome, int iterations, int linearisations, std::int64_t start_ns);
  void reject(std::int64_t start_ns);

  vehicle::VehicleDescription vehicle_;
  AllocationConfig config_;
  const SolveClock& clock_;
  vehicle::EffectivenessModel model_;
  AllocationProblemBuilder builder_;
  std::unique_ptr<AllocationSolver> solver_;
  FaultSet faults_;
  FaultEffect fault_effect_;
  AllocationProblem problem_;
  AllocationProblem relinearised_problem_;  // the next pass's problem, swapped in when it converges
  TiltTrimOverride tilt_aims_;              // idle rotors' tilt trims from the last solved step
  bool after_unmet_moment_ = false;         // the last solved step left a moment unmet
  AllocationResult result_;
  ActuatorVector last_command_;
};

}  // namespace vtol::allocation
