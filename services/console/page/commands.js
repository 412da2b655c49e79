// The operator's commands from the page (docs/console.md, "Commands"): each button POSTs
// {"command", "operator"} to /api/command with the token typed in (kept in this tab's
// sessionStorage only) as a bearer token; the console's answer is shown beside the buttons.
// What was done, by whom and when, comes back as OperatorAction samples (console.js).
// STOP asks for a confirmation first. window.despinCommands exposes the last answer (tests).
"use strict";
(() => {
  const $ = (id) => document.getElementById(id);
  const out = { last: null, sent: 0, answered: 0 };
  window.despinCommands = out;
  for (const [id, key] of [["cmd-token", "despin.token"], ["cmd-operator", "despin.operator"]]) {
    $(id).value = sessionStorage.getItem(key) ?? $(id).value;
    $(id).addEventListener("change", () => sessionStorage.setItem(key, $(id).value));
  }
  const show = (status, answer) => {
    out.last = { status, ...answer };
    out.answered++;
    const a = $("cmd-answer");
    a.textContent = status === 200 ? `${answer.command}: accepted (RunControl ${answer.run_control_seq})`
      : `${answer.command ?? "command"} refused (${status}): ${answer.reason}`;
    a.className = `answer ${status === 200 ? "accepted" : "refused"}`;
  };
  const send = async (command) => {
    if (command === "STOP" && !window.confirm("STOP ends the run for every service. Stop the run?")) return;
    out.sent++;
    const headers = { "Content-Type": "application/json" };
    const token = $("cmd-token").value.trim();
    if (token) headers.Authorization = `Bearer ${token}`;
    try {
      const r = await fetch("/api/command", { method: "POST", headers,
        body: JSON.stringify({ command, operator: $("cmd-operator").value.trim() || "operator" }) });
      show(r.status, await r.json());
    } catch (e) {
      show(0, { command, reason: `no answer from the console (${e.message})` });
    }
  };
  for (const c of ["PAUSE", "RESUME", "HOLD_FIRE", "RELEASE_FIRE", "STOP"]) $(`cmd-${c}`).addEventListener("click", () => send(c));
})();
