// Property test: whatever is asked, at whatever operating point and with whatever valid
// faults, every solver's command is finite, within the position limits, within the rate
// limits of one control step, and parks what the faults removed.
#include <gtest/gtest.h>

#include "test_support.hpp"

namespace vtol::allocation {
namespace {

using namespace testing;

// A random valid fault set of up to two faults.
FaultSet random_faults(const vehicle::VehicleDescription& v, std::mt19937& rng) {
  std::uniform_int_distribution<int> count(0, 2), actuator(0, v.actuator_count() - 1);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  FaultSet f;
  const int n = count(rng);
  for (int k = 0; k < n; ++k) {
    const int i = actuator(rng);
    const vehicle::ActuatorInfo& a = v.actuators[i];
    if (a.kind == vehicle::ActuatorKind::kTilt || (a.kind == vehicle::ActuatorKind::kSurface && unit(rng) < 0.5)) {
      f.add({i, FaultKind::kLock, a.min + unit(rng) * (a.max - a.min)});
    } else {
      f.add({i, FaultKind::kLoss, unit(rng) < 0.5 ? 0.0 : unit(rng)});
    }
    if (!validate_fault_set(v, f).valid) --f.count;  // a second fault on the same actuator
  }
  return f;
}

void check_limits(SolverKind kind, int draws, unsigned seed) {
  const auto& v = test_vehicle();
  const AllocationConfig config = test_config();
  ScriptedClock clock;
  Allocator allocator(v, config, clock, kind);
  const auto points = reference_operating_points(v);
  const Wrench scale = wrench_scale(v);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0), symmetric(-1.0, 1.0);
  int saturated = 0, failed = 0;
  ActuatorVector previous = points[0].command;
  for (int draw = 0; draw < draws; ++draw) {
    const ReferenceOperatingPoint& point = points[draw % points.size()];
    // Half the draws continue from the last command (the flight case), half jump.
    if (draw % 2 == 0) {
      for (int i = 0; i < kActuatorCount; ++i) {
        previous[i] = v.actuators[i].min + unit(rng) * (v.actuators[i].max - v.actuators[i].min);
      }
    }
    const FaultSet faults = random_faults(v, rng);
    Wrench desired;
    const double magnitude = draw % 50 == 0 ? 1e6 : 4.0 * unit(rng);  // up to 4x what the vehicle can do, and absurd
    for (int j = 0; j < 6; ++j) desired[j] = magnitude * scale[j] * symmetric(rng);
    AllocationRequest request = request_at(point, previous, desired);
    request.operating_point.dynamic_pressure_pa = 1.2 * unit(rng) * points[2].dynamic_pressure_pa;
    const AllocationProblem p = problem_for(config, request, faults);
    const AllocationResult& r = allocator.allocate(request, faults);
    ASSERT_TRUE(r.command.allFinite()) << solver_name(kind) << " draw " << draw;
    ASSERT_TRUE(r.status.achieved_wrench.allFinite());
    for (int i = 0; i < kActuatorCount; ++i) {
      const vehicle::ActuatorInfo& a = v.actuators[i];
      const double held = std::clamp(previous[i], a.min, a.max);
      const double step = a.rate_limit_per_s * config.control_period_s;
      const double eps = 1e-12 * (a.max - a.min);
      ASSERT_GE(r.command[i], a.min - eps) << solver_name(kind) << " " << a.name << " draw " << draw;
      ASSERT_LE(r.command[i], a.max + eps) << solver_name(kind) << " " << a.name << " draw " << draw;
      ASSERT_LE(std::abs(r.command[i] - held), step + eps) << solver_name(kind) << " " << a.name << " draw " << draw;
      if (!p.is_free(i)) {
        ASSERT_DOUBLE_EQ(r.command[i], p.command(p.lo)[i]) << a.name << " is removed";
      }
    }
    saturated += r.status.outcome == SolveOutcome::kSaturated;
    failed += r.status.outcome == SolveOutcome::kFailed;
    previous = r.command;
  }
  std::printf("%s: %d draws, %d saturated, %d failed\n", solver_name(kind), draws, saturated, failed);
  EXPECT_GT(saturated, draws / 2) << "the draws must mostly be beyond the actuators";
  EXPECT_EQ(failed, 0);
}

TEST(LimitsProperty, ActiveSetReference) { check_limits(SolverKind::kActiveSet, 5000, 1); }
TEST(LimitsProperty, TunedIpopt) { check_limits(SolverKind::kIpopt, 2000, 2); }
TEST(LimitsProperty, IpoptWithDefaultOptions) { check_limits(SolverKind::kIpoptDefault, 100, 3); }
TEST(LimitsProperty, ExactNonlinearIpopt) { check_limits(SolverKind::kIpoptNlp, 300, 4); }
TEST(LimitsProperty, PseudoInverseWithClipping) { check_limits(SolverKind::kPseudoInverse, 5000, 5); }
TEST(LimitsProperty, LeastNormClipped) { check_limits(SolverKind::kLeastNorm, 5000, 6); }

}  // namespace
}  // namespace vtol::allocation
