#!/usr/bin/env bash
# Flight controller benchmarks: one control step per phase, beside the bare attitude/rate
# loop measured in the same run. Prints rows
#   name<TAB>value<TAB>unit<TAB>baseline_name<TAB>baseline_value
# (CPU time per call, ns). Runs build/bin/vtol_control_bench (BUILD_DIR overrides build).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
bin="$root/${BUILD_DIR:-build}/bin/vtol_control_bench"
if [[ ! -x "$bin" ]]; then
  echo "control.sh: $bin not built (cmake --build build --target vtol_control_bench)" >&2
  exit 1
fi
"$bin" --benchmark_format=csv --benchmark_min_time=0.2 2>/dev/null | awk -F, '
  NR == 1 { next }
  { gsub(/"/, "", $1); cpu[$1] = $4; unit[$1] = $5; order[++n] = $1 }
  END {
    base = "BM_AttitudeRateLoop"
    for (i = 1; i <= n; ++i) {
      name = order[i]
      if (name == base) continue
      printf "control_%s\t%.1f\t%s\tcontrol_%s\t%.1f\n", name, cpu[name], unit[name], base, cpu[base]
    }
  }'
