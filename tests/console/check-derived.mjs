// The derived Foxglove channels of despin-console, live and in the recording of the same run
// (docs/console.md, "Derived channels"), with @foxglove/ws-protocol's client as Foxglove uses it:
//   node check-derived.mjs WS_URL MCAP_FILE DONE_FILE MESH_TRIANGLES
// 1. before the run: the four derived channels are advertised beside the DDS topics with
//    encoding json, schemaEncoding jsonschema and exactly @foxglove/schemas' JSON Schemas;
//    it subscribes to them and to the raw TwinState, AimCommand and PulseResult;
// 2. after the run (DONE_FILE): every derived message validates against its schema (ajv);
//    one FrameTransform per TwinState, N -> B, rotation (x, y, z, w) = the same TwinState's
//    q_BN (w, x, y, z), timestamp = its t_s; the target mesh once, its triangle count =
//    MESH_TRIANGLES (the loaded mesh's, from despin inspect-mesh), one colour per material;
//    one pulse SceneUpdate per PulseResult, the aim sphere at the AimCommand's aim point of the
//    same seq; Log has the run's START and the services' state changes;
// 3. the recording has the same four channels (same encodings and schemas), its derived
//    messages validate and are byte-identical to the live ones for tf, target and pulse.
// Prints one JSON line and exits 0, or "FAIL: ..." and exits 1.
import { existsSync, readFileSync } from "node:fs";
import { setTimeout as sleep } from "node:timers/promises";
import wsProtocol from "@foxglove/ws-protocol";
import { McapStreamReader } from "@mcap/core";
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";
import { decompress } from "fzstd";
import WebSocket from "ws";
import { kDerived, checkDerivedChannel, decodeDerived, seconds } from "./foxglove-derived.mjs";

const { FoxgloveClient } = wsProtocol;
const fail = (why) => {
  console.log(`FAIL: ${why}`);
  process.exit(1);
};
const [url, mcapFile, doneFile, trianglesArg] = process.argv.slice(2);
if (!url || !mcapFile || !doneFile || !trianglesArg) fail("usage: check-derived.mjs WS_URL MCAP_FILE DONE_FILE MESH_TRIANGLES");
const meshTriangles = Number(trianglesArg);
const raw = ["despin_TwinState", "despin_AimCommand", "despin_PulseResult"];
const wanted = new Set([...raw, ...kDerived.map((d) => d.topic)]);

const client = new FoxgloveClient({ ws: new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]) });
const channels = new Map();
const subs = new Map();
const live = new Map(); // topic -> [Uint8Array]
let lastMessage = Date.now();
client.on("error", (e) => fail(`WebSocket error: ${e?.message ?? e}`));
client.on("advertise", (list) => {
  for (const c of list) {
    channels.set(c.topic, c);
    if (wanted.has(c.topic) && ![...subs.values()].some((x) => x.id === c.id)) subs.set(client.subscribe(c.id), c);
  }
});
client.on("message", ({ subscriptionId, data }) => {
  const c = subs.get(subscriptionId);
  if (!c) fail(`messageData for unknown subscription ${subscriptionId}`);
  if (!live.has(c.topic)) live.set(c.topic, []);
  live.get(c.topic).push(new Uint8Array(data.buffer, data.byteOffset, data.byteLength).slice());
  lastMessage = Date.now();
});
const t0 = Date.now();
while (subs.size < wanted.size && Date.now() - t0 < 20000) await sleep(20);
for (const d of kDerived) {
  const c = channels.get(d.topic);
  if (!c) fail(`${d.topic} not advertised (advertised: ${[...channels.keys()]})`);
  try {
    checkDerivedChannel(d, c.encoding, c.schemaName, c.schemaEncoding, c.schema);
  } catch (e) {
    fail(e.message);
  }
}
const idl = channels.get("despin_TwinState").schema;
const readers = Object.fromEntries(raw.map((t) => [t, new MessageReader(channels.get(t).schemaName, parseIDL(idl))]));
console.error(`check-derived: ${kDerived.length} derived channels advertised; waiting for the run`);
while (!existsSync(doneFile)) {
  if (Date.now() - t0 > 600000) fail("DONE_FILE did not appear within 600 s");
  await sleep(100);
}
while (Date.now() - lastMessage < 1000) await sleep(100);
client.close();

// The same checks on a stream of messages (live or recorded): returns counts.
function checkStream(where, byTopic) {
  const get = (t) => byTopic.get(t) ?? [];
  const dec = (d) =>
    get(d.topic).map((b, i) => {
      try {
        return decodeDerived(d, b);
      } catch (e) {
        fail(`${where} ${d.topic} message ${i}: ${e.message}`);
      }
    });
  const [tfD, targetD, pulseD, logD] = kDerived;
  const states = get("despin_TwinState").map((b) => readers.despin_TwinState.readMessage(b));
  const aims = new Map(get("despin_AimCommand").map((b) => readers.despin_AimCommand.readMessage(b)).map((a) => [a.seq, a]));
  const results = get("despin_PulseResult").map((b) => readers.despin_PulseResult.readMessage(b));
  const tf = dec(tfD);
  if (tf.length !== states.length) fail(`${where}: ${tf.length} FrameTransforms for ${states.length} TwinStates`);
  tf.forEach((f, i) => {
    const s = states[i];
    const q = s.q_BN_wxyz;
    if (f.parent_frame_id !== "N" || f.child_frame_id !== "B") fail(`${where}: FrameTransform ${i} is ${f.parent_frame_id} -> ${f.child_frame_id}`);
    const r = f.rotation;
    if (r.w !== q[0] || r.x !== q[1] || r.y !== q[2] || r.z !== q[3])
      fail(`${where}: FrameTransform of TwinState seq ${s.seq}: rotation ${JSON.stringify(r)} is not q_BN (w,x,y,z) ${q}`);
    if (Math.abs(seconds(f.timestamp) - s.t_s) > 1e-9) fail(`${where}: FrameTransform ${i} at ${seconds(f.timestamp)} s, TwinState t_s ${s.t_s}`);
  });
  const target = dec(targetD);
  if (target.length !== 1) fail(`${where}: ${target.length} target SceneUpdates, expected the mesh once`);
  const mesh = target[0].entities.find((e) => e.id === "target");
  if (!mesh || mesh.frame_id !== "B" || !mesh.frame_locked) fail(`${where}: no frame-locked target entity in B`);
  const triangles = mesh.triangles.reduce((n, t) => n + t.indices.length / 3, 0);
  if (triangles !== meshTriangles) fail(`${where}: the mesh has ${triangles} triangles, the loaded mesh ${meshTriangles}`);
  const colours = new Set(mesh.triangles.map((t) => JSON.stringify(t.color)));
  if (colours.size !== mesh.triangles.length) fail(`${where}: ${mesh.triangles.length} materials but ${colours.size} colours`);
  const pulse = dec(pulseD);
  if (pulse.length !== results.length) fail(`${where}: ${pulse.length} pulse SceneUpdates for ${results.length} PulseResults`);
  let aimed = 0;
  pulse.forEach((p, i) => {
    const r = results[i];
    const aim = p.entities.find((e) => e.id === "aim");
    const a = aims.get(r.seq);
    if (Math.abs(seconds(aim.timestamp) - r.t_s) > 1e-9) fail(`${where}: pulse marks ${i} at ${seconds(aim.timestamp)}, PulseResult t_s ${r.t_s}`);
    if (!a || a.hold_fire || r.held) {
      if (aim.spheres.length !== 0) fail(`${where}: pulse ${r.seq} held but an aim is drawn`);
      return;
    }
    const at = aim.spheres[0].pose.position;
    if (at.x !== a.aim_point_B_m[0] || at.y !== a.aim_point_B_m[1] || at.z !== a.aim_point_B_m[2])
      fail(`${where}: pulse ${r.seq}: aim drawn at ${JSON.stringify(at)}, AimCommand aim point ${a.aim_point_B_m}`);
    const beam = p.entities.find((e) => e.id === "beam").lines[0].points;
    const dir = [beam[1].x - beam[0].x, beam[1].y - beam[0].y, beam[1].z - beam[0].z];
    const n = Math.hypot(...dir);
    if (dir.some((v, k) => Math.abs(v / n - a.aim_dir_N[k]) > 1e-12)) fail(`${where}: pulse ${r.seq}: beam not along aim_dir_N`);
    aimed++;
  });
  const logs = dec(logD);
  if (!logs.some((l) => /^run START/.test(l.message))) fail(`${where}: no "run START" in the Log: ${logs.map((l) => l.message)}`);
  // Which heartbeats a keep-last-1 reader takes depends on timing; each service's state is in.
  for (const s of ["despin-twin", "despin-tracer", "despin-optimiser", "despin-jitter"])
    if (!logs.some((l) => l.name === s && /^despin-\w+: (\w+ -> )?(STARTING|READY|RUNNING|PAUSED|STOPPING)/.test(l.message)))
      fail(`${where}: no state of ${s} in the Log`);
  return { frames: tf.length, triangles, pulses: pulse.length, aimed, logs: logs.length };
}

const liveCounts = checkStream("live", live);

const decompressHandlers = { zstd: (data, size) => decompress(data, new Uint8Array(Number(size))) };
const stream = new McapStreamReader({ decompressHandlers, validateCrcs: true });
stream.append(new Uint8Array(readFileSync(mcapFile)));
const schemas = new Map();
const recChannels = new Map();
const recorded = new Map();
for (let rec; (rec = stream.nextRecord()) !== undefined; ) {
  if (rec.type === "Schema") schemas.set(rec.id, rec);
  if (rec.type === "Channel") recChannels.set(rec.id, rec);
  if (rec.type === "Message") {
    const topic = recChannels.get(rec.channelId).topic;
    if (!recorded.has(topic)) recorded.set(topic, []);
    recorded.get(topic).push(rec.data);
  }
}
for (const d of kDerived) {
  const c = [...recChannels.values()].find((x) => x.topic === d.topic);
  if (!c) fail(`the recording has no ${d.topic} channel`);
  const s = schemas.get(c.schemaId);
  try {
    checkDerivedChannel(d, c.messageEncoding, s.name, s.encoding, new TextDecoder().decode(s.data));
  } catch (e) {
    fail(`recording: ${e.message}`);
  }
}
const recCounts = checkStream("recording", recorded);
const same = (a, b) => a.length === b.length && a.every((x, i) => x === b[i]);
for (const d of kDerived.slice(0, 3)) {
  const l = live.get(d.topic), r = recorded.get(d.topic);
  if (l.length !== r.length || !l.every((m, i) => same(m, r[i]))) fail(`${d.topic}: live and recorded messages differ`);
}
process.stdout.write(JSON.stringify({ live: liveCounts, recording: recCounts }) + "\n");
