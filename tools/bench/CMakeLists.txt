# Benchmark binaries of the foundation (component benchmarks live with their components).
vtol_benchmark(bench_dds SOURCES bench_dds.cpp DEPS vtol_common_dds)
if(TARGET bench_dds)
  add_dependencies(bench_dds vtol-bus-peer)
endif()
vtol_executable(bench_latency SOURCES bench_latency.cpp DEPS vtol_common_dds)
