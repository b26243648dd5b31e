// Allocation benchmark (not a test): solve time and optimality over the reference set.
//
// The set: hover, transition and cruise; healthy and every single failure; a tracking
// sequence (reachable setpoints moving within the rate limits) and a saturated sequence
// (setpoints beyond the actuators in several axes) for each. Each sequence starts from 10
// unmeasured healthy tracking steps, so a fault's onset is measured as the allocator meets
// it in flight, warm state and all; then 20 measured steps, each linearised about the
// previous command (perfect actuators). Every solver runs the same set in the same process:
//
//   BM_ReferenceSet/<solver>   one pass; counters: median/p99/max solve time (us, wall clock
//                              around the whole allocate() call; medians of the tracking and
//                              the saturated halves too), median/p99 of the thread's CPU time
//                              for the same calls, mean and max iterations (summed over a
//                              step's QPs), mean QPs per step, solves over the
//                              configured budget, optimality gap against the reference
// The reference is the active-set solution of the same problem (linearised solvers) or a
// tight-tolerance (1e-12) Ipopt solve of the exact formulation (ipopt_nlp); the gap is
// (J - J_ref) / J_ref in that problem's objective. Solves run with an unlimited budget so
// the times are the solver's own; `over_budget` counts those a deadline would have cut.
#include <benchmark/benchmark.h>

#include <Eigen/LU>
#include <dlfcn.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <vector>

#include "vtol/allocation/allocator.hpp"
#include "vtol/allocation/dense_ldl.hpp"
#include "vtol/allocation/ipopt_task_clock.hpp"
#include "vtol/allocation/reference_scenarios.hpp"

namespace vtol::allocation {
namespace {

constexpr int kWarmUpSteps = 10;
constexpr int kMeasuredSteps = 20;

const vehicle::VehicleDescription& bench_vehicle() {
  static const vehicle::VehicleDescription v = vehicle::load_vehicle(std::string(VTOL_SOURCE_DIR) + "/" + vehicle::kDefaultVehicleFile);
  return v;
}

const AllocationConfig& flight_config() {
  static const AllocationConfig c = load_allocation_config(std::string(VTOL_SOURCE_DIR) + "/" + kDefaultAllocationFile);
  return c;
}

double percentile(std::vector<double> values, double fraction) {
  std::sort(values.begin(), values.end());
  const std::size_t index = std::min(values.size() - 1, static_cast<std::size_t>(fraction * values.size()));
  return values[index];
}

// CPU time of this thread: what a solve costs when it has a core to itself. The wall time
// is measured around allocate(); on a shared machine it includes waiting for the CPU.
class ThreadCpuClock final : public SolveClock {
 public:
  std::int64_t now_ns() const override {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<std::int64_t>(t.tv_sec) * 1000000000 + t.tv_nsec;
  }
};

// "ipopt_mumps": the tuned solver with MUMPS instead of the dense LDL^T, to price the swap.
constexpr int kIpoptMumps = 100;
// "ipopt_rusage_timers": the tuned solver with Ipopt's own task timers (two getrusage()
// system calls per timed task; vtol/allocation/ipopt_task_clock.hpp), to price the clock.
constexpr int kIpoptRusageTimers = 101;
// "ipopt_one_linearisation": the tuned solver without the allocator's re-linearisation
// pass (config relinearisation.max_passes 0): one QP per step, to price the second pass.
constexpr int kIpoptOneLinearisation = 102;

// Selects Ipopt's task clock for one pass and restores the default after it.
class TaskClockScope {
 public:
  explicit TaskClockScope(IpoptTaskClock clock) { set_ipopt_task_clock(clock); }
  ~TaskClockScope() { set_ipopt_task_clock(IpoptTaskClock::kMonotonic); }
  TaskClockScope(const TaskClockScope&) = delete;
  TaskClockScope& operator=(const TaskClockScope&) = delete;
};

void BM_ReferenceSet(benchmark::State& state) {
  const auto& v = bench_vehicle();
  AllocationConfig config = flight_config();
  const double budget_us = config.solve_budget_us;
  config.solve_budget_us = 1e9;
  const bool mumps = state.range(0) == kIpoptMumps;
  const bool rusage_timers = state.range(0) == kIpoptRusageTimers;
  const bool one_linearisation = state.range(0) == kIpoptOneLinearisation;
  const SolverKind kind =
      mumps || rusage_timers || one_linearisation ? SolverKind::kIpopt : static_cast<SolverKind>(state.range(0));
  if (mumps) config.ipopt.linear_solver = "mumps";
  if (one_linearisation) config.relinearisation_passes = 0;
  state.SetLabel(mumps                ? "ipopt_mumps"
                 : rusage_timers      ? "ipopt_rusage_timers"
                 : one_linearisation  ? "ipopt_one_linearisation"
                                      : solver_name(kind));
  const TaskClockScope task_clock(rusage_timers ? IpoptTaskClock::kGetrusage : IpoptTaskClock::kMonotonic);

  AllocationConfig reference_config = config;
  reference_config.ipopt_nlp.tol = 1e-12;
  const bool exact = kind == SolverKind::kIpoptNlp;
  const ThreadCpuClock cpu_clock;
  std::vector<double> times_us, cpu_times_us, gaps, sequence_times_us[2];
  int iterations_sum = 0, linearisations_sum = 0, iterations_max = 0, over_budget = 0, saturated = 0, deadline = 0, failed = 0;
  for (auto _ : state) {
    Allocator allocator(v, config, cpu_clock, kind);
    const auto linear_reference = make_solver(SolverKind::kActiveSet, reference_config);
    const auto exact_reference = make_solver(SolverKind::kIpoptNlp, reference_config);
    for (const ReferenceOperatingPoint& point : reference_operating_points(v)) {
      for (const FaultCase& fault_case : single_failure_cases(v, point)) {
        for (SequenceKind sequence : {SequenceKind::kTracking, SequenceKind::kSaturated}) {
          ActuatorVector previous = point.command;
          const FaultCase healthy{"healthy", {}};
          for (int step = 0; step < kWarmUpSteps; ++step) {
            previous = allocator
                           .allocate(sequence_request(v, allocator.model(), point, healthy, SequenceKind::kTracking, step,
                                                      config.control_period_s, previous),
                                     healthy.faults)
                           .command;
          }
          for (int step = 0; step < kMeasuredSteps; ++step) {
            const AllocationRequest request = sequence_request(v, allocator.model(), point, fault_case, sequence, step,
                                                               config.control_period_s, previous);
            const auto start = std::chrono::steady_clock::now();
            const AllocationResult& r = allocator.allocate(request, fault_case.faults);
            const double wall_us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
            previous = r.command;
            times_us.push_back(wall_us);
            cpu_times_us.push_back(r.status.solve_time_us);
            sequence_times_us[sequence == SequenceKind::kSaturated].push_back(wall_us);
            iterations_sum += r.status.iterations;
            linearisations_sum += r.status.linearisations;
            iterations_max = std::max(iterations_max, r.status.iterations);
            over_budget += wall_us > budget_us;
            saturated += r.status.outcome == SolveOutcome::kSaturated;
            deadline += r.status.outcome == SolveOutcome::kDeadline;
            failed += r.status.outcome == SolveOutcome::kFailed;
            // Reference of this very problem (not timed).
            const AllocationProblem& p = allocator.last_problem();
            const ActuatorVector x = p.clamp_to_window(r.command.cwiseQuotient(p.range));
            ActuatorVector x_ref = p.clamp_to_window(p.x_previous);
            if (exact) {
              exact_reference->solve(p, SolveBudget{}, x_ref);
              gaps.push_back((p.exact_objective(x) - p.exact_objective(x_ref)) / std::max(p.exact_objective(x_ref), 1e-12));
            } else {
              linear_reference->solve(p, SolveBudget{}, x_ref);
              gaps.push_back((p.objective(x) - p.objective(x_ref)) / std::max(p.objective(x_ref), 1e-12));
            }
          }
        }
      }
    }
  }
  const double n = static_cast<double>(times_us.size());
  state.counters["solves"] = n;
  state.counters["median_us"] = percentile(times_us, 0.5);
  state.counters["p99_us"] = percentile(times_us, 0.99);
  state.counters["max_us"] = *std::max_element(times_us.begin(), times_us.end());
  state.counters["cpu_median_us"] = percentile(cpu_times_us, 0.5);
  state.counters["cpu_p99_us"] = percentile(cpu_times_us, 0.99);
  state.counters["tracking_median_us"] = percentile(sequence_times_us[0], 0.5);
  state.counters["saturated_median_us"] = percentile(sequence_times_us[1], 0.5);
  state.counters["mean_iterations"] = iterations_sum / n;
  state.counters["max_iterations"] = iterations_max;
  state.counters["mean_linearisations"] = linearisations_sum / n;
  state.counters["over_budget"] = over_budget;
  state.counters["saturated"] = saturated;
  state.counters["deadline"] = deadline;
  state.counters["failed"] = failed;
  state.counters["gap_median"] = percentile(gaps, 0.5);
  state.counters["gap_p99"] = percentile(gaps, 0.99);
  state.counters["gap_max"] = *std::max_element(gaps.begin(), gaps.end());
  // Which malloc this binary runs on (allocation_bench: tcmalloc; allocation_bench_glibc_malloc: glibc).
  state.counters["tcmalloc"] = dlsym(RTLD_DEFAULT, "tc_version") != nullptr;
}

BENCHMARK(BM_ReferenceSet)
    ->ArgName("solver")
    ->Arg(static_cast<int>(SolverKind::kIpopt))
    ->Arg(kIpoptOneLinearisation)
    ->Arg(kIpoptRusageTimers)
    ->Arg(kIpoptMumps)
    ->Arg(static_cast<int>(SolverKind::kIpoptDefault))
    ->Arg(static_cast<int>(SolverKind::kIpoptNlp))
    ->Arg(static_cast<int>(SolverKind::kActiveSet))
    ->Arg(static_cast<int>(SolverKind::kPseudoInverse))
    ->Arg(static_cast<int>(SolverKind::kLeastNorm))
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

// The KKT factorisation Ipopt asks for at every iteration (24 x 24, 6 constraints), with
// the dense LDL^T behind the MA27 interface; Eigen's partial-pivoting LU of the same matrix
// as the baseline.
Eigen::MatrixXd kkt_matrix() {
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(24, 24);
  for (int i = 0; i < 18; ++i) k(i, i) = 1.0 + 0.1 * i;
  for (int j = 0; j < 6; ++j) {
    for (int i = 0; i < 12; ++i) k(18 + j, i) = k(i, 18 + j) = std::sin(1.0 + i + 7.0 * j);
    k(18 + j, 12 + j) = k(12 + j, 18 + j) = 1e-3;
    k(18 + j, 18 + j) = -1e-8;
  }
  return k;
}

void BM_KktFactorSolve_DenseLdl(benchmark::State& state) {
  const Eigen::MatrixXd k = kkt_matrix();
  Eigen::MatrixXd a = k;
  std::vector<int> perm(24), block(24);
  std::vector<double> work(48);
  Eigen::VectorXd rhs = Eigen::VectorXd::Ones(24);
  for (auto _ : state) {
    a = k;
    ldl_factor(a.data(), 24, perm.data(), block.data(), work.data(), 0.0);
    rhs.setOnes();
    ldl_solve(a.data(), 24, perm.data(), block.data(), rhs.data(), work.data());
    benchmark::DoNotOptimize(rhs.data());
  }
}
BENCHMARK(BM_KktFactorSolve_DenseLdl);

void BM_KktFactorSolve_EigenLu(benchmark::State& state) {
  const Eigen::MatrixXd k = kkt_matrix();
  Eigen::PartialPivLU<Eigen::MatrixXd> lu(24);
  Eigen::VectorXd rhs = Eigen::VectorXd::Ones(24), x(24);
  for (auto _ : state) {
    lu.compute(k);
    x = lu.solve(rhs);
    benchmark::DoNotOptimize(x.data());
  }
}
BENCHMARK(BM_KktFactorSolve_EigenLu);

}  // namespace
}  // namespace vtol::allocation

BENCHMARK_MAIN();
