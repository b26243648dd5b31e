// Baseline: pseudo-inverse with clipping, as PX4's ControlAllocationPseudoInverse.
//
// x = x_trim + Bn^+ (vn - Bn x_trim), then clipped to the window (positions and rate
// limits). Saturation is handled by plain clipping only: once an actuator clips, the wrench
// is off in every axis and no priority applies. Do not expect good tracking when saturated;
// it is here as the comparison the allocation paper and PX4 users start from.
#include "pseudo_inverse.hpp"
#include "solver_factories.hpp"

namespace vtol::allocation {

namespace {

class PseudoInverseSolver final : public AllocationSolver {
 public:
  SolverKind kind() const override { return SolverKind::kPseudoInverse; }

  SolverReport solve(const AllocationProblem& p, const SolveBudget&, ActuatorVector& x) override {
    x = p.clamp_to_window(p.x_trim + minimum_norm_(p.b_normalised, p.normalised_residual(p.x_trim)));
    return {SolverStatus::kConverged, 1};
  }

 private:
  MinimumNormSolve minimum_norm_;
};

}  // namespace

std::unique_ptr<AllocationSolver> make_pseudo_inverse_solver() { return std::make_unique<PseudoInverseSolver>(); }

}  // namespace vtol::allocation
