// Playback controls of `despin-console --mcap` (docs/console.md): play / pause, rate and a
// seek slider, through the Foxglove WebSocket protocol's parameters (playback.paused,
// playback.rate, playback.seek_s; playback.position_s and playback.duration_s read four times
// a second). Shown only when the server offers the "parameters" capability (a recording). A
// seek reloads the page: the console's history then holds exactly what follows the seek, so
// every chart is drawn afresh from there. window.despinPlayback holds the last values.
"use strict";
(() => {
  const $ = (id) => document.getElementById(id);
  const pb = { values: {}, client: null };
  window.despinPlayback = pb;
  const set = (name, value, id) => pb.client?.setParameters([{ name, value }], id ?? "set");
  const show = () => {
    const v = pb.values;
    $("pb-play").textContent = v["playback.paused"] ? "▶ play" : "❚❚ pause";
    $("pb-seek").max = String(v["playback.duration_s"] ?? 1);
    if (!pb.dragging) $("pb-seek").value = String(v["playback.position_s"] ?? 0);
    const r = String(v["playback.rate"]);
    if ([...$("pb-rate").options].some((o) => o.value === r)) $("pb-rate").value = r;
    $("pb-position").textContent = `${(v["playback.position_s"] ?? 0).toFixed(2)} / ${(v["playback.duration_s"] ?? 0).toFixed(2)} s` +
      (v["playback.done"] ? " (end)" : "");
  };
  const attach = (client) => {
    pb.client = client;
    client.on("parameterValues", ({ parameters, id }) => {
      for (const p of parameters) pb.values[p.name] = p.value;
      show();
      if (id === "seek") location.reload();
    });
    $("playback").classList.add("on");
    client.getParameters([], "poll");
  };
  $("pb-play").onclick = () => set("playback.paused", !pb.values["playback.paused"]);
  $("pb-rate").onchange = () => set("playback.rate", Number($("pb-rate").value));
  $("pb-seek").oninput = () => (pb.dragging = true);
  $("pb-seek").onchange = () => {
    pb.dragging = false;
    set("playback.seek_s", Number($("pb-seek").value), "seek");
  };
  setInterval(() => {
    const c = window.despinClient, info = window.despin?.serverInfo;
    if (c && c !== pb.client && info?.capabilities?.includes("parameters")) attach(c);
    if (pb.client) pb.client.getParameters([], "poll");
  }, 250);
})();
