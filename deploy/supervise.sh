# The supervisor of deploy/run.sh (sourced, not run): starts each component of a run
# through deploy/component.sh, restarts one that dies as its policy says
# (config/deploy/supervision.yaml, read by vtol-supervision), logs every death and restart to
# stderr and to logs/supervision.log, and stops every child on Ctrl-C, SIGTERM or at the end
# of the run, so nothing is left running.
#
#   sup_load_policy FILE               the restart policy (exit 2 on a bad file)
#   sup_start KEY LOG_NAME ARGS...     starts `deploy/component.sh ARGS`; KEY names it
#                                      (plant, allocator, detector:ID, ...)
#   sup_watch_plant                    supervises until the plant exits; sets sup_plant_rc
#   sup_wait_rest SECONDS              gives the others that long to end, then stops them
#   sup_stop_all                       SIGTERM to every child, SIGKILL after 5 s
#
# Variables of the caller: sup_bin (executables), sup_run_dir (logs/ goes under it), and
# sup_exec_on[COMPONENT] (optional): the command a component's start is prefixed with, to run
# it on another host (deploy/hil/partition.sh: `ip netns exec NS env CYCLONEDDS_URI=...`).

declare -A sup_restart=() sup_max=() sup_backoff=()   # policy by component
declare -A sup_key_of=()                             # live pid -> key
declare -A sup_exec_on=()                            # component -> command prefix (a partition's host)
declare -A sup_args=() sup_log=() sup_count=()       # key -> component.sh arguments, log name, restarts
declare -A sup_due=()                                # key -> when its restart is due (epoch us), after its back-off
sup_plant_rc=0

sup_load_policy() {
  local text line c r m b
  text=$("$sup_bin/vtol-supervision" --config "$1") || exit 2
  while read -r c r m b; do
    sup_restart[$c]=$r sup_max[$c]=$m sup_backoff[$c]=$b
  done <<<"$text"
}

sup_note() {
  local line
  line="supervision: $(date -u +%H:%M:%S.%N | cut -c1-12) $*"
  echo "run.sh: $line" >&2
  [[ -n "${sup_run_dir:-}" ]] && echo "$line" >>"$sup_run_dir/logs/supervision.log"
  return 0
}

# Starts (or restarts) KEY. The scenario's stdout (the progress lines) also goes to ours.
sup_launch() {
  local key=$1 log=$sup_run_dir/logs/${sup_log[$1]} on
  on=${sup_exec_on[$(sup_policy_of "$key")]:-}   # execs the component: $! stays its pid
  # shellcheck disable=SC2086
  if [[ $key == scenario ]]; then
    $on deploy/component.sh ${sup_args[$key]} 2>>"$log.log" > >(tee -a "$log.out") &
  else
    $on deploy/component.sh ${sup_args[$key]} >>"$log.out" 2>>"$log.log" &
  fi
  sup_key_of[$!]=$key
}

sup_start() {
  local key=$1 log=$2
  shift 2
  sup_args[$key]="$*" sup_log[$key]=$log sup_count[$key]=0
  sup_launch "$key"
}

sup_policy_of() { [[ $1 == detector:* ]] && echo detector || echo "$1"; }

sup_describe_exit() {
  local rc=$1
  if [[ $rc -gt 128 ]]; then echo "killed by signal $((rc - 128))"; else echo "exited $rc"; fi
}

# A child ended while the plant flies: restart it if its policy says so.
sup_on_exit() {
  local key=$1 rc=$2 policy n wait_s
  policy=$(sup_policy_of "$key")
  if [[ $rc -eq 0 ]]; then
    sup_note "$key $(sup_describe_exit "$rc") (clean: not restarted)"
    return
  fi
  n=$((sup_count[$key] + 1))
  if [[ ${sup_restart[$policy]:-never} != on-failure ]]; then
    sup_note "$key died ($(sup_describe_exit "$rc")); policy never: not restarted"
    return
  fi
  if [[ $n -gt ${sup_max[$policy]} ]]; then
    sup_note "$key died ($(sup_describe_exit "$rc")); ${sup_max[$policy]} restart(s) used: not restarted"
    return
  fi
  wait_s=0.000
  [[ ${sup_backoff[$policy]} == 0.000 ]] || wait_s=$(awk -v b="${sup_backoff[$policy]}" -v n="$n" 'BEGIN { printf "%.3f", b * 2 ^ (n - 1) }')
  sup_note "$key died ($(sup_describe_exit "$rc")); restart $n of ${sup_max[$policy]} in $wait_s s"
  sup_count[$key]=$n
  # Due after its back-off; the others are watched meanwhile (sup_watch_plant).
  sup_due[$key]=$(($(sup_now_us) + $(awk -v w="$wait_s" 'BEGIN { printf "%d", w * 1e6 }')))
  sup_restart_due
}

# Wall time in microseconds (EPOCHREALTIME's separator follows the locale).
sup_now_us() { echo "${EPOCHREALTIME/[.,]/}"; }

# Relaunches every component whose back-off has passed.
sup_restart_due() {
  local key now
  now=$(sup_now_us)
  for key in "${!sup_due[@]}"; do
    [[ $now -ge ${sup_due[$key]} ]] || continue
    unset "sup_due[$key]"
    echo "--- run.sh supervision: restart ${sup_count[$key]} ---" >>"$sup_run_dir/logs/${sup_log[$key]}.log"
    sup_launch "$key"
    sup_note "$key restarted (pid $!)"
  done
}

# Polls every child each 20 ms instead of `wait -n`: bash's `wait -n` reports one of the
# children that die together (a group killed at once, two crashing on the same input) and
# drops the rest, which were then never restarted nor logged (10 detectors killed at once:
# 1 restarted), and one that died while a restart was handled was lost the same way;
# `wait PID` still has each one's status. A back-off delays that component alone. The tick
# is a `read -t` on a pipe that never has data: a sleep without a fork.
sup_watch_plant() {
  local p rc key tick
  exec {tick}<> <(:)
  while [[ ${#sup_key_of[@]} -gt 0 || ${#sup_due[@]} -gt 0 ]]; do
    read -r -t 0.02 -u "$tick" _ || true
    [[ ${#sup_due[@]} -eq 0 ]] || sup_restart_due
    for p in "${!sup_key_of[@]}"; do
      kill -0 "$p" 2>/dev/null && continue  # running (or not yet reaped: the next tick)
      rc=0
      wait "$p" 2>/dev/null || rc=$?
      key=${sup_key_of[$p]}
      unset "sup_key_of[$p]"
      if [[ $key == plant ]]; then
        sup_plant_rc=$rc
        for key in "${!sup_due[@]}"; do sup_note "$key not restarted: the plant has ended"; done
        sup_due=()
        exec {tick}<&-
        return
      fi
      sup_on_exit "$key" "$rc"
    done
  done
  exec {tick}<&-
}

# Every component stops on the plant's final step; give them time, then insist.
sup_wait_rest() {
  local deadline=$((SECONDS + $1)) p
  for p in "${!sup_key_of[@]}"; do
    while kill -0 "$p" 2>/dev/null && [[ $SECONDS -lt $deadline ]]; do sleep 0.2; done
    if kill -0 "$p" 2>/dev/null; then
      sup_note "${sup_key_of[$p]} still running after the plant's end: stopped"
      kill "$p" 2>/dev/null || true
    fi
    wait "$p" 2>/dev/null || true
    unset "sup_key_of[$p]"
  done
}

sup_stop_all() {
  local p deadline=$((SECONDS + 5))
  [[ ${#sup_key_of[@]} -gt 0 ]] || return 0
  for p in "${!sup_key_of[@]}"; do kill "$p" 2>/dev/null || true; done
  for p in "${!sup_key_of[@]}"; do
    while kill -0 "$p" 2>/dev/null && [[ $SECONDS -lt $deadline ]]; do sleep 0.1; done
    kill -9 "$p" 2>/dev/null || true
    wait "$p" 2>/dev/null || true
  done
  sup_key_of=()
}
