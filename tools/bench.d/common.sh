#!/usr/bin/env bash
# DDS layer rows: in-process write+take (ours vs raw C API) and the cross-process round trip
# through our layer beside `ddsperf ping`/`pong`, all measured now, on one DDS domain of
# their own. Prints: name<TAB>value<TAB>unit<TAB>baseline_name<TAB>baseline_value
set -euo pipefail
bin=${BUILD_DIR:-build}/bin
export VTOL_DOMAIN_ID=${VTOL_DOMAIN_ID:-$((200 + $$ % 30))}
export CYCLONEDDS_URI=${CYCLONEDDS_URI:-file://$(pwd)/config/dds/cyclonedds.xml}
json=$(mktemp)
trap 'rm -f "$json"' EXIT
"$bin/bench_dds" --benchmark_format=json --benchmark_out="$json" --benchmark_out_format=json >/dev/null 2>&1

# ddsperf's own ping/pong on the same host and configuration: the transport's floor.
ddsperf -D 4 -i "$VTOL_DOMAIN_ID" pong >/dev/null 2>&1 &
pong=$!
ping_out=$(ddsperf -D 3 -i "$VTOL_DOMAIN_ID" ping 2>&1 || true)
kill "$pong" 2>/dev/null || true
wait "$pong" 2>/dev/null || true
ddsperf_line=$(grep -E ' 50% ' <<<"$ping_out" | tail -n 1)
p50=$(sed -E 's/.* 50% ([0-9.]+)us.*/\1/' <<<"$ddsperf_line")
p99=$(sed -E 's/.* 99% ([0-9.]+)us.*/\1/' <<<"$ddsperf_line")

python3 - "$json" "$p50" "$p99" <<'PY'
import json, sys
runs = {b["name"]: b for b in json.load(open(sys.argv[1]))["benchmarks"]}
p50, p99 = sys.argv[2], sys.argv[3]
def ns(name):
    b = runs[name]
    scale = {"ns": 1, "us": 1e3, "ms": 1e6}[b["time_unit"]]
    return b["real_time"] * scale
print(f"dds/write_take/ours\t{ns('BM_WriteTake_Ours'):.0f}\tns\tdds/write_take/raw_c\t{ns('BM_WriteTake_RawC'):.0f}")
for arg, label in (("0", "waitset"), ("1", "listener")):
    b = runs[f"BM_RoundTrip_Ours/{arg}/min_time:2.000"]
    print(f"dds/roundtrip/{label}_pong/p50\t{b['p50_us']:.1f}\tus\tddsperf/roundtrip/p50\t{p50}")
    print(f"dds/roundtrip/{label}_pong/p99\t{b['p99_us']:.1f}\tus\tddsperf/roundtrip/p99\t{p99}")
PY
