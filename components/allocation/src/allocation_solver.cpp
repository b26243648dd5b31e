// make_solver: the solver a config names.
#include "vtol/allocation/allocation_solver.hpp"

#include "solver_factories.hpp"

namespace vtol::allocation {

std::unique_ptr<AllocationSolver> make_solver(SolverKind kind, const AllocationConfig& config) {
  switch (kind) {
    case SolverKind::kIpopt: return make_ipopt_linear_solver(kind, config.ipopt);
    case SolverKind::kIpoptDefault: return make_ipopt_linear_solver(kind, default_ipopt_settings());
    case SolverKind::kIpoptNlp: return make_ipopt_nonlinear_solver(config.ipopt_nlp);
    case SolverKind::kActiveSet: return make_active_set_solver(config.active_set_max_iterations);
    case SolverKind::kPseudoInverse: return make_pseudo_inverse_solver();
    case SolverKind::kLeastNorm: return make_least_norm_solver();
  }
  return nullptr;
}

}  // namespace vtol::allocation
