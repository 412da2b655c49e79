// The operator page's live side: a Foxglove WebSocket client (@foxglove/ws-protocol) on the
// console's own port, each messageData payload decoded in the page with its advertised
// omgidl schema (@foxglove/omgidl-serialization), the plots of plots.js fed per pulse seq.
// window.despin exposes the decoded state for the page test (tests/console/check-page.mjs).
"use strict";
(() => {
  const { FoxgloveClient, MessageReader, parseIDL } = window.despinDeps;
  const { plots, put } = window.despinPlots;
  const DEG = 180 / Math.PI;
  const WANTED = ["despin_TwinState", "despin_PulseResult", "despin_AimCommand", "despin_ServiceStatus",
    "despin_ScenarioAnnouncement", "despin_RunControl", "despin_OperatorAction", "despin_Alarm"];
  const SERVICE_STATES = ["STARTING", "READY", "RUNNING", "PAUSED", "STOPPING", "FAILED"];
  const RUN_COMMANDS = ["START", "PAUSE", "RESUME", "STOP", "HOLD_FIRE", "RELEASE_FIRE"];
  const $ = (id) => document.getElementById(id);
  const state = {
    connected: false, captureRate_deg_s: NaN, run: "—", services: new Map(), messages: 0,
    lastHeard: new Map(), silent: [],  // service -> page time of its last heartbeat [ms]; services silent now
    received: { state: new Map(), aim: new Map(), pulse: new Map() },  // seq -> receive time [ms]
    cum: { dLz: 0, fired: 0, onTarget: 0, restricted: 0, missed: 0 }, lastPulseSeq: -1,
    pulsesApplied: 0, fireHeld: false, actions: [],  // OperatorAction samples, in arrival order
  };
  window.despin = state;
  // The other panels (laser_eye.js, forecast.js, playback.js) listen to topics of their own,
  // raw (cdr) or derived (json): window.despinListen(topic, fn(message, receive_ms)).
  const LISTENERS = new Map();
  window.despinListen = (topic, fn) => LISTENERS.set(topic, [...(LISTENERS.get(topic) ?? []), fn]);
  const JSON_READER = { readMessage: (d) => JSON.parse(new TextDecoder().decode(d)) };

  const onState = (m, t_ms) => {
    const w = m.omega_BN_B_rad_s;
    const seq = Number(m.seq);
    state.received.state.set(seq, t_ms);
    timing(seq);
    put(plots.omega, seq, [w[0] * DEG, w[1] * DEG, w[2] * DEG]);
    const norm = Math.hypot(w[0], w[1], w[2]) * DEG;
    put(plots.norm, seq, [norm, state.captureRate_deg_s]);
    state.pulsesApplied = Number(m.pulses_applied);
    $("applied").textContent = String(m.pulses_applied);
    $("rate").textContent = norm.toFixed(3);
    $("capture").textContent = m.capture_reached ? "reached" : "not yet";
    if (m.end_of_run) setRun("ended");
  };
  const onPulse = (m, t_ms) => {
    const seq = Number(m.seq);
    if (seq <= state.lastPulseSeq) return;  // sums run in seq order; a repeat is ignored
    state.lastPulseSeq = seq;
    state.received.pulse.set(seq, t_ms);
    const c = state.cum;
    c.dLz += m.delta_L_B_kgm2_s[2];
    c.fired += m.energy_fired_J;
    c.onTarget += m.energy_on_target_J;
    c.restricted += m.energy_restricted_J;
    c.missed += m.energy_missed_J;
    put(plots.dl, seq, [m.delta_L_B_kgm2_s[2], c.dLz]);
    put(plots.energy, seq, [c.fired, c.onTarget, c.restricted, c.missed]);
    timing(seq);
  };
  // Stage latencies and the pulse rate of pulse seq, once its state, aim and result have all
  // arrived, whatever their order (live, or from the console's history on a late join).
  const timing = (seq) => {
    const ts = state.received.state.get(seq), ta = state.received.aim.get(seq), tp = state.received.pulse.get(seq);
    if (ts === undefined || ta === undefined || tp === undefined) return;
    let n = 0;  // pulses over the last 10 pulse periods
    while (n < 10 && state.received.pulse.has(seq - n - 1)) n++;
    const rate = n > 0 ? (1000 * n) / (tp - state.received.pulse.get(seq - n)) : null;
    put(plots.timing, seq, [ta - ts, tp - ta, rate]);
  };
  const onAim = (m, t_ms) => {
    state.received.aim.set(Number(m.seq), t_ms);
    timing(Number(m.seq));
  };
  // A service is flagged silent after more than two heartbeat periods (4 Hz) without one,
  // unless it said it is stopping; the flag is the page's own watch, from arrival times.
  const HEARTBEAT_MS = 250;
  const silentFor = (name) => performance.now() - (state.lastHeard.get(name) ?? performance.now());
  const onStatus = (m) => {
    state.services.set(m.service_name, m);
    state.lastHeard.set(m.service_name, performance.now());
    renderServices();
  };
  const renderServices = () => {
    state.silent = [];
    const rows = [...state.services.values()].sort((a, b) => a.service_name.localeCompare(b.service_name));
    $("service-rows").innerHTML = "";
    for (const s of rows) {
      const tr = document.createElement("tr");
      const st = SERVICE_STATES[s.state] ?? String(s.state);
      const quiet = silentFor(s.service_name);
      const silent = quiet > 2 * HEARTBEAT_MS && st !== "STOPPING";
      if (silent) state.silent.push(s.service_name);
      tr.className = silent || st === "FAILED" ? "alarm" : "";
      for (const [v, cls] of [[s.service_name], [st, st], [silent ? `SILENT ${(quiet / 1000).toFixed(1)} s` : "ok"],
        [s.last_seq], [s.samples_in], [s.samples_out], [s.deadline_misses], [s.liveliness_lost], [s.detail]]) {
        const td = document.createElement("td");
        td.textContent = String(v);
        if (cls) td.className = cls;
        tr.appendChild(td);
      }
      $("service-rows").appendChild(tr);
    }
  };
  const onScenario = (m) => {
    const c = /capture_rate_deg_s:\s*([-+0-9.eE]+)/.exec(m.scenario_text);
    state.captureRate_deg_s = c ? Number(c[1]) : NaN;
    const p = plots.norm;  // the line spans every state already plotted
    p.data[2] = p.data[0].map(() => state.captureRate_deg_s);
    p.dirty = true;
  };
  const setRun = (what) => {
    state.run = what;
    $("run").textContent = what;
  };
  // RUN_HOLD_FIRE / RUN_RELEASE_FIRE change the fire state, not the run's.
  const onControl = (m) => {
    const name = RUN_COMMANDS[m.command] ?? String(m.command);
    state.fireHeld = name === "HOLD_FIRE" || (name !== "RELEASE_FIRE" && (m.fire_held || (name !== "START" && state.fireHeld)));
    $("fire").textContent = state.fireHeld ? "HELD" : "free";
    $("fire").className = state.fireHeld ? "held" : "";
    if (name !== "HOLD_FIRE" && name !== "RELEASE_FIRE") setRun(name);
  };
  const onAction = (m) => {
    state.actions.push(m);
    const tr = document.createElement("tr");
    const when = new Date(Number(m.time_utc_ns / 1000000n)).toISOString().replace("T", " ").slice(0, 23);
    const result = m.accepted ? `accepted (RunControl ${m.run_control_seq})` : `refused: ${m.reason}`;
    const what = m.kind === 1 ? `ACKNOWLEDGE ${m.alarm_id}` : RUN_COMMANDS[m.command] ?? String(m.command);
    for (const v of [when, m.operator_name, what, m.kind === 1 && m.accepted ? "accepted" : result]) {
      const td = document.createElement("td");
      td.textContent = String(v);
      tr.appendChild(td);
    }
    if (!m.accepted) tr.className = "alarm";
    $("action-rows").prepend(tr);
  };
  const HANDLERS = { despin_TwinState: onState, despin_PulseResult: onPulse, despin_AimCommand: onAim,
    despin_ServiceStatus: onStatus, despin_ScenarioAnnouncement: onScenario, despin_RunControl: onControl,
    despin_OperatorAction: onAction, despin_Alarm: (m) => window.despinAlarms?.onAlarm(m) };

  const connect = () => {
    const url = `${location.protocol === "https:" ? "wss" : "ws"}://${location.host}/`;
    const client = new FoxgloveClient({ ws: new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]) });
    const subs = new Map();  // subscription id -> { topic, reader }
    window.despinClient = client;  // playback.js: parameters
    client.on("serverInfo", (info) => (state.serverInfo = info));
    client.on("open", () => {
      state.connected = true;
      $("link").textContent = "live";
      $("link").className = "badge live";
    });
    client.on("close", () => {
      state.connected = false;
      $("link").textContent = "disconnected, retrying";
      $("link").className = "badge down";
      setTimeout(connect, 1000);
    });
    client.on("advertise", (channels) => {
      for (const c of channels) {
        if (!WANTED.includes(c.topic) && !LISTENERS.has(c.topic)) continue;
        if (c.encoding === "json" && LISTENERS.has(c.topic)) {
          subs.set(client.subscribe(c.id), { topic: c.topic, reader: JSON_READER, channel: c.id });
          continue;
        }
        if (c.encoding !== "cdr" || c.schemaEncoding !== "omgidl") continue;
        const reader = new MessageReader(c.schemaName, parseIDL(c.schema));
        subs.set(client.subscribe(c.id), { topic: c.topic, reader, channel: c.id });
      }
    });
    client.on("unadvertise", (ids) => {
      for (const [sid, s] of subs) if (ids.includes(s.channel)) subs.delete(sid);
    });
    client.on("message", ({ subscriptionId, timestamp, data }) => {
      const s = subs.get(subscriptionId);
      if (!s) return;
      state.messages++;
      const m = s.reader.readMessage(data), t_ms = Number(timestamp) / 1e6;  // receive time [ms]
      HANDLERS[s.topic]?.(m, t_ms);
      for (const fn of LISTENERS.get(s.topic) ?? []) fn(m, t_ms);
    });
  };
  setInterval(renderServices, HEARTBEAT_MS);
  connect();
})();
