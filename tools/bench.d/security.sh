#!/usr/bin/env bash
# DDS Security rows (docs/BENCHMARKS.md, "DDS Security"): what authentication, access
# control and encryption cost, each beside the same measurement without them in this run,
# on a DDS domain of their own, with material made by deploy/security/make_security.sh:
#   security/roundtrip_p50_us, _p99_us   SimStep -> StepAck to a vtol-bus-peer process
#                                        (bench_dds BM_RoundTrip_Ours, peer in a waitset),
#                                        both with the `bench` identity, beside dds/roundtrip_*
#                                        measured plain just before
#   security/lockstep_rtf                the scenario flown by deploy/run.sh --security in
#                                        lockstep (every process its own identity): simulated
#                                        time / the plant's wall time from step 0 to the final
#                                        step, beside loop/lockstep_rtf flown plain just before
#   security/lockstep_job_rtf            the same over the whole run.sh (start, discovery with
#                                        the handshakes, flight, shutdown, figures)
# Prints: name<TAB>value<TAB>unit<TAB>baseline_name<TAB>baseline_value
#
#   [BENCH_SCENARIO=hover_nominal] tools/bench.d/security.sh
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
cd "$root"
export VTOL_DOMAIN_ID=${VTOL_DOMAIN_ID:-$((140 + $$ % 30))}
unset VTOL_SECURITY
# shellcheck source=tools/bench.d/lockstep_flight.bash
source tools/bench.d/lockstep_flight.bash
deploy/security/make_security.sh "$out/security" >/dev/null
duration=$("$bin/vtol-scenario" --scenario "config/scenarios/$scenario.yaml" --describe | sed -n 's/^duration_s=//p')

# The round trip, plain then secured (the peer inherits the environment).
roundtrip() {  # prints p50 p99
  local json=$1
  shift
  env "$@" "$bin/bench_dds" --benchmark_filter='BM_RoundTrip_Ours/0/' --benchmark_format=json --benchmark_out="$json" \
    --benchmark_out_format=json >/dev/null 2>&1
  python3 - "$json" <<'PY'
import json, sys
b = [b for b in json.load(open(sys.argv[1]))["benchmarks"] if b["name"].startswith("BM_RoundTrip_Ours/0/")][0]
print(f"{b['p50_us']:.1f} {b['p99_us']:.1f}")
PY
}
read -r plain50 plain99 <<<"$(roundtrip "$out/plain.json")"
read -r sec50 sec99 <<<"$(roundtrip "$out/secured.json" CYCLONEDDS_URI="$CYCLONEDDS_URI,file://$out/security/bench/cyclonedds.xml" \
  VTOL_SECURITY="$out/security")"
printf 'security/roundtrip_p50_us\t%s\tus\tdds/roundtrip_p50_us\t%s\n' "$sec50" "$plain50"
printf 'security/roundtrip_p99_us\t%s\tus\tdds/roundtrip_p99_us\t%s\n' "$sec99" "$plain99"

# The closed loop in lockstep, plain then secured: the plant's flight time and the whole job's.
read -r plain_flight plain_job <<<"$(fly_lockstep "$out/plain")"
read -r sec_flight sec_job <<<"$(fly_lockstep "$out/secured" --security "$out/security")"
cmp -s "$out"/plain/*/*/summary.json "$out"/secured/*/*/summary.json ||
  echo "security.sh: the secured flight's summary.json differs from the plain one's" >&2
printf 'security/lockstep_rtf\t%s\tx\tloop/lockstep_rtf\t%s\n' "$(ratio "$duration" "$sec_flight")" "$(ratio "$duration" "$plain_flight")"
printf 'security/lockstep_job_rtf\t%s\tx\tloop/lockstep_job_rtf\t%s\n' "$(ratio "$duration" "$sec_job")" "$(ratio "$duration" "$plain_job")"
