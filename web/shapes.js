// SPDX-License-Identifier: MIT
// shapes.js: the Shapes demo (method text Figs. 76-80, 124).
//
// Two to four key shapes (closed rings or open curves, any vertex counts) are associated by
// `ib.shapeInterpolator` (equal counts one to one, else over the union of normalized
// arc-length breakpoints, the start and direction of rings chosen by FFT); the page draws
// the keys with their original (filled) and inserted (hollow) vertices, the correspondence
// lines between consecutive keys, and the in-between at time t (scrub or play). Pin mode
// adds moving point constraints (Fig. 80): a pinned vertex follows the path through its
// (t, x, y) keys, its neighbours follow smoothly. *Vertices per key* resamples every key to
// thousands of vertices at equal arc length along its outline. Every build (resampling,
// association, pins, pin paths) and every in-between runs in a worker (kit/offthread.js): the
// page keeps drawing the last good result while a build runs. All state is in the query string.
import { load, loadWorker, transfer } from 'inbetween';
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
import { workerApi, progress, track } from './kit/offthread.js';
import { PRESETS } from './shapes/presets.js';
import { shapeBuilder, pinList } from './shapes/build.js';
import { drawShapes, KEY_COLORS, COLORS } from './shapes/draw.js';

// ---- constants ----------------------------------------------------------------------

const MAX_VERTICES = 120;
// Vertices per key: 0 keeps the drawn vertices; else every key is resampled to that many.
const RESAMPLE = [0, 1000, 5000, 20000, 50000];
// A build that ends sooner shows no progress line (no flicker while dragging).
const PROGRESS_DELAY_MS = 150;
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
  vk: field.choice('0', RESAMPLE.map(String)),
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
// The last good build (from the worker): { si (a proxy of the ShapeInterpolator held there),
// corr (its correspondence()), pins (si.pins), trails (per pin: its vertex's positions over
// t), counts (drawn vertices per key), resampled (vertices per key, or 0), ms, ... }.
let shown = null;
let frame = null;       // Float64Array: shown.si's in-between at frameT
let frameT = NaN;
let frameOf = null;     // the si that frame belongs to
let spare = null;       // the buffer the next in-between is written into (moved to the worker and back)
let framesInFlight = false;
let view = fitView(WORLD, 800, 500);
let stage = null;
let handles = null;
const clock = playClock({ durationMs: () => state.dur * 1000 });
let frameUs = 0;
let dirty = true;
let builtOnce = false;  // the first build (or its failure) is done: the page is ready
const model = { vertexCount: 0, counts: [], resampled: 0, inserted: [], cost: [], alignment: [], buildMs: 0, error: '' };
// One worker: nothing this page calls is split across a pool (docs/threads.md).
const worker = workerApi(loadWorker, { threads: 1 });

const keys = () => Array.from({ length: state.nk }, (_, k) => state[`k${k}`]);

const buildProgress = progress(status, 'Building the in-between in a worker', { delayMs: PROGRESS_DELAY_MS });
const builder = shapeBuilder({ worker, progress: buildProgress });

// Asks the worker for a build of the current state; the newest request wins, and the last
// good build stays on screen until it arrives.
function build() {
  const choice = {
    keys: keys().map((p) => p.map((q) => [...q])), nk: state.nk, cl: state.cl, vk: Number(state.vk),
    sp: state.sp, as: state.as, rot: state.rot, rev: state.rev, pr: state.pr,
    pins: state.pins.map((r) => [...r]), t: state.t,
  };
  buildProgress.show();
  builder.request(choice).then((r) => {
    if (r === undefined) return;  // overtaken by a newer request
    buildProgress.hide();
    if (!r.si) {
      model.error = r.error ? describeError(r.error) : r.warn;
      if (r.error) status.error(r.error);
      else status.warn(r.warn);
      setShown(null);
      return;
    }
    model.error = '';
    if (r.warn) status.warn(r.warn);
    else status.clear();
    setShown(r);
  }, (err) => {
    buildProgress.hide();
    status.error(err);
  }).finally(() => {
    builtOnce = true;
    loop.request();
  });
}

// How many of a key's common vertices were inserted (original index -1).
function insertedCount(original) {
  let n = 0;
  for (let i = 0; i < original.length; i++) if (original[i] < 0) n++;
  return n;
}

// Puts build r on screen (null: nothing to show) and frees the one it replaces.
function setShown(r) {
  shown?.si.dispose().catch(() => {});
  shown = r;
  frame = r ? r.frame : null;
  frameT = r ? r.t : NaN;
  frameOf = r ? r.si : null;
  spare = null;
  if (!r) return;
  const { si, corr } = r;
  model.vertexCount = si.vertexCount;
  model.counts = r.counts;
  model.resampled = r.resampled;
  model.inserted = corr.original.map(insertedCount);
  model.cost = Array.from(corr.cost);
  model.alignment = corr.alignment.map((a) => ({ ...a }));
  model.buildMs = r.ms;
  frameUs = r.atMs * 1000;
  r.entry.outcome = 'shown';
  showLive();
}

// The in-between at state.t, from the worker (one request at a time; the newest t after it).
function evaluate() {
  if (!shown || framesInFlight || (frameOf === shown.si && frameT === state.t)) return;
  const { si } = shown, t = state.t;
  const out = spare?.length === 2 * si.vertexCount ? spare : new Float64Array(2 * si.vertexCount);
  spare = null;
  framesInFlight = true;
  const t0 = performance.now();
  track(si.at(t, transfer(out, [out.buffer]))).then((p) => {
    if (si !== shown?.si) return;
    if (frameOf === si) spare = frame;
    frame = p;
    frameT = t;
    frameOf = si;
    frameUs = (performance.now() - t0) * 1000;
  }, () => {}).finally(() => {
    framesInFlight = false;
    loop.request();
  });
}

// Live C++ objects on this thread and in the worker.
function showLive() {
  worker().then((w) => w.liveInstances()).then((n) => {
    document.getElementById('live').textContent = `live C++ objects: ${ib.liveInstances() + n} (${n} in the worker)`;
  }, () => {});
}

// ---- drawing --------------------------------------------------------------------------

function drawStage(ctx, size) {
  view = fitView(WORLD, size.width, size.height, 14);
  drawShapes(ctx, size, { view, state, keys: keys(), shown, frame, selected: handles?.selected ?? null });
}

// ---- panel ----------------------------------------------------------------------------

function renderPanel() {
  const stats = document.getElementById('stats');
  const rows = [];
  const corr = shown?.corr;
  if (shown) {
    rows.push(['common vertices', String(model.vertexCount)]);
    model.counts.forEach((n, k) => rows.push([`key ${k + 1}`,
      `${n}${model.resampled ? ` drawn, ${model.resampled} resampled` : ''} + ${model.inserted[k]} inserted`]));
    model.alignment.forEach((a, k) => {
      if (k > 0) rows.push([`key ${k + 1} start`, `s = ${a.offset.toFixed(3)}${a.reversed ? ', reversed' : ''}`]);
    });
    model.cost.forEach((c, k) => rows.push([`cost ${k + 1}→${k + 2}`, c.toFixed(2)]));
    rows.push(['build (worker)', `${model.buildMs.toFixed(1)} ms`]);
    rows.push(['at(t) (worker)', `${(frameUs / 1000).toFixed(1)} ms`]);
  }
  stats.innerHTML = rows.map(([a, b]) => `<dt>${a}</dt><dd>${b}</dd>`).join('');
  document.getElementById('key-about').textContent = corr
    ? (corr.byIndex
      ? 'Equal vertex counts: vertex i goes with vertex σ(i), the cyclic shift and direction that move least (Fig. 77). '
      : 'Different counts: each key gets the union of every key\'s normalized arc-length breakpoints (hollow: inserted), the original vertices stay (Fig. 124). ')
      + (state.cl ? 'The start of each ring is found by FFT cross-correlation.' : '')
    : '';
  document.getElementById('pin-about').textContent =
    `${state.pins.length} pin key(s) on ${shown ? shown.pins.length : 0} vertex(es). A pinned vertex follows the spline through its (t, x, y) keys; `
    + `the neighbours within ${state.pr} of the shape's length follow smoothly (Wendland kernel).`;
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
  if (shown) state.pins.forEach(([i, , px, py], r) => {
    if (i >= shown.si.vertexCount) return;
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
  if (builtOnce) markReady('__shapesReady');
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
  add(keyHost, select(state, 'vk', {
    label: 'Vertices per key', options: RESAMPLE.map((n) => ({ value: String(n), label: n ? `${n.toLocaleString('en')} (resampled)` : 'As drawn' })),
    onChange: () => changed(),
  }));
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
  codePanel(() => code(state, { pins: shown ? pinList(shown.si.vertexCount, state.pins) : [] }));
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
    correspondence: () => {
      const c = shown?.corr;
      return c ? { count: c.count, keys: c.keys.map((k) => Array.from(k)), original: c.original.map((o) => Array.from(o)) } : null;
    },
    // The keys the shown build interpolates (flat x, y): the drawn ones or their resamplings.
    get builds() { return JSON.parse(JSON.stringify(builder.log)); },
    keysUsed: () => (shown ? shown.keys.map((k) => Array.from(k)) : null),
    // On this thread and in the worker (a promise).
    liveInstances: async () => ib.liveInstances() + await (await worker()).liveInstances(),
    flushUrl: () => url.flush(urlState()),
  };
  window.addEventListener('pagehide', () => {
    url.flush(urlState());
    setShown(null);
  });
  changed({ writeUrl: false });
}

main();
