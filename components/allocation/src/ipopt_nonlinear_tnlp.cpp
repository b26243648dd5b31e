// The exact formulation for Ipopt: constraints S^-1 wrench(u(x)) + sigma .* s = S^-1 v with
// the effectiveness model's true thrust-vector geometry; no linearisation, so the operating
// point only matters as Ipopt's starting point. Jacobian and Hessian are exact.
#include "ipopt_formulations.hpp"

namespace vtol::allocation {

namespace {
constexpr int kAxes = vehicle::kWrenchSize;
}  // namespace

Wrench NonlinearAllocationTnlp::constraint_function(const ActuatorVector& x_full) const {
  const AllocationProblem& p = *problem_;
  return p.exact_wrench(p.command(x_full)).cwiseQuotient(p.wrench_scale);
}

Wrench NonlinearAllocationTnlp::constraint_rhs() const {
  return problem_->desired_wrench.cwiseQuotient(problem_->wrench_scale);
}

bool NonlinearAllocationTnlp::eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Number* g) {
  const Wrench w = constraint_function(full_vector(x));
  for (int j = 0; j < kAxes; ++j) g[j] = w[j] + problem_->sigma[j] * x[kSlack + j];
  return true;
}

bool NonlinearAllocationTnlp::eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Index,
                                         Ipopt::Index* i_row, Ipopt::Index* j_col, Ipopt::Number* values) {
  if (!values) {
    jacobian_structure(i_row, j_col);
    return true;
  }
  const AllocationProblem& p = *problem_;
  const ActuatorVector u = p.physical_command(p.command(full_vector(x)));
  const vehicle::EffectivenessMatrix b = p.model->matrix(u, p.dynamic_pressure_pa, p.efficiency);
  int e = 0;
  for (int j = 0; j < kAxes; ++j) {
    for (int i = 0; i < kActuatorCount; ++i) {
      values[e++] = is_free(i) ? b(j, i) * p.range[i] / p.wrench_scale[j] : 0.0;  // removed: fixed value
    }
  }
  for (int j = 0; j < kAxes; ++j) values[e++] = p.sigma[j];
  return true;
}

bool NonlinearAllocationTnlp::eval_h(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number obj_factor,
                                     Ipopt::Index, const Ipopt::Number* lambda, bool, Ipopt::Index,
                                     Ipopt::Index* i_row, Ipopt::Index* j_col, Ipopt::Number* values) {
  const int diagonal = kActuatorCount + kAxes;
  if (!values) {
    hessian_diagonal_structure(i_row, j_col);
    for (int r = 0; r < kRotorCount; ++r) {
      i_row[diagonal + r] = kRotorCount + r;  // tilt row, thrust column: lower triangle
      j_col[diagonal + r] = r;
    }
    return true;
  }
  hessian_diagonal_values(obj_factor, values);
  const AllocationProblem& p = *problem_;
  const ActuatorVector u = p.command(full_vector(x));
  Wrench lambda_scaled;
  for (int j = 0; j < kAxes; ++j) lambda_scaled[j] = lambda[j] / p.wrench_scale[j];
  for (int r = 0; r < kRotorCount; ++r) {
    const int thrust = r, tilt = kRotorCount + r;
    values[diagonal + r] = 0.0;
    if (!is_free(thrust) || !is_free(tilt)) continue;
    const double e = p.efficiency.rotor[r];
    const double tilt_rad = u[tilt];
    // d2/dT dt (e T g(t)) = e g'(t);  d2/dt2 = e T g''(t) = -e T g(t); chain rule for x = u / range.
    const double cross = e * lambda_scaled.dot(p.model->rotor_unit_wrench_tilt_derivative(r, tilt_rad));
    const double curvature = -e * u[thrust] * lambda_scaled.dot(p.model->rotor_unit_wrench(r, tilt_rad));
    values[diagonal + r] = cross * p.range[thrust] * p.range[tilt];
    values[tilt] += curvature * p.range[tilt] * p.range[tilt];
  }
  return true;
}

}  // namespace vtol::allocation
