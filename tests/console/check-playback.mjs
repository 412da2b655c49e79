// Playback control of `despin-console --mcap FILE --paused` through the Foxglove WebSocket
// protocol's parameters (docs/console.md), with @foxglove/ws-protocol's client:
//   node check-playback.mjs WS_URL MCAP_FILE
// 1. started paused: the "parameters" capability is offered, playback.paused is true and no
//    TwinState arrives in 1 s; refused values (rate -1, a seek past the end, a read-only
//    parameter) answer with a status and change nothing;
// 2. seek to the middle at full speed, play: the TwinStates and FrameTransforms delivered are
//    exactly the recording's from that time on (bytes and log times), nothing from before;
// 3. a client that joins after that seek gets, from the history, the same (nothing before it);
// 4. seek to just before the first TwinState at a rate that plays them in ~3 s, pause after
//    1 s: nothing arrives while paused and the position holds; play: the rest arrives, every
//    message from the seek on in order.
// Prints one JSON line and exits 0, or "FAIL: ..." and exits 1.
import { readFileSync } from "node:fs";
import { setTimeout as sleep } from "node:timers/promises";
import wsProtocol from "@foxglove/ws-protocol";
import { McapStreamReader } from "@mcap/core";
import { decompress } from "fzstd";
import WebSocket from "ws";

const { FoxgloveClient } = wsProtocol;
const fail = (why) => {
  console.log(`FAIL: ${why}`);
  process.exit(1);
};
const [url, mcapFile] = process.argv.slice(2);
const TOPICS = ["despin_TwinState", "/despin/tf"];

// The recording: per topic, [log time, bytes] in file order.
const stream = new McapStreamReader({ decompressHandlers: { zstd: (d, n) => decompress(d, new Uint8Array(Number(n))) } });
stream.append(new Uint8Array(readFileSync(mcapFile)));
const topicOf = new Map();
const rec = Object.fromEntries(TOPICS.map((t) => [t, []]));
let first;
for (let r; (r = stream.nextRecord()) !== undefined; ) {
  if (r.type === "Channel") topicOf.set(r.id, r.topic);
  if (r.type === "Message") {
    first = first === undefined || r.logTime < first ? r.logTime : first;
    const t = topicOf.get(r.channelId);
    if (t in rec) rec[t].push([r.logTime, r.data]);
  }
}

const connect = async () => {
  const c = { client: new FoxgloveClient({ ws: new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]) }), got: {}, subs: new Map(), params: {}, statuses: [] };
  for (const t of TOPICS) c.got[t] = [];
  c.client.on("error", (e) => fail(`WebSocket error: ${e?.message ?? e}`));
  c.client.on("serverInfo", (i) => (c.info = i));
  c.client.on("status", (s) => c.statuses.push(s.message));
  c.client.on("advertise", (list) => {
    for (const ch of list) if (TOPICS.includes(ch.topic)) c.subs.set(c.client.subscribe(ch.id), ch.topic);
  });
  c.client.on("message", ({ subscriptionId, timestamp, data }) =>
    c.got[c.subs.get(subscriptionId)].push([timestamp, new Uint8Array(data.buffer, data.byteOffset, data.byteLength).slice()]));
  c.client.on("parameterValues", ({ parameters, id }) => {
    for (const p of parameters) c.params[p.name] = p.value;
    c.answered = id;
  });
  const t0 = Date.now();
  while (c.subs.size < TOPICS.length && Date.now() - t0 < 10000) await sleep(20);
  if (c.subs.size < TOPICS.length) fail("not every channel advertised");
  return c;
};
let asked = 0;
const ask = async (c, names = []) => {
  const id = `q${++asked}`;
  c.client.getParameters(names, id);
  const t0 = Date.now();
  while (c.answered !== id) {
    if (Date.now() - t0 > 5000) fail(`no parameterValues for ${id}`);
    await sleep(10);
  }
  return c.params;
};
const setp = async (c, params) => {
  const id = `s${++asked}`;
  c.client.setParameters(params, id);
  const t0 = Date.now();
  while (c.answered !== id) {
    if (Date.now() - t0 > 5000) fail(`no parameterValues for ${id}`);
    await sleep(10);
  }
  return c.params;
};
const waitDone = async (c, seeks) => {
  const t0 = Date.now();
  for (;;) {
    const p = await ask(c);
    if (p["playback.done"] && p["playback.seeks"] >= seeks) return p;
    if (Date.now() - t0 > 60000) fail("the playback did not reach the end within 60 s");
    await sleep(100);
  }
};
const same = (a, b) => a.length === b.length && a.every((x, i) => x === b[i]);
const expectFrom = (where, got, fromNs) => {
  for (const t of TOPICS) {
    const want = rec[t].filter(([ns]) => ns >= fromNs);
    const have = got[t];
    if (have.length !== want.length) fail(`${where}: ${t}: ${have.length} messages, the recording has ${want.length} from the seek on`);
    have.forEach(([ns, b], i) => {
      if (ns !== want[i][0] || !same(b, want[i][1])) fail(`${where}: ${t} message ${i} is not the recording's (log time ${ns} vs ${want[i][0]})`);
    });
  }
};
const clear = (c) => TOPICS.forEach((t) => (c.got[t] = []));

// 1. Paused at start.
const a = await connect();
if (!a.info?.capabilities?.includes("parameters")) fail(`serverInfo capabilities ${JSON.stringify(a.info?.capabilities)}`);
let p = await ask(a);
if (p["playback.paused"] !== true) fail("not paused at start (--paused)");
const D = p["playback.duration_s"];
if (!(D > 0)) fail(`duration ${D}`);
await sleep(1000);
if (a.got.despin_TwinState.length !== 0) fail(`${a.got.despin_TwinState.length} TwinStates arrived while paused`);
const before = a.statuses.length;
p = await setp(a, [{ name: "playback.rate", value: -1 }, { name: "playback.seek_s", value: D + 10 }, { name: "playback.position_s", value: 1 }]);
if (a.statuses.length - before !== 3) fail(`refused parameters: ${a.statuses.length - before} statuses, expected 3`);
if (p["playback.rate"] !== 1 || p["playback.seeks"] !== 0) fail(`a refused value was applied: ${JSON.stringify(p)}`);

// 2. Seek to the middle, as fast as possible.
const half = D / 2;
const fromNs = first + BigInt(Math.round(half * 1e9));
await setp(a, [{ name: "playback.rate", value: 0 }, { name: "playback.seek_s", value: half }, { name: "playback.paused", value: false }]);
await waitDone(a, 1);
await sleep(300);
expectFrom("after the seek", a.got, fromNs);
const afterSeek = a.got.despin_TwinState.length;

// 3. A client joining now gets the history of what followed the seek only.
const b = await connect();
await sleep(1000);
expectFrom("a late client after the seek", b.got, fromNs);
b.client.close();

// 4. From just before the first TwinState, at a rate that plays the TwinStates in ~3 s;
//    pause after 1 s.
clear(a);
const tw = rec.despin_TwinState;
const span_s = Number(tw[tw.length - 1][0] - tw[0][0]) * 1e-9;
const seek2 = Math.max(0, Number(tw[0][0] - first) * 1e-9 - 0.001);
const from2 = first + BigInt(Math.round(seek2 * 1e9));
await setp(a, [{ name: "playback.rate", value: span_s / 3 }, { name: "playback.seek_s", value: seek2 }]);
await sleep(1000);
await setp(a, [{ name: "playback.paused", value: true }]);
await sleep(300);
const n1 = a.got.despin_TwinState.length, pos1 = (await ask(a))["playback.position_s"];
await sleep(1000);
const n2 = a.got.despin_TwinState.length, pos2 = (await ask(a))["playback.position_s"];
if (n2 !== n1 || pos2 !== pos1) fail(`paused but ${n2 - n1} TwinStates arrived, position ${pos1} -> ${pos2}`);
if (n1 === 0 || n1 >= tw.length) fail(`paused after 1 s of ~3 s with ${n1} of ${tw.length} TwinStates`);
await setp(a, [{ name: "playback.paused", value: false }]);
await waitDone(a, 2);
await sleep(300);
expectFrom("played on after a pause", a.got, from2);
a.client.close();
console.log(JSON.stringify({ duration_s: D, seek_s: half, after_seek: afterSeek, paused_at: n1, whole: a.got.despin_TwinState.length }));
process.exit(0);
