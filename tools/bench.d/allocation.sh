#!/usr/bin/env bash
# Allocation benchmark rows for tools/bench.sh: runs build/bin/allocation_bench once and
# prints name<TAB>value<TAB>unit<TAB>baseline_name<TAB>baseline_value, one row per figure.
#
#   tools/bench.d/allocation.sh            (BUILD_DIR defaults to build)
#
# Figures per solver over the reference set (components/allocation/bench/allocation_bench.cpp):
# solve time median/p99/max (us, wall clock), median/p99 of the thread's CPU time, the wall
# medians of the tracking and saturated halves, mean iterations, solves over the configured budget,
# optimality gap median/max against the reference. Baseline: tuned Ipopt for every other
# solver, Ipopt with default options for tuned Ipopt. The rows of tuned Ipopt and of
# ipopt_glibc_malloc (the same solver from allocation_bench_glibc_malloc, the same code
# without tcmalloc) are medians over three alternating passes each. Plus the KKT
# factorisation alone.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
bin="$root/${BUILD_DIR:-build}/bin/allocation_bench"
if [[ ! -x "$bin" ]]; then
  echo "allocation.sh: $bin not built (cmake --build build --target allocation_bench)" >&2
  exit 2
fi
json=$("$bin" --benchmark_format=json 2>/dev/null)
# Tuned Ipopt on tcmalloc (this binary) and on glibc's malloc (the same benchmark linked
# without it), three passes each, alternating so both see the same neighbours; each figure
# of these two rows is the median over its three passes.
pairs=()
if [[ -x "${bin}_glibc_malloc" ]]; then
  for _ in 1 2 3; do
    pairs+=("$("$bin" --benchmark_filter='BM_ReferenceSet/solver:0/' --benchmark_format=json 2>/dev/null)")
    pairs+=("$("${bin}_glibc_malloc" --benchmark_filter='BM_ReferenceSet/solver:0/' --benchmark_format=json 2>/dev/null)")
  done
fi
python3 - "$json" "${pairs[@]}" <<'PY'
import json, statistics, sys

runs = json.loads(sys.argv[1])["benchmarks"]
sets = {r["label"]: r for r in runs if r["name"].startswith("BM_ReferenceSet")}
passes = {"ipopt": [], "ipopt_glibc_malloc": []}
for text in sys.argv[2:]:
    for r in json.loads(text)["benchmarks"]:
        passes["ipopt" if r.get("tcmalloc") else "ipopt_glibc_malloc"].append(r)
for label, rs in passes.items():
    if rs:
        keys = [k for k, v in rs[0].items() if isinstance(v, (int, float))]
        sets[label] = {k: statistics.median(r[k] for r in rs) for k in keys}
figures = [("median", "median_us", "us"), ("p99", "p99_us", "us"), ("max", "max_us", "us"),
           ("cpu_median", "cpu_median_us", "us"), ("cpu_p99", "cpu_p99_us", "us"),
           ("tracking_median", "tracking_median_us", "us"), ("saturated_median", "saturated_median_us", "us"),
           ("mean_iterations", "mean_iterations", "iterations"), ("mean_linearisations", "mean_linearisations", "QPs"), ("over_budget", "over_budget", "solves"),
           ("gap_median", "gap_median", "relative"), ("gap_max", "gap_max", "relative")]
order = ["ipopt", "ipopt_one_linearisation", "ipopt_glibc_malloc", "ipopt_rusage_timers", "ipopt_mumps", "ipopt_default", "ipopt_nlp", "active_set", "pinv", "least_norm"]
for solver in order:
    if solver not in sets:
        continue
    baseline = "ipopt_default" if solver == "ipopt" else "ipopt"
    for name, key, unit in figures:
        value = sets[solver][key]
        base = sets.get(baseline, {}).get(key, float("nan"))
        print(f"alloc/{solver}/{name}\t{value:.6g}\t{unit}\talloc/{baseline}/{name}\t{base:.6g}")
micro = {r["name"]: r for r in runs if r["name"].startswith("BM_KktFactorSolve")}
dense, lu = micro.get("BM_KktFactorSolve_DenseLdl"), micro.get("BM_KktFactorSolve_EigenLu")
if dense and lu:
    print(f"alloc/kkt24/dense_ldl\t{dense['real_time']:.6g}\t{dense['time_unit']}\talloc/kkt24/eigen_lu\t{lu['real_time']:.6g}")
PY
