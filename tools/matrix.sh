#!/usr/bin/env bash
# The coverage matrix: every single failure of the vehicle's 12 actuators, in hover and in
# cruise, flown in each knowledge mode with the in-process loop (build/bin/vtol-scenario-loop),
# one run per case, mode and seed, as independent jobs through GNU parallel.
#
#   tools/matrix.sh [--jobs N] [--modes known,unaware,identified,identified_nofb] [--wind]
#                   [--seeds N] [--filter REGEX] [--identification FILE] [--out DIR]
#                   [--sshloginfile F]
#
# Failures (tools/matrix.py): rotors lost (efficiency 0) and half lost (0.5); tilts and
# surfaces locked at two angles, 45 % of the travel from the phase's trim towards each stop.
# Modes: known (the allocator is told at the onset), unaware, identified (the identifier's
# report only, full sensor suite), identified_nofb (the same with
# config/sensing/no_actuator_feedback.yaml).
#   --jobs N          runs at a time per host (default 2)
#   --modes LIST      the modes to fly (default all four)
#   --wind            config/sim/gusty_hover.yaml's wind (in cruise across the track)
#   --seeds N         sensor and plant seeds: the repository's, then +1 .. +N-1 (default 1)
#   --filter REGEX    only the runs whose key CASE/MODE/seedI matches (Python regex), e.g.
#                     'hover_rotor_front_right_loss0/(known|identified)/'
#   --identification FILE  every run's identifier file instead of the scenarios' (an
#                     ablation, e.g. a copy of config/identification/tiltrotor.yaml with
#                     alarms.enabled false; relative to the repository)
#   --out DIR         default out/matrix; writes DIR/cases/ (generated scenario and sim
#                     files), DIR/runs/CASE/MODE/seedI/{summary.json,log.txt}, DIR/joblog.tsv,
#                     DIR/matrix.{md,json,csv,png}
#   --sshloginfile F  spread the runs over the hosts of F (GNU parallel's format; ':' is this
#                     host). Every host needs this checkout, built, at the same path; the
#                     case files go out with --basefile and each run's directory comes back.
# BUILD_DIR (default build/, relative to the repository) is the build tree whose
# bin/vtol-scenario-loop flies the runs; each run is started with nice -n MATRIX_NICE
# (default 10: a campaign shares the machine).
#
# A run that fails its bounds is a result, not an error; the script exits 0 once the report
# is written, 1 if a run left no summary.json, 2 on a usage error.
set -euo pipefail

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
jobs=2 modes=known,unaware,identified,identified_nofb wind="" seeds=1 filter="" identification="" out="$repo/out/matrix" sshloginfile=""
usage() { sed -n '2,/^set -euo/p' "${BASH_SOURCE[0]}" | sed '$d' | sed 's/^# \{0,1\}//'; }
die() { echo "matrix: $*" >&2; exit 2; }
while [[ $# -gt 0 ]]; do
  case $1 in
    --jobs|--modes|--seeds|--filter|--identification|--out|--sshloginfile)
      [[ $# -ge 2 ]] || die "$1 needs a value"
      printf -v "${1#--}" '%s' "$2"; shift 2 ;;
    --wind) wind=--wind; shift ;;
    -h|--help) usage; exit 0 ;;
    *) die "unknown argument '$1' (--help)" ;;
  esac
done
[[ $jobs =~ ^[1-9][0-9]*$ ]] || die "--jobs: not a positive number: '$jobs'"
[[ $seeds =~ ^[1-9][0-9]*$ ]] || die "--seeds: not a positive number: '$seeds'"
for m in ${modes//,/ }; do
  case $m in known|unaware|identified|identified_nofb) ;; *) die "--modes: unknown mode '$m'" ;; esac
done
[[ -z $sshloginfile || -f $sshloginfile ]] || die "--sshloginfile: no file '$sshloginfile'"
identification_flag=""
if [[ -n $identification ]]; then
  [[ -f $identification || -f $repo/$identification ]] || die "--identification: no file '$identification'"
  identification_flag="--identification $(cd "$repo" && realpath -m "$identification")"
fi
command -v parallel >/dev/null || die "GNU parallel is missing (tools/bootstrap.sh installs it)"
build_dir=$(cd "$repo" && realpath -m "${BUILD_DIR:-build}")
loop=$build_dir/bin/vtol-scenario-loop
[[ -x $loop ]] || die "no $loop: build it (cmake --build build --target vtol-scenario-loop)"
# The interpreter with numpy, matplotlib and yaml: Debian's, not a shim that may lack them.
python=${PYTHON:-$( [[ -x /usr/bin/python3 ]] && echo /usr/bin/python3 || echo python3 )}

mkdir -p "$out"
out=$(cd "$out" && pwd)
rm -rf "$out/cases" "$out/runs"
"$python" "$repo/tools/matrix.py" generate --out "$out" --modes "$modes" --seeds "$seeds" --filter "$filter" $wind \
  || exit 2

remote=()
if [[ -n $sshloginfile ]]; then
  remote=(--sshloginfile "$sshloginfile" --workdir "$repo" --basefile "$out/cases" --return "{4}" --cleanup)
fi
# One job: one vtol-scenario-loop run (scenario, knowledge, sensor file, run directory).
nice_cmd=(nice -n "${MATRIX_NICE:-10}")
parallel --will-cite --jobs "$jobs" --colsep '\t' --joblog "$out/joblog.tsv" --halt never "${remote[@]}" \
  "mkdir -p {4} && ${nice_cmd[*]} $loop {1} --knowledge {2} --sensors {3} $identification_flag --out {4} > {4}/log.txt 2>&1; test \$? -le 1" \
  :::: "$out/jobs.tsv" || true

"$python" "$repo/tools/matrix.py" report --out "$out"
missing=$(awk -F'\t' '{print $4 "/summary.json"}' "$out/jobs.tsv" | while read -r f; do [[ -f $f ]] || echo "$f"; done)
if [[ -n $missing ]]; then
  echo "matrix: runs without a summary (see their log.txt):" >&2
  echo "$missing" >&2
  exit 1
fi
