#!/usr/bin/env bash
# kill -9 of the recorder: the file has no summary, but every chunk flushed before the
# kill is intact; `despin-recorder recover` rebuilds a complete file holding them, and
# recovering truncated copies of the crashed file keeps a prefix and never fails.
source "$(dirname "$0")/mcap_lib.sh"
N=200
start_recorder "$WORK/crash.mcap" --flush-interval 0.2 --chunk-size 4
"$BIN/mcap_dds_peer" publish $N "$WORK/ref.mcap" >/dev/null || fail "publisher failed"
sleep 1.0   # five flush intervals: everything received is on disk
kill -9 "$REC_PID"
wait "$REC_PID" 2>/dev/null || true
size=$(stat -c %s "$WORK/crash.mcap")
echo "crashed file: $size bytes"
# A summary-less file is refused by the verifying reader...
if "$BIN/mcap_dds_peer" compare "$WORK/ref.mcap" "$WORK/crash.mcap" 2>/dev/null; then fail "crashed file read as complete"; fi
# ...and recovered in full: the publisher finished a second before the kill.
"$BIN/despin-recorder" recover "$WORK/crash.mcap" "$WORK/recovered.mcap" >"$WORK/recover.json" || fail "recover failed"
cat "$WORK/recover.json"
[[ $(json "$WORK/recover.json" "j['chunks_dropped']") == 0 ]] || fail "recover dropped chunks"
"$BIN/mcap_dds_peer" compare "$WORK/ref.mcap" "$WORK/recovered.mcap" --padded || fail "recovered file lost messages"
node_check "$WORK/recovered.mcap" --expect despin_TwinState=$N --expect despin_PulseResult=$N
# The recovered file itself marks what no CRC vouches for (no DataEnd after kill -9: the
# schemas and channels the recorder wrote outside chunks), read here by the Node reader.
if [[ -n "${DESPIN_NODE_CHECK:-}" ]]; then
  $DESPIN_NODE_CHECK "$WORK/recovered.mcap" --metadata despin.recover >"$WORK/mark.json" ||
    fail "independent reader rejected the recovered file"
  unverified=$(json "$WORK/recover.json" "j['unverified_records']")
  [[ $unverified -gt 0 ]] || fail "a file cut by kill -9 reported nothing unverified"
  [[ $(json "$WORK/mark.json" "len(j['metadata'])") == 1 ]] || fail "no despin.recover metadata record"
  [[ $(json "$WORK/mark.json" "j['metadata'][0]['unverified_records']") == "$unverified" ]] ||
    fail "metadata unverified_records differs from the report"
  [[ $(json "$WORK/mark.json" "j['metadata'][0]['data_crc']") == "no DataEnd" ]] || fail "metadata data_crc"
  [[ $(json "$WORK/mark.json" "j['metadata'][0]['complete']") == false ]] || fail "metadata complete"
  listed=$(json "$WORK/mark.json" "len(j['metadata'][0]['unverified'].splitlines())")
  [[ $listed == "$unverified" ]] || fail "metadata lists $listed unverified records, the report counts $unverified"
  json "$WORK/mark.json" "j['metadata'][0]['unverified'].splitlines()[0]" | grep -Eq '^(schema [0-9]+ despin::|channel despin_)' ||
    fail "first unverified record: $(json "$WORK/mark.json" "j['metadata'][0]['unverified']")"
  echo "recovered file marks $unverified unverified records"
fi
# Truncated copies: recover keeps the messages of the complete chunks, in order.
for frac in 10 33 50 77 99; do
  cut=$((size * frac / 100))
  head -c "$cut" "$WORK/crash.mcap" >"$WORK/cut.mcap"
  "$BIN/despin-recorder" recover "$WORK/cut.mcap" "$WORK/cut_rec.mcap" >"$WORK/cut.json" || fail "recover crashed at $cut"
  "$BIN/mcap_dds_peer" compare "$WORK/ref.mcap" "$WORK/cut_rec.mcap" --padded --prefix >/dev/null ||
    fail "recovered prefix at $cut differs"
  node_check "$WORK/cut_rec.mcap" >/dev/null
  echo "cut at $cut: $(cat "$WORK/cut.json")"
done
echo PASS
