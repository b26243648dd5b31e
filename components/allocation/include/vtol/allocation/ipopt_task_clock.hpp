// The clock Ipopt times its internal tasks with.
//
// Ipopt 3.11 wraps every internal task (function evaluations, the KKT factorisation, the
// line search, the convergence test, ...) in a TimedTask whose Start() and End() call
// Ipopt::CpuTime() and Ipopt::SysTime(), each a getrusage() system call: about 430 calls
// per allocation solve, 1.3-1.6 us each on the project's VMs, over half of a solve's time
// (docs/BENCHMARKS.md). No option switches the timing off in 3.11, so the library defines
// both functions itself; libipopt calls them through its PLT and the dynamic linker binds
// those calls to the executable's definitions (exported by the link options of
// vtol_allocation). The monotonic clock is read through the vDSO, without a system call.
//
// What changes for Ipopt: its CPU-time figures become wall-clock time of the process and
// its system time reads zero. The allocation never uses them: the deadline is the
// solver's own SolveClock, and Ipopt's max_cpu_time is left at its default (1e6 s).
#pragma once

namespace vtol::allocation {

enum class IpoptTaskClock {
  kMonotonic,  // CLOCK_MONOTONIC through the vDSO (the default)
  kGetrusage,  // Ipopt's own: getrusage() user and system time (for the benchmark's baseline)
};

// Process-wide (Ipopt's functions are free functions); safe to call from any thread.
void set_ipopt_task_clock(IpoptTaskClock clock);
IpoptTaskClock ipopt_task_clock();

// True when libipopt's CpuTime()/SysTime() calls resolve to the library's definitions, i.e.
// when the clock above is the one Ipopt reads.
bool ipopt_task_clock_interposed();

}  // namespace vtol::allocation
