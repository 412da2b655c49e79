#!/usr/bin/env bash
# The project's own test hosts on one machine (docs/hil.md): two network namespaces, "onboard"
# and "ground", joined by one veth pair on a private /30, each with its own loopback. Nothing
# is added outside the namespaces this script creates; everything is removed when it exits,
# whatever the exit (normal, failure, Ctrl-C, SIGTERM).
#
#   deploy/hosts/netns-hosts.sh run COMMAND [ARGS...]
#       creates the hosts, runs COMMAND in the caller's namespace with DESPIN_HOSTS_FILE set
#       to the rig file (below), removes the hosts, exits with COMMAND's status.
#   deploy/hosts/netns-hosts.sh check
#       exit 0 when ip netns is permitted here, else 77 (ctest SKIP_RETURN_CODE) with why.
#   deploy/hosts/netns-hosts.sh link down|up        (inside `run`: uses DESPIN_HOSTS_FILE)
#       takes the ground end of the veth down or up: the link outage of docs/hil.md.
#
# The rig file (read by `despin run --hosts FILE`) has one line per host:
#   host NAME netns=NS address=A fastdds=PROFILE cyclonedds=PROFILE
# PROFILE files are made here from deploy/dds/fastdds-lan.xml and cyclonedds-lan.xml, bound to
# the host's veth address only, with unicast discovery to the two addresses (no multicast).
# Addresses: DESPIN_HOSTS_NET (default 10.231.0) .1 onboard, .2 ground, /30.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
dds="$here/../dds"
net="${DESPIN_HOSTS_NET:-10.231.0}"
VETH_ONBOARD=dsp-onboard
VETH_GROUND=dsp-ground

usage() { sed -n '2,22p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//' >&2; exit 2; }

rig_field() {  # rig_field HOST KEY: a field of the rig file's host line
  local host=$1 key=$2
  : "${DESPIN_HOSTS_FILE:?not inside netns-hosts.sh run (DESPIN_HOSTS_FILE unset)}"
  awk -v h="$host" -v k="$key" '$1 == "host" && $2 == h {
      for (i = 3; i <= NF; i++) if (index($i, k "=") == 1) { print substr($i, length(k) + 2); exit } }' \
    "$DESPIN_HOSTS_FILE"
}

cmd_check() {
  [[ $(id -u) -eq 0 ]] || { echo "SKIP: ip netns needs root (CAP_SYS_ADMIN); running as uid $(id -u)" >&2; exit 77; }
  command -v ip >/dev/null || { echo "SKIP: no ip command (iproute2)" >&2; exit 77; }
  local probe="despin-probe-$$" err
  if ! err=$(ip netns add "$probe" 2>&1); then
    echo "SKIP: ip netns is not permitted here: $err" >&2
    exit 77
  fi
  ip netns del "$probe"
}

cmd_link() {
  case "${1:-}" in
    down | up) ip -n "$(rig_field ground netns)" link set "$VETH_GROUND" "$1" ;;
    *) usage ;;
  esac
}

# wait_running NS DEV: until DEV in NS is operationally up (IFF_RUNNING; ip link: state UP).
# A veth end is UP with carrier at once, but RUNNING only when the kernel's link watch has
# run, measured 0.15-0.85 s later; a Fast DDS 2.9 participant started meanwhile leaves the
# interface out and never sends or hears anything (docs/hil.md). COMMAND starts on running links.
wait_running() {
  local ns=$1 dev=$2 i state=""
  for ((i = 0; i < 100; i++)); do
    state=$(ip -n "$ns" -o link show dev "$dev" | grep -o 'state [A-Z]*' || true)
    [[ $state == "state UP" || $state == "state UNKNOWN" ]] && return 0
    sleep 0.05
  done
  echo "netns-hosts: $dev in $ns is not running after 5 s ($state)" >&2
  return 1
}

# Per-host profiles: the LAN templates with their placeholder addresses replaced.
write_profiles() {  # write_profiles DIR HOST SELF PEER
  local dir=$1 host=$2 self=$3 peer=$4
  sed -e "s/192\.168\.10\.11/$self/g" -e "s/192\.168\.10\.12/$peer/g" "$dds/fastdds-lan.xml" >"$dir/fastdds-$host.xml"
  sed -e "s/192\.168\.10\.11/$self/g" -e "s/192\.168\.10\.12/$peer/g" "$dds/cyclonedds-lan.xml" >"$dir/cyclonedds-$host.xml"
}

cmd_run() {
  [[ $# -gt 0 ]] || usage
  cmd_check
  local tag="despin-$$" work
  local ns_onboard="$tag-onboard" ns_ground="$tag-ground"
  work="$(mktemp -d "${TMPDIR:-/tmp}/despin-hosts.XXXXXX")"
  # Removal on every path. Processes still inside the two namespaces are ours (started by
  # COMMAND there): they are killed first, so the namespaces and the veth really go.
  teardown() {
    local ns pid
    trap - EXIT INT TERM
    for ns in "$ns_onboard" "$ns_ground"; do
      if [[ -e /run/netns/$ns ]]; then
        for pid in $(ip netns pids "$ns" 2>/dev/null); do kill -9 "$pid" 2>/dev/null || true; done
        ip netns del "$ns" 2>/dev/null || echo "netns-hosts: could not remove $ns" >&2
      fi
    done
    rm -rf "$work"
  }
  local child=""
  stop_child() { [[ -z $child ]] || { kill -TERM "$child" 2>/dev/null || true; wait "$child" 2>/dev/null || true; }; }
  trap 'rc=$?; teardown; exit $rc' EXIT
  trap 'stop_child; teardown; exit 130' INT
  trap 'stop_child; teardown; exit 143' TERM
  ip netns add "$ns_onboard"
  ip netns add "$ns_ground"
  # Both ends are created directly inside the namespaces: nothing appears in the caller's.
  ip link add "$VETH_ONBOARD" netns "$ns_onboard" type veth peer name "$VETH_GROUND" netns "$ns_ground"
  ip -n "$ns_onboard" addr add "$net.1/30" dev "$VETH_ONBOARD"
  ip -n "$ns_ground" addr add "$net.2/30" dev "$VETH_GROUND"
  local ns
  for ns in "$ns_onboard" "$ns_ground"; do ip -n "$ns" link set lo up; done
  ip -n "$ns_onboard" link set "$VETH_ONBOARD" up
  ip -n "$ns_ground" link set "$VETH_GROUND" up
  wait_running "$ns_onboard" "$VETH_ONBOARD"
  wait_running "$ns_ground" "$VETH_GROUND"
  write_profiles "$work" onboard "$net.1" "$net.2"
  write_profiles "$work" ground "$net.2" "$net.1"
  {
    echo "# despin rig made by deploy/hosts/netns-hosts.sh (pid $$); removed when it exits"
    echo "host onboard netns=$ns_onboard address=$net.1 fastdds=$work/fastdds-onboard.xml cyclonedds=$work/cyclonedds-onboard.xml"
    echo "host ground netns=$ns_ground address=$net.2 fastdds=$work/fastdds-ground.xml cyclonedds=$work/cyclonedds-ground.xml"
  } >"$work/hosts.rig"
  export DESPIN_HOSTS_FILE="$work/hosts.rig"
  # COMMAND runs as a background child that we wait for: a signal to this script runs its
  # trap at once (a foreground child would defer it), which stops COMMAND and removes the hosts.
  local rc=0
  "$@" &
  child=$!
  wait "$child" || rc=$?
  child=""
  exit $rc
}

case "${1:-}" in
  run) shift; cmd_run "$@" ;;
  check) cmd_check ;;
  link) shift; cmd_link "$@" ;;
  *) usage ;;
esac
