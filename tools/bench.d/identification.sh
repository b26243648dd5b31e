#!/usr/bin/env bash
# Identification benchmark rows for tools/bench.sh: runs build/bin/identification_bench
# once and prints name<TAB>value<TAB>unit<TAB>baseline_name<TAB>baseline_value.
#
#   tools/bench.d/identification.sh            (BUILD_DIR defaults to build)
#
# Figures: wall time of one FaultIdentifier step in hover (feedback only), in cruise
# (feedback + wrench residual + trigger) and in cruise while fitting hypotheses; baseline:
# one effectiveness-model wrench and matrix evaluation, measured in the same run.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
bin="$root/${BUILD_DIR:-build}/bin/identification_bench"
if [[ ! -x "$bin" ]]; then
  echo "identification.sh: $bin not built (cmake --build build --target identification_bench)" >&2
  exit 2
fi
json=$(cd "$root" && "$bin" --benchmark_format=json 2>/dev/null)
python3 - "$json" <<'PY'
import json, sys

runs = {r["name"].split("/")[0]: r for r in json.loads(sys.argv[1])["benchmarks"]}
base = runs["BM_EffectivenessWrenchAndMatrix"]
for name, label in [("BM_IdentifierStep_Hover", "hover"), ("BM_IdentifierStep_Cruise", "cruise"),
                    ("BM_IdentifierStep_CruiseFitting", "cruise_fitting")]:
    r = runs[name]
    print(f"ident/step/{label}\t{r['real_time']:.6g}\t{r['time_unit']}\tident/effectiveness_wrench_and_matrix\t{base['real_time']:.6g}")
PY
