// SPDX-License-Identifier: MIT
// shapes.js: the Shapes demo (method text Figs. 76-80, 124).
//
// Two to four key shapes (closed rings or open curves, any vertex counts) are associated by
// `ib.shapeInterpolator` (equal counts one to one, else over the union of normalized
// arc-length breakpoints, the start and direction of rings chosen by FFT); the page draws
// the keys with their original (filled) and inserted (hollow) vertices, the correspondence
// lines between consecutive keys, and the in-between at time t (scrub or play). Pin mode
// adds moving point constraints (Fig. 80): a pinned vertex follows the path through its
// (t, x, y) keys, its neighbours follow smoothly. All state is in the query string.
import { load } from 'inbetween';
import { setupCanvas, fitView } from './kit/canvas.js';
import { dragHandles } from './kit/handles.js';
import { insertionIndex } from './kit/polygon.js';
import { slider, select, toggle } from './kit/controls.js';
import { field, readState, urlWriter } from './kit/urlstate.js';
import { statusLine, describeError } from './kit/status.js';
import { frameLoop, playClock } from './kit/loop.js';
import { boot, markReady } from './kit/boot.js';
import { undoStack, undoButtons } from './kit/undo.js';
import { WORLD, ROUND } from './kit/units.js';
import { codePanel } from './kit/code.js';
import { code } from './shapes/code.js';

// ---- constants ----------------------------------------------------------------------

const MAX_VERTICES = 120;
const KEY_COLORS = ['#2563eb', '#d97706', '#059669', '#9333ea'];
const COLORS = {
  bg: '#fdfdfb', grid: '#e6e3da', line: 'rgba(95, 107, 122, 0.45)', ink: '#1d2430',
  fill: 'rgba(43, 111, 117, 0.13)', pin: '#b8612c', trail: 'rgba(184, 97, 44, 0.55)',
};

function ring(n, cx, cy, rx, ry, phase = 0, wobble = () => 1) {
  return Array.from({ length: n }, (_, i) => {
    const a = phase + (2 * Math.PI * i) / n;
    const r = wobble(a);
    return [ROUND(cx + rx * r * Math.cos(a)), ROUND(cy + ry * r * Math.sin(a))];
  });
}
const star = (cx, cy, r) => Array.from({ length: 10 }, (_, i) => {
  const a = -Math.PI / 2 + (Math.PI * i) / 5, rr = i % 2 ? r * 0.45 : r;
  return [ROUND(cx + rr * Math.cos(a)), ROUND(cy + rr * Math.sin(a))];
});

const PRESETS = {
  squareCircle: {
    label: 'Square → circle (4 vs 24)', closed: true,
    keys: [[[20, 30], [60, 30], [60, 70], [20, 70]], ring(24, 115, 50, 26, 26, 0.4)],
  },
  starBlob: {
    label: 'Star → blob (10 vs 17)', closed: true,
    keys: [star(42, 50, 30), ring(17, 115, 52, 28, 22, 1.0, (a) => 1 + 0.22 * Math.cos(3 * a))],
  },
  egg: {
    label: 'Egg splatting on a wall (Fig. 78)', closed: true,
    keys: [
      ring(20, 40, 50, 14, 19, -Math.PI / 2, (a) => 1 + 0.12 * Math.sin(a)),
      ring(14, 104, 50, 12, 18, -Math.PI / 2),
      ring(30, 140, 50, 7, 36, -Math.PI / 2, (a) => 1 + 0.12 * Math.cos(5 * a)),
    ],
  },
  threeKeys: {
    label: 'Triangle → square → hexagon', closed: true,
    keys: [ring(3, 28, 52, 22, 22, -Math.PI / 2), ring(4, 80, 50, 22, 22, Math.PI / 4), ring(6, 132, 50, 22, 22, 0)],
  },
  open: {
    label: 'Open curves: wave → arc (9 vs 5)', closed: false,
    keys: [
      Array.from({ length: 9 }, (_, i) => [ROUND(12 + 8 * i), ROUND(35 + 12 * Math.sin(i * 0.9))]),
      Array.from({ length: 5 }, (_, i) => {
        const a = Math.PI * (1 - i / 4);
        return [ROUND(120 + 28 * Math.cos(a)), ROUND(78 - 34 * Math.sin(a))];
      }),
    ],
  },
};
const PRESET_NAMES = Object.keys(PRESETS);

const SPLINES = [
  { value: 'catmullRom', label: 'Catmull-Rom (C1)' },
  { value: 'natural', label: 'Natural cubic (C2)' },
  { value: 'linear', label: 'Linear' },
];
const MODES = [
  { value: 'auto', label: 'Auto (index if counts equal)' },
  { value: 'arcLength', label: 'Normalized arc length (Fig. 124)' },
  { value: 'index', label: 'One to one (Fig. 77)' },
];

const keyField = () => field.points(undefined, { minCount: 0, maxCount: MAX_VERTICES, lo: -50, hi: 250, digits: 1 });
const SCHEMA = {
  pre: field.choice('squareCircle', PRESET_NAMES),
  nk: field.number(undefined, { min: 2, max: 4, integer: true }),
  cl: field.boolean(undefined),
  k0: keyField(), k1: keyField(), k2: keyField(), k3: keyField(),
  sp: field.choice('catmullRom', SPLINES.map((s) => s.value)),
  as: field.choice('auto', MODES.map((s) => s.value)),
  rot: field.boolean(true),
  rev: field.boolean(true),
  ln: field.boolean(true),
  sk: field.boolean(true),
  t: field.number(0.5, { min: 0, max: 1, digits: 3 }),
  dur: field.number(3, { min: 0.5, max: 20, digits: 1 }),
  pm: field.boolean(false),
  pr: field.number(0.15, { min: 0.01, max: 1, digits: 3 }),
  pins: field.tuples([], { arity: 4, maxCount: 40, ranges: [[0, 100000], [0, 1], [-50, 250], [-50, 250]], digits: 3 }),
  ek: field.number(0, { min: 0, max: 3, integer: true }),
};
// The preset-dependent keys (nk, cl, k0..k3) default to the preset's values: absent from the
// URL means "as the preset", and they are written only when they differ from it.
const PRESET_KEYS = ['nk', 'cl', 'k0', 'k1', 'k2', 'k3'];

function presetValues(name) {
  const p = PRESETS[name] ?? PRESETS.squareCircle;
  const v = { nk: p.keys.length, cl: p.closed };
  for (let k = 0; k < 4; k++) v[`k${k}`] = p.keys[k] ? p.keys[k].map((q) => [...q]) : [];
  return v;
}

function initialState() {
  const s = readState(SCHEMA);
  const pv = presetValues(s.pre);
  for (const key of PRESET_KEYS) if (s[key] === undefined) s[key] = pv[key];
  s.ek = Math.min(s.ek, s.nk - 1);
  return s;
}

const state = initialState();
const url = urlWriter(SCHEMA);
const urlState = () => {
  const pv = presetValues(state.pre);
  const out = { ...state };
  for (const key of PRESET_KEYS) if (JSON.stringify(out[key]) === JSON.stringify(pv[key])) out[key] = undefined;
  for (let k = state.nk; k < 4; k++) out[`k${k}`] = undefined;
  if (clock.playing) out.t = undefined;
  return out;
};
const status = statusLine(document.getElementById('status'));

// ---- model ----------------------------------------------------------------------------

let ib = null;
let si = null;          // the ShapeInterpolator
let corr = null;        // its correspondence()
let frame = null;       // Float64Array: the in-between at state.t
let trails = [];        // per pin: the pinned vertex's positions over t
let view = fitView(WORLD, 800, 500);
let stage = null;
let handles = null;
const clock = playClock({ durationMs: () => state.dur * 1000 });
let setupMs = 0;
let frameUs = 0;
let dirty = true;
const model = { vertexCount: 0, counts: [], inserted: [], cost: [], alignment: [], error: '' };

const keys = () => Array.from({ length: state.nk }, (_, k) => state[`k${k}`]);

// Pins in the state are rows (index, t, x, y); rows with the same index form one path.
function pinList(N) {
  const by = new Map();
  for (const [i, t, x, y] of state.pins) {
    if (i >= N) continue;
    if (!by.has(i)) by.set(i, []);
    by.get(i).push([t, x, y]);
  }
  return [...by].map(([index, path]) => ({
    index,
    path: path.sort((a, b) => a[0] - b[0]).filter((k, j, arr) => j === 0 || k[0] > arr[j - 1][0]),
  }));
}

function disposeAll() {
  si?.dispose();
  si = null;
  corr = null;
}

function build() {
  disposeAll();
  status.clear();
  model.error = '';
  const ks = keys();
  const need = state.cl ? 3 : 2;
  const short = ks.findIndex((p) => p.length < need);
  if (short >= 0) {
    model.error = `Key ${short + 1} has ${ks[short].length} vertices: a ${state.cl ? 'closed' : 'open'} shape needs at least ${need}. Click to add vertices.`;
    status.warn(model.error);
    frame = null;
    return;
  }
  try {
    const t0 = performance.now();
    si = ib.shapeInterpolator(ks, {
      closed: state.cl, spline: state.sp, association: state.as, rotate: state.rot, reverse: state.rev,
      pinRadius: state.pr,
    });
    setupMs = performance.now() - t0;
    corr = si.correspondence();
    const pins = pinList(si.vertexCount);
    const dropped = state.pins.filter(([i]) => i >= si.vertexCount).length;
    si.setPins(pins);
    if (dropped) status.warn(`${dropped} pin key(s) refer to vertices beyond the ${si.vertexCount} common vertices and are ignored.`);
  } catch (err) {
    disposeAll();
    model.error = describeError(err);
    status.error(err);
    frame = null;
    return;
  }
  model.vertexCount = si.vertexCount;
  model.counts = ks.map((p) => p.length);
  model.inserted = corr.original.map((o) => o.filter((j) => j < 0).length);
  model.cost = Array.from(corr.cost);
  model.alignment = corr.alignment.map((a) => ({ ...a }));
  frame = new Float64Array(2 * si.vertexCount);
  trails = si.pins.map(() => new Float64Array(2 * 101));
  if (si.pins.length) {
    const buf = new Float64Array(2 * si.vertexCount);
    for (let j = 0; j <= 100; j++) {
      si.at(j / 100, buf);
      si.pins.forEach((p, q) => {
        trails[q][2 * j] = buf[2 * p.index];
        trails[q][2 * j + 1] = buf[2 * p.index + 1];
      });
    }
  }
}

function evaluate() {
  if (!si || !frame) return;
  const t0 = performance.now();
  si.at(state.t, frame);
  frameUs = (performance.now() - t0) * 1000;
}

// ---- drawing --------------------------------------------------------------------------

function path(ctx, flatOrPts, closed) {
  const get = ArrayBuffer.isView(flatOrPts) ? (i) => [flatOrPts[2 * i], flatOrPts[2 * i + 1]] : (i) => flatOrPts[i];
  const n = ArrayBuffer.isView(flatOrPts) ? flatOrPts.length / 2 : flatOrPts.length;
  ctx.beginPath();
  for (let i = 0; i < n; i++) {
    const [x, y] = view.toScreen(get(i));
    if (i === 0) ctx.moveTo(x, y);
    else ctx.lineTo(x, y);
  }
  if (closed) ctx.closePath();
}

function drawStage(ctx, { width, height }) {
  view = fitView(WORLD, width, height, 14);
  ctx.fillStyle = COLORS.bg;
  ctx.fillRect(0, 0, width, height);
  ctx.fillStyle = COLORS.grid;
  for (let x = WORLD[0]; x <= WORLD[2]; x += 10)
    for (let y = WORLD[1]; y <= WORLD[3]; y += 10) {
      const [px, py] = view.toScreen([x, y]);
      ctx.fillRect(px - 1, py - 1, 2, 2);
    }
  const ks = keys();
  const sel = handles?.selected ?? null;

  // Correspondence lines between consecutive keys (Fig. 124's association).
  if (corr && state.ln) {
    ctx.strokeStyle = COLORS.line;
    ctx.lineWidth = 1;
    ctx.beginPath();
    for (let k = 0; k + 1 < corr.keys.length; k++)
      for (let i = 0; i < corr.count; i++) {
        const [ax, ay] = view.toScreen([corr.keys[k][2 * i], corr.keys[k][2 * i + 1]]);
        const [bx, by] = view.toScreen([corr.keys[k + 1][2 * i], corr.keys[k + 1][2 * i + 1]]);
        ctx.moveTo(ax, ay);
        ctx.lineTo(bx, by);
      }
    ctx.stroke();
  }

  // Key shapes: outline, original vertices filled, inserted ones hollow; vertex 0 marked.
  if (state.sk)
    ks.forEach((pts, k) => {
      const color = KEY_COLORS[k];
      ctx.strokeStyle = color;
      ctx.globalAlpha = 0.75;
      ctx.lineWidth = 1.5;
      path(ctx, pts, state.cl);
      ctx.stroke();
      ctx.globalAlpha = 1;
      if (corr)
        for (let i = 0; i < corr.count; i++) {
          if (corr.original[k][i] >= 0) continue;
          const [x, y] = view.toScreen([corr.keys[k][2 * i], corr.keys[k][2 * i + 1]]);
          ctx.beginPath();
          ctx.arc(x, y, 2.6, 0, 2 * Math.PI);
          ctx.strokeStyle = color;
          ctx.lineWidth = 1.2;
          ctx.fillStyle = COLORS.bg;
          ctx.fill();
          ctx.stroke();
        }
      pts.forEach((p, j) => {
        const [x, y] = view.toScreen(p);
        const id = `k${k}:${j}`;
        ctx.beginPath();
        ctx.arc(x, y, id === sel ? 6.5 : j === 0 ? 5 : 4, 0, 2 * Math.PI);
        ctx.fillStyle = color;
        ctx.fill();
        if (j === 0 || id === sel) {
          ctx.strokeStyle = COLORS.ink;
          ctx.lineWidth = id === sel ? 2 : 1;
          ctx.stroke();
        }
      });
    });

  // The in-between at t.
  if (frame) {
    path(ctx, frame, state.cl);
    if (state.cl) {
      ctx.fillStyle = COLORS.fill;
      ctx.fill();
    }
    ctx.strokeStyle = COLORS.ink;
    ctx.lineWidth = 2.5;
    ctx.lineJoin = 'round';
    ctx.stroke();
    ctx.fillStyle = COLORS.ink;
    for (let i = 0; i < frame.length / 2; i++) {
      const [x, y] = view.toScreen([frame[2 * i], frame[2 * i + 1]]);
      ctx.fillRect(x - 1.5, y - 1.5, 3, 3);
    }
  }

  // Pins: the pinned vertex's path over t, its keys (squares), where it is now.
  if (si && frame) {
    si.pins.forEach((p, q) => {
      ctx.strokeStyle = COLORS.trail;
      ctx.setLineDash([5, 4]);
      ctx.lineWidth = 1.5;
      path(ctx, trails[q], false);
      ctx.stroke();
      ctx.setLineDash([]);
      const [x, y] = view.toScreen([frame[2 * p.index], frame[2 * p.index + 1]]);
      ctx.beginPath();
      ctx.arc(x, y, 6, 0, 2 * Math.PI);
      ctx.strokeStyle = COLORS.pin;
      ctx.lineWidth = 2.5;
      ctx.stroke();
    });
    state.pins.forEach(([i, t, px, py], r) => {
      if (i >= si.vertexCount) return;
      const [x, y] = view.toScreen([px, py]);
      const id = `p${r}`;
      const s = id === sel ? 7 : 5;
      ctx.fillStyle = COLORS.pin;
      ctx.fillRect(x - s, y - s, 2 * s, 2 * s);
      ctx.fillStyle = COLORS.ink;
      ctx.font = '11px system-ui, sans-serif';
      ctx.fillText(`t=${t.toFixed(2)}`, x + 8, y - 6);
    });
  }
}

// ---- panel ----------------------------------------------------------------------------

function renderPanel() {
  const stats = document.getElementById('stats');
  const rows = [];
  if (si) {
    rows.push(['common vertices', String(model.vertexCount)]);
    model.counts.forEach((n, k) => rows.push([`key ${k + 1}`, `${n} + ${model.inserted[k]} inserted`]));
    model.alignment.forEach((a, k) => {
      if (k > 0) rows.push([`key ${k + 1} start`, `s = ${a.offset.toFixed(3)}${a.reversed ? ', reversed' : ''}`]);
    });
    model.cost.forEach((c, k) => rows.push([`cost ${k + 1}→${k + 2}`, c.toFixed(2)]));
    rows.push(['set-up', `${setupMs.toFixed(2)} ms`]);
    rows.push(['at(t)', `${frameUs.toFixed(0)} µs`]);
  }
  stats.innerHTML = rows.map(([a, b]) => `<dt>${a}</dt><dd>${b}</dd>`).join('');
  document.getElementById('key-about').textContent = corr
    ? (corr.byIndex
      ? 'Equal vertex counts: vertex i goes with vertex σ(i), the cyclic shift and direction that move least (Fig. 77).'
      : 'Different counts: each key gets the union of every key\'s normalized arc-length breakpoints (hollow: inserted), the original vertices stay (Fig. 124). ')
      + (state.cl ? 'The start of each ring is found by FFT cross-correlation.' : '')
    : '';
  document.getElementById('pin-about').textContent =
    `${state.pins.length} pin key(s) on ${si ? si.pins.length : 0} vertex(es). A pinned vertex follows the spline through its (t, x, y) keys; `
    + `the neighbours within ${state.pr} of the shape's length follow smoothly (Wendland kernel).`;
  document.getElementById('live').textContent = ib ? `live C++ objects: ${ib.liveInstances()}` : '';
  document.getElementById('play').textContent = clock.playing ? 'Pause' : 'Play';
}

function renderLegend() {
  document.getElementById('legend').innerHTML =
    `<span class="group"><span class="group-title">Keys</span>${KEY_COLORS.map((c, k) =>
      `<span class="item"><span class="swatch" style="background:${c}"></span>${k + 1}</span>`).join('')}</span>` +
    '<span class="group"><span class="group-title">Vertices</span>' +
    '<span class="item"><span class="swatch" style="background:#5f6b7a"></span>original</span>' +
    '<span class="item" style="color:#5f6b7a"><span class="swatch ring"></span>inserted</span></span>' +
    `<span class="group"><span class="item"><span class="swatch" style="background:${COLORS.ink}"></span>in-between at t</span>` +
    `<span class="item"><span class="swatch" style="background:${COLORS.pin}"></span>pins</span></span>`;
}

// ---- editing --------------------------------------------------------------------------

function handleList() {
  const out = [];
  if (state.sk)
    keys().forEach((pts, k) => pts.forEach((p, j) => {
      const [x, y] = view.toScreen(p);
      out.push({ id: `k${k}:${j}`, x, y });
    }));
  if (si) state.pins.forEach(([i, , px, py], r) => {
    if (i >= si.vertexCount) return;
    const [x, y] = view.toScreen([px, py]);
    out.push({ id: `p${r}`, x, y });
  });
  return out;
}

function parseId(id) {
  if (id?.startsWith('p')) return { pin: Number(id.slice(1)) };
  const m = /^k(\d):(\d+)$/.exec(id ?? '');
  return m ? { key: Number(m[1]), vertex: Number(m[2]) } : null;
}

function addAt(x, y) {
  const w = view.toWorld(x, y).map(ROUND);
  if (state.pm) {
    if (!frame) return null;
    let best = -1, bestD = 30;
    for (let i = 0; i < frame.length / 2; i++) {
      const [sx, sy] = view.toScreen([frame[2 * i], frame[2 * i + 1]]);
      const d = Math.hypot(sx - x, sy - y);
      if (d < bestD) { bestD = d; best = i; }
    }
    if (best < 0) {
      status.info('Pin mode: click within 30 px of the in-between (black) to pin its nearest vertex.');
      return null;
    }
    const t = Math.round(state.t * 1000) / 1000;
    // One key per (vertex, time): a click at the same time moves that key.
    const same = state.pins.findIndex(([i, tt]) => i === best && Math.abs(tt - t) < 1e-3);
    if (same >= 0) state.pins[same] = [best, t, ...w];
    else state.pins.push([best, t, ...w]);
    changed();
    return `p${same >= 0 ? same : state.pins.length - 1}`;
  }
  const k = Math.min(state.ek, state.nk - 1);
  const pts = state[`k${k}`];
  if (pts.length >= MAX_VERTICES) return null;
  const at = insertionIndex(pts.map((p) => view.toScreen(p)), [x, y], state.cl);
  pts.splice(at, 0, w);
  rebuildEditKey();
  changed();
  return `k${k}:${at}`;
}

function moveTo(id, x, y) {
  const h = parseId(id);
  if (!h) return;
  const w = view.toWorld(x, y).map((v) => ROUND(Math.max(-50, Math.min(250, v))));
  if (h.pin !== undefined) {
    const row = state.pins[h.pin];
    if (row) state.pins[h.pin] = [row[0], row[1], ...w];
  } else {
    state[`k${h.key}`][h.vertex] = w;
  }
  changed();
}

function nudge(id, dx, dy) {
  const h = parseId(id);
  if (!h) return;
  const p = h.pin !== undefined ? state.pins[h.pin]?.slice(2) : state[`k${h.key}`][h.vertex];
  if (!p) return;
  const [x, y] = view.toScreen(p);
  moveTo(id, x + dx, y + dy);
}

function remove(id) {
  const h = parseId(id);
  if (!h) return;
  if (h.pin !== undefined) state.pins.splice(h.pin, 1);
  else state[`k${h.key}`].splice(h.vertex, 1);
  handles?.select(null);
  rebuildEditKey();
  changed();
}

// ---- wiring ---------------------------------------------------------------------------

const controls = [];

function changed({ structural = true, writeUrl = true } = {}) {
  if (structural) dirty = true;
  if (writeUrl) url.write(urlState());
  if (!handles?.dragging) undo?.commit();
  loop.request();
}

// Undo / Redo of the key shapes, pins and settings (not the time t).
let undo = null;
function setupUndo() {
  const b = undoButtons();
  document.getElementById('stage-tools').append(b.el);
  undo = undoStack({
    capture: () => ({ ...state, t: undefined }),
    restore: (snap) => {
      const t = state.t;
      Object.assign(state, snap, { t });
      handles?.select(null);
      for (const c of controls) c.refresh();
      rebuildEditKey();
      changed();
    },
    undoButton: b.undo,
    redoButton: b.redo,
  });
}

const loop = frameLoop(renderNow);

function renderNow(now) {
  if (!ib) return;
  if (clock.playing) {
    state.t = clock.phase(now);
    timeControl?.refresh();
  }
  if (dirty) {
    dirty = false;
    build();
  }
  evaluate();
  renderPanel();
  stage.drawNow();
  markReady('__shapesReady');
  if (clock.playing) loop.request();
}

function setPlaying(on) {
  if (on === clock.playing) return;
  if (on) clock.play(state.t);
  else clock.pause();
  url.flush(urlState());
  loop.request();
}

function applyPreset() {
  Object.assign(state, presetValues(state.pre));
  state.pins = [];
  state.ek = 0;
  handles?.select(null);
  for (const c of controls) c.refresh();
  rebuildEditKey();
  changed();
}

let timeControl = null;
let editKeyHost = null;
function rebuildEditKey() {
  editKeyHost.innerHTML = '';
  const c = select(state, 'ek', {
    label: 'Edit key',
    options: Array.from({ length: state.nk }, (_, k) => ({ value: String(k), label: `Key ${k + 1} (${state[`k${k}`].length} vertices)` })),
    onChange: () => { state.ek = Number(state.ek); changed({ structural: false }); },
  });
  editKeyHost.append(c.el);
}

function buildControls() {
  const keyHost = document.getElementById('key-controls');
  const add = (host, c) => { host.append(c.el); controls.push(c); return c; };
  add(keyHost, select(state, 'pre', {
    label: 'Preset', options: PRESET_NAMES.map((n) => ({ value: n, label: PRESETS[n].label })), onChange: applyPreset,
  }));
  editKeyHost = document.createElement('div');
  keyHost.append(editKeyHost);
  rebuildEditKey();
  add(keyHost, toggle(state, 'cl', { label: 'Closed rings', onChange: () => changed() }));
  add(keyHost, select(state, 'as', { label: 'Association', options: MODES, onChange: () => changed() }));
  add(keyHost, toggle(state, 'rot', { label: 'Search the start vertex', onChange: () => changed() }));
  add(keyHost, toggle(state, 'rev', { label: 'Try the reversed direction', onChange: () => changed() }));
  add(keyHost, toggle(state, 'ln', { label: 'Correspondence lines', onChange: () => changed({ structural: false }) }));
  add(keyHost, toggle(state, 'sk', { label: 'Show key shapes', onChange: () => changed({ structural: false }) }));
  const timeHost = document.getElementById('time-controls');
  timeControl = add(timeHost, slider(state, 't', {
    label: 't', min: 0, max: 1, step: 0.001, format: (v) => v.toFixed(3),
    onChange: () => { setPlaying(false); changed({ structural: false }); },
  }));
  add(timeHost, select(state, 'sp', { label: 'Spline over time', options: SPLINES, onChange: () => changed() }));
  add(timeHost, slider(state, 'dur', { label: 'Duration', min: 0.5, max: 20, step: 0.5, format: (v) => `${v} s`, onChange: () => changed({ structural: false }) }));
  const pinHost = document.getElementById('pin-controls');
  add(pinHost, toggle(state, 'pm', { label: 'Pin mode (click the in-between)', onChange: () => changed({ structural: false }) }));
  add(pinHost, slider(state, 'pr', { label: 'Pin radius', min: 0.01, max: 1, step: 0.01, format: (v) => v.toFixed(2), onChange: () => changed() }));
}

function reset() {
  setPlaying(false);
  const fresh = readState(SCHEMA, '');
  Object.assign(state, fresh, presetValues(fresh.pre));
  for (const c of controls) c.refresh();
  rebuildEditKey();
  handles?.select(null);
  url.flush(urlState());
  changed({ writeUrl: false });
}

async function main() {
  renderLegend();
  buildControls();
  document.getElementById('reset').addEventListener('click', reset);
  codePanel(() => code(state, { pins: si ? pinList(si.vertexCount) : [] }));
  document.getElementById('play').addEventListener('click', () => setPlaying(!clock.playing));
  document.getElementById('clear-pins').addEventListener('click', () => { state.pins = []; changed(); });
  document.getElementById('clear-key').addEventListener('click', () => {
    state[`k${state.ek}`] = [];
    handles?.select(null);
    rebuildEditKey();
    changed();
  });
  document.getElementById('add-key').addEventListener('click', () => {
    if (state.nk >= 4) return status.info('At most 4 keys on this page.');
    const last = state[`k${state.nk - 1}`];
    state[`k${state.nk}`] = last.map(([x, y]) => [ROUND(x + 8), ROUND(y + 6)]);
    state.nk += 1;
    state.ek = state.nk - 1;
    rebuildEditKey();
    changed();
  });
  document.getElementById('remove-key').addEventListener('click', () => {
    if (state.nk <= 2) return status.info('Shape interpolation needs at least 2 keys.');
    state[`k${state.nk - 1}`] = [];
    state.nk -= 1;
    state.ek = Math.min(state.ek, state.nk - 1);
    state.pins = [];
    handles?.select(null);
    rebuildEditKey();
    changed();
  });
  const canvas = document.getElementById('stage');
  stage = setupCanvas(canvas, drawStage);
  const booted = await boot({ status, load });
  if (!booted) return;
  ib = booted.ib;
  handles = dragHandles(canvas, {
    handles: handleList,
    onAdd: addAt,
    onMove: moveTo,
    onNudge: nudge,
    onDelete: remove,
    onSelect: () => loop.request(),
    onHover: () => loop.request(),
    onDragEnd: () => {
      url.flush(urlState());
      undo?.commit();
    },
  });
  setupUndo();
  canvas.addEventListener('keydown', (ev) => {
    if (ev.key === ' ') {
      ev.preventDefault();
      setPlaying(!clock.playing);
    }
  });
  window.__shapes = {
    get state() { return JSON.parse(JSON.stringify(state)); },
    get model() { return JSON.parse(JSON.stringify(model)); },
    get playing() { return clock.playing; },
    get t() { return state.t; },
    play: () => setPlaying(true),
    pause: () => setPlaying(false),
    setTime: (t) => { setPlaying(false); state.t = t; timeControl.refresh(); changed({ structural: false }); },
    // CSS pixels inside the canvas of a world point; of vertex j of key k; of common vertex i at t.
    toScreen: (p) => view.toScreen(p),
    vertexScreen: (k, j) => view.toScreen(state[`k${k}`][j]),
    inBetweenScreen: (i) => (frame ? view.toScreen([frame[2 * i], frame[2 * i + 1]]) : null),
    inBetween: () => (frame ? Array.from(frame) : null),
    correspondence: () => (corr ? { count: corr.count, keys: corr.keys.map((k) => Array.from(k)), original: corr.original.map((o) => Array.from(o)) } : null),
    liveInstances: () => ib.liveInstances(),
    flushUrl: () => url.flush(urlState()),
  };
  window.addEventListener('pagehide', () => {
    url.flush(urlState());
    disposeAll();
  });
  changed({ writeUrl: false });
}

main();
