# Helpers of the two-host tests (sourced after lib.sh): the test runs inside the rig of
# deploy/hosts/netns-hosts.sh, which it enters by re-executing itself (first line of the test:
# `in_rig "$@"`). Where ip netns is not permitted, netns-hosts.sh exits 77: ctest reports the
# test as skipped (SKIP_RETURN_CODE 77) with the reason on stderr; it never passes silently.
HOSTS="$SRC/deploy/hosts/netns-hosts.sh"

in_rig() {
  if [[ -z "${DESPIN_HOSTS_FILE:-}" ]]; then
    trap - EXIT
    rm -rf "$WORK"
    exec "$HOSTS" run bash "$0" "$@"
  fi
}

# rig_run OUT PLACEMENT... -- ARGS...: a distributed run on the rig; stderr in OUT.log.
rig_run() {
  local out=$1; shift
  "$BIN/despin" run "$SCENARIO" "${LIGHT[@]}" --no-plots --out "$out" --mode distributed --insecure \
    --hosts "$DESPIN_HOSTS_FILE" "$@" >/dev/null 2>"$out.log"
}
