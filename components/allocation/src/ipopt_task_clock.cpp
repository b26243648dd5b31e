// Ipopt's task clock (see vtol/allocation/ipopt_task_clock.hpp): Ipopt::CpuTime() and
// Ipopt::SysTime() defined here, replacing libipopt's getrusage() versions.
#include "vtol/allocation/ipopt_task_clock.hpp"

#include <coin/IpUtils.hpp>
#include <dlfcn.h>
#include <sys/resource.h>
#include <time.h>

#include <atomic>

namespace vtol::allocation {

namespace {

std::atomic<IpoptTaskClock> g_clock{IpoptTaskClock::kMonotonic};

double seconds(const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); }

rusage process_usage() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage;
}

double monotonic_s() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace

void set_ipopt_task_clock(IpoptTaskClock clock) { g_clock.store(clock, std::memory_order_relaxed); }

IpoptTaskClock ipopt_task_clock() { return g_clock.load(std::memory_order_relaxed); }

bool ipopt_task_clock_interposed() {
  // The first definition in the global lookup scope is the one libipopt's PLT binds to.
  Ipopt::Number (*ours)() = &Ipopt::CpuTime;
  return dlsym(RTLD_DEFAULT, "_ZN5Ipopt7CpuTimeEv") == reinterpret_cast<void*>(ours);
}

}  // namespace vtol::allocation

namespace Ipopt {

Number CpuTime() {
  using vtol::allocation::IpoptTaskClock;
  if (vtol::allocation::ipopt_task_clock() == IpoptTaskClock::kMonotonic) return vtol::allocation::monotonic_s();
  return vtol::allocation::seconds(vtol::allocation::process_usage().ru_utime);
}

Number SysTime() {
  using vtol::allocation::IpoptTaskClock;
  if (vtol::allocation::ipopt_task_clock() == IpoptTaskClock::kMonotonic) return 0.0;
  return vtol::allocation::seconds(vtol::allocation::process_usage().ru_stime);
}

}  // namespace Ipopt
