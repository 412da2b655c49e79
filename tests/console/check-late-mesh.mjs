// A client that joins late still gets the target mesh (the latched /despin/scene/target
// channel, docs/console.md) while the console's history has already let the rest expire:
//   node check-late-mesh.mjs WS_URL MESH_TRIANGLES
// Subscribes to /despin/scene/target and /despin/tf, listens 2 s, and expects exactly one
// mesh of MESH_TRIANGLES triangles (valid against @foxglove/schemas) and no FrameTransform.
import { setTimeout as sleep } from "node:timers/promises";
import wsProtocol from "@foxglove/ws-protocol";
import WebSocket from "ws";
import { kDerived, decodeDerived } from "./foxglove-derived.mjs";

const { FoxgloveClient } = wsProtocol;
const fail = (why) => {
  console.log(`FAIL: ${why}`);
  process.exit(1);
};
const [url, triangles] = process.argv.slice(2);
const client = new FoxgloveClient({ ws: new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]) });
const got = { "/despin/scene/target": [], "/despin/tf": [] };
const subs = new Map();
client.on("error", (e) => fail(`WebSocket error: ${e?.message ?? e}`));
client.on("advertise", (list) => {
  for (const c of list) if (c.topic in got) subs.set(client.subscribe(c.id), c.topic);
});
client.on("message", ({ subscriptionId, data }) => got[subs.get(subscriptionId)].push(new Uint8Array(data.buffer, data.byteOffset, data.byteLength).slice()));
await sleep(2000);
client.close();
if (subs.size !== 2) fail(`subscribed to ${subs.size} of 2 channels`);
if (got["/despin/scene/target"].length !== 1) fail(`${got["/despin/scene/target"].length} meshes, expected 1`);
const scene = decodeDerived(kDerived[1], got["/despin/scene/target"][0]);
const n = scene.entities.find((e) => e.id === "target").triangles.reduce((k, t) => k + t.indices.length / 3, 0);
if (n !== Number(triangles)) fail(`late mesh has ${n} triangles, expected ${triangles}`);
if (got["/despin/tf"].length !== 0) fail(`${got["/despin/tf"].length} FrameTransforms still in an expired history`);
console.log(JSON.stringify({ late_mesh_triangles: n, expired_frames: got["/despin/tf"].length }));
