#!/usr/bin/env bash
# Detection benchmarks: RLS pair update (na = nb = 5), a full pair step and an effectiveness
# channel step, each beside the naive batch least-squares refit per sample measured in the
# same run; and one frame through the whole alfa.yaml and tiltrotor.yaml banks, beside the
# same frame through the bank of $DETECTION_BASELINE_CONFIG when set (an earlier alfa.yaml,
# e.g. `git show REV:config/detection/alfa.yaml > /tmp/before.yaml`), else beside the sum of
# that many single pair steps. Prints one row per figure:
# name<TAB>value<TAB>unit<TAB>baseline_name<TAB>baseline_value (CPU time, ns).
#
#   [DETECTION_BASELINE_CONFIG=FILE] tools/bench.d/detection.sh [build_dir]
set -euo pipefail
build_dir=${1:-build}
bin="$build_dir/bin/detection_benchmark"
if [[ ! -x "$bin" ]]; then
  echo "detection.sh: $bin not built (cmake --build $build_dir --target detection_benchmark)" >&2
  exit 1
fi
json=$(VTOL_BENCH_DETECTION_CONFIG=${DETECTION_BASELINE_CONFIG:-} "$bin" --benchmark_format=json --benchmark_min_time=0.5 2>/dev/null)
python3 - "$json" <<'PY'
import json, sys
runs = {b["name"]: b for b in json.loads(sys.argv[1])["benchmarks"]}
base = runs["BM_BatchRefitPerSample"]
def ns(b):
    scale = {"ns": 1.0, "us": 1e3, "ms": 1e6}[b["time_unit"]]
    return b["cpu_time"] * scale
for name, label in (("BM_RlsUpdate", "detection_rls_update_na5_nb5"),
                    ("BM_PairDetectorStep", "detection_pair_step_na5_nb5"),
                    ("BM_EffectivenessStep", "detection_effectiveness_step")):
    b = runs[name]
    print(f"{label}\t{ns(b):.1f}\tns\tbatch_ls_refit_per_sample_w200\t{ns(base):.1f}")
    print(f"{label}_rate\t{b['items_per_second']:.0f}\tupdates/s/core\tbatch_ls_refit_per_sample_w200\t{base['items_per_second']:.0f}")
step = runs["BM_PairDetectorStep"]
for name in ("alfa", "tiltrotor"):
    b = runs[f"BM_BankFrame/{name}"]
    if name == "alfa" and "BM_BankFrame/extra" in runs:
        print(f"detection_bank_frame_{name}\t{ns(b):.1f}\tns\tbaseline_config_bank_frame\t{ns(runs['BM_BankFrame/extra']):.1f}")
    else:
        pairs = int(b["pairs"])
        print(f"detection_bank_frame_{name}\t{ns(b):.1f}\tns\tpair_step_x{pairs}\t{pairs * ns(step):.1f}")
PY
