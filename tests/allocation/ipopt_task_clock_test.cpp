// Ipopt's task clock (vtol/allocation/ipopt_task_clock.hpp): libipopt's timer calls reach
// the library's definitions in an executable linked like every allocation executable, and
// the clock changes nothing about a solve.
#include <gtest/gtest.h>

#include <coin/IpUtils.hpp>
#include <sys/resource.h>

#include "test_support.hpp"
#include "vtol/allocation/ipopt_task_clock.hpp"

namespace vtol::allocation {
namespace {

using namespace testing;

// Restores the default clock however a test ends.
struct DefaultClockAfter {
  ~DefaultClockAfter() { set_ipopt_task_clock(IpoptTaskClock::kMonotonic); }
};

TEST(IpoptTaskClock, LibipoptBindsToTheLibrarysTimers) {
  EXPECT_TRUE(ipopt_task_clock_interposed())
      << "libipopt still calls its own getrusage() timers: the executable does not export Ipopt::CpuTime "
         "(see the link options of vtol_allocation)";
  EXPECT_EQ(ipopt_task_clock(), IpoptTaskClock::kMonotonic);
}

TEST(IpoptTaskClock, MonotonicByDefaultAndGetrusageOnRequest) {
  const DefaultClockAfter restore;
  // Monotonic: seconds since boot, system time zero; it advances with the wall clock.
  const double t0 = Ipopt::CpuTime();
  EXPECT_EQ(Ipopt::SysTime(), 0.0);
  timespec pause{0, 2'000'000};
  nanosleep(&pause, nullptr);
  EXPECT_GE(Ipopt::CpuTime() - t0, 1.5e-3);

  // Getrusage: the process's user time, as libipopt's own timer reports it.
  set_ipopt_task_clock(IpoptTaskClock::kGetrusage);
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const double user_s = static_cast<double>(usage.ru_utime.tv_sec) + 1e-6 * static_cast<double>(usage.ru_utime.tv_usec);
  EXPECT_NEAR(Ipopt::CpuTime(), user_s, 0.05);
  EXPECT_GE(Ipopt::SysTime(), 0.0);
}

TEST(IpoptTaskClock, SolutionsDoNotDependOnTheClock) {
  const DefaultClockAfter restore;
  const AllocationConfig config = test_config();
  const auto& v = test_vehicle();
  const vehicle::EffectivenessModel model(v);
  const ReferenceOperatingPoint& point = reference_operating_points(v).front();
  const FaultCase healthy{"healthy", {}};
  const auto reference = make_solver(SolverKind::kActiveSet, config);
  // The same sequence of tracking and saturated solves under each clock, bit for bit.
  std::vector<ActuatorVector> solutions[2];
  for (IpoptTaskClock clock : {IpoptTaskClock::kMonotonic, IpoptTaskClock::kGetrusage}) {
    set_ipopt_task_clock(clock);
    const auto solver = make_solver(SolverKind::kIpopt, config);
    ActuatorVector previous = point.command;
    for (SequenceKind kind : {SequenceKind::kTracking, SequenceKind::kSaturated}) {
      for (int step = 0; step < 5; ++step) {
        const AllocationProblem p = problem_for(
            config, sequence_request(v, model, point, healthy, kind, step, config.control_period_s, previous), {});
        ActuatorVector x = p.clamp_to_window(p.x_previous), x_ref = x;
        ASSERT_EQ(solver->solve(p, SolveBudget{}, x).status, SolverStatus::kConverged);
        reference->solve(p, SolveBudget{}, x_ref);
        EXPECT_LE(p.objective(x) - p.objective(x_ref), 1e-4 * std::max(p.objective(x_ref), 1.0));
        solutions[clock == IpoptTaskClock::kGetrusage].push_back(x);
        previous = p.command(x);
      }
    }
  }
  ASSERT_EQ(solutions[0].size(), solutions[1].size());
  for (std::size_t k = 0; k < solutions[0].size(); ++k) EXPECT_EQ(solutions[0][k], solutions[1][k]) << "solve " << k;
}

}  // namespace
}  // namespace vtol::allocation
