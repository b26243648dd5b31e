#!/usr/bin/env bash
# The test command: installs dependencies if needed, configures, builds, runs every test,
# then the bounded fuzz run (docs/DEPLOYMENT.md "Fuzzing").
#
#   tools/test.sh                     everything: the suites, then the fuzz targets
#   tools/test.sh [ctest args...]     the suites only, e.g. tools/test.sh -L allocation
#   tools/test.sh -L fuzz             the fuzz targets only
# Environment: BUILD_DIR (default build), FUZZ_BUILD_DIR (default build-fuzz), JOBS
# (default: number of cores), VTOL_FUZZ_SECONDS (fuzzing per target, default 5).
#
# The fuzz targets need clang and its libFuzzer runtime (tools/bootstrap.sh installs both);
# without them this fails, it never skips. Their build is a second, small build tree:
# only the libraries the targets link, instrumented with ASan and UBSan.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
build_dir=${BUILD_DIR:-build}
fuzz_build_dir=${FUZZ_BUILD_DIR:-build-fuzz}
jobs=${JOBS:-$(nproc)}

suites=1
fuzz=1
if [[ $# -gt 0 ]]; then
  if [[ "$*" == "-L fuzz" ]]; then suites=0; else fuzz=0; fi
fi

tools/bootstrap.sh

if [[ $suites -eq 1 ]]; then
  cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release
  cmake --build "$build_dir" -j "$jobs"
  (cd "$build_dir" && ctest --output-on-failure -j "$jobs" "$@")
fi

if [[ $fuzz -eq 1 ]]; then
  for c in clang clang++; do
    command -v "$c" >/dev/null || { echo "test.sh: $c not found: the fuzz tests cannot run (tools/bootstrap.sh installs it)" >&2; exit 1; }
  done
  start=$(date +%s)
  cmake -S . -B "$fuzz_build_dir" -DVTOL_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DVTOL_FUZZ_SECONDS="${VTOL_FUZZ_SECONDS:-5}"
  cmake --build "$fuzz_build_dir" --target vtol_fuzz_targets -j "$jobs"
  echo "test.sh: fuzz build took $(( $(date +%s) - start )) s"
  (cd "$fuzz_build_dir" && ctest --output-on-failure -j "$jobs" -L fuzz)
fi
