// Ipopt as the allocation solver: one IpoptApplication and one TNLP per solver, reused
// from step to step.
//
// The first solve goes through OptimizeTNLP; later ones, faults included, through
// ReOptimizeTNLP, warm-started from the previous primal and dual solution. A step's
// re-linearised pass (resolve) starts from the first pass's solution of a nearly equal
// problem: it is pushed barely off its bounds, with a barrier near the tolerance already
// (config ipopt.relinearised_start); the next step's first solve, whose window and wrench
// have moved, gets the pushes and barrier of the other solves back. Tuned options
// declare what the formulation guarantees (constant Hessian and Jacobian for the
// linearised QP), set the barrier strategy from the config (monotone by default;
// Mehrotra's predictor-corrector on request, convex problem only), pass any further
// options the config names, and may route the KKT factorisation to the dense LDL^T behind
// the MA27 interface. print_level 0 and no options file: nothing is printed or read in
// the loop. The application's options list stores each answer it gives until an option
// changes (ipopt_option_cache.hpp): a solve re-reads all of them. The "ipopt_default"
// solver sets only print_level and the banner: Ipopt's own defaults, MUMPS.
#include <coin/IpIpoptApplication.hpp>

#include "ipopt_formulations.hpp"
#include "solver_factories.hpp"
#include "vtol/allocation/dense_ldl.hpp"
#include "vtol/allocation/ipopt_option_cache.hpp"
#include "vtol/allocation/ipopt_task_clock.hpp"

namespace vtol::allocation {

namespace {

// An application whose options list is the cache: the factory's application registers
// every option and opens the journal, and lends both to it.
Ipopt::SmartPtr<Ipopt::IpoptApplication> make_application() {
  const Ipopt::SmartPtr<Ipopt::IpoptApplication> registry = IpoptApplicationFactory();
  return new Ipopt::IpoptApplication(registry->RegOptions(),
                                     new IpoptOptionCache(registry->RegOptions(), registry->Jnlst()),
                                     registry->Jnlst());
}

class IpoptAllocationSolver final : public AllocationSolver {
 public:
  IpoptAllocationSolver(SolverKind kind, const IpoptSettings& settings, Ipopt::SmartPtr<AllocationTnlp> tnlp,
                        bool linear)
      : kind_(kind), settings_(settings), tnlp_(tnlp), app_(make_application()) {
    // Referencing the task clock links src/ipopt_task_clock.cpp into every executable that
    // solves with Ipopt, so libipopt's timers bind to it (vtol/allocation/ipopt_task_clock.hpp).
    static_cast<void>(ipopt_task_clock_interposed());
    Ipopt::OptionsList& o = *app_->Options();
    o.SetIntegerValue("print_level", 0);
    o.SetStringValue("sb", "yes");  // no banner
    if (settings.linear_solver == "dense_ldl") {
      use_dense_ldl_as_ma27();
      o.SetStringValue("linear_solver", "ma27");
    }
    if (settings.tuned) {
      o.SetNumericValue("tol", settings.tol);
      o.SetIntegerValue("max_iter", settings.max_iter);
      o.SetStringValue("mu_strategy", settings.mu_strategy);
      o.SetNumericValue("mu_init", settings.mu_init);
      o.SetNumericValue("warm_start_bound_push", settings.warm_start_bound_push);
      o.SetNumericValue("warm_start_mult_bound_push", settings.warm_start_mult_bound_push);
      if (linear) {
        o.SetStringValue("hessian_constant", "yes");
        o.SetStringValue("jac_c_constant", "yes");
        o.SetStringValue("jac_d_constant", "yes");
        if (settings.mehrotra) o.SetStringValue("mehrotra_algorithm", "yes");
      }
      for (const IpoptOption& option : settings.options) set_option(option);
    }
    // Read no ipopt.opt from the working directory: the config is the only source.
    initialised_ = app_->Initialize(std::string()) == Ipopt::Solve_Succeeded;
    first_start_ = start_options();
    relinearised_start_ = {settings.relinearised.mu_init, settings.relinearised.warm_start_bound_push,
                           settings.relinearised.warm_start_bound_push,
                           settings.relinearised.warm_start_mult_bound_push};
  }

  SolverKind kind() const override { return kind_; }
  bool exact_model() const override { return kind_ == SolverKind::kIpoptNlp; }

  SolverReport resolve(const AllocationProblem& problem, const SolveBudget& budget, ActuatorVector& x) override {
    if (!settings_.tuned) return solve(problem, budget, x);
    set_start_options(relinearised_start_);
    const SolverReport report = solve(problem, budget, x);
    set_start_options(first_start_);
    return report;
  }

  SolverReport solve(const AllocationProblem& problem, const SolveBudget& budget, ActuatorVector& x) override {
    if (!initialised_) return {SolverStatus::kFailed, 0};
    tnlp_->start(problem, budget, x);
    set_warm_start(settings_.warm_start && tnlp_->has_warm_start());
    // The structure never changes (see ipopt_allocation_tnlp.hpp): only the first solve
    // builds Ipopt's problem, the others reuse it.
    const Ipopt::ApplicationReturnStatus status = optimised_ ? app_->ReOptimizeTNLP(tnlp_) : app_->OptimizeTNLP(tnlp_);
    optimised_ = true;
    SolverReport report{SolverStatus::kFailed, tnlp_->iterations()};
    switch (status) {
      case Ipopt::Solve_Succeeded:
      case Ipopt::Solved_To_Acceptable_Level:
      case Ipopt::Search_Direction_Becomes_Too_Small:
        if (tnlp_->solution_available()) {
          x = tnlp_->solution();
          report.status = SolverStatus::kConverged;
        }
        break;
      case Ipopt::User_Requested_Stop:
      case Ipopt::Maximum_Iterations_Exceeded:
      case Ipopt::Maximum_CpuTime_Exceeded:
        x = tnlp_->best_point();
        report.status = SolverStatus::kBudgetExceeded;
        break;
      default:
        // Failed: a later solve must not warm-start from whatever this one left.
        tnlp_->forget_warm_start();
        break;
    }
    return report;
  }

 private:
  void set_option(const IpoptOption& option) {
    Ipopt::OptionsList& o = *app_->Options();
    bool accepted = false;
    switch (option.type) {
      case IpoptOption::Type::kString: accepted = o.SetStringValue(option.name, option.string_value); break;
      case IpoptOption::Type::kInteger: accepted = o.SetIntegerValue(option.name, option.integer_value); break;
      case IpoptOption::Type::kNumber: accepted = o.SetNumericValue(option.name, option.number_value); break;
    }
    if (!accepted) {
      throw ConfigError(settings_.source_file, 0, settings_.section + ".options." + option.name,
                        "Ipopt rejects this option or its value");
    }
  }

  // Where a warm start begins: Ipopt's barrier and how far it pushes the previous point and
  // multipliers off the bounds.
  struct StartOptions {
    double mu_init, bound_push, bound_frac, mult_bound_push;
  };
  StartOptions start_options() const {
    const Ipopt::OptionsList& o = *app_->Options();
    StartOptions s{};
    o.GetNumericValue("mu_init", s.mu_init, "");
    o.GetNumericValue("warm_start_bound_push", s.bound_push, "");
    o.GetNumericValue("warm_start_bound_frac", s.bound_frac, "");
    o.GetNumericValue("warm_start_mult_bound_push", s.mult_bound_push, "");
    return s;
  }
  void set_start_options(const StartOptions& s) {
    Ipopt::OptionsList& o = *app_->Options();
    o.SetNumericValue("mu_init", s.mu_init);
    o.SetNumericValue("warm_start_bound_push", s.bound_push);
    o.SetNumericValue("warm_start_bound_frac", s.bound_frac);
    o.SetNumericValue("warm_start_mult_bound_push", s.mult_bound_push);
  }

  void set_warm_start(bool on) {
    if (on == warm_start_set_) return;
    app_->Options()->SetStringValue("warm_start_init_point", on ? "yes" : "no");
    warm_start_set_ = on;
  }

  SolverKind kind_;
  IpoptSettings settings_;
  Ipopt::SmartPtr<AllocationTnlp> tnlp_;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app_;
  StartOptions first_start_{}, relinearised_start_{};
  bool initialised_ = false;
  bool warm_start_set_ = false;
  bool optimised_ = false;
};

}  // namespace

std::unique_ptr<AllocationSolver> make_ipopt_linear_solver(SolverKind kind, const IpoptSettings& settings) {
  return std::make_unique<IpoptAllocationSolver>(kind, settings, new LinearAllocationTnlp(), true);
}

std::unique_ptr<AllocationSolver> make_ipopt_nonlinear_solver(const IpoptSettings& settings) {
  return std::make_unique<IpoptAllocationSolver>(SolverKind::kIpoptNlp, settings, new NonlinearAllocationTnlp(), false);
}

}  // namespace vtol::allocation
