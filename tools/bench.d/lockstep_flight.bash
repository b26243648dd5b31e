# Shared by the loop and security suites (sourced from the repository root, after the suite
# chose its VTOL_DOMAIN_ID; not a suite itself: bench.sh runs *.sh). Sets what both start
# with: $build and $bin, $scenario (BENCH_SCENARIO, a name under config/scenarios/), the
# transport config, and $out, a scratch directory removed on exit.
build=${BUILD_DIR:-build}
# shellcheck disable=SC2034  # the suites use it
bin=$build/bin
scenario=${BENCH_SCENARIO:-hover_nominal}
export CYCLONEDDS_URI=${CYCLONEDDS_URI:-file://$PWD/config/dds/cyclonedds.xml}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

ratio() { python3 -c "import sys; print(f'{float(sys.argv[1]) / float(sys.argv[2]):.3f}')" "$1" "$2"; }
seconds_since() { python3 -c "import sys, time; print(time.time() - float(sys.argv[1]))" "$1"; }

# Flies the scenario in lockstep with deploy/run.sh (extra run.sh flags after DIR); prints the
# plant's flight wall time (step 0 to the final step) and the whole job's.
fly_lockstep() {
  local dir=$1
  shift
  local t0
  t0=$(date +%s.%N)
  BUILD_DIR=$build deploy/run.sh "$scenario" --out "$dir" "$@" >"$dir.log" 2>&1 || true
  local job_s
  job_s=$(seconds_since "$t0")
  local flight_s
  flight_s=$(cat "$dir"/*/*/logs/plant.log 2>/dev/null | sed -n 's/.*final step [0-9]* at [0-9.]* s after \([0-9.]*\) s wall clock.*/\1/p' | tail -n 1)
  [[ -n "$flight_s" ]] || { echo "bench: the lockstep flight in $dir did not finish (see $dir.log)" >&2; exit 1; }
  echo "$flight_s $job_s"
}
