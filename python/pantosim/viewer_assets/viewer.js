/* pantosim view: the page's script. It reads the data pantosim.viewer embeds (JSON, with the
 * long series as base64 float32), builds the animation, the force chart, the sweep charts and
 * the tables with uPlot, and exposes a small read-only state for tests and benchmarks as
 * window.pantosimView (docs/viewer.md). It fetches nothing. */
(function () {
  "use strict";

  const state = (window.pantosimView = {
    ready: false,
    errors: [],
    timings: {},
    frame: 0,
    time: 0,
    frameCount: 0,
    drawn: [], // per track: {x_m, px, frame} of the last pantograph drawn on the contact wire
    sweepCharts: [],
  });
  window.addEventListener("error", (e) => state.errors.push(String(e.message || e)));

  const PALETTE = ["#1f77b4", "#d95f02", "#2ca02c", "#9467bd", "#c2185b", "#17becf", "#8c6d31", "#e7298a"];
  const WIRE_PALETTE = ["#2b2b2b", "#7b3294", "#1b7837", "#b35806", "#2166ac", "#762a83"];
  const FOLLOW_HALF_WIDTH_M = 50;
  const dpr = () => uPlot.pxRatio || window.devicePixelRatio || 1;

  // ---- data -------------------------------------------------------------------------------
  const t0 = performance.now();
  const DATA = JSON.parse(document.getElementById("pantosim-data").textContent);

  function f32(b64) {
    if (b64 == null) return null;
    const s = atob(b64);
    const bytes = new Uint8Array(s.length);
    for (let i = 0; i < s.length; i++) bytes[i] = s.charCodeAt(i);
    return new Float32Array(bytes.buffer);
  }

  const runs = DATA.runs;
  const sweeps = DATA.sweeps;
  const tracks = []; // one per (run, pantograph)
  runs.forEach((run, r) => {
    run.index = r;
    run.wireColor = WIRE_PALETTE[r % WIRE_PALETTE.length];
    run.pantographs.forEach((p, k) => {
      const track = {
        run: r,
        p: k,
        name: p.name,
        label: runs.length > 1 ? `${run.label}: ${p.name}` : p.name,
        color: PALETTE[tracks.length % PALETTE.length],
        t: f32(p.time),
        x: f32(p.position),
        force: f32(p.force),
        filtered: f32(p.filtered),
        head: f32(p.head),
        wire: f32(p.wire_height),
        info: p,
      };
      tracks.push(track);
    });
    const fr = run.frames;
    if (fr) {
      fr.x = f32(fr.positions);
      fr.mm = {};
      for (const w of Object.keys(fr.wires)) {
        const m = f32(fr.wires[w]);
        for (let i = 0; i < m.length; i++) m[i] *= 1000;
        fr.mm[w] = m;
      }
      fr.px = f32(fr.pantograph_x);
    }
  });
  state.timings.decode_ms = performance.now() - t0;

  // ---- helpers ----------------------------------------------------------------------------
  function el(tag, attrs, ...children) {
    const e = document.createElement(tag);
    if (attrs) for (const [k, v] of Object.entries(attrs)) {
      if (k === "class") e.className = v;
      else if (k === "text") e.textContent = v;
      else e.setAttribute(k, v);
    }
    for (const c of children) if (c != null) e.append(c);
    return e;
  }
  function fmt(v, digits = 1) {
    if (v == null || !isFinite(v)) return "–";
    return Number(v).toFixed(digits);
  }
  function alpha(color, a) {
    const n = parseInt(color.slice(1), 16);
    return `rgba(${(n >> 16) & 255},${(n >> 8) & 255},${n & 255},${a})`;
  }
  /** Largest i with a[i] <= v (0 when v is before a[0]); a ascending. */
  function floorIndex(a, v) {
    let lo = 0, hi = a.length - 1;
    if (hi < 0 || v < a[0]) return 0;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (a[mid] <= v) lo = mid; else hi = mid - 1;
    }
    return lo;
  }
  function nearestIndex(a, v) {
    const i = floorIndex(a, v);
    return i + 1 < a.length && Math.abs(a[i + 1] - v) < Math.abs(a[i] - v) ? i + 1 : i;
  }
  function width(container) {
    return Math.max(320, Math.floor(container.getBoundingClientRect().width || 900));
  }

  // ---- the timeline: every frame time of every run (or, without frames, the histories) ----
  const timeline = (() => {
    const all = [];
    for (const run of runs) if (run.frames) all.push(...run.frames.times);
    if (all.length === 0) {
      let lo = Infinity, hi = -Infinity;
      for (const tr of tracks) if (tr.t.length) { lo = Math.min(lo, tr.t[0]); hi = Math.max(hi, tr.t[tr.t.length - 1]); }
      if (!isFinite(lo)) return [0];
      const n = 400;
      return Array.from({ length: n + 1 }, (_, i) => lo + ((hi - lo) * i) / n);
    }
    all.sort((a, b) => a - b);
    const out = [all[0]];
    for (const t of all) if (t - out[out.length - 1] > 1e-9) out.push(t);
    return out;
  })();
  state.frameCount = timeline.length;

  function runFrame(run, t) {
    return run.frames ? floorIndex(run.frames.times, t + 1e-9) : -1;
  }
  /** Where a track's pantograph is at time t: the frame's own position when there are frames. */
  function trackState(tr, t) {
    const run = runs[tr.run];
    const fr = run.frames;
    const k = nearestIndex(tr.t, t);
    let x = tr.x[k];
    const f = runFrame(run, t);
    if (fr && fr.px && tr.p < fr.num_pantographs) x = fr.px[f * fr.num_pantographs + tr.p];
    return { k, x, strip_mm: stripHeight(tr, k), head_mm: tr.head[k] * 1000, force: tr.force[k], filtered: tr.filtered ? tr.filtered[k] : null };
  }
  /** Where the strip is drawn, in the wire's datum (mm): on the wire while in contact; out of
   * contact, where it left the wire plus the head's own motion since. (The head's displacement
   * is from the pantograph's static position, the wire's from the wire's sagged static shape:
   * the two datums differ along a sagged line, so the head is never drawn by its own value.) */
  function stripHeight(tr, k) {
    if (tr.force[k] > 0) return tr.wire[k] * 1000;
    let c = k;
    while (c > 0 && k - c < 100000 && !(tr.force[c] > 0)) c--;
    return (tr.wire[c] + tr.head[k] - tr.head[c]) * 1000;
  }

  // ---- layout marks (spans, supports, droppers, any further family) ------------------------
  const marks = (() => {
    const spans = [], supports = [], droppers = [], extra = {};
    const add = (list, item, same) => { if (!list.some((o) => same(o, item))) list.push(item); };
    for (const run of runs) {
      const L = run.layout || {};
      for (const x of L.span_boundaries_m || []) add(spans, x, (a, b) => Math.abs(a - b) < 1e-6);
      for (const s of L.supports || []) add(supports, s, (a, b) => a.wire === b.wire && Math.abs(a.x_m - b.x_m) < 1e-6);
      for (const d of L.droppers || []) add(droppers, d, (a, b) => Math.abs(a.x_m - b.x_m) < 1e-6 && a.upper_wire === b.upper_wire);
      for (const [family, list] of Object.entries(L)) {
        if (["span_boundaries_m", "supports", "droppers"].includes(family) || !Array.isArray(list)) continue;
        extra[family] = extra[family] || [];
        for (const o of list) if (o && typeof o.x_m === "number") add(extra[family], o, (a, b) => Math.abs(a.x_m - b.x_m) < 1e-6 && a.wire === b.wire);
      }
    }
    return { spans, supports, droppers, extra };
  })();
  const contactWires = new Set(runs.map((r) => r.contact_wire));

  function inPlot(u, px) {
    return px >= u.bbox.left - 1 && px <= u.bbox.left + u.bbox.width + 1;
  }
  function drawVertical(u, x, color, dash) {
    const px = u.valToPos(x, "x", true);
    if (!inPlot(u, px)) return;
    const ctx = u.ctx;
    ctx.save();
    ctx.strokeStyle = color;
    ctx.lineWidth = dpr();
    ctx.setLineDash(dash || []);
    ctx.beginPath();
    ctx.moveTo(px, u.bbox.top);
    ctx.lineTo(px, u.bbox.top + u.bbox.height);
    ctx.stroke();
    ctx.restore();
  }
  function triangle(u, x, fill, stroke) {
    const px = u.valToPos(x, "x", true);
    if (!inPlot(u, px)) return;
    const s = 5 * dpr(), y = u.bbox.top + u.bbox.height;
    const ctx = u.ctx;
    ctx.save();
    ctx.setLineDash([]);
    ctx.beginPath();
    ctx.moveTo(px, y - 2 * s);
    ctx.lineTo(px - s, y);
    ctx.lineTo(px + s, y);
    ctx.closePath();
    ctx.fillStyle = fill;
    ctx.fill();
    ctx.strokeStyle = stroke;
    ctx.lineWidth = dpr();
    ctx.stroke();
    ctx.restore();
  }
  function diamond(u, x, color) {
    const px = u.valToPos(x, "x", true);
    if (!inPlot(u, px)) return;
    const s = 4 * dpr(), y = u.bbox.top + u.bbox.height - 3 * s;
    const ctx = u.ctx;
    ctx.save();
    ctx.setLineDash([]);
    ctx.beginPath();
    ctx.moveTo(px, y - s); ctx.lineTo(px + s, y); ctx.lineTo(px, y + s); ctx.lineTo(px - s, y);
    ctx.closePath();
    ctx.fillStyle = color;
    ctx.fill();
    ctx.restore();
  }
  function tick(u, x, color) {
    const px = u.valToPos(x, "x", true);
    if (!inPlot(u, px)) return;
    const ctx = u.ctx, y = u.bbox.top + u.bbox.height;
    ctx.save();
    ctx.setLineDash([]);
    ctx.strokeStyle = color;
    ctx.lineWidth = dpr();
    ctx.beginPath();
    ctx.moveTo(px, y);
    ctx.lineTo(px, y - 7 * dpr());
    ctx.stroke();
    ctx.restore();
  }
  /** Spans, supports and droppers; `wire` limits supports and droppers to one wire. */
  function drawMarks(u, wire) {
    for (const x of marks.spans) drawVertical(u, x, "rgba(90,100,110,0.45)", [4 * dpr(), 4 * dpr()]);
    for (const d of marks.droppers) {
      if (wire == null || d.upper_wire === wire || d.lower_wire === wire) tick(u, d.x_m, "rgba(60,60,60,0.75)");
    }
    for (const s of marks.supports) {
      if (wire != null && s.wire !== wire) continue;
      if (contactWires.has(s.wire)) triangle(u, s.x_m, "#c0392b", "#7b1d12");
      else triangle(u, s.x_m, "#ffffff", "#333333");
    }
    for (const list of Object.values(marks.extra)) {
      for (const o of list) if (wire == null || o.wire == null || o.wire === wire) diamond(u, o.x_m, "#8e44ad");
    }
  }
  function marksLegend(wire) {
    const items = [el("span", { text: "┆ span boundary" })];
    const supports = marks.supports.filter((s) => wire == null || s.wire === wire);
    if (supports.some((s) => contactWires.has(s.wire))) items.push(el("span", { text: "▲ (red) support on the contact wire (registration)" }));
    const others = [...new Set(supports.filter((s) => !contactWires.has(s.wire)).map((s) => s.wire))];
    if (others.length) items.push(el("span", { text: `△ support on the ${others.join(", ")}` }));
    if (marks.droppers.length) items.push(el("span", { text: "╷ dropper" }));
    for (const family of Object.keys(marks.extra)) items.push(el("span", { text: `◆ ${family.replace(/_/g, " ")}` }));
    return el("div", { class: "marks" }, ...items);
  }

  // ---- page skeleton ----------------------------------------------------------------------
  const app = document.getElementById("app");
  const header = el("header", null, el("h1", { text: "pantosim view" }));
  // The header names a case by its file name; the path it was run from (this machine's own) is
  // the tooltip.
  const fileName = (path) => String(path || "").split(/[\\/]/).pop();
  for (const run of runs) {
    const speed = run.run && run.run.speed_kmh != null ? `, ${run.run.speed_kmh} km/h` : "";
    header.append(el("p", { class: "sub", title: run.case, text: `${run.label}: ${fileName(run.case)}${speed}; ${run.catenary.name || ""} (${fmt(run.catenary.length_m, 1)} m, ${run.catenary.num_spans} spans)` }));
  }
  for (const sw of sweeps) {
    header.append(el("p", { class: "sub", title: sw.case, text: `${sw.label}: sweep of ${fileName(sw.case)} over ${sw.keys.join(", ")} (${sw.points.length} points)` }));
  }
  app.append(header);
  const allNotes = [];
  for (const run of runs) for (const n of run.notes) allNotes.push(`${run.label}: ${n}`);
  for (const sw of sweeps) for (const n of sw.notes) allNotes.push(`${sw.label}: ${n}`);
  if (allNotes.length) app.append(el("div", { class: "notes", id: "notes" }, ...allNotes.map((n) => el("p", { text: n }))));

  // ---- animation --------------------------------------------------------------------------
  const wireCharts = [];
  const forceCharts = [];
  let follow = -1; // track index followed, -1 = whole line
  let playing = false;

  const animation = el("section", { id: "animation" });
  const controls = el("div", { class: "controls" });
  const playButton = el("button", { id: "play", type: "button", title: "play / pause (space)", text: "▶ play" });
  const prevButton = el("button", { type: "button", title: "previous frame", text: "◀" });
  const nextButton = el("button", { type: "button", title: "next frame", text: "▶" });
  const slider = el("input", { id: "time-slider", type: "range", min: "0", max: String(timeline.length - 1), step: "1", value: "0" });
  const readout = el("span", { class: "readout", id: "time-readout" });
  const speedSelect = el("select", { id: "play-speed", title: "playback speed" });
  for (const [value, text] of [["frames", "every frame"], ["0.1", "0.1× real time"], ["0.25", "0.25× real time"], ["0.5", "0.5× real time"], ["1", "real time"], ["2", "2× real time"]]) {
    speedSelect.append(el("option", { value, text }));
  }
  const viewSelect = el("select", { id: "follow", title: "what the wire charts show" });
  viewSelect.append(el("option", { value: "-1", text: "whole line" }));
  tracks.forEach((tr, i) => viewSelect.append(el("option", { value: String(i), text: `follow ${tr.label} (±${FOLLOW_HALF_WIDTH_M} m)` })));
  const fitWires = el("input", { type: "checkbox", id: "fit-wires", checked: "checked" });
  fitWires.addEventListener("change", () => setFrame(state.frame));
  controls.append(playButton, prevButton, nextButton, slider, readout, el("label", { text: "speed" }), speedSelect, el("label", { text: "view" }), viewSelect,
    el("label", { for: "fit-wires", title: "the displacement axes span the frames while a pantograph is in its statistics window (untick: every frame)" }, fitWires, " axes fitted to the statistics window"));
  const panReadout = el("div", { class: "pantograph-readout", id: "pantograph-readout" });
  animation.append(el("h2", { text: "Wires and pantographs" }), controls, panReadout);
  app.append(animation);

  const wireNames = [];
  for (const run of runs) if (run.frames) for (const w of run.wires) if (run.frames.mm[w] && !wireNames.includes(w)) wireNames.push(w);

  function buildWireChart(wire) {
    const members = runs.filter((r) => r.frames && r.frames.mm[wire]);
    // One x array when every run samples the same points, else their union.
    const same = members.every((r) => r.frames.x.length === members[0].frames.x.length && r.frames.x.every((v, i) => Math.abs(v - members[0].frames.x[i]) < 1e-6));
    let xs, maps = null;
    if (same) xs = Float64Array.from(members[0].frames.x);
    else {
      const set = new Set();
      for (const r of members) for (const v of r.frames.x) set.add(v);
      xs = Float64Array.from([...set].sort((a, b) => a - b));
      const index = new Map();
      xs.forEach((v, i) => index.set(v, i));
      maps = members.map((r) => Int32Array.from(r.frames.x, (v) => index.get(v)));
    }
    const rangeOf = (key) => {
      let lo = Infinity, hi = -Infinity;
      for (const r of members) { lo = Math.min(lo, r.frames[key][wire][0] * 1000); hi = Math.max(hi, r.frames[key][wire][1] * 1000); }
      if (!(hi - lo > 1e-3)) { lo -= 1; hi += 1; }
      const pad = 0.08 * (hi - lo);
      return [lo - pad, hi + pad];
    };
    const yAll = rangeOf("ranges_m"), yWindow = rangeOf("window_ranges_m");
    const isContact = contactWires.has(wire);
    const box = el("div", { class: "chart", id: `wire-${wire}` });
    animation.append(box);
    const buffers = members.map(() => (maps ? new Array(xs.length).fill(null) : null));
    const dataAt = (t) => {
      const data = [xs];
      members.forEach((r, j) => {
        const f = runFrame(r, t), n = r.frames.num_points;
        const row = r.frames.mm[wire].subarray(f * n, (f + 1) * n);
        if (!maps) data.push(row);
        else {
          const b = buffers[j];
          b.fill(null);
          for (let i = 0; i < n; i++) b[maps[j][i]] = row[i];
          data.push(b);
        }
      });
      return data;
    };
    const opts = {
      width: width(animation),
      height: isContact ? 260 : 190,
      title: `${wire}: displacement from the static position (mm)${isContact ? ", with the pantographs" : ""}`,
      scales: { x: { time: false }, y: { range: () => (fitWires.checked ? yWindow : yAll) } },
      axes: [{ label: "x along the line (m)" }, { label: "mm", size: 60 }],
      series: [{ label: "x (m)", value: (u, v) => (v == null ? "–" : v.toFixed(2)) }].concat(
        members.map((r, j) => ({
          label: runs.length > 1 ? r.label : wire,
          stroke: r.wireColor,
          width: 1.5,
          dash: j > 0 ? [6, 3] : undefined,
          spanGaps: true,
          points: { show: false },
          value: (u, v) => (v == null ? "–" : v.toFixed(2) + " mm"),
        }))
      ),
      cursor: { sync: { key: "pantosim-wires" }, points: { show: false } },
      hooks: {
        draw: [(u) => { drawMarks(u, wire); drawPantographs(u, wire); }],
        setScale: [(u, key) => {
          // a zoom (drag, double-click) of the whole-line view: kept for the next frames, shared
          if (key !== "x" || follow >= 0 || u.scales.x.min == null) return;
          chart.range = [u.scales.x.min, u.scales.x.max];
          syncWireScales(u);
        }],
      },
    };
    // The x range the whole-line view shows (the line until the user zooms); set on every frame.
    const chart = { wire, u: null, dataAt, isContact, box, full: [xs[0], xs[xs.length - 1]], range: [xs[0], xs[xs.length - 1]] };
    const u = (chart.u = new uPlot(opts, dataAt(timeline[0]), box));
    wireCharts.push(chart);
    box.append(marksLegend(wire));
    if (isContact) {
      box.append(el("div", { class: "chart-note", text: "Each pantograph is drawn at its contact point with its strips (■, at their offsets; visible when zoomed in): on the wire while in contact, and during a loss of contact where it left the wire plus its head's own motion since. Drag to zoom, double-click for the whole line." }));
    }
    return chart;
  }

  let syncing = false;
  function syncWireScales(src) {
    if (syncing || follow >= 0) return;
    syncing = true;
    for (const c of wireCharts) {
      if (c.u === src) continue;
      c.range = [src.scales.x.min, src.scales.x.max];
      if (c.u.scales.x.min !== c.range[0] || c.u.scales.x.max !== c.range[1]) c.u.setScale("x", { min: c.range[0], max: c.range[1] });
    }
    syncing = false;
  }

  function drawPantographs(u, wire) {
    const t = state.time;
    const contact = contactWires.has(wire);
    const ctx = u.ctx, d = dpr();
    tracks.forEach((tr, i) => {
      const run = runs[tr.run];
      if (!run.frames || !run.frames.mm[wire]) return;
      const s = trackState(tr, t);
      const px = u.valToPos(s.x, "x", true);
      const visible = inPlot(u, px) && s.x >= -1e-9 && s.x <= (run.catenary.length_m || Infinity) + 1e-9;
      if (!contact || wire !== run.contact_wire) {
        if (visible) drawVertical(u, s.x, alpha(tr.color, 0.55), [2 * d, 3 * d]);
        return;
      }
      state.drawn[i] = { x_m: s.x, px: visible ? px / d : null, frame: state.frame };
      if (!visible) return;
      const top = u.bbox.top, bottom = u.bbox.top + u.bbox.height;
      const hy = Math.min(bottom, Math.max(top, u.valToPos(s.strip_mm, "y", true)));
      const strips = tr.info.strips.length ? tr.info.strips.map((q) => q.offset_m) : [0];
      const lo = Math.min(...strips), hi = Math.max(...strips);
      let x0 = u.valToPos(s.x + lo, "x", true), x1 = u.valToPos(s.x + hi, "x", true);
      if (x1 - x0 < 14 * d) { const c = (x0 + x1) / 2; x0 = c - 7 * d; x1 = c + 7 * d; }
      ctx.save();
      ctx.setLineDash([]);
      ctx.strokeStyle = tr.color;
      ctx.fillStyle = tr.color;
      ctx.lineWidth = 2 * d;
      // mast and frame: from the bottom of the chart to the head
      ctx.beginPath();
      ctx.moveTo(px, bottom);
      ctx.lineTo(px, hy + 4 * d);
      ctx.stroke();
      ctx.beginPath();
      ctx.moveTo(px - 8 * d, bottom);
      ctx.lineTo(px, hy + 4 * d);
      ctx.lineTo(px + 8 * d, bottom);
      ctx.stroke();
      // head and strips
      ctx.fillRect(x0, hy + 2 * d, x1 - x0, 2 * d);
      for (const off of strips) {
        const sx = u.valToPos(s.x + off, "x", true);
        ctx.fillStyle = "#111";
        ctx.fillRect(sx - 2.5 * d, hy - 2 * d, 5 * d, 4 * d);
      }
      ctx.fillStyle = tr.color;
      ctx.font = `${11 * d}px system-ui, sans-serif`;
      // right of the mast, kept inside the plot, one line per pantograph so that close ones
      // do not write over each other
      const width = ctx.measureText(tr.label).width;
      const lx = Math.max(u.bbox.left + 2 * d, Math.min(px + 10 * d, u.bbox.left + u.bbox.width - width - 4 * d));
      ctx.fillText(tr.label, lx, bottom - 6 * d - i * 13 * d);
      ctx.restore();
    });
  }

  if (wireNames.length === 0) {
    animation.append(el("p", { class: "chart-note", text: "No snapshots: the slider moves the pantographs along the force chart only." }));
  } else {
    for (const w of wireNames) buildWireChart(w);
  }

  // ---- contact force ----------------------------------------------------------------------
  const forceSection = el("section", { id: "force" }, el("h2", { text: "Contact force against position" }));
  app.append(forceSection);
  const fitBox = el("input", { type: "checkbox", id: "fit-window", checked: "checked" });
  const forceControls = el("div", { class: "chart-note" }, fitBox, el("label", { for: "fit-window", text: " fit the force axis to the statistics window" }), " · drag to zoom, double-click to reset, click to move the animation there");
  forceSection.append(forceControls);
  const forceBox = el("div", { class: "chart", id: "force-chart" });
  forceSection.append(forceBox);
  const clipNote = el("div", { class: "chart-note", id: "clip-note" });

  let forceChart = null; // assigned below; the chart's hooks may run while it is being built
  forceChart = (() => {
    if (tracks.length === 0) return null;
    const tables = tracks.map((tr) => {
      const cols = [tr.x, tr.force];
      if (tr.filtered) cols.push(tr.filtered);
      return cols;
    });
    const data = tables.length === 1 ? tables[0].map((c) => c) : uPlot.join(tables);
    const series = [{ label: "x (m)", value: (u, v) => (v == null ? "–" : v.toFixed(2)) }];
    const seriesInfo = [];
    tracks.forEach((tr, i) => {
      series.push({ label: `${tr.label}, raw`, stroke: alpha(tr.color, tr.filtered ? 0.45 : 1), width: 1, spanGaps: true, points: { show: false }, value: (u, v) => (v == null ? "–" : v.toFixed(1) + " N") });
      seriesInfo.push({ track: i, kind: "raw" });
      if (tr.filtered) {
        series.push({ label: `${tr.label}, 0–20 Hz`, stroke: tr.color, width: 2, spanGaps: true, points: { show: false }, value: (u, v) => (v == null ? "–" : v.toFixed(1) + " N") });
        seriesInfo.push({ track: i, kind: "filtered" });
      }
    });
    // The force range inside each track's statistics window.
    let wlo = Infinity, whi = -Infinity, total = 0;
    for (const tr of tracks) {
      const w = tr.info.window;
      for (let k = 0; k < tr.x.length; k++) {
        total++;
        if (w && (tr.t[k] < w.t_min - 1e-9 || tr.t[k] > w.t_max + 1e-9)) continue;
        wlo = Math.min(wlo, tr.force[k]); whi = Math.max(whi, tr.force[k]);
        if (tr.filtered) { wlo = Math.min(wlo, tr.filtered[k]); whi = Math.max(whi, tr.filtered[k]); }
      }
    }
    const pad = 0.08 * (whi - wlo || 10);
    const windowRange = [Math.min(0, wlo - pad), whi + pad];
    let outside = 0;
    for (const tr of tracks) for (let k = 0; k < tr.force.length; k++) if (tr.force[k] > windowRange[1] || tr.force[k] < windowRange[0]) outside++;
    // The statistics windows: one grey band where every track has the same, else one per track.
    const windows = tracks.filter((tr) => tr.info.window);
    const same = windows.every((tr) => Math.abs(tr.info.window.x_min - windows[0].info.window.x_min) < 1e-6 && Math.abs(tr.info.window.x_max - windows[0].info.window.x_max) < 1e-6);
    const bands = same && windows.length
      ? [{ x_min: windows[0].info.window.x_min, x_max: windows[0].info.window.x_max, color: "rgba(110,120,130,0.10)" }]
      : windows.map((tr) => ({ x_min: tr.info.window.x_min, x_max: tr.info.window.x_max, color: alpha(tr.color, 0.08) }));
    const cursors = tracks.map((tr) => { const d = el("div", { class: "cursor-line" }); d.style.borderColor = tr.color; return d; });
    const opts = {
      width: width(forceSection),
      height: 360,
      scales: {
        x: { time: false },
        y: { range: (u, min, max) => (fitBox.checked && isFinite(windowRange[0]) ? windowRange : uPlot.rangeNum(Math.min(0, min), max, 0.08, true)) },
      },
      axes: [{ label: "pantograph position x (m)" }, { label: "contact force (N)", size: 60 }],
      series,
      cursor: { points: { show: false } },
      hooks: {
        drawClear: [(u) => {
          const ctx = u.ctx;
          for (const band of bands) {
            const a = Math.max(u.valToPos(band.x_min, "x", true), u.bbox.left);
            const b = Math.min(u.valToPos(band.x_max, "x", true), u.bbox.left + u.bbox.width);
            if (b <= a) continue;
            ctx.fillStyle = band.color;
            ctx.fillRect(a, u.bbox.top, b - a, u.bbox.height);
          }
        }],
        draw: [(u) => {
          drawMarks(u, null);
          const ctx = u.ctx;
          for (const tr of tracks) {
            const f0 = tr.info.static_uplift_n;
            if (f0 == null) continue;
            const y = u.valToPos(f0, "y", true);
            if (y < u.bbox.top || y > u.bbox.top + u.bbox.height) continue;
            ctx.save();
            ctx.strokeStyle = alpha(tr.color, 0.8);
            ctx.setLineDash([6 * dpr(), 4 * dpr()]);
            ctx.lineWidth = dpr();
            ctx.beginPath();
            ctx.moveTo(u.bbox.left, y);
            ctx.lineTo(u.bbox.left + u.bbox.width, y);
            ctx.stroke();
            ctx.restore();
          }
        }],
        setScale: [() => updateForceCursors()],
        ready: [(u) => { for (const c of cursors) u.over.append(c); }],
      },
    };
    const u = new uPlot(opts, data, forceBox);
    fitBox.addEventListener("change", () => u.setScale("y", { min: u.scales.y.min, max: u.scales.y.max }));
    fitBox.addEventListener("change", () => u.redraw());
    // A click (not a drag) moves the animation to when the first track's pantograph was there.
    let down = null;
    u.over.addEventListener("mousedown", (e) => (down = [e.clientX, e.clientY]));
    u.over.addEventListener("mouseup", (e) => {
      if (!down || Math.abs(e.clientX - down[0]) > 3 || Math.abs(e.clientY - down[1]) > 3) return;
      const x = u.posToVal(e.offsetX, "x");
      const tr = tracks[0];
      const k = Math.min(tr.x.length - 1, floorIndex(tr.x, x));
      setFrame(nearestIndex(timeline, tr.t[k]));
    });
    forceBox.append(marksLegend(null));
    clipNote.textContent = outside
      ? `${outside} of ${total} samples lie outside the force axis fitted to the statistics window (shaded) and are clipped; untick the box to see them.`
      : "Every sample lies within the force axis.";
    forceSection.append(clipNote);
    return { u, cursors, seriesInfo, windowRange };
  })();
  if (forceChart) forceCharts.push(forceChart);

  function updateForceCursors() {
    if (!forceChart) return;
    const u = forceChart.u;
    tracks.forEach((tr, i) => {
      const s = trackState(tr, state.time);
      const px = u.valToPos(s.x, "x");
      const c = forceChart.cursors[i];
      c.style.display = px >= 0 && px <= u.bbox.width / dpr() ? "block" : "none";
      c.style.left = `${px}px`;
    });
  }

  // ---- statistics table ---------------------------------------------------------------------
  if (tracks.length) {
    const sec = el("section", { id: "statistics" }, el("h2", { text: "Statistics (summary.json, raw force over the statistics window)" }));
    const table = el("table", { class: "data" });
    table.append(el("tr", null, ...["pantograph", "F0 (N)", "high (N)", "low (N)", "mean (N)", "σ (N)", "variation (%)", "loss of contact", "window (m)"].map((h, i) => el("th", { class: i === 0 ? "key" : "", text: h }))));
    for (const tr of tracks) {
      const s = tr.info.statistics || {};
      const w = tr.info.window;
      table.append(el("tr", null,
        el("td", { class: "text" }, el("span", { class: "swatch", style: `background:${tr.color}` }), tr.label),
        el("td", { text: fmt(tr.info.static_uplift_n) }),
        el("td", { text: fmt(s.max_n) }), el("td", { text: fmt(s.min_n) }), el("td", { text: fmt(s.mean_n) }),
        el("td", { text: fmt(s.std_n) }), el("td", { text: fmt(s.percent_variation) }),
        el("td", { text: s.loss_of_contact ? `${tr.info.loss_events} event(s), ${fmt(100 * s.loss_fraction, 2)} %` : "none" }),
        el("td", { text: w ? `${fmt(w.x_min)} … ${fmt(w.x_max)}` : "–" })));
    }
    sec.append(table);
    app.append(sec);
  }

  // ---- sweeps -------------------------------------------------------------------------------
  function sweepSection(sw, si) {
    const sec = el("section", { class: "sweep", id: `sweep-${si}` }, el("h2", { text: `Sweep: ${sw.label}` }));
    const axisSelect = el("select", { id: `sweep-${si}-axis` });
    sw.axes.forEach((keys, a) => axisSelect.append(el("option", { value: String(a), text: keys.join(" / ") })));
    sec.append(el("div", { class: "chart-note" }, el("label", { text: "against " }), axisSelect, ` · ${sw.points.length} points, ${sw.points.filter((p) => p.error).length} failed; one line per pantograph${sw.axes.length > 1 ? " and per value of the other keys" : ""}`));
    const grid = el("div", { class: "sweep-grid" });
    sec.append(grid);
    let charts = [];
    function build() {
      for (const c of charts) c.u.destroy();
      charts = [];
      grid.textContent = "";
      state.sweepCharts = state.sweepCharts.filter((c) => c.sweep !== si);
      const a = Number(axisSelect.value);
      const key = sw.axes[a][0];
      const values = sw.points.map((p) => p.values[key]);
      const numeric = values.every((v) => typeof v === "number");
      const categories = numeric ? null : [...new Set(values.map((v) => JSON.stringify(v)))];
      const xOf = (v) => (numeric ? v : categories.indexOf(JSON.stringify(v)));
      const others = sw.axes.filter((_, b) => b !== a);
      const groupOf = (p) => others.map((keys) => keys.map((k) => `${k}=${JSON.stringify(p.values[k])}`).join(", ")).join("; ");
      const groups = [...new Set(sw.points.map(groupOf))];
      for (const stat of sw.statistics) {
        const tables = [], labels = [];
        let n = 0;
        groups.forEach((g) => {
          for (let p = 0; p < sw.num_pantographs; p++) {
            const pts = sw.points.filter((q) => groupOf(q) === g && !q.error && q.statistics[p]);
            const xy = pts.map((q) => [xOf(q.values[key]), q.statistics[p][stat.key]]).filter((v) => v[1] != null).sort((m, k) => m[0] - k[0]);
            if (!xy.length) continue;
            tables.push([xy.map((v) => v[0]), xy.map((v) => v[1])]);
            n += xy.length;
            labels.push([g, sw.num_pantographs > 1 ? `pantograph ${p + 1}` : ""].filter(Boolean).join(", ") || stat.label);
          }
        });
        if (!tables.length) continue;
        const data = tables.length === 1 ? tables[0] : uPlot.join(tables);
        const box = el("div", { class: "chart sweep-chart" });
        grid.append(box);
        const u = new uPlot({
          width: Math.max(360, Math.floor((grid.getBoundingClientRect().width || 900) / 2) - 16),
          height: 230,
          title: stat.label,
          scales: { x: { time: false } },
          axes: [{ label: sw.axes[a].join(" / "), values: numeric ? undefined : (u, ticks) => ticks.map((t) => (Number.isInteger(t) && categories[t] != null ? JSON.parse(categories[t]) : "")) }, { size: 56 }],
          legend: { show: labels.length > 1 },
          series: [{ label: key }].concat(labels.map((l, i) => ({ label: l, stroke: PALETTE[i % PALETTE.length], width: 1.5, spanGaps: true, points: { show: true, size: 6 } }))),
        }, data, box);
        charts.push({ u });
        state.sweepCharts.push({ sweep: si, statistic: stat.key, series: tables.length, points: n });
      }
    }
    axisSelect.addEventListener("change", build);
    // The table of every point
    const table = el("table", { class: "data" });
    const statKeys = ["max_n", "min_n", "mean_n", "std_n", "percent_variation", "loss_fraction"];
    table.append(el("tr", null, ...sw.keys.map((k) => el("th", { class: "key", text: k })), ...(sw.num_pantographs > 1 ? [el("th", { text: "pantograph" })] : []), ...statKeys.map((k) => el("th", { text: sw.statistics.find((s) => s.key === k).label })), el("th", { text: "error" })));
    for (const p of sw.points) {
      const rows = p.error ? [null] : p.statistics;
      rows.forEach((s, i) => table.append(el("tr", null,
        ...sw.keys.map((k) => el("td", { class: "key", text: JSON.stringify(p.values[k]) })),
        ...(sw.num_pantographs > 1 ? [el("td", { text: s ? String(i + 1) : "" })] : []),
        ...statKeys.map((k) => el("td", { text: s ? fmt(s[k], 2) : "" })),
        el("td", { class: p.error ? "error" : "", text: p.error || "" }))));
    }
    sec.append(el("div", { class: "scroll" }, table));
    const info = el("table", { class: "data" });
    info.append(el("tr", null, el("th", { class: "key", text: "case" }), el("td", { class: "text", text: sw.case })));
    if (sw.overrides.length) info.append(el("tr", null, el("th", { class: "key", text: "--set" }), el("td", { class: "text", text: sw.overrides.join(" ") })));
    sec.append(info);
    app.append(sec);
    build();
  }
  sweeps.forEach(sweepSection);

  // ---- inputs -------------------------------------------------------------------------------
  if (runs.length) {
    const sec = el("section", { id: "inputs" }, el("h2", { text: "Inputs (the resolved case.toml)" }));
    const keys = [];
    const maps = runs.map((r) => new Map(r.inputs));
    for (const r of runs) for (const [k] of r.inputs) if (!keys.includes(k)) keys.push(k);
    const filter = el("input", { type: "search", placeholder: "filter keys, e.g. tension or pantographs[1]" });
    const onlyDiff = el("input", { type: "checkbox", id: "only-diff" });
    sec.append(el("div", { class: "filter" }, filter, runs.length > 1 ? el("label", { for: "only-diff", text: "  " }, onlyDiff, " only the keys that differ") : null));
    const table = el("table", { class: "data", id: "inputs-table" });
    table.append(el("tr", null, el("th", { class: "key", text: "key" }), ...runs.map((r) => el("th", { class: "key", text: r.label }))));
    const rows = [];
    for (const k of keys) {
      const vals = maps.map((m) => (m.has(k) ? m.get(k) : "–"));
      const differs = vals.some((v) => v !== vals[0]);
      const tr = el("tr", { class: differs ? "diff" : "" }, el("td", { class: "key", text: k }), ...vals.map((v) => el("td", { class: "key", text: v })));
      rows.push([k, differs, tr]);
      table.append(tr);
    }
    const apply = () => {
      const q = filter.value.trim().toLowerCase();
      for (const [k, differs, tr] of rows) tr.style.display = (!q || k.toLowerCase().includes(q)) && (!onlyDiff.checked || differs) ? "" : "none";
    };
    filter.addEventListener("input", apply);
    onlyDiff.addEventListener("change", apply);
    sec.append(el("div", { class: "scroll" }, table));
    app.append(sec);
  }
  app.append(el("footer", { text: `pantosim ${DATA.version} · charts by uPlot (MIT) · this page is self-contained: it loads nothing from the network` }));

  // ---- stepping and playing -------------------------------------------------------------------
  function setFrame(i) {
    i = Math.max(0, Math.min(timeline.length - 1, Math.round(i)));
    state.frame = i;
    const t = (state.time = timeline[i]);
    slider.value = String(i);
    const lead = tracks.length ? trackState(tracks[0], t) : null;
    readout.textContent = `t = ${t.toFixed(3)} s  ·  frame ${i + 1} / ${timeline.length}`;
    for (const c of wireCharts) {
      c.u.batch(() => {
        c.u.setData(c.dataAt(t), false);
        if (follow >= 0) {
          const x = trackState(tracks[follow], t).x;
          c.u.setScale("x", { min: x - FOLLOW_HALF_WIDTH_M, max: x + FOLLOW_HALF_WIDTH_M });
        } else c.u.setScale("x", { min: c.range[0], max: c.range[1] });
      });
    }
    updateForceCursors();
    panReadout.textContent = "";
    for (const tr of tracks) {
      const s = trackState(tr, t);
      panReadout.append(el("span", null, el("span", { class: "swatch", style: `background:${tr.color}` }),
        `${tr.label}: x = ${s.x.toFixed(1)} m, F = ${fmt(s.force)} N${s.filtered != null ? ` (0–20 Hz ${fmt(s.filtered)} N)` : ""}, ${tr.info.head_body} ${fmt(s.head_mm, 1)} mm from its static position${s.force > 0 ? "" : ", out of contact"}`));
    }
    animation.dataset.frame = String(i);
    animation.dataset.time = String(t);
    if (lead) animation.dataset.pantographX = tracks.map((tr) => trackState(tr, t).x.toFixed(4)).join(",");
  }
  state.setFrame = setFrame;

  slider.addEventListener("input", () => setFrame(Number(slider.value)));
  prevButton.addEventListener("click", () => setFrame(state.frame - 1));
  nextButton.addEventListener("click", () => setFrame(state.frame + 1));
  viewSelect.addEventListener("change", () => {
    follow = Number(viewSelect.value);
    if (follow < 0) for (const c of wireCharts) c.range = c.full.slice();
    setFrame(state.frame);
  });
  let last = null, simTime = 0;
  function tickPlay(now) {
    if (!playing) return;
    const mode = speedSelect.value;
    if (mode === "frames") setFrame(state.frame + 1 >= timeline.length ? 0 : state.frame + 1);
    else {
      if (last != null) simTime += ((now - last) / 1000) * Number(mode);
      last = now;
      if (simTime > timeline[timeline.length - 1]) simTime = timeline[0];
      const i = floorIndex(timeline, simTime + 1e-9);
      if (i !== state.frame) setFrame(i);
    }
    requestAnimationFrame(tickPlay);
  }
  function setPlaying(on) {
    playing = on;
    playButton.textContent = on ? "❚❚ pause" : "▶ play";
    animation.dataset.playing = on ? "1" : "0";
    if (on) { last = null; simTime = state.time; requestAnimationFrame(tickPlay); }
  }
  state.setPlaying = setPlaying;
  playButton.addEventListener("click", () => setPlaying(!playing));
  document.addEventListener("keydown", (e) => {
    if (e.target instanceof HTMLInputElement && e.target.type !== "range") return;
    if (e.code === "Space") { e.preventDefault(); setPlaying(!playing); }
  });
  window.addEventListener("resize", () => {
    for (const c of wireCharts) c.u.setSize({ width: width(animation), height: c.u.height });
    if (forceChart) forceChart.u.setSize({ width: width(forceSection), height: forceChart.u.height });
  });

  // ---- what tests and benchmarks read ------------------------------------------------------------
  /** Points each force series holds (samples that are not gaps), by track. */
  state.forceCounts = () => {
    if (!forceChart) return [];
    const out = tracks.map((tr) => ({ run: runs[tr.run].label, pantograph: tr.name, raw: 0, filtered: 0 }));
    forceChart.seriesInfo.forEach((s, j) => {
      const ys = forceChart.u.data[j + 1];
      let n = 0;
      for (let k = 0; k < ys.length; k++) if (ys[k] != null) n++;
      out[s.track][s.kind] = n;
    });
    return out;
  };
  state.wireCharts = () => wireCharts.map((c) => ({ wire: c.wire, points: c.u.data[0].length, series: c.u.series.length - 1 }));
  /** Step through `n` frames from the first; ms per step (setFrame with its drawing, which uPlot's
   * batch() makes synchronous). */
  state.stepTiming = (n) => {
    const times = [];
    const count = Math.min(n, timeline.length);
    for (let i = 0; i < count; i++) {
      const a = performance.now();
      setFrame(i);
      times.push(performance.now() - a);
    }
    const sorted = times.slice().sort((a, b) => a - b);
    return { steps: count, median_ms: sorted[Math.floor(count / 2)], max_ms: sorted[count - 1], mean_ms: times.reduce((a, b) => a + b, 0) / count };
  };

  if (runs.length === 0) { animation.remove(); forceSection.remove(); } // a page of sweeps only
  setFrame(0);
  state.timings.build_ms = performance.now() - t0;
  requestAnimationFrame(() => {
    state.timings.first_draw_ms = performance.now();
    state.ready = true;
    document.body.dataset.ready = "1";
  });
})();
