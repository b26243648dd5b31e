#!/usr/bin/env bash
# Starts one component of a run with the flags its scenario implies: the one place that says
# how each process of the stack is started. deploy/run.sh starts every component through it,
# and each service of deploy/docker-compose.yml does too, so the two cannot disagree.
#
#   deploy/component.sh COMPONENT
#
#   COMPONENT  recorder | allocator | controller | sensing | identifier | scenario | plant
#              | detector ID (one entry of the detection config's processes:)
#              | detectors (every entry, each its own process; ends when all have)
#              | detector-ids (prints them, one a line) | describe (prints what the run is)
#
# Environment:
#   SCENARIO          a name under config/scenarios/ or a scenario file (default hover_motor_loss)
#   KNOWLEDGE         what the scenario process tells the allocator: known, unaware or
#                     identified (default known; a scenario without failure flies nominal)
#   IDENTIFIER        yes: vtol-identifier flies and the plant waits for it (default: yes
#                     exactly when KNOWLEDGE is identified)
#   MODE              lockstep or realtime (default lockstep)
#   SENSORS           a sensor suite file in place of the scenario's
#   SOLVER            allocator solver override (ipopt, active_set, pinv, ...)
#   RUN_DIR           recording/ and summary.json go here (default out/NAME/KNOWLEDGE)
#   DETECTION_CONFIG  detector bank and its processes in place of the scenario's files.detection
#                     (default config/detection/tiltrotor.yaml)
#   VTOL_BIN          directory of the executables (default: found on PATH)
#   VTOL_PIN          1: pin the control chain to the last CPU, the rest to the others
#   VTOL_SCENARIO_DESCRIPTION  `describe`'s output for SCENARIO, when the caller has it
#                     (deploy/run.sh): saves loading the scenario at every start
#   VTOL_SECURITY     a directory made by deploy/security/make_security.sh: the component joins
#                     a DDS Security domain with its own identity (IDENTITY/cyclonedds.xml
#                     appended to CYCLONEDDS_URI, default config/dds/cyclonedds.xml); exit 2
#                     when the identity's files are missing
set -euo pipefail
cd "$(dirname "$0")/.."

die() { echo "component.sh: $*" >&2; exit 2; }
component=${1:?usage: deploy/component.sh COMPONENT (see the header of this file)}
exe() { if [[ -n "${VTOL_BIN:-}" ]]; then echo "$VTOL_BIN/$1"; else echo "$1"; fi; }

scenario=${SCENARIO:-hover_motor_loss}
scenario_file=$scenario
[[ -f "$scenario_file" ]] || scenario_file="config/scenarios/$scenario.yaml"
[[ -f "$scenario_file" ]] || die "no scenario '$scenario' (looked for $scenario_file)"
knowledge=${KNOWLEDGE:-known}
case "$knowledge" in known|unaware|identified) ;; *) die "KNOWLEDGE must be known, unaware or identified" ;; esac
mode=${MODE:-lockstep}
case "$mode" in lockstep|realtime) ;; *) die "MODE must be lockstep or realtime" ;; esac
# Paced on the wall clock nothing waits for lockstep-only inputs and nothing acknowledges.
host=()
[[ "$mode" == realtime ]] && host=(--no-lockstep)
# In lockstep the plant waits for ActuatorCommand k, which the allocator makes of the
# controller's WrenchSetpoint k, made of sensing's SensorData k: that command acknowledges
# all three, who then acknowledge only their first and the final step (each still takes part
# in the plant's discovery and its end).
chain=("${host[@]}")
[[ "$mode" == lockstep ]] && chain=(--acked-by-command)
identifier=${IDENTIFIER:-$([[ "$knowledge" == identified ]] && echo yes || echo no)}

# What the scenario is. deploy/run.sh hands its own reading down (VTOL_SCENARIO_DESCRIPTION):
# loading the scenario again took ~0.25 s of every (re)start, time a restarted allocator's
# plant flies on a held command.
if [[ -n "${VTOL_SCENARIO_DESCRIPTION:-}" ]]; then
  describe=$VTOL_SCENARIO_DESCRIPTION
else
  describe=$("$(exe vtol-scenario)" --scenario "$scenario_file" --describe) || exit 2
fi
field() { sed -n "s/^$1=//p" <<<"$describe"; }
detection_file=${DETECTION_CONFIG:-$(field detection_file)}
[[ -f "$detection_file" ]] || die "DETECTION_CONFIG: no file '$detection_file'"
name=$(field name)
sensors_file=${SENSORS:-$(field sensors_file)}
[[ -f "$sensors_file" ]] || die "SENSORS: no file '$sensors_file'"
vehicle_file=$(field vehicle_file)
run_label=$knowledge
[[ "$(field failure)" == yes ]] || run_label=nominal
run_dir=${RUN_DIR:-out/$name/$run_label}

# With VTOL_SECURITY: this process's identity (docs/DEPLOYMENT.md, "DDS Security").
secure_as() {
  [[ -n "${VTOL_SECURITY:-}" ]] || return 0
  local dir f
  dir=$(cd "$VTOL_SECURITY" 2>/dev/null && pwd) || die "VTOL_SECURITY: no directory '$VTOL_SECURITY' (make it with deploy/security/make_security.sh DIR)"
  for f in "$1/cyclonedds.xml" "$1/cert.pem" "$1/key.pem" "$1/permissions.p7s" governance.p7s ca/ca_cert.pem; do
    [[ -r "$dir/$f" ]] || die "VTOL_SECURITY: no $dir/$f for identity '$1' (deploy/security/make_security.sh $dir makes it)"
  done
  export VTOL_SECURITY=$dir CYCLONEDDS_URI="${CYCLONEDDS_URI:-file://$PWD/config/dds/cyclonedds.xml},file://$dir/$1/cyclonedds.xml"
}

detector_ids() { "$(exe vtol-detector)" --config "$detection_file" --list-processes | cut -d' ' -f1; }
join_ids() { local out="" id; for id in "$@"; do out+="${out:+,}$id"; done; echo "$out"; }

# VTOL_PIN=1 (deploy/run.sh --pin): the control chain, one step's serial path (plant,
# sensing, controller, allocator), on the last CPU, every other process on the others, so
# the detectors, the judge and the recorder do not preempt it (docs/BENCHMARKS.md: 13 %
# faster on the 2-core VM). Off by default: runs side by side (a test suite, a matrix)
# would stack their chains on one CPU.
if [[ "${VTOL_PIN:-0}" == 1 && "$component" != describe && "$component" != detector-ids ]] && command -v taskset >/dev/null; then
  cpus=$(nproc)
  if [[ $cpus -ge 2 ]]; then
    case "$component" in
      plant|sensing|controller|allocator) taskset -pc "$((cpus - 1))" $$ >/dev/null ;;
      *) taskset -pc "0-$((cpus - 2))" $$ >/dev/null ;;
    esac
  fi
fi
case "$component" in
  describe)
    echo "$describe"
    echo "run_dir=$run_dir"
    ;;
  recorder)
    secure_as recorder
    mkdir -p "$run_dir/recording"
    exec "$(exe vtol-topic)" record --all --until-final-step --out "$run_dir/recording"
    ;;
  allocator)
    secure_as allocator
    flags=("${chain[@]}")
    [[ -n "${SOLVER:-}" ]] && flags+=(--solver "$SOLVER")
    # Lockstep runs are deterministic: no wall-clock solve deadline either.
    [[ "$mode" == lockstep ]] && flags+=(--no-deadline)
    # The last command and fault set survive a restart in the run's state/, as the controller's progress.
    mkdir -p "$run_dir/state"
    exec "$(exe vtol-allocator)" --config "$(field allocation_file)" --vehicle "$vehicle_file" \
      --state "$run_dir/state/allocator_state.yaml" "${flags[@]}"
    ;;
  controller)
    secure_as controller
    # Mission progress survives a restart in the run's state/ (deploy/run.sh starts each run
    # with an empty directory; a file of a later plant time than the start is ignored).
    mkdir -p "$run_dir/state"
    exec "$(exe vtol-controller)" --mission "$scenario_file" --config "$(field controller_file)" --vehicle "$vehicle_file" \
      --allocation-feedback --mission-progress "$run_dir/state/controller_mission.yaml" "${chain[@]}"
    ;;
  sensing)
    secure_as sensing
    exec "$(exe vtol-sensing)" --config "$sensors_file" --vehicle "$vehicle_file" --expect-setpoints --expect-commands "${chain[@]}"
    ;;
  identifier)
    secure_as identifier
    # The reported fault set survives a restart in the run's state/, as the controller's progress.
    mkdir -p "$run_dir/state"
    exec "$(exe vtol-identifier)" --config "$(field identification_file)" --vehicle "$vehicle_file" \
      --controller "$(field controller_file)" --fault-state "$run_dir/state/identifier_faults.yaml" "${host[@]}"
    ;;
  detector)
    secure_as detector
    id=${2:?usage: deploy/component.sh detector ID}
    exec "$(exe vtol-detector)" --config "$detection_file" --process "$id" "${host[@]}"
    ;;
  detector-ids)
    detector_ids
    ;;
  detectors)
    secure_as detector
    mapfile -t ids < <(detector_ids)
    pids=()
    trap 'kill "${pids[@]}" 2>/dev/null || true' INT TERM
    for id in "${ids[@]}"; do
      "$(exe vtol-detector)" --config "$detection_file" --process "$id" "${host[@]}" &
      pids+=($!)
    done
    status=0
    for p in "${pids[@]}"; do wait "$p" || status=1; done
    exit $status
    ;;
  scenario)
    secure_as scenario
    mkdir -p "$run_dir"
    told=$knowledge
    [[ "$run_label" == nominal ]] && told=unaware
    exec "$(exe vtol-scenario)" --scenario "$scenario_file" --knowledge "$told" --summary "$run_dir/summary.json" "${host[@]}"
    ;;
  plant)
    secure_as plant
    flags=(--mode "$mode")
    if [[ "$mode" == lockstep ]]; then
      lockstep=sensing,controller,allocator,scenario
      [[ "$identifier" == yes ]] && lockstep+=,identifier
      mapfile -t ids < <(detector_ids)
      # The detectors are observers: waited for at every step while they live, dropped if one dies.
      observers=$(join_ids "${ids[@]}")
      flags+=(--lockstep "$lockstep" --lockstep-observers "${observers:-none}")
    fi
    # The recorder's and the judge's readers are matched before step 0 (sensing, scenario, recorder).
    exec "$(exe vtol-plant)" --scenario "$(field sim_file)" --vehicle "$vehicle_file" --plant "$(field plant_file)" \
      --duration "$(field duration_s)" --wait-readers 3 "${flags[@]}"
    ;;
  *) die "unknown component '$component'" ;;
esac
