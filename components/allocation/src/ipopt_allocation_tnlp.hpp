// Ipopt's view of the allocation problem (private to the library): the part shared by the
// linearised and the exact formulation.
//
// Variables: the 12 actuators (normalised, window bounds) then one slack per wrench axis
// (free). Objective: sum w (x - xt)^2 + d (x - xp)^2 + sum s^2. Constraints: 6 equalities
// g(x) + sigma .* s = rhs, where g is Bn x (linearised) or S^-1 wrench(u(x)) (exact).
// A removed actuator has a zero column: it is out of the problem. Ipopt still sees a
// variable for it, decoupled from everything (bounds one unit either side of its park
// value, cost (x - park)^2, ignored on output), so that the problem structure never
// changes and a fault costs no re-initialisation of Ipopt in the step that reacts to it.
// Besides the callbacks it keeps what makes a solve fast and safe in a loop: the previous
// primal/dual solution for warm starts, the best feasible point seen (every point in the
// window is feasible: the slack absorbs the wrench error), and the budget check that stops
// Ipopt at the deadline. The TNLP allocates nothing per solve (Ipopt itself does).
#pragma once

#include <coin/IpTNLP.hpp>

#include <array>

#include "vtol/allocation/allocation_problem.hpp"
#include "vtol/allocation/solve_clock.hpp"

namespace vtol::allocation {

constexpr int kMaxIpoptVariables = kActuatorCount + vehicle::kWrenchSize;

class AllocationTnlp : public Ipopt::TNLP {
 public:
  // Prepares one solve.
  void start(const AllocationProblem& problem, const SolveBudget& budget, const ActuatorVector& x_start);
  bool has_warm_start() const { return has_warm_start_; }
  void forget_warm_start() { has_warm_start_ = false; }

  // After a solve.
  bool budget_stopped() const { return budget_stopped_; }
  int iterations() const { return iterations_; }
  const ActuatorVector& solution() const { return solution_; }  // full normalised vector
  const ActuatorVector& best_point() const { return best_x_; }
  bool solution_available() const { return solution_available_; }

  // Ipopt callbacks shared by both formulations.
  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m, Ipopt::Number* g_l,
                       Ipopt::Number* g_u) override;
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z, Ipopt::Number* z_L,
                          Ipopt::Number* z_U, Ipopt::Index m, bool init_lambda, Ipopt::Number* lambda) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number& obj_value) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number* grad_f) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Index nele_jac,
                  Ipopt::Index* i_row, Ipopt::Index* j_col, Ipopt::Number* values) override;
  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor, Ipopt::Index m,
              const Ipopt::Number* lambda, bool new_lambda, Ipopt::Index nele_hess, Ipopt::Index* i_row,
              Ipopt::Index* j_col, Ipopt::Number* values) override;
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter, Ipopt::Number obj_value,
                             Ipopt::Number inf_pr, Ipopt::Number inf_du, Ipopt::Number mu, Ipopt::Number d_norm,
                             Ipopt::Number regularization_size, Ipopt::Number alpha_du, Ipopt::Number alpha_pr,
                             Ipopt::Index ls_trials, const Ipopt::IpoptData* ip_data,
                             Ipopt::IpoptCalculatedQuantities* ip_cq) override;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m, const Ipopt::Number* g,
                         const Ipopt::Number* lambda, Ipopt::Number obj_value, const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities* ip_cq) override;

 protected:
  // The formulation: g(x) of the full normalised actuator vector, its Jacobian (removed
  // columns zero), its right-hand side, and the objective with the slack eliminated (to
  // rank points by).
  virtual Wrench constraint_function(const ActuatorVector& x_full) const = 0;
  virtual NormalisedMatrix constraint_jacobian(const ActuatorVector& x_full) const = 0;
  virtual Wrench constraint_rhs() const = 0;
  virtual double eliminated_objective(const ActuatorVector& x_full) const = 0;
  // Hessian entries beyond the diagonal: their count, structure and the constraints' second
  // derivatives weighted by lambda (added to the diagonal and the extra entries).
  virtual int extra_hessian_entries() const { return 0; }
  virtual void extra_hessian_structure(Ipopt::Index* /*i_row*/, Ipopt::Index* /*j_col*/) const {}
  virtual void add_constraint_hessian(const ActuatorVector& /*x_full*/, const Ipopt::Number* /*lambda*/,
                                      Ipopt::Number* /*diagonal*/, Ipopt::Number* /*extra*/) const {}

  // Full normalised actuator vector from Ipopt's variables (removed actuators at lo = hi).
  ActuatorVector full_vector(const Ipopt::Number* x) const;
  bool is_free(int actuator) const { return problem_->is_free(actuator); }

  static constexpr int kSlack = kActuatorCount;  // index of the first slack variable
  const AllocationProblem* problem_ = nullptr;

 private:
  SolveBudget budget_;
  ActuatorVector start_ = ActuatorVector::Zero();
  bool has_warm_start_ = false;
  std::array<double, kMaxIpoptVariables> warm_z_lower_{}, warm_z_upper_{};
  std::array<double, vehicle::kWrenchSize> warm_lambda_{};
  ActuatorVector best_x_ = ActuatorVector::Zero();
  double best_objective_ = 0.0;
  ActuatorVector solution_ = ActuatorVector::Zero();
  bool solution_available_ = false;
  bool budget_stopped_ = false;
  int iterations_ = 0;
};

}  // namespace vtol::allocation
