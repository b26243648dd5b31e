#!/usr/bin/env bash
# Makes (or removes) two network namespaces joined by a point-to-point link, standing in for
# the two hosts of a partition map (deploy/hil/two_hosts.yaml): namespace PREFIX-HOST holds the
# host's address from the map. Needs root. Only addresses inside the namespaces this script
# creates are used.
#
#   deploy/hil/netns_hosts.sh up MAP PREFIX [NETEM...]   e.g. up deploy/hil/two_hosts.yaml vh1 loss 5% delay 20ms
#   deploy/hil/netns_hosts.sh down MAP PREFIX
#
# The link is a veth pair. NETEM (tc netem arguments) shapes both of its ends, so each
# direction has the loss and the one-way delay given. A kernel without sch_netem (as on the
# machines of docs/DEPLOYMENT.md) gets deploy/hil/link_emulator.py instead: two TUN devices
# and a process between them that drops and delays, for `loss N%` and `delay Nms` only.
# PREFIX is at most 10 characters (the link's ends are PREFIX0, PREFIX1: 15 at most).
set -euo pipefail
usage="usage: netns_hosts.sh up|down MAP PREFIX [netem args]"
cmd=${1:?$usage}
map=${2:?$usage}
prefix=${3:?$usage}
shift 3
[[ ${#prefix} -le 10 ]] || { echo "netns_hosts: prefix '$prefix' is longer than 10 characters" >&2; exit 2; }
here=$(cd "$(dirname "$0")" && pwd)
bin=${VTOL_BIN:-$here/../../build/bin}
mapfile -t hosts < <("$bin/vtol-partition" --config "$map" | sed -n 's/^host //p')
[[ ${#hosts[@]} -eq 2 ]] || { echo "netns_hosts: $map: field 'hosts': one link joins exactly two hosts, got ${#hosts[@]}" >&2; exit 2; }
name=("${hosts[0]%% *}" "${hosts[1]%% *}")
addr=("${hosts[0]##* }" "${hosts[1]##* }")
emulator_pid=/run/vtol-hil-$prefix.pid

# The emulator's two numbers from netem arguments: "LOSS_PERCENT DELAY_MS", or exit 2.
emulated() {
  local loss=0 delay=0
  while [[ $# -gt 0 ]]; do
    case "$1 ${2:-}" in
      loss\ *%) loss=${2%\%} ;;
      delay\ *ms) delay=${2%ms} ;;
      *) echo "netns_hosts: this kernel has no tc netem, and its stand-in emulates only 'loss N%' and 'delay Nms', not '$*'" >&2; exit 2 ;;
    esac
    shift 2
  done
  echo "$loss $delay"
}

# Puts end I of the link (PREFIX$I, in this namespace) on host I.
place() {
  local i=$1 ns="$prefix-${name[$1]}"
  ip link set "${prefix}$i" netns "$ns"
  # A point-to-point address: the peer is reachable whatever subnet the map's addresses are in.
  ip -n "$ns" addr add "${addr[$i]}" peer "${addr[$((1 - i))]}" dev "${prefix}$i"
  ip -n "$ns" link set "${prefix}$i" up
}

case "$cmd" in
  up)
    for n in "${name[@]}"; do
      ip netns add "$prefix-$n"
      ip -n "$prefix-$n" link set lo up   # participant creation fails without it
    done
    # Whether this kernel has netem: tried on the first host's loopback, then removed.
    if [[ $# -eq 0 ]] || ip netns exec "$prefix-${name[0]}" tc qdisc add dev lo root netem delay 0ms 2>/dev/null; then
      [[ $# -eq 0 ]] || ip netns exec "$prefix-${name[0]}" tc qdisc del dev lo root
      ip link add "${prefix}0" type veth peer name "${prefix}1"
      for i in 0 1; do
        place $i
        [[ $# -eq 0 ]] || ip netns exec "$prefix-${name[$i]}" tc qdisc add dev "${prefix}$i" root netem "$@"
      done
      exit 0
    fi
    read -r loss delay < <(emulated "$@") || exit 2
    python3 "$here/link_emulator.py" "$prefix" "$loss" "$delay" 1 >"$emulator_pid.out" &
    echo $! >"$emulator_pid"
    for _ in $(seq 100); do grep -q ready "$emulator_pid.out" && break; sleep 0.1; done
    grep -q ready "$emulator_pid.out" || { echo "netns_hosts: the link emulator did not start" >&2; exit 1; }
    place 0
    place 1
    echo "netns_hosts: no tc netem in this kernel: link emulated in user space (loss $loss %, delay $delay ms each way)" >&2
    ;;
  down)
    if [[ -f "$emulator_pid" ]]; then
      pid=$(cat "$emulator_pid")
      kill "$pid" 2>/dev/null || true
      while kill -0 "$pid" 2>/dev/null; do sleep 0.05; done   # its TUN devices go with it
      rm -f "$emulator_pid" "$emulator_pid.out"
    fi
    for n in "${name[@]}"; do ip netns del "$prefix-$n" 2>/dev/null || true; done
    ip link del "${prefix}0" 2>/dev/null || true   # an `up` that failed before moving it
    ;;
  *) echo "netns_hosts: unknown command $cmd" >&2; exit 2 ;;
esac
