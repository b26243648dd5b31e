// Primal active-set solver of the normalised problem: the reference the Ipopt solvers are
// checked and benchmarked against (Nocedal & Wright, Algorithm 16.3).
//
// With the slack eliminated the problem is a strictly convex QP over the box lo..hi, so the
// method terminates at the unique optimum after finitely many working-set changes, exact to
// linear-algebra precision. Each equality-constrained subproblem is solved in augmented form
//   [2 diag(a_F)  -Bn_F'        ] [x_F]   [2 a_F xbar_F    ]
//   [Bn_F          diag(sigma^2/2)] [lam] = [vn - Bn_W x_W ]
// (a = w + d, xbar the weighted centre of trim and previous), which stays well conditioned
// for a large tracking penalty where the normal equations would not. Fixed-capacity
// matrices: no allocation per step.
#include <Eigen/LU>
#include <cmath>

#include "solver_factories.hpp"

namespace vtol::allocation {

namespace {

constexpr int kMaxKkt = kActuatorCount + vehicle::kWrenchSize;
using KktMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxKkt, kMaxKkt>;
using KktVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxKkt, 1>;

enum class Bound { kNone, kLower, kUpper };

class ActiveSetSolver final : public AllocationSolver {
 public:
  explicit ActiveSetSolver(int max_iterations) : max_iterations_(max_iterations) {}
  SolverKind kind() const override { return SolverKind::kActiveSet; }

  SolverReport solve(const AllocationProblem& p, const SolveBudget& budget, ActuatorVector& x) override {
    x = p.clamp_to_window(x);
    std::array<Bound, kActuatorCount> working{};
    for (int k = 0; k < p.free_count; ++k) {
      const int i = p.free_index[k];
      working[i] = x[i] <= p.lo[i] ? Bound::kLower : x[i] >= p.hi[i] ? Bound::kUpper : Bound::kNone;
    }
    for (int iteration = 1; iteration <= max_iterations_; ++iteration) {
      const ActuatorVector target = subproblem_minimiser(p, working, x);
      const ActuatorVector step = target - x;
      if (step.cwiseAbs().maxCoeff() <= kStepTolerance) {
        // At the subproblem's minimiser: optimal unless a working bound pulls inwards.
        const ActuatorVector g = p.objective_gradient(x);
        int release = -1;
        double worst = -kMultiplierTolerance * std::max(1.0, g.cwiseAbs().maxCoeff());
        for (int k = 0; k < p.free_count; ++k) {
          const int i = p.free_index[k];
          const double multiplier = working[i] == Bound::kLower ? g[i] : working[i] == Bound::kUpper ? -g[i] : 0.0;
          if (multiplier < worst) {
            worst = multiplier;
            release = i;
          }
        }
        if (release < 0) return {SolverStatus::kConverged, iteration};
        working[release] = Bound::kNone;
      } else {
        // Step towards it, stopping at the first bound in the way.
        double alpha = 1.0;
        int blocking = -1;
        for (int k = 0; k < p.free_count; ++k) {
          const int i = p.free_index[k];
          if (working[i] != Bound::kNone) continue;
          const double room = step[i] < 0.0 ? (p.lo[i] - x[i]) / step[i] : step[i] > 0.0 ? (p.hi[i] - x[i]) / step[i] : 1.0;
          if (room < alpha) {
            alpha = std::max(0.0, room);
            blocking = i;
          }
        }
        x += alpha * step;
        if (blocking >= 0) {
          working[blocking] = step[blocking] < 0.0 ? Bound::kLower : Bound::kUpper;
          x[blocking] = working[blocking] == Bound::kLower ? p.lo[blocking] : p.hi[blocking];
        }
        x = p.clamp_to_window(x);
      }
      if (budget.exceeded()) return {SolverStatus::kBudgetExceeded, iteration};
    }
    return {SolverStatus::kBudgetExceeded, max_iterations_};
  }

 private:
  // Minimiser over the actuators off the working set, the others held where they are.
  ActuatorVector subproblem_minimiser(const AllocationProblem& p, const std::array<Bound, kActuatorCount>& working,
                                      const ActuatorVector& x) {
    int n = 0;
    for (int k = 0; k < p.free_count; ++k) {
      if (working[p.free_index[k]] == Bound::kNone) index_[n++] = p.free_index[k];
    }
    ActuatorVector held = x;
    for (int k = 0; k < n; ++k) held[index_[k]] = 0.0;
    const Wrench rhs_wrench = p.v_normalised - p.b_normalised * held;
    const int size = n + vehicle::kWrenchSize;
    kkt_.setZero(size, size);
    rhs_.setZero(size);
    for (int k = 0; k < n; ++k) {
      const int i = index_[k];
      const double a = p.trim_weight[i] + p.change_weight[i];
      kkt_(k, k) = 2.0 * a;
      rhs_[k] = 2.0 * (p.trim_weight[i] * p.x_trim[i] + p.change_weight[i] * p.x_previous[i]);
      for (int j = 0; j < vehicle::kWrenchSize; ++j) {
        kkt_(k, n + j) = -p.b_normalised(j, i);
        kkt_(n + j, k) = p.b_normalised(j, i);
      }
    }
    for (int j = 0; j < vehicle::kWrenchSize; ++j) {
      kkt_(n + j, n + j) = 0.5 * p.sigma[j] * p.sigma[j];
      rhs_[n + j] = rhs_wrench[j];
    }
    lu_.compute(kkt_);
    solution_ = lu_.solve(rhs_);
    ActuatorVector out = x;
    for (int k = 0; k < n; ++k) out[index_[k]] = solution_[k];
    return out;
  }

  static constexpr double kStepTolerance = 1e-13;        // normalised actuator units
  static constexpr double kMultiplierTolerance = 1e-11;  // relative to the largest gradient entry
  int max_iterations_;
  std::array<int, kActuatorCount> index_{};
  KktMatrix kkt_;
  KktVector rhs_, solution_;
  Eigen::PartialPivLU<KktMatrix> lu_;
};

}  // namespace

std::unique_ptr<AllocationSolver> make_active_set_solver(int max_iterations) {
  return std::make_unique<ActiveSetSolver>(max_iterations);
}

}  // namespace vtol::allocation
