// The per-step allocation (see allocator.hpp).
#include "vtol/allocation/allocator.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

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
  builder_.build(request, fault_effect_, tilt_aims_, after_unmet_moment_, problem_);

  // Start from the previous command within this step's window: feasible, and what a
  // failed solve holds.
  const ActuatorVector hold = problem_.clamp_to_window(problem_.x_previous);
  ActuatorVector x = hold;
  const SolveBudget budget{&clock_, start_ns, config_.solve_budget_us};
  SolverReport report = solver_->solve(problem_, budget, x);
  x = problem_.clamp_to_window(x);
  if (report.status == SolverStatus::kFailed || !x.allFinite()) {
    finish(hold, SolveOutcome::kFailed, report.iterations, 1, start_ns);
    return result_;
  }
  const int linearisations = 1 + relinearise(request, budget, x, report);
  // Judged alike for every solver: late is a deadline miss, whatever the solver said.
  if (report.status == SolverStatus::kBudgetExceeded || budget.exceeded()) {
    ++result_.status.deadline_misses;
    finish(x, SolveOutcome::kDeadline, report.iterations, linearisations, start_ns);
    return result_;
  }
  finish(x, SolveOutcome::kOptimal, report.iterations, linearisations, start_ns);
  tilt_aims_ = aim_idle_tilts(vehicle_, model_, config_, request.phase, problem_, x);
  const Wrench error = (result_.status.desired_wrench - result_.status.achieved_wrench).cwiseQuotient(problem_.wrench_scale);
  if (error.lpNorm<Eigen::Infinity>() > config_.saturation_tolerance) result_.status.outcome = SolveOutcome::kSaturated;
  after_unmet_moment_ = error.tail<3>().lpNorm<Eigen::Infinity>() > config_.saturation_tolerance;
  return result_;
}

int Allocator::relinearise(const AllocationRequest& request, const SolveBudget& budget, ActuatorVector& x,
                           SolverReport& report) {
  // The exact formulation has no linearisation point; a solve cut by the deadline is not
  // worth refining.
  if (solver_->exact_model() || report.status != SolverStatus::kConverged) return 0;
  AllocationRequest again = request;
  OperatingPoint& point = again.operating_point;
  int passes = 0;
  while (passes < config_.relinearisation_passes && !budget.exceeded()) {
    // How far the solution is from the linearisation point, as a fraction of range.
    const ActuatorVector u = problem_.command(x);
    double distance = 0.0;
    for (int r = 0; r < kRotorCount; ++r) {
      const int thrust = vehicle_.thrust_index(r);
      distance = std::max(distance, std::abs(u[thrust] - point.rotor_thrust_n[r]) / problem_.range[thrust]);
    }
    if (distance <= config_.relinearisation_threshold) break;
    for (int r = 0; r < kRotorCount; ++r) point.rotor_thrust_n[r] = u[vehicle_.thrust_index(r)];
    builder_.build(again, fault_effect_, tilt_aims_, after_unmet_moment_, relinearised_problem_);
    ActuatorVector x_next = relinearised_problem_.clamp_to_window(x);
    const SolverReport next = solver_->resolve(relinearised_problem_, budget, x_next);
    report.iterations += next.iterations;
    if (next.status != SolverStatus::kConverged || !x_next.allFinite()) break;  // keep the last converged pass
    std::swap(problem_, relinearised_problem_);
    x = problem_.clamp_to_window(x_next);
    ++passes;
  }
  return passes;
}

void Allocator::finish(const ActuatorVector& x, SolveOutcome outcome, int iterations, int linearisations,
                       std::int64_t start_ns) {
  const AllocationProblem& p = problem_;
  AllocationStatus& s = result_.status;
  result_.command = p.command(x);
  last_command_ = result_.command;
  s.solver = solver_->kind();
  s.outcome = outcome;
  s.iterations = iterations;
  s.linearisations = linearisations;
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
  s.linearisations = 0;
  s.residual_norm = 0.0;
  s.solve_time_us = 1e-3 * static_cast<double>(clock_.now_ns() - start_ns);
}

}  // namespace vtol::allocation
