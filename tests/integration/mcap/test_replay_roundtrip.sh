#!/usr/bin/env bash
# Round trip: record (Fast DDS -> Cyclone), replay (Cyclone) into a fresh recorder: the
# second file holds the same messages, byte for byte. Replay to a Fast DDS subscriber
# (the onboard side): every TwinState and PulseResult arrives and decodes to the same
# bytes Fast DDS serializes.
source "$(dirname "$0")/mcap_lib.sh"
N=100
start_recorder "$WORK/rec1.mcap" --flush-interval 0.2
"$BIN/mcap_dds_peer" publish $N "$WORK/ref.mcap" >/dev/null || fail "publisher failed"
sleep 0.5
stop_recorder "$WORK/rec1.mcap"

start_recorder "$WORK/rec2.mcap" --flush-interval 0.2
"$BIN/despin-replay" "$WORK/rec1.mcap" --live --rate 8 --wait-readers 1 --wait-timeout 30 >"$WORK/replay1.json" ||
  fail "replay failed"
cat "$WORK/replay1.json"
sleep 0.5
stop_recorder "$WORK/rec2.mcap"
[[ $(json "$WORK/replay1.json" "j['published']") == $((2 * N + 4)) ]] || fail "replay did not publish every message"
"$BIN/mcap_dds_peer" compare "$WORK/rec1.mcap" "$WORK/rec2.mcap" || fail "replayed recording differs"
# Pacing: the replayed span is the recorded span / 8 (loose bound: scheduling on a busy
# machine adds delay, never removes it: at least 90 % of span/8, at most span/8 + 0.5 s).
span1=$("$BIN/mcap_dds_peer" span "$WORK/rec1.mcap")
span2=$("$BIN/mcap_dds_peer" span "$WORK/rec2.mcap")
echo "recorded span $span1 s, replayed at rate 8: $span2 s"
python3 -c "import sys; a,b=float(sys.argv[1]),float(sys.argv[2]); sys.exit(0 if 0.9*a/8 <= b <= a/8+0.5 else 1)" \
  "$span1" "$span2" || fail "replay pacing: span $span2 s, want $span1/8 s"
node_check "$WORK/rec2.mcap" --expect despin_TwinState=$N --expect despin_PulseResult=$N --expect despin_MeritMap=3

# Cyclone replay -> Fast DDS subscriber; --topics and --start/--end select what is sent.
"$BIN/mcap_dds_peer" subscribe $N 60 "$WORK/sub.mcap" >"$WORK/sub.json" 2>"$WORK/sub.err" &
SUB=$!
PIDS+=("$SUB")
"$BIN/despin-replay" "$WORK/rec1.mcap" --live --as-fast-as-possible --topics despin_TwinState,despin_PulseResult \
  --wait-readers 1 --wait-timeout 30 >"$WORK/replay2.json" || fail "replay to Fast DDS failed"
wait "$SUB" || fail "Fast DDS subscriber did not receive everything: $(cat "$WORK/sub.json")"
"$BIN/mcap_dds_peer" compare "$WORK/sub.mcap" "$WORK/rec1.mcap" --padded --subset || fail "Fast DDS received other bytes"
# An empty window publishes nothing.
"$BIN/despin-replay" "$WORK/rec1.mcap" --start 1000 --end 1001 >"$WORK/replay3.json" || fail "windowed replay failed"
[[ $(json "$WORK/replay3.json" "j['published']") == 0 ]] || fail "window outside the recording published messages"
echo PASS
