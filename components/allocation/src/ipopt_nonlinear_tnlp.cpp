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

NormalisedMatrix NonlinearAllocationTnlp::constraint_jacobian(const ActuatorVector& x_full) const {
  const AllocationProblem& p = *problem_;
  const ActuatorVector u = p.physical_command(p.command(x_full));
  NormalisedMatrix j = p.wrench_scale.cwiseInverse().asDiagonal() * p.model->matrix(u, p.dynamic_pressure_pa, p.efficiency) *
                       p.range.asDiagonal();
  for (int i = 0; i < kActuatorCount; ++i) {
    if (!is_free(i)) j.col(i).setZero();  // a removed actuator sits at its fixed value
  }
  return j;
}

void NonlinearAllocationTnlp::extra_hessian_structure(Ipopt::Index* i_row, Ipopt::Index* j_col) const {
  for (int r = 0; r < kRotorCount; ++r) {
    i_row[r] = kRotorCount + r;  // tilt row, thrust column: lower triangle
    j_col[r] = r;
  }
}

void NonlinearAllocationTnlp::add_constraint_hessian(const ActuatorVector& x_full, const Ipopt::Number* lambda,
                                                     Ipopt::Number* diagonal, Ipopt::Number* extra) const {
  const AllocationProblem& p = *problem_;
  const ActuatorVector u = p.command(x_full);
  Wrench lambda_scaled;
  for (int j = 0; j < kAxes; ++j) lambda_scaled[j] = lambda[j] / p.wrench_scale[j];
  for (int r = 0; r < kRotorCount; ++r) {
    const int thrust = r, tilt = kRotorCount + r;
    extra[r] = 0.0;
    if (!is_free(thrust) || !is_free(tilt)) continue;
    const double e = p.efficiency.rotor[r];
    const double tilt_rad = u[tilt];
    // d2/dT dt (e T g(t)) = e g'(t);  d2/dt2 = e T g''(t) = -e T g(t); chain rule for x = u / range.
    const double cross = e * lambda_scaled.dot(p.model->rotor_unit_wrench_tilt_derivative(r, tilt_rad));
    const double curvature = -e * u[thrust] * lambda_scaled.dot(p.model->rotor_unit_wrench(r, tilt_rad));
    extra[r] = cross * p.range[thrust] * p.range[tilt];
    diagonal[tilt] += curvature * p.range[tilt] * p.range[tilt];
  }
}

}  // namespace vtol::allocation
