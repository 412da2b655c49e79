#!/usr/bin/env bash
# Fast DDS publishers (onboard) -> Cyclone DDS recorder (ground): every sample of a
# lockstep run is recorded, payloads byte for byte as Fast DDS serialized them, and the
# independent reader decodes every message with its omgidl schema.
source "$(dirname "$0")/mcap_lib.sh"
N=200
start_recorder "$WORK/rec.mcap" --flush-interval 0.2 --chunk-size 16
"$BIN/mcap_dds_peer" publish $N "$WORK/ref.mcap" >"$WORK/pub.json" || fail "publisher failed"
sleep 0.5
stop_recorder "$WORK/rec.mcap"
cat "$WORK/rec.mcap.json"
[[ $(json "$WORK/rec.mcap.json" "j['dropped']") == 0 ]] || fail "recorder dropped samples"
# Payloads: what Fast DDS serialized, plus the zero padding RTPS adds to a multiple of 4.
"$BIN/mcap_dds_peer" compare "$WORK/ref.mcap" "$WORK/rec.mcap" --padded || fail "recording differs from what was published"
node_check "$WORK/rec.mcap" --expect despin_TwinState=$N --expect despin_PulseResult=$N \
  --expect despin_ScenarioAnnouncement=1 --expect despin_MeritMap=3
# The independent reader is not a rubber stamp: one flipped bit in the data section
# (inside the first Schema record, which no chunk CRC covers) is refused.
if [[ -n "${DESPIN_NODE_CHECK:-}" ]]; then
  python3 -c "import sys; b=bytearray(open(sys.argv[1],'rb').read()); b[600]^=1; open(sys.argv[2],'wb').write(b)" \
    "$WORK/rec.mcap" "$WORK/bad.mcap"
  if $DESPIN_NODE_CHECK "$WORK/bad.mcap" 2>/dev/null; then fail "independent reader accepted a corrupted file"; fi
fi
# The same recording uncompressed is read the same way.
start_recorder "$WORK/plain.mcap" --compression none
"$BIN/mcap_dds_peer" publish 20 "$WORK/ref2.mcap" >/dev/null || fail "publisher failed"
sleep 0.3
stop_recorder "$WORK/plain.mcap"
"$BIN/mcap_dds_peer" compare "$WORK/ref2.mcap" "$WORK/plain.mcap" --padded || fail "uncompressed recording differs"
node_check "$WORK/plain.mcap" --expect despin_TwinState=20
echo PASS
