// The operator's alarms on the page (docs/console.md, "Alarms"): every despin_Alarm sample
// (decoded by console.js) updates its alarm, newest sample per alarm_id by seq. The list
// shows unacknowledged alarms first (raised, or cleared without an acknowledgement), in their
// level's colour, each with an ACK button; acknowledged and cleared ones below, dimmed. ACK
// POSTs {"alarm_id", "operator"} to /api/alarm/acknowledge with the command token of the
// Commands bar as a bearer token (401 without it); the acknowledgement comes back as a new
// Alarm sample. window.despinAlarms exposes the alarms and the last answer (tests).
"use strict";
(() => {
  const $ = (id) => document.getElementById(id);
  const LEVELS = ["WATCH", "WARNING", "CRITICAL"];
  const STATES = ["RAISED", "ACKNOWLEDGED", "CLEARED"];
  const out = { alarms: new Map(), samples: 0, last: null, answered: 0 };
  window.despinAlarms = out;
  const unacknowledged = (a) => a.acknowledged_utc_ns === 0n;
  const utc = (ns) => (ns === 0n ? "" : new Date(Number(ns / 1000000n)).toISOString().slice(11, 23));
  const fmt = (v) => (Math.abs(v) >= 100 || v === 0 ? v.toFixed(0) : v.toPrecision(3));

  const acknowledge = async (id) => {
    const headers = { "Content-Type": "application/json" };
    const token = $("cmd-token").value.trim();
    if (token) headers.Authorization = `Bearer ${token}`;
    let status = 0, answer;
    try {
      const r = await fetch("/api/alarm/acknowledge", { method: "POST", headers,
        body: JSON.stringify({ alarm_id: id, operator: $("cmd-operator").value.trim() || "operator" }) });
      status = r.status;
      answer = await r.json();
    } catch (e) {
      answer = { reason: `no answer from the console (${e.message})` };
    }
    out.last = { status, alarm_id: id, ...answer };
    out.answered++;
    const a = $("alarm-answer");
    a.textContent = status === 200 ? `${id}: acknowledged` : `${id}: not acknowledged (${status}): ${answer.reason}`;
    a.className = `answer ${status === 200 ? "accepted" : "refused"}`;
  };

  const render = () => {
    const list = [...out.alarms.values()].sort((a, b) =>
      (unacknowledged(b) - unacknowledged(a)) || (b.level - a.level) || Number(b.raised_utc_ns - a.raised_utc_ns));
    const open = list.filter(unacknowledged).length;
    const badge = $("alarm-count");
    badge.textContent = open ? `${open} unacknowledged` : list.length ? "all acknowledged" : "none";
    const worst = list.filter(unacknowledged).reduce((m, a) => Math.max(m, a.level), -1);
    badge.className = `badge ${worst >= 0 ? `alarm-${LEVELS[worst]}` : ""}`;
    $("alarm-rows").innerHTML = "";
    for (const a of list) {
      const tr = document.createElement("tr");
      tr.className = `alarm-${LEVELS[a.level]} ${STATES[a.state]}${unacknowledged(a) ? " unack" : ""}`;
      tr.dataset.alarmId = a.alarm_id;
      const cells = [LEVELS[a.level], STATES[a.state], a.alarm_id, `${fmt(a.value)} / ${fmt(a.limit)} ${a.unit}`,
        utc(a.raised_utc_ns), utc(a.cleared_utc_ns), a.acknowledged_by ? `${a.acknowledged_by} ${utc(a.acknowledged_utc_ns)}` : "",
        a.detail];
      for (const v of cells) {
        const td = document.createElement("td");
        td.textContent = String(v);
        tr.appendChild(td);
      }
      const td = document.createElement("td");
      if (unacknowledged(a)) {
        const b = document.createElement("button");
        b.textContent = "ACK";
        b.className = "ack";
        b.addEventListener("click", () => acknowledge(a.alarm_id));
        td.appendChild(b);
      }
      tr.appendChild(td);
      $("alarm-rows").appendChild(tr);
    }
  };

  out.onAlarm = (m) => {
    out.samples++;
    const had = out.alarms.get(m.alarm_id);
    if (had && had.seq >= m.seq) return;  // a repeat, or an older sample from the history
    out.alarms.set(m.alarm_id, m);
    render();
  };
  out.acknowledge = acknowledge;
  render();
})();
