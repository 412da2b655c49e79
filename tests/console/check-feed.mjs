// Checks despin-console's Foxglove WebSocket feed against the MCAP recording of the same run,
// with the Foxglove client library (@foxglove/ws-protocol) as a Foxglove app would use it:
//   node check-feed.mjs WS_URL MCAP_FILE DONE_FILE [--topology FILE]
// 1. connects before the run, checks serverInfo and that every topology topic is advertised
//    with encoding cdr, schemaEncoding omgidl, schemaName despin::<Type> and the full IDL
//    schema (which @foxglove/omgidl-parser parses), and subscribes to every channel;
// 2. collects every messageData frame until DONE_FILE exists (the run and its recording
//    are complete) and the feed has been quiet for 1 s;
// 3. reads MCAP_FILE: for every stream topic (profiles despin_pulse_cycle, despin_bulk) the
//    payloads forwarded live are byte-identical to the recorded messages, in the same order;
//    for the state topics (keep-last 1 per key: which early samples a reader gets depends on
//    when it matched each writer, and writers interleave freely) each key's live and
//    recorded sequences are byte-identical from their first common sample to the end. Every
//    payload decodes with its omgidl schema.
// Prints one JSON line (counts per topic) and exits 0, or prints "FAIL: ..." and exits 1.
import { existsSync, readFileSync } from "node:fs";
import { setTimeout as sleep } from "node:timers/promises";
import wsProtocol from "@foxglove/ws-protocol";
import { McapStreamReader } from "@mcap/core";
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";
import { decompress } from "fzstd";
import WebSocket from "ws";

const { FoxgloveClient } = wsProtocol; // a CommonJS package

const fail = (why) => {
  console.log(`FAIL: ${why}`);
  process.exit(1);
};
const [url, mcapFile, doneFile, ...rest] = process.argv.slice(2);
if (!url || !mcapFile || !doneFile) fail("usage: check-feed.mjs WS_URL MCAP_FILE DONE_FILE [--topology FILE]");
const topologyFile = rest[0] === "--topology" ? rest[1] : new URL("../../deploy/topology/despin.topology", import.meta.url).pathname;
// The topology's topics: `topic { type: "X" name: "despin_X" ...`.
const topics = [
  ...readFileSync(topologyFile, "utf8").matchAll(
    /topic\s*\{\s*type:\s*"(\w+)"\s*name:\s*"(\w+)"\s*profile:\s*"(\w+)"\s*key:\s*"(\w*)"/g,
  ),
].map((m) => ({ type: m[1], name: m[2], profile: m[3], key: m[4] }));
if (topics.length === 0) fail(`no topic in ${topologyFile}`);

// 1. Connect, check what is advertised, subscribe to everything.
const client = new FoxgloveClient({ ws: new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]) });
const channels = new Map(); // id -> channel
const subs = new Map(); // subscription id -> channel
const live = new Map(); // topic -> [Uint8Array]
let serverInfo;
let lastMessage = Date.now();
const statuses = [];
client.on("error", (e) => fail(`WebSocket error: ${e?.message ?? e}`));
client.on("serverInfo", (info) => (serverInfo = info));
client.on("status", (s) => statuses.push(s));
client.on("advertise", (list) => {
  for (const c of list) {
    channels.set(c.id, c);
    if (![...subs.values()].some((x) => x.id === c.id)) subs.set(client.subscribe(c.id), c);
  }
});
client.on("unadvertise", (ids) => {
  for (const [sid, c] of subs) if (ids.includes(c.id)) subs.delete(sid);
});
client.on("message", ({ subscriptionId, data }) => {
  const c = subs.get(subscriptionId);
  if (!c) fail(`messageData for unknown subscription ${subscriptionId}`);
  const bytes = new Uint8Array(data.buffer, data.byteOffset, data.byteLength).slice();
  if (!live.has(c.topic)) live.set(c.topic, []);
  live.get(c.topic).push(bytes);
  lastMessage = Date.now();
});

const t0 = Date.now();
while (channels.size < topics.length && Date.now() - t0 < 20000) await sleep(20);
if (!serverInfo) fail("no serverInfo");
if (serverInfo.name !== "despin-console") fail(`serverInfo name "${serverInfo.name}"`);
const idl = readFileSync(new URL("../../idl/despin.idl", import.meta.url));
const decoders = new Map();
for (const t of topics) {
  const c = [...channels.values()].find((x) => x.topic === t.name);
  if (!c) fail(`topic ${t.name} not advertised (advertised: ${[...channels.values()].map((x) => x.topic)})`);
  if (c.encoding !== "cdr") fail(`${t.name}: encoding ${c.encoding}, expected cdr`);
  if (c.schemaEncoding !== "omgidl") fail(`${t.name}: schemaEncoding ${c.schemaEncoding}, expected omgidl`);
  if (c.schemaName !== `despin::${t.type}`) fail(`${t.name}: schemaName ${c.schemaName}`);
  if (c.schema !== idl.toString("utf8")) fail(`${t.name}: schema is not the whole idl/despin.idl`);
  decoders.set(t.name, new MessageReader(c.schemaName, parseIDL(c.schema)));
}
console.error(`check-feed: ${channels.size} channels advertised and subscribed; waiting for the run`);

// 2. Collect until the run is over and the feed is quiet.
while (!existsSync(doneFile)) {
  if (Date.now() - t0 > 600000) fail("DONE_FILE did not appear within 600 s");
  await sleep(100);
}
while (Date.now() - lastMessage < 1000) await sleep(100);
client.close();

// 3. Compare with the recording, message by message.
const decompressHandlers = { zstd: (data, size) => decompress(data, new Uint8Array(Number(size))) };
const stream = new McapStreamReader({ decompressHandlers, validateCrcs: true });
stream.append(new Uint8Array(readFileSync(mcapFile)));
const recChannels = new Map();
const recorded = new Map(); // topic -> [Uint8Array], in channel sequence order
for (let rec; (rec = stream.nextRecord()) !== undefined; ) {
  if (rec.type === "Channel") recChannels.set(rec.id, rec.topic);
  if (rec.type === "Message") {
    const topic = recChannels.get(rec.channelId);
    if (!recorded.has(topic)) recorded.set(topic, []);
    recorded.get(topic).push(rec.data);
  }
}
const same = (a, b) => a.length === b.length && a.every((x, i) => x === b[i]);
const stream_ = (t) => t.profile === "despin_pulse_cycle" || t.profile === "despin_bulk";
const counts = {};
for (const t of topics) {
  const dec = decoders.get(t.name);
  const decode = (m, i) => {
    try {
      return dec.readMessage(m);
    } catch (e) {
      fail(`${t.name} message ${i}: does not decode with despin::${t.type}: ${e.message}`);
    }
  };
  const a = live.get(t.name) ?? [];
  const b = recorded.get(t.name) ?? [];
  counts[t.name] = a.length;
  a.forEach(decode);
  if (stream_(t)) {
    if (a.length !== b.length) fail(`${t.name}: ${a.length} forwarded live, ${b.length} recorded`);
    for (let i = 0; i < a.length; i++)
      if (!same(a[i], b[i])) fail(`${t.name} message ${i}: live payload differs from the recording`);
    continue;
  }
  const byKey = (list) => {
    const m = new Map();
    list.forEach((x, i) => {
      const k = String(decode(x, i)[t.key]);
      if (!m.has(k)) m.set(k, []);
      m.get(k).push(x);
    });
    return m;
  };
  const la = byKey(a), lb = byKey(b);
  // The recorder's own heartbeat is not in its recording (it ignores its own writer,
  // services/recorder/README.md); the console sees it live.
  if (t.name === "despin_ServiceStatus") la.delete("despin-recorder");
  if ([...la.keys()].sort().join() !== [...lb.keys()].sort().join())
    fail(`${t.name}: keys live ${[...la.keys()]}, recorded ${[...lb.keys()]}`);
  for (const [k, xa] of la) {
    const xb = lb.get(k);
    let i = 0, j = 0; // the first common sample
    while (i < xa.length && !xb.some((y) => same(y, xa[i]))) i++;
    if (i === xa.length) fail(`${t.name} ${t.key}=${k}: no live sample was recorded`);
    while (!same(xb[j], xa[i])) j++;
    const ta = xa.slice(i), tb = xb.slice(j);
    if (ta.length !== tb.length || !ta.every((x, n) => same(x, tb[n])))
      fail(`${t.name} ${t.key}=${k}: live and recorded samples differ after the first common one`);
  }
}
const errors = statuses.filter((s) => s.level >= 1);
if (errors.length) fail(`server status messages: ${JSON.stringify(errors)}`);
console.log(JSON.stringify({ channels: channels.size, forwarded: counts }));
process.exit(0);
