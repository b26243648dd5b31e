// The two Ipopt formulations of the allocation problem (private to the library):
// linearised (a convex QP, the paper's Eq. 1-2) and exact (true thrust-vector geometry:
// wrench(u) nonlinear in thrust and tilt, exact Jacobian and Hessian).
#pragma once

#include "ipopt_allocation_tnlp.hpp"

namespace vtol::allocation {

class LinearAllocationTnlp final : public AllocationTnlp {
 public:
  bool get_constraints_linearity(Ipopt::Index m, LinearityType* const_types) override;

 protected:
  Wrench constraint_function(const ActuatorVector& x_full) const override { return problem_->b_normalised * x_full; }
  NormalisedMatrix constraint_jacobian(const ActuatorVector&) const override { return problem_->b_normalised; }
  Wrench constraint_rhs() const override { return problem_->v_normalised; }
  double eliminated_objective(const ActuatorVector& x_full) const override { return problem_->objective(x_full); }
};

class NonlinearAllocationTnlp final : public AllocationTnlp {
 protected:
  Wrench constraint_function(const ActuatorVector& x_full) const override;
  NormalisedMatrix constraint_jacobian(const ActuatorVector& x_full) const override;
  Wrench constraint_rhs() const override;
  double eliminated_objective(const ActuatorVector& x_full) const override { return problem_->exact_objective(x_full); }
  // One thrust-tilt entry per rotor, always (zero when either is removed): the rotor wrench
  // T g(t) has g'' = -g and surfaces are linear, so these are the only off-diagonal terms.
  int extra_hessian_entries() const override { return kRotorCount; }
  void extra_hessian_structure(Ipopt::Index* i_row, Ipopt::Index* j_col) const override;
  void add_constraint_hessian(const ActuatorVector& x_full, const Ipopt::Number* lambda, Ipopt::Number* diagonal,
                              Ipopt::Number* extra) const override;
};

}  // namespace vtol::allocation
