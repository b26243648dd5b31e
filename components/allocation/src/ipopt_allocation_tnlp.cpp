// The Ipopt callbacks shared by both formulations (see ipopt_allocation_tnlp.hpp).
#include "ipopt_allocation_tnlp.hpp"

#include <algorithm>

namespace vtol::allocation {

namespace {
constexpr double kUnbounded = 2e19;     // beyond Ipopt's nlp_{lower,upper}_bound_inf (1e19)
constexpr double kRemovedMargin = 1.0;  // bounds of a removed actuator's variable around its park value
constexpr int kAxes = vehicle::kWrenchSize;
}  // namespace

void AllocationTnlp::start(const AllocationProblem& problem, const SolveBudget& budget, const ActuatorVector& x_start) {
  problem_ = &problem;
  budget_ = budget;
  start_ = problem.clamp_to_window(x_start);
  best_x_ = start_;
  best_objective_ = eliminated_objective(start_);
  budget_stopped_ = false;
  solution_available_ = false;
  iterations_ = 0;
}

ActuatorVector AllocationTnlp::full_vector(const Ipopt::Number* x) const {
  ActuatorVector full = problem_->lo;  // removed actuators sit at lo = hi
  for (int i = 0; i < kActuatorCount; ++i) {
    if (is_free(i)) full[i] = x[i];
  }
  return full;
}

bool AllocationTnlp::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                                  IndexStyleEnum& index_style) {
  n = kActuatorCount + kAxes;
  m = kAxes;
  nnz_jac_g = kAxes * kActuatorCount + kAxes;
  nnz_h_lag = n + extra_hessian_entries();
  index_style = C_STYLE;
  return true;
}

bool AllocationTnlp::get_bounds_info(Ipopt::Index, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index,
                                     Ipopt::Number* g_l, Ipopt::Number* g_u) {
  for (int i = 0; i < kActuatorCount; ++i) {
    const double margin = is_free(i) ? 0.0 : kRemovedMargin;
    x_l[i] = problem_->lo[i] - margin;
    x_u[i] = problem_->hi[i] + margin;
  }
  for (int j = 0; j < kAxes; ++j) {
    x_l[kSlack + j] = -kUnbounded;
    x_u[kSlack + j] = kUnbounded;
  }
  const Wrench rhs = constraint_rhs();
  for (int j = 0; j < kAxes; ++j) g_l[j] = g_u[j] = rhs[j];
  return true;
}

bool AllocationTnlp::get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                                        Ipopt::Number* z_L, Ipopt::Number* z_U, Ipopt::Index, bool init_lambda,
                                        Ipopt::Number* lambda) {
  if (init_x) {
    // Primal-feasible start: the slack takes up the wrench error of the start point.
    for (int i = 0; i < kActuatorCount; ++i) x[i] = start_[i];
    const Wrench slack = (constraint_rhs() - constraint_function(start_)).cwiseQuotient(problem_->sigma);
    for (int j = 0; j < kAxes; ++j) x[kSlack + j] = slack[j];
  }
  if (init_z) {
    if (!has_warm_start_) return false;
    std::copy(warm_z_lower_.begin(), warm_z_lower_.begin() + n, z_L);
    std::copy(warm_z_upper_.begin(), warm_z_upper_.begin() + n, z_U);
  }
  if (init_lambda) {
    if (!has_warm_start_) return false;
    std::copy(warm_lambda_.begin(), warm_lambda_.end(), lambda);
  }
  return true;
}

bool AllocationTnlp::eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& obj_value) {
  const AllocationProblem& p = *problem_;
  double f = 0.0;
  for (int i = 0; i < kActuatorCount; ++i) {
    if (is_free(i)) {
      f += p.trim_weight[i] * (x[i] - p.x_trim[i]) * (x[i] - p.x_trim[i]) +
           p.change_weight[i] * (x[i] - p.x_previous[i]) * (x[i] - p.x_previous[i]);
    } else {
      f += (x[i] - p.lo[i]) * (x[i] - p.lo[i]);  // decoupled anchor of a removed actuator
    }
  }
  for (int j = 0; j < kAxes; ++j) f += x[kSlack + j] * x[kSlack + j];
  obj_value = f;
  // Every point Ipopt tries is a feasible command once inside the window; keep the best, to
  // return at a deadline.
  const ActuatorVector candidate = problem_->clamp_to_window(full_vector(x));
  const double merit = eliminated_objective(candidate);
  if (merit < best_objective_) {
    best_objective_ = merit;
    best_x_ = candidate;
  }
  return true;
}

bool AllocationTnlp::eval_grad_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number* grad_f) {
  const AllocationProblem& p = *problem_;
  for (int i = 0; i < kActuatorCount; ++i) {
    grad_f[i] = is_free(i) ? 2.0 * (p.trim_weight[i] * (x[i] - p.x_trim[i]) + p.change_weight[i] * (x[i] - p.x_previous[i]))
                           : 2.0 * (x[i] - p.lo[i]);
  }
  for (int j = 0; j < kAxes; ++j) grad_f[kSlack + j] = 2.0 * x[kSlack + j];
  return true;
}

bool AllocationTnlp::eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Number* g) {
  const Wrench w = constraint_function(full_vector(x));
  for (int j = 0; j < kAxes; ++j) g[j] = w[j] + problem_->sigma[j] * x[kSlack + j];
  return true;
}

bool AllocationTnlp::eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Index,
                                Ipopt::Index* i_row, Ipopt::Index* j_col, Ipopt::Number* values) {
  // Dense rows over the actuators, then the slack identity scaled by sigma.
  int e = 0;
  if (!values) {
    for (int j = 0; j < kAxes; ++j) {
      for (int i = 0; i < kActuatorCount; ++i, ++e) {
        i_row[e] = j;
        j_col[e] = i;
      }
    }
    for (int j = 0; j < kAxes; ++j, ++e) {
      i_row[e] = j;
      j_col[e] = kSlack + j;
    }
    return true;
  }
  const NormalisedMatrix jacobian = constraint_jacobian(full_vector(x));
  for (int j = 0; j < kAxes; ++j) {
    for (int i = 0; i < kActuatorCount; ++i) values[e++] = jacobian(j, i);
  }
  for (int j = 0; j < kAxes; ++j) values[e++] = problem_->sigma[j];
  return true;
}

bool AllocationTnlp::eval_h(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number obj_factor, Ipopt::Index,
                            const Ipopt::Number* lambda, bool, Ipopt::Index, Ipopt::Index* i_row, Ipopt::Index* j_col,
                            Ipopt::Number* values) {
  // The objective's Hessian is diagonal: 2 (w + d) per actuator (2 for a removed one's
  // anchor), 2 per slack.
  const int diagonal = kActuatorCount + kAxes;
  if (!values) {
    for (int k = 0; k < diagonal; ++k) i_row[k] = j_col[k] = k;
    extra_hessian_structure(i_row + diagonal, j_col + diagonal);
    return true;
  }
  for (int i = 0; i < kActuatorCount; ++i) {
    values[i] = obj_factor * 2.0 * (is_free(i) ? problem_->trim_weight[i] + problem_->change_weight[i] : 1.0);
  }
  for (int j = 0; j < kAxes; ++j) values[kSlack + j] = obj_factor * 2.0;
  add_constraint_hessian(full_vector(x), lambda, values, values + diagonal);
  return true;
}

bool AllocationTnlp::intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index iter, Ipopt::Number, Ipopt::Number,
                                           Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                                           Ipopt::Number, Ipopt::Index, const Ipopt::IpoptData*,
                                           Ipopt::IpoptCalculatedQuantities*) {
  iterations_ = iter;
  if (budget_.exceeded()) {
    budget_stopped_ = true;
    return false;  // Ipopt stops with User_Requested_Stop
  }
  return true;
}

void AllocationTnlp::finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                                       const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index,
                                       const Ipopt::Number*, const Ipopt::Number* lambda, Ipopt::Number,
                                       const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) {
  const bool solved = status == Ipopt::SUCCESS || status == Ipopt::STOP_AT_ACCEPTABLE_POINT ||
                      status == Ipopt::STOP_AT_TINY_STEP;
  if (!solved) return;
  solution_ = problem_->clamp_to_window(full_vector(x));
  solution_available_ = true;
  std::copy(z_L, z_L + n, warm_z_lower_.begin());
  std::copy(z_U, z_U + n, warm_z_upper_.begin());
  std::copy(lambda, lambda + kAxes, warm_lambda_.begin());
  has_warm_start_ = true;
}

}  // namespace vtol::allocation
