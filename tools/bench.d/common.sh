#!/usr/bin/env bash
# DDS layer rows: in-process write+take of an ActuatorCommand through our layer beside the raw
# C API, measured now on a DDS domain of its own. (The cross-process round trip beside
# ddsperf is in the loop set, tools/bench.d/loop.sh, with the loop it bounds.)
# Prints: name<TAB>value<TAB>unit<TAB>baseline_name<TAB>baseline_value
set -euo pipefail
bin=${BUILD_DIR:-build}/bin
export VTOL_DOMAIN_ID=${VTOL_DOMAIN_ID:-$((200 + $$ % 30))}
export CYCLONEDDS_URI=${CYCLONEDDS_URI:-file://$(pwd)/config/dds/cyclonedds.xml}
json=$(mktemp)
trap 'rm -f "$json"' EXIT
"$bin/bench_dds" --benchmark_filter=BM_WriteTake --benchmark_format=json --benchmark_out="$json" --benchmark_out_format=json >/dev/null 2>&1
python3 - "$json" <<'PY'
import json, sys
runs = {b["name"]: b for b in json.load(open(sys.argv[1]))["benchmarks"]}
def ns(name):
    b = runs[name]
    scale = {"ns": 1, "us": 1e3, "ms": 1e6}[b["time_unit"]]
    return b["real_time"] * scale
print(f"dds/write_take/ours\t{ns('BM_WriteTake_Ours'):.0f}\tns\tdds/write_take/raw_c\t{ns('BM_WriteTake_RawC'):.0f}")
PY
