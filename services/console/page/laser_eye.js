// The laser's-eye view (docs/console.md; the paper's Fig. 8): the target as the laser sees it
// now — its mesh (/despin/scene/target) turned by the last FrameTransform's q_BN (/despin/tf)
// and projected along the line of sight from the laser to the centre of mass — with the aim
// points of the previous pulses (light red, turned with the body) and the current aim point
// (red cross), from /despin/scene/pulse. uPlot draws the axes and scales (image right / up
// [m]); the silhouette and the marks are drawn in its draw hook. window.despinLaserEye holds
// what is drawn (the page test reads it).
"use strict";
(() => {
  if (!window.uPlot || !window.despinListen) return;
  const HISTORY = 2000;  // aim points kept
  const view = { mesh: null, laser: [-80, 0, 0], q: [0, 0, 0, 1], aims: [], current: null, drawn: { triangles: 0, aims: 0 }, dirty: false };
  window.despinLaserEye = view;

  // v_N = q_BN * v_B with q = (x, y, z, w) as Foxglove writes it.
  const rotate = (q, v) => {
    const [x, y, z, w] = q;
    const tx = 2 * (y * v[2] - z * v[1]), ty = 2 * (z * v[0] - x * v[2]), tz = 2 * (x * v[1] - y * v[0]);
    return [v[0] + w * tx + (y * tz - z * ty), v[1] + w * ty + (z * tx - x * tz), v[2] + w * tz + (x * ty - y * tx)];
  };
  const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  const unit = (a) => { const n = Math.hypot(...a) || 1; return a.map((c) => c / n); };
  // The camera: looking from the laser at the centre of mass, N's z up (N's y when along z).
  const camera = () => {
    const d = unit(view.laser.map((c) => -c));
    let up = [0, 0, 1];
    if (Math.abs(dot(up, d)) > 0.99) up = [0, 1, 0];
    up = unit(up.map((c, i) => c - dot(up, d) * d[i]));
    return { d, up, right: cross(d, up) };
  };

  const el = document.getElementById("laser-eye");
  const size = 420;
  let R = 2;  // half the image [m], from the mesh
  const chart = new uPlot({
    width: size, height: size,
    scales: { x: { time: false, auto: false, range: () => [-R, R] }, y: { auto: false, range: () => [-R, R] } },
    axes: [{ label: "image right [m]" }, { label: "image up [m]" }],
    legend: { show: false }, cursor: { show: false },
    series: [{}, { label: "aim", stroke: "transparent" }],
    hooks: { draw: [(u) => paint(u)] },
  }, [[0], [null]], el);

  const paint = (u) => {
    const ctx = u.ctx, cam = camera();
    const X = (p) => u.valToPos(dot(p, cam.right), "x", true), Y = (p) => u.valToPos(dot(p, cam.up), "y", true);
    ctx.save();
    ctx.beginPath();
    ctx.rect(u.bbox.left, u.bbox.top, u.bbox.width, u.bbox.height);
    ctx.clip();
    let n = 0;
    if (view.mesh) {
      const faces = [];
      for (const list of view.mesh) {
        const pts = list.points.map((p) => rotate(view.q, [p.x, p.y, p.z]));
        for (let i = 0; i + 2 < list.indices.length; i += 3) {
          const a = pts[list.indices[i]], b = pts[list.indices[i + 1]], c = pts[list.indices[i + 2]];
          const normal = unit(cross(b.map((v, k) => v - a[k]), c.map((v, k) => v - a[k])));
          const facing = -dot(normal, cam.d);
          if (facing <= 0) continue;  // turned away from the laser
          faces.push({ a, b, c, depth: dot(a, cam.d) + dot(b, cam.d) + dot(c, cam.d), shade: 0.35 + 0.65 * facing, color: list.color });
        }
      }
      faces.sort((f, g) => g.depth - f.depth);  // far first
      for (const f of faces) {
        const k = f.shade;
        ctx.fillStyle = `rgb(${255 * f.color.r * k},${255 * f.color.g * k},${255 * f.color.b * k})`;
        ctx.beginPath();
        ctx.moveTo(X(f.a), Y(f.a));
        ctx.lineTo(X(f.b), Y(f.b));
        ctx.lineTo(X(f.c), Y(f.c));
        ctx.closePath();
        ctx.fill();
      }
      n = faces.length;
    }
    let shown = 0;
    ctx.fillStyle = "rgba(255, 120, 120, 0.75)";
    for (const p of view.aims) {
      const q = rotate(view.q, p);
      if (dot(q, cam.d) > 0.05 * R) continue;  // on the far side now
      ctx.beginPath();
      ctx.arc(X(q), Y(q), 2.5, 0, 2 * Math.PI);
      ctx.fill();
      shown++;
    }
    if (view.current) {
      const q = rotate(view.q, view.current), x = X(q), y = Y(q);
      ctx.strokeStyle = "#e00000";
      ctx.lineWidth = 3;
      ctx.beginPath();
      ctx.moveTo(x - 9, y - 9); ctx.lineTo(x + 9, y + 9);
      ctx.moveTo(x - 9, y + 9); ctx.lineTo(x + 9, y - 9);
      ctx.stroke();
    }
    ctx.restore();
    view.drawn = { triangles: n, aims: shown };
  };

  window.despinListen("/despin/scene/target", (m) => {
    for (const e of m.entities) {
      if (e.id === "target") {
        view.mesh = e.triangles;
        let r = 0;
        for (const l of e.triangles) for (const p of l.points) r = Math.max(r, Math.hypot(p.x, p.y, p.z));
        R = 1.1 * r;
        chart.setScale("x", { min: -R, max: R });
        chart.setScale("y", { min: -R, max: R });
      }
      if (e.id === "laser" && e.spheres.length) { const p = e.spheres[0].pose.position; view.laser = [p.x, p.y, p.z]; }
    }
    view.dirty = true;
  });
  window.despinListen("/despin/tf", (m) => {
    const r = m.rotation;
    view.q = [r.x, r.y, r.z, r.w];
    view.dirty = true;
  });
  window.despinListen("/despin/scene/pulse", (m) => {
    const aim = m.entities.find((e) => e.id === "aim");
    if (!aim || aim.spheres.length === 0) { view.current = null; return; }
    const p = aim.spheres[0].pose.position;
    if (view.current) view.aims.push(view.current);
    if (view.aims.length > HISTORY) view.aims.shift();
    view.current = [p.x, p.y, p.z];
    view.dirty = true;
  });
  setInterval(() => {
    if (!view.dirty) return;
    view.dirty = false;
    chart.redraw(false, true);
  }, 200);
})();
