// The linearised formulation for Ipopt: constraints Bn x + sigma .* s = vn, a convex QP
// with constant Hessian and (within one solve) constant Jacobian, which the tuned options
// declare so Ipopt evaluates them once.
#include "ipopt_formulations.hpp"

namespace vtol::allocation {

namespace {
constexpr int kAxes = vehicle::kWrenchSize;
}  // namespace

Wrench LinearAllocationTnlp::constraint_function(const ActuatorVector& x_full) const {
  return problem_->b_normalised * x_full;
}

Wrench LinearAllocationTnlp::constraint_rhs() const { return problem_->v_normalised; }

bool LinearAllocationTnlp::get_constraints_linearity(Ipopt::Index m, LinearityType* const_types) {
  for (int j = 0; j < m; ++j) const_types[j] = LINEAR;
  return true;
}

bool LinearAllocationTnlp::eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Number* g) {
  const Wrench bx = constraint_function(full_vector(x));
  for (int j = 0; j < kAxes; ++j) g[j] = bx[j] + problem_->sigma[j] * x[kSlack + j];
  return true;
}

bool LinearAllocationTnlp::eval_jac_g(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Index, Ipopt::Index,
                                      Ipopt::Index* i_row, Ipopt::Index* j_col, Ipopt::Number* values) {
  if (!values) {
    jacobian_structure(i_row, j_col);
    return true;
  }
  int e = 0;
  for (int j = 0; j < kAxes; ++j) {
    for (int i = 0; i < kActuatorCount; ++i) values[e++] = problem_->b_normalised(j, i);  // removed: zero
  }
  for (int j = 0; j < kAxes; ++j) values[e++] = problem_->sigma[j];
  return true;
}

bool LinearAllocationTnlp::eval_h(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Number obj_factor, Ipopt::Index,
                                  const Ipopt::Number*, bool, Ipopt::Index, Ipopt::Index* i_row, Ipopt::Index* j_col,
                                  Ipopt::Number* values) {
  if (!values) {
    hessian_diagonal_structure(i_row, j_col);
  } else {
    hessian_diagonal_values(obj_factor, values);  // the constraints are linear: no lambda terms
  }
  return true;
}

}  // namespace vtol::allocation
