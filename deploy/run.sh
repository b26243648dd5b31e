#!/usr/bin/env bash
# The main job: flies one scenario end to end with every component as its own process over
# DDS, records every topic, prints progress and a verdict, draws the figures.
#
#   deploy/run.sh SCENARIO [--knowledge known|unaware|identified|both|all] [--realtime] [--pin] [--solver NAME]
#                 [--sensors FILE] [--supervision FILE] [--partition MAP [--netem ARGS]] [--security DIR]
#                 [--out DIR]
#
#   SCENARIO     a name under config/scenarios/ (hover_nominal, hover_nominal_gusty, mission_nominal,
#                hover_motor_loss, hover_tilt_lock, cruise_motor_loss, cruise_elevator_lock,
#                cruise_aileron_lock) or a path to a scenario file
#   --knowledge  known: the scenario tells the allocator what failed at the injection time
#                (the paper's assumption); unaware: nobody does; identified: the
#                vtol-identifier process names the failure from what the vehicle measures
#                (the scenario tells nothing); both: known and unaware; all: known, unaware
#                and identified. Default known. A nominal scenario flies once, with the
#                identifier on board when the choice is identified or all.
#   --realtime   pace on the wall clock instead of lockstep
#   --pin        the control chain (plant, sensing, controller, allocator) on the last CPU,
#                every other process on the others (faster on a 2-core machine running one
#                job; not for jobs side by side)
#   --solver     allocator solver override (ipopt, pinv, ...)
#   --sensors    sensor suite file in place of the scenario's (for example
#                config/sensing/no_actuator_feedback.yaml)
#   --supervision restart policy per component (default config/deploy/supervision.yaml;
#                config/deploy/no_restarts.yaml restarts nothing): a component that dies
#                is restarted as it says, each death and restart logged (logs/supervision.log)
#                and in summary.json's restarts; Ctrl-C or SIGTERM stops every child
#   --partition  a hardware-in-the-loop partition map (deploy/hil/two_hosts.yaml): each of
#                its two hosts becomes a network namespace on this machine, joined by a
#                veth pair, and each component runs in its host's namespace with a Cyclone
#                config for unicast peers on that link (written to out/SCENARIO/partition/);
#                supervised as on one host; the namespaces are removed at the end or on
#                Ctrl-C. Needs root. Across two real machines see docs/DEPLOYMENT.md.
#   --netem      tc netem arguments for both ends of that link, e.g. "loss 5% delay 20ms"
#                (each direction loses and delays by that much)
#   --security   DDS Security: DIR made by deploy/security/make_security.sh DIR; every
#                process joins with its own identity and permissions (authenticated,
#                access-controlled, encrypted; docs/DEPLOYMENT.md "DDS Security"). The
#                material is checked first (deploy/security/check_security.sh): exit 2 if bad
#
# Every process reads the files the scenario names (vehicle, plant, sensors, controller,
# allocation, identification), as the in-process loop does. Writes out/SCENARIO/KNOWLEDGE/
# (nominal: out/SCENARIO/nominal/): recording/*.csv, summary.json, logs/*.log; PNG figures
# in out/SCENARIO/. Ends with one line comparing the runs. Exit code 0 exactly when every
# run meant to recover (known, identified, nominal) passed: an unaware run is the
# comparison, not a failure of the job. Builds first if needed. Lockstep runs are
# deterministic.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"

usage() { sed -n '2,48p' "$0" | sed 's/^# \{0,1\}//'; }
[[ $# -ge 1 ]] || { usage >&2; exit 2; }
case "$1" in -h|--help) usage; exit 0 ;; esac
scenario=$1
shift
knowledge=known
mode=lockstep
solver=""
out_root=out
sensors_override=""
supervision_file=config/deploy/supervision.yaml
partition_file=""
netem=""
security_dir=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    --knowledge) knowledge=${2:?--knowledge needs known, unaware, identified, both or all}; shift 2 ;;
    --realtime) mode=realtime; shift ;;
    --pin) export VTOL_PIN=1; shift ;;
    --solver) solver=${2:?--solver needs a name}; shift 2 ;;
    --out) out_root=${2:?--out needs a directory}; shift 2 ;;
    --sensors) sensors_override=${2:?--sensors needs a file}; shift 2 ;;
    --supervision) supervision_file=${2:?--supervision needs a file}; shift 2 ;;
    --partition) partition_file=${2:?--partition needs a map file}; shift 2 ;;
    --netem) netem=${2:?--netem needs tc netem arguments}; shift 2 ;;
    --security) security_dir=${2:?--security needs a directory made by deploy/security/make_security.sh}; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) echo "run.sh: unknown argument '$1'" >&2; usage >&2; exit 2 ;;
  esac
done
case "$knowledge" in known|unaware|identified|both|all) ;; *) echo "run.sh: --knowledge must be known, unaware, identified, both or all" >&2; exit 2 ;; esac

scenario_file=$scenario
[[ -f "$scenario_file" ]] || scenario_file="config/scenarios/$scenario.yaml"
[[ -f "$scenario_file" ]] || { echo "run.sh: no scenario '$scenario' (looked for $scenario_file)" >&2; exit 2; }
name=$(basename "$scenario_file" .yaml)

build_dir=${BUILD_DIR:-build}
bin=$build_dir/bin
needed=(vtol-plant vtol-sensing vtol-controller vtol-allocator vtol-scenario vtol-identifier vtol-detector vtol-topic vtol-supervision vtol-partition)
missing=0
for b in "${needed[@]}"; do [[ -x "$bin/$b" ]] || missing=1; done
if [[ $missing -eq 1 || "${VTOL_REBUILD:-0}" == 1 ]]; then
  echo "run.sh: building ..."
  tools/bootstrap.sh >/dev/null
  cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$build_dir" -j "$(nproc)" --target "${needed[@]}" >/dev/null
fi

# What the scenario is: whether it injects a failure. Each component's flags come from
# deploy/component.sh, as in the compose file.
export SCENARIO=$scenario_file VTOL_BIN=$bin
[[ -n "$solver" ]] && export SOLVER=$solver
[[ -n "$sensors_override" ]] && export SENSORS=$sensors_override
[[ "$mode" == realtime ]] && export MODE=realtime
describe=$(deploy/component.sh describe) || exit 2
VTOL_SCENARIO_DESCRIPTION=$(grep -v "^run_dir=" <<<"$describe")   # every start and restart reuses it
export VTOL_SCENARIO_DESCRIPTION
has_failure=$(sed -n 's/^failure=//p' <<<"$describe")
mapfile -t detector_ids < <(deploy/component.sh detector-ids) || exit 2
[[ ${#detector_ids[@]} -gt 0 ]] || { echo "run.sh: the detection config hosts no detector process" >&2; exit 2; }
nominal_identified=no
if [[ "$has_failure" != yes ]]; then
  runs=(nominal)
  [[ "$knowledge" == identified || "$knowledge" == all ]] && nominal_identified=yes
elif [[ "$knowledge" == both ]]; then
  runs=(known unaware)
elif [[ "$knowledge" == all ]]; then
  runs=(known unaware identified)
else
  runs=("$knowledge")
fi

# One DDS domain per run of this script, so parallel runs never meet: the first free one
# from a random start, claimed by a lock every process of the run holds (the tests claim the
# same files); a random choice alone let two runs share a domain. Only domains whose fixed
# ports (7400 + 250 d, up to ~100 more with participant indices) lie below the kernel's
# ephemeral range: above it another process's socket may hold one ("address in use").
if [[ -z "${VTOL_DOMAIN_ID:-}" ]]; then
  read -r ephemeral_low _ < /proc/sys/net/ipv4/ip_local_port_range 2>/dev/null || ephemeral_low=32768
  domain_high=$(( (ephemeral_low - 7500) / 250 ))
  (( domain_high >= 21 )) || domain_high=21
  domain_count=$(( domain_high - 20 + 1 ))
  domain_start=$RANDOM
  for ((domain_k = 0; domain_k < domain_count; ++domain_k)); do
    domain_try=$(( (domain_start + domain_k) % domain_count + 20 ))
    exec {domain_lock_fd}>>"/tmp/vtol-dds-domain-$domain_try.lock" || continue
    if flock -n "$domain_lock_fd"; then VTOL_DOMAIN_ID=$domain_try; break; fi
    exec {domain_lock_fd}>&-
  done
  export VTOL_DOMAIN_ID=${VTOL_DOMAIN_ID:-$(( RANDOM % domain_count + 20 ))}
fi
export VTOL_DOMAIN_ID

# Every process of the run with its own identity (deploy/component.sh reads VTOL_SECURITY).
if [[ -n "$security_dir" ]]; then
  deploy/security/check_security.sh "$security_dir" plant sensing controller allocator identifier detector scenario recorder >/dev/null || exit 2
  VTOL_SECURITY=$(cd "$security_dir" && pwd)
  export VTOL_SECURITY
fi

sup_bin=$bin
# shellcheck source=deploy/supervise.sh
source deploy/supervise.sh
sup_load_policy "$supervision_file"
# shellcheck source=deploy/hil/partition.sh
source deploy/hil/partition.sh
[[ -z "$partition_file" ]] || hil_load "$partition_file" "$netem"
[[ -n "$partition_file" || -z "$netem" ]] || { echo "run.sh: --netem needs --partition (it shapes the link between its hosts)" >&2; exit 2; }
# Children first: a namespace is only gone once no process is left in it.
trap 'sup_stop_all; hil_down; exit 130' INT
trap 'sup_stop_all; hil_down; exit 143' TERM
trap 'sup_stop_all; hil_down' EXIT
[[ -z "$partition_file" ]] || hil_up "$out_root/$name/partition"

fly() {
  local run=$1
  local dir=$out_root/$name/$run
  rm -rf "$dir"
  mkdir -p "$dir/logs" "$dir/recording"
  local told=unaware with_identifier=no
  [[ "$run" == known ]] && told=known
  [[ "$run" == identified ]] && told=identified
  [[ "$run" == identified || ( "$run" == nominal && "$nominal_identified" == yes ) ]] && with_identifier=yes
  export KNOWLEDGE=$told IDENTIFIER=$with_identifier RUN_DIR=$dir
  echo "run.sh: $name ($run, $mode), domain $VTOL_DOMAIN_ID${VTOL_SECURITY:+ secured by $VTOL_SECURITY} -> $dir"

  sup_run_dir=$dir
  local c
  local components=(recorder allocator controller sensing)
  [[ "$with_identifier" == yes ]] && components+=(identifier)
  for c in "${components[@]}"; do sup_start "$c" "$c" "$c"; done
  for c in "${detector_ids[@]}"; do sup_start "detector:$c" "$c" detector "$c"; done
  sup_start scenario scenario scenario
  sleep 0.5   # the recorder and the components open their endpoints before step 0
  sup_start plant plant plant
  sup_watch_plant
  local plant_rc=$sup_plant_rc
  sup_wait_rest 20
  if [[ $plant_rc -ne 0 ]]; then
    echo "run.sh: plant exited $plant_rc; last lines of its log:" >&2
    tail -n 5 "$dir/logs/plant.log" >&2
  fi
  [[ -f "$dir/summary.json" ]] || { echo "run.sh: no summary.json written (see $dir/logs/scenario.log)" >&2; return 1; }
  python3 - "$dir/summary.json" "$name" "$run" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
keys = ["crashed", "max_attitude_error_deg", "altitude_loss_m", "max_cross_track_m", "final_position_error_m", "recovery_time_s"]
def fmt(v):
    return f"{v:.2f}" if isinstance(v, float) else str(v)
print(f"verdict: {sys.argv[2]} ({sys.argv[3]}): {'PASSED' if s.get('passed') else 'FAILED'}  " +
      "  ".join(f"{k}={fmt(s.get(k))}" for k in keys))
for r in s.get("restarts", []):
    gap = "open" if r["gap_s"] is None else f"{r['gap_s']:.3f} s"
    print(f"restart: {r['component']} died at {r['time_s']:.3f} s, {gap} without its {r['gap_of']}")
sys.exit(0 if s.get("passed") else 1)
PY
}

status=0
results=()
for run in "${runs[@]}"; do
  if fly "$run"; then
    results+=("$run passed")
  else
    results+=("$run FAILED")
    # Unaware is the comparison: the vehicle is expected not to cope.
    [[ "$run" == unaware ]] || status=1
  fi
done
summary_line="run.sh: $name: ${results[0]}"
for r in "${results[@]:1}"; do summary_line+=", $r"; done
[[ ${#runs[@]} -gt 1 ]] && summary_line+=" (every run meant to recover $([[ $status -eq 0 ]] && echo passed || echo 'did NOT pass'))"

# Figures: under the interpreter that has matplotlib (a plain Debian python3 does). The
# detection figure draws the thresholds of the detection file the detectors flew with.
plotter=python3
for candidate in /usr/bin/python3 python3; do
  if "$candidate" -c "import matplotlib, numpy, yaml" 2>/dev/null; then plotter=$candidate; break; fi
done
detection_file=${DETECTION_CONFIG:-$(sed -n 's/^detection_file=//p' <<<"$describe")}
"$plotter" tools/plot_scenario.py "$out_root/$name" --detection "$detection_file" ||
  echo "run.sh: plots not drawn (see message above)" >&2
echo "$summary_line"
exit $status
