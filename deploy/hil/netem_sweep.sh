#!/usr/bin/env bash
# Flies hover_motor_loss (identified unless --knowledge says otherwise; realtime) across the
# partition once per link given,
# and prints one line per run: the link, the verdict and the load average around it (a
# realtime run's verdict depends on the machine's load as much as on the link).
#
#   deploy/hil/netem_sweep.sh [--out DIR] [--knowledge K] LINK...   LINK: one-host | ideal | LOSS%,DELAYms
#   e.g. deploy/hil/netem_sweep.sh one-host ideal 5%,20ms 10%,20ms 5%,100ms
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${TMPDIR:-/tmp}/vtol-netem-sweep
knowledge=identified
[[ "${1:-}" == --out ]] && { out=$2; shift 2; }
[[ "${1:-}" == --knowledge ]] && { knowledge=$2; shift 2; }
printf "%-10s %-7s %-8s %-10s %-9s %-8s %s\n" link verdict crashed att_deg recovery wall_s "load average before / after"
for link in "$@"; do
  args=(--partition deploy/hil/two_hosts.yaml)
  case "$link" in
    one-host) args=() ;;
    ideal) ;;
    *%,*ms) args+=(--netem "loss ${link%%,*} delay ${link##*,}") ;;
    *) echo "netem_sweep: a link is one-host, ideal or LOSS%,DELAYms, not '$link'" >&2; exit 2 ;;
  esac
  dir=$out/${link//[%,]/_}
  mkdir -p "$out"
  before=$(cut -d' ' -f1-3 /proc/loadavg)
  start=$SECONDS
  deploy/run.sh hover_motor_loss --knowledge "$knowledge" --realtime "${args[@]}" --out "$dir" >"$dir.log" 2>&1 || true
  after=$(cut -d' ' -f1-3 /proc/loadavg)
  python3 - "$dir/hover_motor_loss/$knowledge/summary.json" "$link" "$((SECONDS - start))" "$before" "$after" <<'PY'
import json, sys
path, link, wall, before, after = sys.argv[1:]
try:
    s = json.load(open(path))
except OSError:
    s = {}
fmt = lambda v: f"{v:.2f}" if isinstance(v, float) else str(v)
verdict = "no-run" if not s else ("passed" if s.get("passed") else "FAILED")
print(f"{link:<10} {verdict:<7} {fmt(s.get('crashed')):<8} {fmt(s.get('max_attitude_error_deg')):<10} "
      f"{fmt(s.get('recovery_time_s')):<9} {wall:<8} {before} / {after}")
PY
done
