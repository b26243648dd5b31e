#!/usr/bin/env bash
# Makes (or removes) two network namespaces joined by a veth pair, standing in for the two
# hosts of deploy/hil/two_hosts.yaml, optionally with a lossy, delayed link (tc netem).
# Needs root. Only addresses inside the namespaces this script creates are used.
#
#   deploy/hil/netns_hosts.sh up PREFIX [NETEM...]   e.g. up vtolhil delay 2ms loss 1%
#   deploy/hil/netns_hosts.sh down PREFIX
set -euo pipefail
cmd=${1:?usage: netns_hosts.sh up|down PREFIX [netem args]}
prefix=${2:?usage: netns_hosts.sh up|down PREFIX [netem args]}
shift 2
sim="${prefix}-sim"
flight="${prefix}-flight"
case "$cmd" in
  up)
    ip netns add "$sim"
    ip netns add "$flight"
    ip link add "${prefix}a" type veth peer name "${prefix}b"
    ip link set "${prefix}a" netns "$sim"
    ip link set "${prefix}b" netns "$flight"
    ip -n "$sim" addr add 10.77.0.1/24 dev "${prefix}a"
    ip -n "$flight" addr add 10.77.0.2/24 dev "${prefix}b"
    for ns in "$sim" "$flight"; do
      ip -n "$ns" link set lo up   # participant creation fails without it
    done
    ip -n "$sim" link set "${prefix}a" up
    ip -n "$flight" link set "${prefix}b" up
    if [[ $# -gt 0 ]]; then
      ip netns exec "$sim" tc qdisc add dev "${prefix}a" root netem "$@" \
        || { echo "netns_hosts: tc netem unavailable on this kernel (link left ideal)" >&2; exit 1; }
    fi
    ;;
  down)
    ip netns del "$sim" 2>/dev/null || true
    ip netns del "$flight" 2>/dev/null || true
    ;;
  *) echo "netns_hosts: unknown command $cmd" >&2; exit 2 ;;
esac
