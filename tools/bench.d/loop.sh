#!/usr/bin/env bash
# Closed-loop rows (docs/BENCHMARKS.md, "Closed loop"), each beside its baseline measured in
# this run, on a DDS domain of their own:
#   loop/lockstep_rtf            the scenario flown by deploy/run.sh in lockstep, every process
#                                of the pipeline (every detector process of the detection
#                                config), the allocator on its configured solver (Ipopt):
#                                simulated time / the plant's wall time from step 0 to the
#                                final step; beside loop/inprocess_rtf, the same scenario in
#                                vtol-scenario-loop (its own wall time of the loop)
#   loop/lockstep_rtf/detector_processes_N   the same with the pairs hosted by N detector
#                                processes (the pairs, and so the work, unchanged)
#   loop/lockstep_rtf/pinned     the same as loop/lockstep_rtf with deploy/run.sh --pin (the
#                                control chain on one CPU, every other process on the others)
#   loop/lockstep_job_rtf        the same over the whole run.sh (start, discovery, flight,
#                                shutdown, figures) beside the whole vtol-scenario-loop process
#   dds/roundtrip_p50_us, _p99_us            SimStep -> StepAck to a vtol-bus-peer process
#                                through the project's DDS layer (peer in a waitset loop;
#                                dds/roundtrip_listener_*: from a listener), beside
#                                dds/ddsperf_p50_us / _p99_us: Debian's ddsperf ping/pong
#   loop/realtime_p50_us, _p99_us            sensor-to-actuator latency of the stack in
#                                realtime mode (bench_latency: SensorData k -> ActuatorCommand k)
#                                beside the ddsperf round trip
#   loop/step/<hop>_p50_us       one more lockstep flight with VTOL_STEP_TRACE set: each hop of
#                                a step (tools/step_trace.py) beside the step period
#   loop/step/wakeups_per_step, cpu_us_per_step   the same flight: threads woken per step
#                                over every process (beside their number) and CPU time per step
#                                (beside the in-process loop's time per step), tools/wakeups.py
# Prints: name<TAB>value<TAB>unit<TAB>baseline_name<TAB>baseline_value
#
#   [BENCH_SCENARIO=hover_nominal] [BENCH_DETECTOR_PROCESSES="1 4"] tools/bench.d/loop.sh
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
cd "$root"
export VTOL_DOMAIN_ID=${VTOL_DOMAIN_ID:-$((170 + $$ % 30))}
# shellcheck source=tools/bench.d/lockstep_flight.bash
source tools/bench.d/lockstep_flight.bash
detection=${DETECTION_CONFIG:-config/detection/tiltrotor.yaml}
duration=$("$bin/vtol-scenario" --scenario "config/scenarios/$scenario.yaml" --describe | sed -n 's/^duration_s=//p')

# The transport's floor: ddsperf's own ping/pong, same host and Cyclone configuration.
ddsperf -D 4 -i "$VTOL_DOMAIN_ID" pong >/dev/null 2>&1 &
pong=$!
ping_out=$(ddsperf -D 3 -i "$VTOL_DOMAIN_ID" ping 2>&1 || true)
kill "$pong" 2>/dev/null || true
wait "$pong" 2>/dev/null || true
ddsperf_line=$(grep -E ' 50% ' <<<"$ping_out" | tail -n 1)
rtt50=$(sed -E 's/.* 50% ([0-9.]+)us.*/\1/' <<<"$ddsperf_line")
rtt99=$(sed -E 's/.* 99% ([0-9.]+)us.*/\1/' <<<"$ddsperf_line")

# Our layer's round trip to another process.
"$bin/bench_dds" --benchmark_filter=BM_RoundTrip_Ours --benchmark_format=json --benchmark_out="$out/dds.json" \
  --benchmark_out_format=json >/dev/null 2>&1
python3 - "$out/dds.json" "$rtt50" "$rtt99" <<'PY'
import json, sys
runs = {b["name"]: b for b in json.load(open(sys.argv[1]))["benchmarks"]}
for arg, label in (("0", "roundtrip"), ("1", "roundtrip_listener")):
    b = runs[f"BM_RoundTrip_Ours/{arg}/min_time:2.000"]
    print(f"dds/{label}_p50_us\t{b['p50_us']:.1f}\tus\tdds/ddsperf_p50_us\t{sys.argv[2]}")
    print(f"dds/{label}_p99_us\t{b['p99_us']:.1f}\tus\tdds/ddsperf_p99_us\t{sys.argv[3]}")
PY

# The detection config with its pairs hosted by N processes (contiguous groups, same order),
# the pairs as the detector itself lists them.
hosted_by() {
  local listed
  listed=$("$bin/vtol-detector" --config "$detection" --list-processes)
  python3 - "$detection" "$1" "$listed" <<'PY'
import math, sys
lines = open(sys.argv[1]).read().split("\n")
n = int(sys.argv[2])
start = lines.index("processes:")
pairs = [p for line in sys.argv[3].splitlines() for p in line.split()[1].split(",")]
size = math.ceil(len(pairs) / n)
groups = [pairs[i:i + size] for i in range(0, len(pairs), size)]
print("\n".join(lines[:start + 1] + [f"  - {{id: detector_group{i}, pairs: [{', '.join(g)}]}}" for i, g in enumerate(groups)]))
PY
}
times=$(DETECTION_CONFIG=$detection fly_lockstep "$out/lockstep")
read -r flight_s job_s <<<"$times"
t0=$(date +%s.%N)
loop_out=$("$bin/vtol-scenario-loop" "$scenario" --detection "$detection" 2>&1 || true)
loop_job_s=$(seconds_since "$t0")
loop_s=$(sed -n 's/.* wall=\([0-9.]*\)s .*/\1/p' <<<"$loop_out" | head -n 1)
[[ -n "$loop_s" ]] || { echo "loop.sh: vtol-scenario-loop printed no wall time: $loop_out" >&2; exit 1; }
inprocess_rtf=$(ratio "$duration" "$loop_s")
printf 'loop/lockstep_rtf\t%s\tx\tloop/inprocess_rtf\t%s\n' "$(ratio "$duration" "$flight_s")" "$inprocess_rtf"
printf 'loop/lockstep_job_rtf\t%s\tx\tloop/inprocess_job_rtf\t%s\n' "$(ratio "$duration" "$job_s")" "$(ratio "$duration" "$loop_job_s")"
for n in ${BENCH_DETECTOR_PROCESSES:-1 4}; do
  hosted_by "$n" >"$out/detection_$n.yaml"
  times=$(DETECTION_CONFIG=$out/detection_$n.yaml fly_lockstep "$out/detectors_$n")
  read -r flight_s _ <<<"$times"
  printf 'loop/lockstep_rtf/detector_processes_%s\t%s\tx\tloop/inprocess_rtf\t%s\n' "$n" "$(ratio "$duration" "$flight_s")" "$inprocess_rtf"
done

times=$(DETECTION_CONFIG=$detection fly_lockstep "$out/pinned" --pin)
read -r flight_s _ <<<"$times"
printf 'loop/lockstep_rtf/pinned\t%s\tx\tloop/inprocess_rtf\t%s\n' "$(ratio "$duration" "$flight_s")" "$inprocess_rtf"

# Realtime: the same stack paced on the wall clock; latency measured while it flies.
DETECTION_CONFIG=$detection BUILD_DIR=$build deploy/run.sh "$scenario" --realtime --out "$out/realtime" >/dev/null 2>&1 &
job=$!
lat=$("$bin/bench_latency" --duration 14 --skip 3 2>/dev/null || true)
wait "$job" 2>/dev/null || true
printf 'loop/realtime_p50_us\t%s\tus\tdds/ddsperf_p50_us\t%s\n' "$(sed -n 's/^p50_us //p' <<<"$lat")" "$rtt50"
printf 'loop/realtime_p99_us\t%s\tus\tdds/ddsperf_p99_us\t%s\n' "$(sed -n 's/^p99_us //p' <<<"$lat")" "$rtt99"

# Where a lockstep step goes: one traced flight, each hop beside the step period.
mkdir -p "$out/trace"
python3 tools/wakeups.py "$VTOL_DOMAIN_ID" "$out/traced/*/*/logs/plant.log" --rows loop/step --inprocess-s "$loop_s" \
  >"$out/wakeups.rows" &
sampler=$!
VTOL_STEP_TRACE=$out/trace DETECTION_CONFIG=$detection fly_lockstep "$out/traced" >/dev/null
wait "$sampler" && cat "$out/wakeups.rows"
python3 tools/step_trace.py "$out/trace" --rows loop/step
