// Constructors of the concrete solvers, for make_solver (private to the library).
#pragma once

#include <memory>

#include "vtol/allocation/allocation_solver.hpp"

namespace vtol::allocation {

std::unique_ptr<AllocationSolver> make_pseudo_inverse_solver();
std::unique_ptr<AllocationSolver> make_least_norm_solver();
std::unique_ptr<AllocationSolver> make_active_set_solver(int max_iterations);
std::unique_ptr<AllocationSolver> make_ipopt_linear_solver(SolverKind kind, const IpoptSettings& settings);
std::unique_ptr<AllocationSolver> make_ipopt_nonlinear_solver(const IpoptSettings& settings);

}  // namespace vtol::allocation
