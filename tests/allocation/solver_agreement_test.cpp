// Solvers against an independent check: the active-set reference satisfies the KKT
// conditions of the problem; tuned and default Ipopt reach its optimum; the exact nonlinear
// formulation agrees with the linearised one to second order near the operating point.
#include <gtest/gtest.h>

#include "test_support.hpp"

namespace vtol::allocation {
namespace {

using namespace testing;

// One problem per operating point, fault case and sequence kind: reachable setpoints and
// setpoints beyond the actuators, so that some solutions sit on bounds.
struct Case {
  std::string name;
  AllocationProblem problem;
  bool saturated_kind;
};

std::vector<Case> reference_cases(const AllocationConfig& config) {
  const auto& v = test_vehicle();
  const vehicle::EffectivenessModel model(v);
  std::vector<Case> cases;
  for (const ReferenceOperatingPoint& point : reference_operating_points(v)) {
    for (const FaultCase& fault_case : single_failure_cases(v, point)) {
      for (SequenceKind kind : {SequenceKind::kTracking, SequenceKind::kSaturated}) {
        for (int step : {1, 7}) {
          const AllocationRequest request =
              sequence_request(v, model, point, fault_case, kind, step, config.control_period_s, point.command);
          cases.push_back({point.name + " / " + fault_case.name + (kind == SequenceKind::kSaturated ? " / saturated" : "") +
                               " / step " + std::to_string(step),
                           problem_for(config, request, fault_case.faults), kind == SequenceKind::kSaturated});
        }
      }
    }
  }
  return cases;
}

ActuatorVector solve_with(AllocationSolver& solver, const AllocationProblem& p) {
  ActuatorVector x = p.clamp_to_window(p.x_previous);
  const SolverReport r = solver.solve(p, SolveBudget{}, x);
  EXPECT_NE(r.status, SolverStatus::kFailed);
  return x;
}

// Scale of the objective's gradient terms. The tracking penalty makes the problem stiff
// (curvature up to 1/sigma^2 ~ 1e9 along the wrench directions, ~1 along the others), so
// stationarity is judged relative to the largest term, not absolutely.
double gradient_scale(const AllocationProblem& p, const ActuatorVector& x) {
  const Wrench weighted = p.normalised_residual(x).cwiseQuotient(p.sigma.cwiseAbs2());
  const ActuatorVector cost = 2.0 * (p.trim_weight.cwiseProduct(x - p.x_trim) + p.change_weight.cwiseProduct(x - p.x_previous));
  return std::max({1.0, (2.0 * p.b_normalised.transpose() * weighted).cwiseAbs().maxCoeff(), cost.cwiseAbs().maxCoeff()});
}

TEST(SolverAgreement, ReferenceSatisfiesTheKktConditions) {
  const AllocationConfig config = test_config();
  const auto reference = make_solver(SolverKind::kActiveSet, config);
  int on_bounds = 0;
  for (const Case& c : reference_cases(config)) {
    const AllocationProblem& p = c.problem;
    const ActuatorVector x = solve_with(*reference, p);
    const ActuatorVector g = p.objective_gradient(x);
    const double tol = 1e-6 * gradient_scale(p, x);
    for (int k = 0; k < p.free_count; ++k) {
      const int i = p.free_index[k];
      ASSERT_GE(x[i], p.lo[i]);
      ASSERT_LE(x[i], p.hi[i]);
      if (x[i] == p.lo[i]) {
        EXPECT_GE(g[i], -tol) << c.name << " actuator " << i << ": a lower bound must push inwards";
        ++on_bounds;
      } else if (x[i] == p.hi[i]) {
        EXPECT_LE(g[i], tol) << c.name << " actuator " << i << ": an upper bound must push inwards";
        ++on_bounds;
      } else {
        EXPECT_LE(std::abs(g[i]), tol) << c.name << " actuator " << i << ": stationary off the bounds";
      }
    }
  }
  EXPECT_GT(on_bounds, 100) << "the cases must exercise the bounds";
}

// Ipopt against the reference on every case. Where the wrench is reachable the optimum is
// well determined: the commands agree (normalised by actuator range). When saturated the
// large tracking penalty leaves directions whose curvature is ~1e-9 of the objective's,
// which an interior-point method resolves only to its relative tolerance: there the
// objectives agree (relative). (The objective is not the measure where reachable: a 1e-8
// wrench error costs 1e-7 there, a large part of a small objective.)
void expect_matches_reference(SolverKind kind, const AllocationConfig& config, double tolerance) {
  const auto reference = make_solver(SolverKind::kActiveSet, config);
  const auto ipopt = make_solver(kind, config);
  double worst_gap = 0.0, worst_dx = 0.0;
  int reachable = 0, saturated = 0;
  for (const Case& c : reference_cases(config)) {
    const AllocationProblem& p = c.problem;
    const ActuatorVector x_ref = solve_with(*reference, p), x = solve_with(*ipopt, p);
    if (normalised_error(p, p.linear_wrench(p.command(x_ref)), p.desired_wrench) < config.saturation_tolerance) {
      const double dx = (x - x_ref).cwiseAbs().maxCoeff();
      EXPECT_LT(dx, tolerance) << solver_name(kind) << " " << c.name;
      worst_dx = std::max(worst_dx, dx);
      ++reachable;
    } else {
      const double j_ref = p.objective(x_ref);
      const double gap = (p.objective(x) - j_ref) / j_ref;
      EXPECT_LE(std::abs(gap), tolerance) << solver_name(kind) << " " << c.name;
      worst_gap = std::max(worst_gap, std::abs(gap));
      ++saturated;
    }
  }
  EXPECT_GT(reachable, 40);
  EXPECT_GT(saturated, 50);
  std::printf("%s: worst |x - x_ref| where reachable %.2e, worst relative objective gap where saturated %.2e\n",
              solver_name(kind), worst_dx, worst_gap);
}

TEST(SolverAgreement, IpoptAtTightToleranceMatchesTheReferenceWithin1e6) {
  AllocationConfig config = test_config();
  config.ipopt.tol = 1e-11;
  expect_matches_reference(SolverKind::kIpopt, config, 1e-6);
}

TEST(SolverAgreement, IpoptAsConfiguredAndWithDefaultOptionsReachTheReferenceOptimum) {
  // The flight tolerance trades the last digits for iterations: 1e-4 of an actuator's range
  // is 5 mN of thrust or 0.2 mrad of tilt.
  const AllocationConfig config = test_config();
  expect_matches_reference(SolverKind::kIpopt, config, 1e-4);
  expect_matches_reference(SolverKind::kIpoptDefault, config, 1e-4);
}

TEST(SolverAgreement, NonlinearFormulationAgreesWithTheLinearisedOneToSecondOrder) {
  // Linearised about the trim, with the trim as the previous command: asking for the trim's
  // wrench plus delta moves both optima by O(delta) and they differ by O(delta^2), so halving
  // delta quarters the gap.
  AllocationConfig config = test_config();
  config.ipopt_nlp.tol = 1e-12;
  const auto& v = test_vehicle();
  const auto linear = make_solver(SolverKind::kActiveSet, config);
  const auto exact = make_solver(SolverKind::kIpoptNlp, config);
  Wrench direction;
  direction << 0.3, 0.0, -0.5, 0.2, -0.4, 0.3;
  for (const ReferenceOperatingPoint& point : reference_operating_points(v)) {
    for (const FaultCase& fault_case : {single_failure_cases(v, point)[0], single_failure_cases(v, point)[1]}) {
      const AllocationProblem at_point = problem_for(config, request_at(point, point.command, Wrench::Zero()), fault_case.faults);
      const ActuatorVector trim = at_point.command(at_point.clamp_to_window(at_point.x_trim));
      double gap[2];
      for (int k = 0; k < 2; ++k) {
        const double delta = k == 0 ? 2e-3 : 1e-3;  // fraction of the wrench scale
        AllocationRequest request = request_at(point, trim, Wrench::Zero());
        AllocationProblem p = problem_for(config, request, fault_case.faults);
        request.desired_wrench_body = p.exact_wrench(trim) + delta * direction.cwiseProduct(p.wrench_scale);
        p = problem_for(config, request, fault_case.faults);
        const ActuatorVector x_lin = solve_with(*linear, p), x_exact = solve_with(*exact, p);
        EXPECT_EQ(p.active_bounds(x_lin, 1e-9), 0u) << "the check needs an interior optimum";
        gap[k] = (x_exact - x_lin).cwiseAbs().maxCoeff();
        EXPECT_LT(normalised_error(p, p.exact_wrench(p.command(x_exact)), request.desired_wrench_body), 1e-6);
      }
      const std::string where = point.name + " / " + fault_case.name;
      std::printf("%s: |x_exact - x_linear| %.2e at delta 2e-3, %.2e at 1e-3\n", where.c_str(), gap[0], gap[1]);
      EXPECT_LT(gap[0], 1e-4) << where;
      EXPECT_LT(gap[1], 0.35 * gap[0]) << where << ": gaps " << gap[0] << " " << gap[1];
    }
  }
}

}  // namespace
}  // namespace vtol::allocation
