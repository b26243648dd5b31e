// The per-step allocation (see allocator.hpp).
#include "vtol/allocation/allocator.hpp"

#include <cmath>

namespace vtol::allocation {

namespace {

bool finite(double v) { return std::isfinite(v); }
template <typename M>
bool all_finite(const M& m) {
  return m.allFinite();
}

}  // namespace

Allocator::Allocator(const vehicle::VehicleDescription& vehicle, const AllocationConfig& config,
                     const SolveClock& clock)
    : Allocator(vehicle, config, clock, config.solver) {}

Allocator::Allocator(const vehicle::VehicleDescription& vehicle, const AllocationConfig& config,
                     const SolveClock& clock, SolverKind solver)
    : vehicle_(vehicle),
      config_(config),
      clock_(clock),
      model_(vehicle_),
      builder_(vehicle_, model_, config_),
      solver_(make_solver(solver, config_)),
      fault_effect_(fault_effect(vehicle_, faults_, config_.lost_rotor_tilt_rad, config_.surface_trim_rad)) {
  // Until a first valid request: motors off, tilts and surfaces as close to zero as allowed.
  for (int i = 0; i < kActuatorCount; ++i) {
    last_command_[i] = std::min(std::max(0.0, vehicle_.actuators[i].min), vehicle_.actuators[i].max);
  }
  result_.command = last_command_;
  result_.status.solver = solver;
}

const char* Allocator::request_problem(const AllocationRequest& r) {
  const OperatingPoint& op = r.operating_point;
  if (!all_finite(r.desired_wrench_body)) return "desired wrench is not finite";
  if (!finite(r.tilt_trim_rad)) return "tilt trim is not finite";
  const int phase = static_cast<int>(r.phase);
  if (phase < 0 || phase >= kFlightPhaseCount) return "unknown flight phase";
  if (!all_finite(op.rotor_thrust_n) || !all_finite(op.tilt_rad)) return "operating point is not finite";
  if (!finite(op.dynamic_pressure_pa) || op.dynamic_pressure_pa < 0.0) return "dynamic pressure is negative or not finite";
  if (!all_finite(op.previous_command)) return "previous command is not finite";
  return "";
}

const AllocationResult& Allocator::allocate(const AllocationRequest& request, const FaultSet& faults) {
  const std::int64_t start_ns = clock_.now_ns();
  if (*request_problem(request) != '\0') {
    reject(start_ns);
    return result_;
  }
  if (faults != faults_) {
    if (!validate_fault_set(vehicle_, faults).valid) {
      reject(start_ns);
      return result_;
    }
    faults_ = faults;
    fault_effect_ = fault_effect(vehicle_, faults_, config_.lost_rotor_tilt_rad, config_.surface_trim_rad);
  }
  builder_.build(request, fault_effect_, problem_);

  // Start from the previous command within this step's window: feasible, and what a
  // failed solve holds.
  const ActuatorVector hold = problem_.clamp_to_window(problem_.x_previous);
  ActuatorVector x = hold;
  const SolveBudget budget{&clock_, start_ns, config_.solve_budget_us};
  const SolverReport report = solver_->solve(problem_, budget, x);
  x = problem_.clamp_to_window(x);
  if (report.status == SolverStatus::kFailed || !x.allFinite()) {
    finish(hold, SolveOutcome::kFailed, report.iterations, start_ns);
    return result_;
  }
  // Judged alike for every solver: late is a deadline miss, whatever the solver said.
  if (report.status == SolverStatus::kBudgetExceeded || budget.exceeded()) {
    ++result_.status.deadline_misses;
    finish(x, SolveOutcome::kDeadline, report.iterations, start_ns);
    return result_;
  }
  finish(x, SolveOutcome::kOptimal, report.iterations, start_ns);
  const Wrench error = (result_.status.desired_wrench - result_.status.achieved_wrench).cwiseQuotient(problem_.wrench_scale);
  if (error.lpNorm<Eigen::Infinity>() > config_.saturation_tolerance) result_.status.outcome = SolveOutcome::kSaturated;
  return result_;
}

void Allocator::finish(const ActuatorVector& x, SolveOutcome outcome, int iterations, std::int64_t start_ns) {
  const AllocationProblem& p = problem_;
  AllocationStatus& s = result_.status;
  result_.command = p.command(x);
  last_command_ = result_.command;
  s.solver = solver_->kind();
  s.outcome = outcome;
  s.iterations = iterations;
  s.desired_wrench = p.desired_wrench;
  s.achieved_wrench = solver_->exact_model() ? p.exact_wrench(result_.command) : p.linear_wrench(result_.command);
  s.residual_norm = (s.desired_wrench - s.achieved_wrench).norm();
  s.failed_mask = p.removed_mask;
  s.active_bounds_mask = p.active_bounds(x, config_.active_bound_tolerance);
  s.solve_time_us = 1e-3 * static_cast<double>(clock_.now_ns() - start_ns);
}

void Allocator::reject(std::int64_t start_ns) {
  AllocationStatus& s = result_.status;
  ++s.rejected_requests;
  result_.command = last_command_;
  s.solver = solver_->kind();
  s.outcome = SolveOutcome::kFailed;
  s.iterations = 0;
  s.residual_norm = 0.0;
  s.solve_time_us = 1e-3 * static_cast<double>(clock_.now_ns() - start_ns);
}

}  // namespace vtol::allocation
