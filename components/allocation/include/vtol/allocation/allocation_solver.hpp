// The interface every allocation solver implements, and the factory that picks one by
// config. A solver takes the normalised problem of one step and returns a point within the
// window lo..hi (removed actuators at their fixed lo = hi). It does not judge whether the
// wrench was achieved (the Allocator does, for every solver alike).
#pragma once

#include <memory>

#include "vtol/allocation/allocation_config.hpp"
#include "vtol/allocation/allocation_problem.hpp"
#include "vtol/allocation/solve_clock.hpp"

namespace vtol::allocation {

enum class SolverStatus {
  kConverged,       // solved to the solver's tolerance (or in closed form)
  kBudgetExceeded,  // time or iteration budget spent: x is the best feasible point found
  kFailed,          // no usable result: x is left as given
};

struct SolverReport {
  SolverStatus status = SolverStatus::kFailed;
  int iterations = 0;
};

class AllocationSolver {
 public:
  virtual ~AllocationSolver() = default;
  virtual SolverKind kind() const = 0;
  // True when the solver works on the exact (nonlinear) wrench rather than the linearisation.
  virtual bool exact_model() const { return false; }
  // x: on entry a feasible start (within lo..hi); on exit the result, within lo..hi.
  virtual SolverReport solve(const AllocationProblem& problem, const SolveBudget& budget, ActuatorVector& x) = 0;
  // The same for the re-linearisation of the problem this solver has just solved, x its
  // solution (Allocator::relinearise): a solver that can start next to its last primal-dual
  // point says so here.
  virtual SolverReport resolve(const AllocationProblem& problem, const SolveBudget& budget, ActuatorVector& x) {
    return solve(problem, budget, x);
  }
};

std::unique_ptr<AllocationSolver> make_solver(SolverKind kind, const AllocationConfig& config);

}  // namespace vtol::allocation
