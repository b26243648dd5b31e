#!/usr/bin/env bash
# Closed-loop rows: the real-time factor of a whole scenario flown as separate processes in
# lockstep (deploy/run.sh) beside the same scenario flown in one process (vtol-scenario-loop),
# and the sensor-to-actuator latency (p50/p99) of the stack running in realtime mode beside
# the DDS round trip floor measured by ddsperf in the same run.
# Prints: name<TAB>value<TAB>unit<TAB>baseline_name<TAB>baseline_value
set -euo pipefail
build=${BUILD_DIR:-build}
bin=$build/bin
scenario=${BENCH_SCENARIO:-hover_nominal}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
export VTOL_DOMAIN_ID=${VTOL_DOMAIN_ID:-$((170 + $$ % 30))}

duration=$("$bin/vtol-scenario" --scenario "config/scenarios/$scenario.yaml" --describe | sed -n 's/^duration_s=//p')

t0=$(date +%s.%N)
BUILD_DIR=$build deploy/run.sh "$scenario" --out "$out/lockstep" >/dev/null 2>&1 || true
t1=$(date +%s.%N)
"$bin/vtol-scenario-loop" "$scenario" --out "$out/in_process" >/dev/null 2>&1 || true
t2=$(date +%s.%N)
rtf_processes=$(python3 -c "print($duration / ($t1 - $t0))")
rtf_inprocess=$(python3 -c "print($duration / ($t2 - $t1))")
printf 'loop/%s/lockstep_processes/rtf\t%.2f\tx\tloop/%s/in_process/rtf\t%.2f\n' "$scenario" "$rtf_processes" "$scenario" "$rtf_inprocess"

# Realtime: the same stack paced on the wall clock; measure while it flies.
BUILD_DIR=$build deploy/run.sh "$scenario" --realtime --out "$out/realtime" >/dev/null 2>&1 &
job=$!
lat=$("$bin/bench_latency" --duration 14 --skip 3 2>/dev/null || true)
wait "$job" 2>/dev/null || true
ddsperf -D 4 -i "$VTOL_DOMAIN_ID" pong >/dev/null 2>&1 &
pong=$!
ping_out=$(ddsperf -D 3 -i "$VTOL_DOMAIN_ID" ping 2>&1 || true)
kill "$pong" 2>/dev/null || true
wait "$pong" 2>/dev/null || true
rtt50=$(grep -E ' 50% ' <<<"$ping_out" | tail -n 1 | sed -E 's/.* 50% ([0-9.]+)us.*/\1/')
rtt99=$(grep -E ' 99% ' <<<"$ping_out" | tail -n 1 | sed -E 's/.* 99% ([0-9.]+)us.*/\1/')
p50=$(sed -n 's/^p50_us //p' <<<"$lat")
p99=$(sed -n 's/^p99_us //p' <<<"$lat")
printf 'loop/%s/realtime/sensor_to_actuator/p50\t%s\tus\tddsperf/roundtrip/p50\t%s\n' "$scenario" "${p50:--}" "${rtt50:--}"
printf 'loop/%s/realtime/sensor_to_actuator/p99\t%s\tus\tddsperf/roundtrip/p99\t%s\n' "$scenario" "${p99:--}" "${rtt99:--}"
