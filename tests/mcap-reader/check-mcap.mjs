// Independent check of a despin MCAP recording with third-party readers:
// @mcap/core (indexed reader over the summary and chunk/message indexes, and a streaming
// reader over every record with chunk CRC validation), @foxglove/crc (the data-section
// CRC) and @foxglove/omgidl-serialization (decodes every message with the omgidl schema
// of its channel).
//
// usage: node check-mcap.mjs FILE.mcap [--expect TOPIC=COUNT]... [--min TOPIC=COUNT]...
//                                       [--metadata NAME] [--dump TOPIC]...
// Prints a JSON summary on stdout (with --metadata: "metadata", the pairs of every Metadata
// record of that name, read through the summary's MetadataIndex; with --dump: "dump", each
// such topic's decoded messages in log-time order, integers as strings); exits 1 with a message on
// the first failed check.
import { readFileSync } from "node:fs";
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";
import { decompress } from "fzstd";
import { crc32 } from "@foxglove/crc";

function fail(msg) {
  process.stderr.write(`check-mcap: ${msg}\n`);
  process.exit(1);
}

const args = process.argv.slice(2);
if (args.length < 1) fail("usage: node check-mcap.mjs FILE.mcap [--expect TOPIC=COUNT] [--min TOPIC=COUNT]");
const file = args[0];
const expect = new Map();
const atLeast = new Map();
let metadataName;
const dumpTopics = new Set();  // --dump TOPIC: its decoded messages in the output ("dump")
const dump = {};
for (let i = 1; i < args.length; i += 2) {
  if (args[i] === "--metadata") {
    metadataName = args[i + 1];
    if (!metadataName) fail("--metadata needs a NAME");
    continue;
  }
  if (args[i] === "--dump") {
    if (!args[i + 1]) fail("--dump needs a TOPIC");
    dumpTopics.add(args[i + 1]);
    continue;
  }
  const [topic, count] = (args[i + 1] ?? "").split("=");
  if (!topic || count === undefined || !/^\d+$/.test(count)) fail(`bad argument ${args[i]} ${args[i + 1]}`);
  if (args[i] === "--expect") expect.set(topic, BigInt(count));
  else if (args[i] === "--min") atLeast.set(topic, BigInt(count));
  else fail(`unknown option ${args[i]}`);
}

const bytes = new Uint8Array(readFileSync(file));
const decompressHandlers = { zstd: (data, size) => decompress(data, new Uint8Array(Number(size))) };

// 1. Streaming pass: every record parses, chunk CRCs and the data-section CRC hold.
const stream = new McapStreamReader({ decompressHandlers, validateCrcs: true });
stream.append(bytes);
const linear = new Map();
let records = 0;
let sawFooter = false;
for (let rec; (rec = stream.nextRecord()) !== undefined; ) {
  records++;
  if (rec.type === "Message") linear.set(rec.channelId, (linear.get(rec.channelId) ?? 0n) + 1n);
  if (rec.type === "Footer") sawFooter = true;
}
if (!stream.done()) fail("stream reader did not reach the end of the file (truncated?)");
if (!sawFooter) fail("no Footer record");

// 2. Indexed pass through the summary: statistics, chunk indexes, message indexes.
const readable = {
  size: async () => BigInt(bytes.length),
  read: async (offset, size) => bytes.subarray(Number(offset), Number(offset + size)),
};
const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers });
const stats = reader.statistics;
if (!stats) fail("no Statistics record in the summary");
if (BigInt(reader.chunkIndexes.length) !== BigInt(stats.chunkCount))
  fail(`Statistics chunkCount ${stats.chunkCount} but ${reader.chunkIndexes.length} ChunkIndex records`);
if (reader.channelsById.size !== stats.channelCount) fail("Statistics channelCount differs from the channels");
if (reader.schemasById.size !== stats.schemaCount) fail("Statistics schemaCount differs from the schemas");
// The DataEnd CRC covers every byte before the DataEnd record (schemas and channels
// outside chunks included, which no chunk CRC protects).
if (reader.dataSectionCrc === undefined) fail("no DataEnd record before the summary");
if (reader.dataSectionCrc !== 0 && crc32(bytes.subarray(0, Number(reader.dataEndOffset))) !== reader.dataSectionCrc)
  fail("DataEnd data_section_crc does not match the data section");

const decoders = new Map();
const perTopic = {};
const perChannel = new Map();
let total = 0n;
let previous = -1n;
for await (const msg of reader.readMessages({ validateCrcs: true })) {
  const channel = reader.channelsById.get(msg.channelId);
  if (!channel) fail(`message on unknown channel ${msg.channelId}`);
  if (msg.logTime < previous) fail("indexed reader returned messages out of log-time order");
  previous = msg.logTime;
  if (channel.messageEncoding === "json") {
    // The derived Foxglove channels (docs/console.md): JSON with a JSON Schema.
    const schema = reader.schemasById.get(channel.schemaId);
    if (!schema || schema.encoding !== "jsonschema") fail(`channel ${channel.topic}: json without a jsonschema schema`);
    try {
      JSON.parse(new TextDecoder().decode(msg.data));
    } catch (e) {
      fail(`${channel.topic} seq ${msg.sequence}: not JSON: ${e.message}`);
    }
    perTopic[channel.topic] = (perTopic[channel.topic] ?? 0n) + 1n;
    perChannel.set(channel.id, (perChannel.get(channel.id) ?? 0n) + 1n);
    total++;
    continue;
  }
  if (channel.messageEncoding !== "cdr") fail(`channel ${channel.topic}: message encoding ${channel.messageEncoding}`);
  let dec = decoders.get(channel.id);
  if (!dec) {
    const schema = reader.schemasById.get(channel.schemaId);
    if (!schema) fail(`channel ${channel.topic}: schema ${channel.schemaId} missing`);
    if (schema.encoding !== "omgidl") fail(`schema ${schema.name}: encoding ${schema.encoding}`);
    const text = new TextDecoder().decode(schema.data);
    dec = new MessageReader(schema.name, parseIDL(text));
    decoders.set(channel.id, dec);
  }
  let value;
  try {
    value = dec.readMessage(msg.data);
  } catch (e) {
    fail(`${channel.topic} seq ${msg.sequence}: cannot decode: ${e.message}`);
  }
  if (typeof value.seq !== "bigint" && typeof value.seq !== "number")
    fail(`${channel.topic}: decoded message has no seq field`);
  // Every sample carries its time: mission time t_s, or (an operator's action at the console,
  // docs/console.md) the UTC time it was received.
  if (channel.topic === "despin_OperatorAction") {
    if (typeof value.time_utc_ns !== "bigint" || value.time_utc_ns === 0n)
      fail(`${channel.topic}: decoded message has no time_utc_ns`);
  } else if (typeof value.t_s !== "number" || !Number.isFinite(value.t_s) && !Number.isNaN(value.t_s)) {
    fail(`${channel.topic}: decoded message has no t_s field`);
  }
  if (dumpTopics.has(channel.topic)) (dump[channel.topic] ??= []).push(value);
  perTopic[channel.topic] = (perTopic[channel.topic] ?? 0n) + 1n;
  perChannel.set(channel.id, (perChannel.get(channel.id) ?? 0n) + 1n);
  total++;
}
if (total !== stats.messageCount) fail(`Statistics messageCount ${stats.messageCount}, indexes reach ${total}`);
for (const [id, n] of stats.channelMessageCounts) {
  if ((perChannel.get(id) ?? 0n) !== n) fail(`channel ${id}: Statistics ${n}, indexed ${perChannel.get(id) ?? 0n}`);
  if ((linear.get(id) ?? 0n) !== n) fail(`channel ${id}: Statistics ${n}, stream ${linear.get(id) ?? 0n}`);
}
for (const [topic, n] of expect)
  if ((perTopic[topic] ?? 0n) !== n) fail(`${topic}: expected ${n} messages, found ${perTopic[topic] ?? 0n}`);
for (const [topic, n] of atLeast)
  if ((perTopic[topic] ?? 0n) < n) fail(`${topic}: expected at least ${n} messages, found ${perTopic[topic] ?? 0n}`);

const out = { file, records, messages: total.toString(), chunks: reader.chunkIndexes.length, topics: {} };
for (const [t, n] of Object.entries(perTopic)) out.topics[t] = n.toString();
if (metadataName !== undefined) {
  out.metadata = [];
  for await (const m of reader.readMetadata({ name: metadataName })) out.metadata.push(Object.fromEntries(m.metadata));
}
if (dumpTopics.size) out.dump = dump;
process.stdout.write(JSON.stringify(out, (k, v) => (typeof v === "bigint" ? v.toString() : v)) + "\n");
