# Control allocation core (no DDS): the per-step problem, fault handling, solvers (Ipopt
# linearised and exact, active-set reference, pseudo-inverse and least-norm baselines) and
# the dense LDL^T behind Ipopt's MA27 interface. Benchmark in bench/.
vtol_library(vtol_allocation
  SOURCES
    src/allocation_config.cpp
    src/fault_set.cpp
    src/allocation_problem.cpp
    src/idle_tilt_aim.cpp
    src/measured_operating_point.cpp
    src/allocator_state.cpp
    src/allocation_solver.cpp
    src/pseudo_inverse_solver.cpp
    src/least_norm_solver.cpp
    src/active_set_solver.cpp
    src/dense_ldl.cpp
    src/dense_ldl_ma27.cpp
    src/ipopt_allocation_tnlp.cpp
    src/ipopt_linear_tnlp.cpp
    src/ipopt_nonlinear_tnlp.cpp
    src/ipopt_task_clock.cpp
    src/ipopt_option_cache.cpp
    src/ipopt_solver.cpp
    src/allocator.cpp
    src/step_allocator.cpp
  DEPS vtol_vehicle vtol_sensing vtol_common_config Eigen3::Eigen PkgConfig::IPOPT)
# Every executable exports Ipopt's task clock (src/ipopt_task_clock.cpp) so libipopt binds
# to it instead of its getrusage() versions (vtol/allocation/ipopt_task_clock.hpp). ld
# exports a symbol that a linked shared library also names anyway; the options make it
# explicit (test IpoptTaskClock.LibipoptBindsToTheLibrarysTimers checks the binding).
target_link_options(vtol_allocation INTERFACE
  "LINKER:--export-dynamic-symbol=_ZN5Ipopt7CpuTimeEv"
  "LINKER:--export-dynamic-symbol=_ZN5Ipopt7SysTimeEv")

# tcmalloc for every executable that runs Ipopt in its loop: Ipopt allocates and frees
# its vectors and cache entries at every iteration, and glibc's malloc/free were 30 % of
# a tuned solve's instructions (tcmalloc: 19 % fewer instructions per solve, 15-20 % less
# wall time; docs/BENCHMARKS.md). Linked without --as-needed: nothing calls it by name,
# it replaces malloc by being loaded.
add_library(vtol_fast_malloc INTERFACE)
target_link_libraries(vtol_fast_malloc INTERFACE "-Wl,--push-state,--no-as-needed" PkgConfig::TCMALLOC "-Wl,--pop-state")

# Reference operating points and setpoint sequences for tests and the benchmark.
vtol_library(vtol_allocation_scenarios
  SOURCES src/reference_scenarios.cpp
  DEPS vtol_allocation)

# Benchmark (not a test): solve time and optimality gap of every solver over the reference
# set; run through tools/bench.d/allocation.sh.
vtol_benchmark(allocation_bench
  SOURCES bench/allocation_bench.cpp
  DEPS vtol_allocation_scenarios vtol_fast_malloc)
# The same benchmark on glibc's malloc: the baseline of the allocator choice.
vtol_benchmark(allocation_bench_glibc_malloc
  SOURCES bench/allocation_bench.cpp
  DEPS vtol_allocation_scenarios)
add_subdirectory(node)
