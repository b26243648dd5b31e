#!/usr/bin/env bash
# Makes (or removes) two network namespaces joined by a veth pair, standing in for the two
# hosts of a partition map (deploy/hil/two_hosts.yaml): namespace PREFIX-HOST holds the
# host's address from the map, optionally behind a lossy, delayed link (tc netem on both
# ends, so each direction has the loss and the one-way delay given). Needs root. Only
# addresses inside the namespaces this script creates are used.
#
#   deploy/hil/netns_hosts.sh up MAP PREFIX [NETEM...]   e.g. up deploy/hil/two_hosts.yaml vh1 delay 20ms loss 5%
#   deploy/hil/netns_hosts.sh down MAP PREFIX
#
# PREFIX is at most 10 characters (the veth ends are PREFIX0, PREFIX1: 15 at most).
set -euo pipefail
usage="usage: netns_hosts.sh up|down MAP PREFIX [netem args]"
cmd=${1:?$usage}
map=${2:?$usage}
prefix=${3:?$usage}
shift 3
[[ ${#prefix} -le 10 ]] || { echo "netns_hosts: prefix '$prefix' is longer than 10 characters" >&2; exit 2; }
bin=${VTOL_BIN:-$(cd "$(dirname "$0")/../.." && pwd)/build/bin}
mapfile -t hosts < <("$bin/vtol-partition" --config "$map" | sed -n 's/^host //p')
[[ ${#hosts[@]} -eq 2 ]] || { echo "netns_hosts: $map: field 'hosts': one veth pair joins exactly two hosts, got ${#hosts[@]}" >&2; exit 2; }
name=("${hosts[0]%% *}" "${hosts[1]%% *}")
addr=("${hosts[0]##* }" "${hosts[1]##* }")
case "$cmd" in
  up)
    ip link add "${prefix}0" type veth peer name "${prefix}1"
    for i in 0 1; do
      ns="$prefix-${name[$i]}"
      ip netns add "$ns"
      ip link set "${prefix}$i" netns "$ns"
      ip -n "$ns" link set lo up   # participant creation fails without it
      # A point-to-point address: the peer is reachable whatever subnet the map's addresses are in.
      ip -n "$ns" addr add "${addr[$i]}" peer "${addr[$((1 - i))]}" dev "${prefix}$i"
      ip -n "$ns" link set "${prefix}$i" up
      if [[ $# -gt 0 ]]; then
        ip netns exec "$ns" tc qdisc add dev "${prefix}$i" root netem "$@" \
          || { echo "netns_hosts: tc netem $* refused (kernel without sch_netem, or bad arguments)" >&2; exit 1; }
      fi
    done
    ;;
  down)
    for n in "${name[@]}"; do ip netns del "$prefix-$n" 2>/dev/null || true; done
    ip link del "${prefix}0" 2>/dev/null || true   # an `up` that failed before moving it
    ;;
  *) echo "netns_hosts: unknown command $cmd" >&2; exit 2 ;;
esac
