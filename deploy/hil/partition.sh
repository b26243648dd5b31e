# deploy/run.sh's hardware-in-the-loop partition (sourced, not run): the hosts of a partition
# map become network namespaces on this machine joined by one veth pair
# (deploy/hil/netns_hosts.sh), each with its Cyclone DDS config for unicast peers on that
# link (deploy/hil/make_cyclone_config.sh), and the supervisor starts each component inside
# its host's namespace (sup_exec_on, deploy/supervise.sh). Files, recordings and the summary
# are where a one-host run puts them: a network namespace shares this machine's filesystem.
#
#   hil_load MAP NETEM   checks the map (vtol-partition) and that we may make namespaces; exit 2 if not
#   hil_up DIR           makes the hosts, writes DIR/cyclonedds-HOST.xml, points each component at its host
#   hil_down             removes the namespaces (after the supervisor has stopped every child)
#
# Variables of the caller: sup_bin (executables).

hil_map="" hil_netem="" hil_prefix=""
declare -a hil_hosts=() hil_components=()   # "NAME ADDRESS", "COMPONENT HOST"

hil_load() {
  local text
  hil_map=$1 hil_netem=$2
  text=$("$sup_bin/vtol-partition" --config "$hil_map") || exit 2
  mapfile -t hil_hosts < <(sed -n 's/^host //p' <<<"$text")
  mapfile -t hil_components < <(sed -n 's/^component //p' <<<"$text")
  if [[ ${#hil_hosts[@]} -ne 2 ]]; then
    echo "run.sh: $hil_map: field 'hosts': on one machine a veth pair joins exactly two hosts, got ${#hil_hosts[@]}" >&2
    exit 2
  fi
  [[ $(id -u) -eq 0 ]] || { echo "run.sh: --partition makes network namespaces: run as root" >&2; exit 2; }
}

hil_up() {
  local dir=$1 h c host ns
  mkdir -p "$dir"
  # Short (interface names are 15 characters at most) and one per run.sh: parallel runs never share a link.
  hil_prefix="vr$(($$ % 100000))"
  # shellcheck disable=SC2086
  VTOL_BIN=$sup_bin deploy/hil/netns_hosts.sh up "$hil_map" "$hil_prefix" $hil_netem \
    || { echo "run.sh: could not make the hosts of $hil_map (netem '$hil_netem')" >&2; exit 2; }
  for h in "${hil_hosts[@]}"; do
    host=${h%% *}
    VTOL_BIN=$sup_bin deploy/hil/make_cyclone_config.sh "$hil_map" "$host" >"$dir/cyclonedds-$host.xml" || exit 2
    echo "run.sh: host $host (${h##* }) is netns $hil_prefix-$host, Cyclone config $dir/cyclonedds-$host.xml${hil_netem:+, link netem $hil_netem}"
  done
  for c in "${hil_components[@]}"; do
    host=${c##* } ns="$hil_prefix-${c##* }"
    # `ip netns exec` and env both exec: the supervisor's pid is the component's.
    sup_exec_on[${c%% *}]="ip netns exec $ns env CYCLONEDDS_URI=file://$(cd "$dir" && pwd)/cyclonedds-$host.xml"
  done
}

hil_down() {
  [[ -n "$hil_prefix" ]] || return 0
  VTOL_BIN=$sup_bin deploy/hil/netns_hosts.sh down "$hil_map" "$hil_prefix"
  hil_prefix=""
}
