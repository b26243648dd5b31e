// Baseline: the unconstrained weighted least-norm solution of Eq. (1)-(2).
//
// min sum a_i (x_i - xbar_i)^2 s.t. Bn x = vn, with a = w + d (trim and change weights) and
// xbar their weighted centre: x = xbar + A^-1/2 (Bn A^-1/2)^+ (vn - Bn xbar). Exact where no
// limit binds; it knows no limits and no axis priority, so the result is clipped to the
// window only to keep the command physical (the Allocator reports the clipped wrench).
#include <cmath>

#include "pseudo_inverse.hpp"
#include "solver_factories.hpp"

namespace vtol::allocation {

namespace {

class LeastNormSolver final : public AllocationSolver {
 public:
  SolverKind kind() const override { return SolverKind::kLeastNorm; }

  SolverReport solve(const AllocationProblem& p, const SolveBudget&, ActuatorVector& x) override {
    const ActuatorVector a = p.trim_weight + p.change_weight;  // zero for removed actuators
    ActuatorVector centre = p.x_trim, inverse_sqrt = ActuatorVector::Zero();
    for (int i = 0; i < kActuatorCount; ++i) {
      if (a[i] <= 0.0) continue;
      centre[i] = (p.trim_weight[i] * p.x_trim[i] + p.change_weight[i] * p.x_previous[i]) / a[i];
      inverse_sqrt[i] = 1.0 / std::sqrt(a[i]);
    }
    for (int i = 0; i < kActuatorCount; ++i) {
      if (!p.is_free(i)) centre[i] = p.lo[i];
    }
    const NormalisedMatrix scaled = p.b_normalised * inverse_sqrt.asDiagonal();
    x = p.clamp_to_window(centre + inverse_sqrt.cwiseProduct(minimum_norm_(scaled, p.normalised_residual(centre))));
    return {SolverStatus::kConverged, 1};
  }

 private:
  MinimumNormSolve minimum_norm_;
};

}  // namespace

std::unique_ptr<AllocationSolver> make_least_norm_solver() { return std::make_unique<LeastNormSolver>(); }

}  // namespace vtol::allocation
