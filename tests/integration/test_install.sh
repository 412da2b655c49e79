#!/usr/bin/env bash
# The installed layout (docs/architecture.md, "install layout"): `cmake --install` into a
# temporary prefix P, then from another directory, with no source-tree variable set,
# P/bin/despin runs P/share/despin/scenarios/dmsp-5d2-f11.pbtxt in process and distributed
# (services, DDS profiles, meshes and materials all found under P), both give the same
# pulses.csv, no installed binary holds the source path, and the systemd templates name P.
# The install made the default PKI (P/etc/despin/pki) and the distributed run is secure with it.
source "$(dirname "$0")/lib.sh"
P="$WORK/prefix"
cmake --install "$BIN/.." --prefix "$P" >"$WORK/install.log" 2>&1 || { cat "$WORK/install.log" >&2; fail "cmake --install failed"; }

for b in despin despin-twin despin-jitter despin-optimiser despin-tracer despin-plant despin-recorder despin-replay; do
  [[ -x "$P/bin/$b" ]] || fail "$b not installed"
  ! grep -q --binary-files=text -F "$SRC/" "$P/bin/$b" || fail "$P/bin/$b holds the source path $SRC"
done
# The install made the default PKI (secure by default, docs/security.md): keys 0600, idempotent.
[[ -x "$P/share/despin/security/make-pki.sh" ]] || fail "make-pki.sh not installed"
for k in "$P/etc/despin/pki/ca.key" "$P/etc/despin/pki/despin-tracer/key.pem" "$P/etc/despin/pki/despin-recorder/key.pem"; do
  [[ "$(stat -c %a "$k" 2>/dev/null)" == 600 ]] || fail "install: $k missing or not 0600"
done
ca="$(sha256sum <"$P/etc/despin/pki/ca.pem")"
cmake --install "$BIN/.." --prefix "$P" >"$WORK/install2.log" 2>&1 || fail "second cmake --install failed"
[[ "$(sha256sum <"$P/etc/despin/pki/ca.pem")" == "$ca" ]] || fail "a reinstall replaced the CA"
grep -q "ExecStart=$P/bin/despin-tracer " "$P/share/despin/launch/despin-tracer@.service" || fail "systemd template not filled in"
grep -q '"../meshes/dmsp-5d2/dmsp-5d2.obj"' "$P/share/despin/scenarios/dmsp-5d2-f11.pbtxt" || fail "installed scenario mesh path"

mkdir "$WORK/elsewhere"
cd "$WORK/elsewhere"
installed() {  # the installed despin with nothing of the checkout in its environment
  env -u FASTRTPS_DEFAULT_PROFILES_FILE -u CYCLONEDDS_URI -u DESPIN_SERVICE_DIR -u DESPIN_NODE_CHECK "$P/bin/despin" "$@"
}
installed check "$P/share/despin/scenarios/dmsp-5d2-f11.pbtxt" >"$WORK/check.out" || fail "despin check failed"
grep -q "$P/share/despin/meshes/dmsp-5d2/dmsp-5d2.obj" "$WORK/check.out" || fail "check does not resolve the installed mesh"
installed run "$P/share/despin/scenarios/dmsp-5d2-f11.pbtxt" "${LIGHT[@]}" --pulses 20 --no-plots --out inproc \
  >"$WORK/inproc.out" 2>"$WORK/inproc.err" || { cat "$WORK/inproc.err" >&2; fail "in-process run failed"; }
installed run "$P/share/despin/scenarios/dmsp-5d2-f11.pbtxt" "${LIGHT[@]}" --pulses 20 --no-plots --out dist \
  --mode distributed >"$WORK/dist.out" 2>"$WORK/dist.err" || { cat "$WORK/dist.err" >&2; fail "distributed run failed"; }
grep -q "DDS Security on (identities, permissions and governance from $P/etc/despin/pki)" "$WORK/dist.err" ||
  fail "the installed distributed run is not secure by default: $(cat "$WORK/dist.err")"
cmp inproc/pulses.csv dist/pulses.csv || fail "installed in-process and distributed pulses.csv differ"
[[ -s dist/run.mcap ]] || fail "the installed recorder wrote no recording"
[[ "$(json dist/summary.json 'j["distributed"]["recording"]["recorder_exited_cleanly"]')" == True ]] || fail "recorder"
echo "installed into $P: in-process and distributed runs identical ($(wc -l <dist/pulses.csv) lines)"
