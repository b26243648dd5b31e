// The two Ipopt formulations of the allocation problem (private to the library):
// linearised (a convex QP, the paper's Eq. 1-2) and exact (true thrust-vector geometry:
// wrench(u) nonlinear in thrust and tilt, exact Jacobian and Hessian).
#pragma once

#include "ipopt_allocation_tnlp.hpp"

namespace vtol::allocation {

class LinearAllocationTnlp final : public AllocationTnlp {
 public:
  bool get_constraints_linearity(Ipopt::Index m, LinearityType* const_types) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Index nele_jac,
                  Ipopt::Index* i_row, Ipopt::Index* j_col, Ipopt::Number* values) override;
  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor, Ipopt::Index m,
              const Ipopt::Number* lambda, bool new_lambda, Ipopt::Index nele_hess, Ipopt::Index* i_row,
              Ipopt::Index* j_col, Ipopt::Number* values) override;

 protected:
  Wrench constraint_function(const ActuatorVector& x_full) const override;
  Wrench constraint_rhs() const override;
  double eliminated_objective(const ActuatorVector& x_full) const override { return problem_->objective(x_full); }
};

class NonlinearAllocationTnlp final : public AllocationTnlp {
 public:
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Index nele_jac,
                  Ipopt::Index* i_row, Ipopt::Index* j_col, Ipopt::Number* values) override;
  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor, Ipopt::Index m,
              const Ipopt::Number* lambda, bool new_lambda, Ipopt::Index nele_hess, Ipopt::Index* i_row,
              Ipopt::Index* j_col, Ipopt::Number* values) override;

 protected:
  Wrench constraint_function(const ActuatorVector& x_full) const override;
  Wrench constraint_rhs() const override;
  double eliminated_objective(const ActuatorVector& x_full) const override { return problem_->exact_objective(x_full); }
  // One thrust-tilt entry per rotor, always (zero when either is removed): the rotor wrench
  // T g(t) has g'' = -g and surfaces are linear, so these are the only off-diagonal terms.
  int extra_hessian_entries() const override { return kRotorCount; }
};

}  // namespace vtol::allocation
