#!/usr/bin/env bash
# Runs every benchmark suite and prints one table, each figure beside its baseline measured
# in the same run, with their ratio. Suites are the scripts in tools/bench.d/, each printing
# rows `name<TAB>value<TAB>unit<TAB>baseline_name<TAB>baseline_value`.
#
#   tools/bench.sh [--json FILE] [SUITE...]     e.g. tools/bench.sh allocation detection
# Environment: BUILD_DIR (default build). Builds first if needed.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
json_out=""
suites=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --json) json_out=${2:?--json needs a FILE}; shift 2 ;;
    -h|--help) sed -n '2,8p' "$0"; exit 0 ;;
    *) suites+=("$1"); shift ;;
  esac
done
export BUILD_DIR=${BUILD_DIR:-build}
if [[ ! -d "$BUILD_DIR" ]]; then
  tools/bootstrap.sh
  cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release
fi
cmake --build "$BUILD_DIR" -j "$(nproc)" >/dev/null

if [[ ${#suites[@]} -eq 0 ]]; then
  for f in tools/bench.d/*.sh; do suites+=("$(basename "$f" .sh)"); done
fi
rows=$(mktemp)
trap 'rm -f "$rows"' EXIT
status=0
for s in "${suites[@]}"; do
  script="tools/bench.d/$s.sh"
  [[ -f "$script" ]] || { echo "bench: no suite '$s' ($script)" >&2; exit 2; }
  echo "bench: running $s ..." >&2
  if ! bash "$script" >>"$rows"; then
    echo "bench: suite $s failed" >&2
    status=1
  fi
done

python3 - "$rows" "$json_out" <<'PY'
import json, sys
rows = []
for line in open(sys.argv[1]):
    parts = line.rstrip("\n").split("\t")
    if len(parts) != 5:
        continue
    name, value, unit, base, base_value = parts
    def num(x):
        try:
            return float(x)
        except ValueError:
            return None
    rows.append({"name": name, "value": num(value), "unit": unit, "baseline": base, "baseline_value": num(base_value)})
w = max([len(r["name"]) for r in rows] + [4])
wb = max([len(r["baseline"]) for r in rows] + [8])
print(f"{'name':<{w}}  {'value':>12} {'unit':<6} {'baseline':<{wb}}  {'baseline':>12}  {'ratio':>7}")
for r in rows:
    v, b = r["value"], r["baseline_value"]
    ratio = f"{v / b:7.2f}" if v is not None and b not in (None, 0) else "      -"
    vs = f"{v:12.4g}" if v is not None else f"{'-':>12}"
    bs = f"{b:12.4g}" if b is not None else f"{'-':>12}"
    print(f"{r['name']:<{w}}  {vs} {r['unit']:<6} {r['baseline']:<{wb}}  {bs}  {ratio}")
if sys.argv[2]:
    with open(sys.argv[2], "w") as f:
        json.dump(rows, f, indent=1)
PY
exit $status
