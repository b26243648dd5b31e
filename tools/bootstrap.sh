#!/usr/bin/env bash
# Installs every system dependency of the project from Debian packages. Idempotent: skips
# what is already installed, runs `apt-get update` only when something is missing, and
# fails with a clear message naming the package that cannot be had.
#
#   tools/bootstrap.sh          install what is missing
#   tools/bootstrap.sh --check  only report what is missing (exit 1 if anything is)
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  cyclonedds-dev cyclonedds-tools          # DDS C core, idlc, ddsperf
  coinor-libipopt-dev                      # Ipopt (pkg-config name ipopt)
  libgoogle-perftools-dev                  # tcmalloc for the processes that run Ipopt
  libdart-dev libdart-external-ikfast-dev  # DART 6 and the headers dart.hpp needs
  libeigen3-dev libyaml-cpp-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  clang libclang-rt-dev                    # the fuzz targets: clang and its libFuzzer/ASan/UBSan runtimes
  python3 python3-numpy python3-matplotlib # plots and reports
  python3-yaml parallel                    # tools/matrix.sh: case files, runs as GNU parallel jobs; plot thresholds
  iproute2                                 # network namespaces for HIL partition tests
  docker-compose                           # the compose file is checked by a test (no engine needed)
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "bootstrap: all ${#packages[@]} packages present"
  exit 0
fi
if [[ "${1:-}" == "--check" ]]; then
  echo "bootstrap: missing: ${missing[*]}"
  exit 1
fi

sudo_cmd=()
if [[ $(id -u) -ne 0 ]]; then
  command -v sudo >/dev/null || { echo "bootstrap: need root (or sudo) to install: ${missing[*]}" >&2; exit 1; }
  sudo_cmd=(sudo)
fi

echo "bootstrap: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq || { echo "bootstrap: apt-get update failed" >&2; exit 1; }
for p in "${missing[@]}"; do
  if ! apt-cache show "$p" >/dev/null 2>&1; then
    echo "bootstrap: package '$p' is not available from the configured Debian sources" >&2
    exit 1
  fi
done
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" \
  || { echo "bootstrap: apt-get install failed for: ${missing[*]}" >&2; exit 1; }
echo "bootstrap: done"
