// SPDX-License-Identifier: MIT
// smoothing.js: the Smoothing demo (method text EQ 59-63, Figs. 62-73).
//
// Draw a noisy path (or a 1D signal) with the mouse, pen or a finger, or load a preset; the
// page smooths it with the package (`ib.smoothLinear`, `ib.smoothCubic`,
// `ib.smoothConvolve`) and draws the original and the smoothed data overlaid. Below, the
// step function the data points define (Fig. 70) with the kernel over the selected sample
// and the area each step gets (Figs. 71-72, from `ib.smoothingSteps`, `ib.smoothingKernel`,
// `ib.smoothingWeights`). All state is in the query string.
import { load } from 'inbetween';
import { setupCanvas, fitView } from './kit/canvas.js';
import { slider, select, toggle, button } from './kit/controls.js';
import { plot } from './kit/plot.js';
import { field } from './kit/urlstate.js';
import { boot } from './kit/boot.js';
import { createPage } from './kit/page.js';
import { drawLock } from './kit/drawlock.js';
import { WORLD, ROUND } from './kit/units.js';
import { PRESETS, fig62, noisySignal } from './smoothing/data.js';
import { codePanel } from './kit/code.js';
import { code } from './smoothing/code.js';

// ---- constants ----------------------------------------------------------------------

const MAX_POINTS = 400;
const SIGNAL_RANGE = [-100, 100];
const MIN_STEP = 2; // world units between drawn path points

const COLORS = {
  original: '#98a2b0',
  originalDot: '#5f6b7a',
  smoothed: '#2b6f75',
  selected: '#b8612c',
  kernel: '#b8612c',
  areaA: 'rgba(184, 97, 44, 0.22)',
  areaB: 'rgba(43, 111, 117, 0.22)',
  grid: '#e9e7e0',
};

const METHODS = [
  { value: 'linear', label: 'Linear averaging (EQ 59)' },
  { value: 'cubic', label: 'Cubic estimate (EQ 60-62)' },
  { value: 'convolve', label: 'Convolution (EQ 63)' },
];
const ABOUT = {
  linear: 'P′ᵢ = (Pᵢ₋₁ + 2 Pᵢ + Pᵢ₊₁) / 4 (EQ 59, Fig. 63), repeated. An open path keeps its two end points.',
  cubic: 'Each point is averaged with the cubic through its two neighbours on either side, evaluated at its ' +
    'parameter: (−Pᵢ₋₂ + 4Pᵢ₋₁ + 4Pᵢ₊₁ − Pᵢ₊₂) / 6 for even spacing (Figs. 64-65). Near open ends a parabola ' +
    'through three neighbours is used (Figs. 66-67); “parabolic” ends smooth the end points too, “fixed” keeps them (Fig. 68).',
  convolve: 'The data points define a step function (Fig. 70); each value is replaced by its integral against the ' +
    'kernel (EQ 63): every step weighted by the area of the kernel over it (Fig. 72). Width is the half-width s ' +
    'in sample spacings; the Gaussian has σ = s / 3 and is cut at ±s.',
};

const inWorld = (p) => p[0] >= -50 && p[0] <= 250 && p[1] >= -50 && p[1] <= 200;
function pointsField(def) {
  const base = field.points(def, { minCount: 0, maxCount: MAX_POINTS, lo: -50, hi: 250, digits: 1 });
  return { ...base, parse: (s) => { const v = base.parse(s); return v && v.every(inWorld) ? v : undefined; } };
}

const SCHEMA = {
  d: field.choice('path', ['path', 'signal']),
  p: pointsField(fig62()),
  s: field.tuples(noisySignal(), { arity: 1, minCount: 0, maxCount: MAX_POINTS, ranges: [SIGNAL_RANGE], digits: 1 }),
  m: field.choice('convolve', METHODS.map((m) => m.value)),
  it: field.number(1, { min: 0, max: 60, integer: true }),
  ends: field.choice('parabolic', ['parabolic', 'fixed']),
  k: field.choice('gaussian', ['box', 'tent', 'gaussian']),
  w: field.number(3, { min: 0.1, max: 40, digits: 2 }),
  e: field.choice('clamp', ['clamp', 'reflect', 'shrink']),
  closed: field.boolean(false),
  ab: field.choice('index', ['index', 'chord']),
  c: field.choice('y', ['x', 'y']),
  i: field.number(-1, { min: -1, max: MAX_POINTS - 1, integer: true }),
};

// ---- state --------------------------------------------------------------------------

const page = createPage({ schema: SCHEMA, hook: '__smoothingReady', name: '__smoothing' });
const { state, url, status } = page;
// The data the user edits (what Undo restores).
const EDITED = ['d', 'p', 's', 'closed'];
let undo = null;
let draw = { on: false };  // touch: a finger draws only while the Draw button is on (kit/drawlock.js)

let ib = null;
let model = null;
let stage = null;
let stepsCanvas = null;
let kernelCanvas = null;
let stageView = null;   // path: fitView; signal: plot mapping
let stepsMap = null;    // the step view's plot mapping
const controls = [];

const isPath = () => state.d === 'path';
const count = () => (isPath() ? state.p.length : state.s.length);
const selected = () => {
  const n = count();
  if (n === 0) return -1;
  return state.i >= 0 && state.i < n ? state.i : Math.floor((n - 1) / 2);
};

// Chord-length abscissae, scaled to a mean spacing of 1 (so the width keeps its meaning).
function chordTimes(pts, closed) {
  const n = pts.length;
  const seg = [];
  for (let i = 1; i < n; i++) seg.push(Math.hypot(pts[i][0] - pts[i - 1][0], pts[i][1] - pts[i - 1][1]));
  const closing = closed && n > 1 ? Math.hypot(pts[0][0] - pts[n - 1][0], pts[0][1] - pts[n - 1][1]) : 0;
  const total = seg.reduce((a, b) => a + b, 0) + closing;
  const mean = total / (closed ? n : n - 1) || 1;
  const t = [0];
  for (const s of seg) t.push(t[t.length - 1] + s / mean);
  return { times: t, period: closed ? t[t.length - 1] + closing / mean : undefined };
}

// ---- the model: everything the library computes for the current state ----------------

function compute() {
  const n = count();
  const path = isPath();
  const dim = path ? 2 : 1;
  const data = path ? state.p : state.s.map((r) => r[0]);
  const closed = path && state.closed;
  const m = { n, dim, data, closed, method: state.m, smoothed: null, steps: null, weights: null, kernel: null,
    influence: null, times: null, sel: selected(), error: null };
  const useTimes = path && state.ab === 'chord' && state.m !== 'linear' && n >= 2;
  let timing = {};
  if (useTimes) {
    const { times, period } = chordTimes(state.p, closed);
    m.times = times;
    timing = closed ? { times, period } : { times };
  }
  const flat = path ? data : data; // points array (2D) or numbers (1D)
  const dimOpt = path ? {} : { dim: 1 };
  const conv = { kernel: state.k, width: state.w, closed, ...(closed ? {} : { edges: state.e }), ...timing };
  try {
    if (state.m === 'linear') m.smoothed = ib.smoothLinear(flat, { ...dimOpt, iterations: state.it, closed });
    else if (state.m === 'cubic')
      m.smoothed = ib.smoothCubic(flat, { ...dimOpt, iterations: state.it, closed, ...(closed ? {} : { ends: state.ends }), ...timing });
    else m.smoothed = ib.smoothConvolve(flat, { ...dimOpt, ...conv });
  } catch (err) {
    m.error = err;
  }
  try {
    m.kernel = ib.smoothingKernel(state.k, state.w, { samples: 161 });
  } catch (err) {
    m.error ??= err;
  }
  if (!m.error && n >= 2) {
    m.steps = ib.smoothingSteps(n, { closed, ...timing });
    if (state.m === 'convolve') m.weights = ib.smoothingWeights(n, m.sel, conv);
    else {
      // linear / cubic: how much each output moves per unit of the selected input
      const imp = new Float64Array(n);
      imp[m.sel] = 1;
      m.influence = state.m === 'linear'
        ? ib.smoothLinear(imp, { dim: 1, iterations: state.it, closed })
        : ib.smoothCubic(imp, { dim: 1, iterations: state.it, closed, ...(closed ? {} : { ends: state.ends }), ...timing });
    }
  }
  return m;
}

function changed({ writeUrl = true } = {}) {
  model = compute();
  if (model.error) status.error(model.error);
  else status.clear();
  updateControls();
  renderWeights();
  if (writeUrl) url.write(state);
  if (!drawingNow) undo?.commit();
  stage.redraw();
  stepsCanvas.redraw();
  kernelCanvas.redraw();
  document.getElementById('live').textContent = `live C++ objects: ${ib.liveInstances()} · ${model.n} samples`;
}

// ---- drawing ------------------------------------------------------------------------

// The value of sample j in the step view: a path coordinate or the signal value.
const value = (arr, j, dim) => (dim === 2 ? arr[2 * j + (state.c === 'x' ? 0 : 1)] : arr[j]);
const dataValue = (j) => (model.dim === 2 ? model.data[j][state.c === 'x' ? 0 : 1] : model.data[j]);
const abscissa = (j) => (model.times ? model.times[j] : j);

function drawPath(ctx, width, height) {
  stageView = fitView(WORLD, width, height, 14);
  const S = stageView.toScreen;
  ctx.fillStyle = COLORS.grid;
  for (let x = 0; x <= 160; x += 10) for (let y = 0; y <= 100; y += 10) {
    const [px, py] = S([x, y]);
    ctx.fillRect(px - 1, py - 1, 2, 2);
  }
  const pts = model.data;
  const line = (get, n, closed, color, w) => {
    if (n < 1) return;
    ctx.strokeStyle = color;
    ctx.lineWidth = w;
    ctx.lineJoin = 'round';
    ctx.beginPath();
    for (let i = 0; i < n; i++) {
      const [px, py] = S(get(i));
      if (i === 0) ctx.moveTo(px, py);
      else ctx.lineTo(px, py);
    }
    if (closed) ctx.closePath();
    ctx.stroke();
  };
  line((i) => pts[i], pts.length, model.closed, COLORS.original, 1.5);
  ctx.fillStyle = COLORS.originalDot;
  for (const p of pts) {
    const [px, py] = S(p);
    ctx.beginPath();
    ctx.arc(px, py, 2.4, 0, 2 * Math.PI);
    ctx.fill();
  }
  const s = model.smoothed;
  if (s) {
    line((i) => [s[2 * i], s[2 * i + 1]], s.length / 2, model.closed, COLORS.smoothed, 3);
    ctx.fillStyle = COLORS.smoothed;
    for (let i = 0; i < s.length / 2; i++) {
      const [px, py] = S([s[2 * i], s[2 * i + 1]]);
      ctx.beginPath();
      ctx.arc(px, py, 2.2, 0, 2 * Math.PI);
      ctx.fill();
    }
  }
  const i = model.sel;
  if (i >= 0) {
    ctx.strokeStyle = COLORS.selected;
    ctx.lineWidth = 2;
    const [ox, oy] = S(pts[i]);
    ctx.beginPath();
    ctx.arc(ox, oy, 6, 0, 2 * Math.PI);
    ctx.stroke();
    if (s) {
      const [sx, sy] = S([s[2 * i], s[2 * i + 1]]);
      ctx.beginPath();
      ctx.arc(sx, sy, 6, 0, 2 * Math.PI);
      ctx.stroke();
      ctx.setLineDash([3, 3]);
      ctx.beginPath();
      ctx.moveTo(ox, oy);
      ctx.lineTo(sx, sy);
      ctx.stroke();
    }
  }
}

function drawSignal(ctx, width, height) {
  const n = model.n;
  const xs = Array.from({ length: n }, (_, j) => j);
  const series = [{ xs, ys: model.data, color: COLORS.original, width: 1.2, dots: 2.6 }];
  if (model.smoothed) series.push({ xs, ys: Array.from(model.smoothed), color: COLORS.smoothed, width: 3 });
  const sel = model.sel;
  stageView = plot(ctx, { x: 0, y: 0, width, height }, {
    xRange: [-0.5, Math.max(1, n - 0.5)], yRange: SIGNAL_RANGE, xLabel: 'sample i', yLabel: 'value',
    series, vlines: sel >= 0 ? [{ x: sel, color: COLORS.selected }] : [],
  });
}

function drawStage(ctx, { width, height }) {
  if (!model) return;
  if (isPath()) drawPath(ctx, width, height);
  else drawSignal(ctx, width, height);
}

// Figs. 70-72: the step function, the kernel over the selected sample, the areas.
function drawSteps(ctx, { width, height }) {
  if (!model || model.n < 1) return;
  const n = model.n, e = model.steps;
  const vals = Array.from({ length: n }, (_, j) => dataValue(j));
  const sm = model.smoothed;
  let lo = Math.min(...vals), hi = Math.max(...vals);
  if (sm) for (let j = 0; j < n; j++) { const v = value(sm, j, model.dim); lo = Math.min(lo, v); hi = Math.max(hi, v); }
  const pad = (hi - lo) * 0.08 || 1;
  lo -= pad;
  hi += pad;
  const x0 = e ? e[0] : -0.5, x1 = e ? e[n] : n - 0.5;
  const series = [];
  if (e) { // the step function (Fig. 70)
    const sx = [], sy = [];
    for (let j = 0; j < n; j++) { sx.push(e[j], e[j + 1]); sy.push(vals[j], vals[j]); }
    series.push({ xs: sx, ys: sy, color: COLORS.original, width: 1.5 });
  }
  series.push({ xs: Array.from({ length: n }, (_, j) => abscissa(j)), ys: vals, color: COLORS.originalDot, width: 0, dots: 2.4 });
  if (sm) series.push({ xs: Array.from({ length: n }, (_, j) => abscissa(j)), ys: Array.from({ length: n }, (_, j) => value(sm, j, model.dim)), color: COLORS.smoothed, width: 2.2 });
  const label = model.dim === 2 ? (state.c === 'y' ? 'y (down, as on the canvas)' : 'x coordinate') : 'value';
  // A path's y grows down the canvas: the step view draws it the same way up.
  const down = model.dim === 2 && state.c === 'y';
  stepsMap = plot(ctx, { x: 0, y: 0, width, height }, {
    xRange: [x0, x1], yRange: [lo, hi], xLabel: model.times ? 'chord-length abscissa (mean spacing 1)' : 'sample i',
    yLabel: label, series, yDown: down,
  });
  const i = model.sel;
  if (i < 0) return;
  const T = stepsMap.toScreen;
  const xi = abscissa(i);
  // the kernel over the selected sample, scaled to a third of the plot's height, and the
  // area of it over each step shaded (Fig. 72b)
  if (state.m === 'convolve' && model.kernel && e) {
    const { x, y } = model.kernel;
    const peak = Math.max(...y) || 1;
    // The kernel rises from the plot's bottom edge (hi when y grows downwards).
    const base = down ? hi : lo, scale = ((down ? -1 : 1) * (hi - lo) * 0.38) / peak;
    const area = stepsMap.area;
    ctx.save();
    ctx.beginPath();
    ctx.rect(area.left, area.top, area.width, area.height);
    ctx.clip();
    for (let j = 0; j < n; j++) {
      const a = Math.max(e[j], xi - state.w), b = Math.min(e[j + 1], xi + state.w);
      if (!(b > a)) continue;
      ctx.fillStyle = j % 2 ? COLORS.areaA : COLORS.areaB;
      ctx.beginPath();
      const steps = 24;
      ctx.moveTo(...T(a, base));
      for (let q = 0; q <= steps; q++) {
        const u = a + ((b - a) * q) / steps;
        ctx.lineTo(...T(u, base + scale * kernelAt(u - xi, y, x)));
      }
      ctx.lineTo(...T(b, base));
      ctx.closePath();
      ctx.fill();
    }
    ctx.strokeStyle = COLORS.kernel;
    ctx.lineWidth = 1.8;
    ctx.beginPath();
    for (let q = 0; q < x.length; q++) {
      const [px, py] = T(xi + x[q], base + scale * y[q]);
      if (q === 0) ctx.moveTo(px, py);
      else ctx.lineTo(px, py);
    }
    ctx.stroke();
    ctx.restore();
  }
  ctx.fillStyle = COLORS.selected;
  if (sm) {
    const [px, py] = T(xi, value(sm, i, model.dim));
    ctx.beginPath();
    ctx.arc(px, py, 5, 0, 2 * Math.PI);
    ctx.fill();
  }
  ctx.strokeStyle = COLORS.selected;
  ctx.lineWidth = 1;
  ctx.setLineDash([3, 3]);
  const [vx] = T(xi, lo);
  ctx.beginPath();
  ctx.moveTo(Math.round(vx) + 0.5, stepsMap.area.top);
  ctx.lineTo(Math.round(vx) + 0.5, stepsMap.area.top + stepsMap.area.height);
  ctx.stroke();
}

// Linear interpolation in the sampled kernel (x evenly spaced over [-w, w]).
function kernelAt(u, y, x) {
  const n = x.length, w = -x[0];
  const f = ((u + w) / (2 * w)) * (n - 1);
  if (!(f >= 0 && f <= n - 1)) return 0;
  const k = Math.min(n - 2, Math.floor(f));
  return y[k] + (y[k + 1] - y[k]) * (f - k);
}

// The kernel's shape (Fig. 71) and the weights of the selected sample's neighbours as bars.
function drawKernel(ctx, { width, height }) {
  if (!model) return;
  if (state.m === 'convolve' && model.kernel) {
    const { x, y } = model.kernel;
    const w = state.w;
    const series = [{ xs: Array.from(x), ys: Array.from(y), color: COLORS.kernel, width: 2 }];
    const peak = Math.max(...y);
    const p = plot(ctx, { x: 0, y: 0, width, height }, {
      xRange: [-w * 1.1, w * 1.1], yRange: [0, peak * 1.15], xLabel: 'u (sample spacings)', yLabel: 'g(u)', series,
    });
    // the unit steps around 0 (uniform case) as a guide
    ctx.strokeStyle = '#c9c5ba';
    ctx.setLineDash([2, 3]);
    for (let k = Math.ceil(-w - 0.5); k <= w + 0.5; k++) {
      const [px] = p.toScreen(k - 0.5, 0);
      if (px < p.area.left || px > p.area.left + p.area.width) continue;
      ctx.beginPath();
      ctx.moveTo(Math.round(px) + 0.5, p.area.top);
      ctx.lineTo(Math.round(px) + 0.5, p.area.top + p.area.height);
      ctx.stroke();
    }
    return;
  }
  // linear / cubic: the selected sample's influence on its neighbours
  const inf = model.influence;
  if (!inf) return;
  const i = model.sel, n = inf.length;
  const xs = [], ys = [];
  for (let off = -8; off <= 8; off++) {
    if (Math.abs(off) * 2 >= n && model.closed) continue; // each sample once round a loop
    const j = model.closed ? (((i + off) % n) + n) % n : i + off;
    if (j < 0 || j >= n) continue;
    xs.push(off);
    ys.push(inf[j]);
  }
  const lo = Math.min(0, ...ys), hi = Math.max(...ys, 0.1);
  const p = plot(ctx, { x: 0, y: 0, width, height }, {
    xRange: [-8.5, 8.5], yRange: [lo - 0.05, hi * 1.1], xLabel: 'offset from the selected sample', yLabel: 'weight',
    series: [{ xs, ys, color: COLORS.kernel, width: 0, dots: 3 }],
  });
  ctx.strokeStyle = COLORS.kernel;
  ctx.lineWidth = 3;
  for (let q = 0; q < xs.length; q++) {
    const [px, py] = p.toScreen(xs[q], ys[q]);
    const [, p0] = p.toScreen(xs[q], 0);
    ctx.beginPath();
    ctx.moveTo(px, p0);
    ctx.lineTo(px, py);
    ctx.stroke();
  }
}

function renderWeights() {
  const el = document.getElementById('weights');
  const about = document.getElementById('kernel-about');
  if (!model || model.error) {
    el.textContent = '';
    about.textContent = '';
    return;
  }
  const i = model.sel;
  if (state.m === 'convolve' && model.weights) {
    const { indices, weights } = model.weights;
    const shown = Array.from(indices).map((j, q) => `${j}: ${weights[q].toFixed(4)}`);
    el.textContent = `weights at sample ${i}: ` + (shown.length > 12 ? `${shown.slice(0, 12).join(', ')}, … (${shown.length})` : shown.join(', '));
    about.textContent = 'Top: the kernel g(u), normalized to area 1, with dashed unit steps. The weights are the ' +
      'areas of the kernel over each sample’s step after the edge rule (clamp: the area beyond an end goes to the end ' +
      'sample; reflect: the data mirrored; shrink: the kernel cut and renormalized). Tent, width 1 gives 1/8, 3/4, 1/8 (Fig. 72).';
  } else if (model.influence) {
    el.textContent = `influence of sample ${i} on sample ${i}: ${model.influence[i].toFixed(4)}`;
    about.textContent = 'The output moved by a unit change of the selected sample (the method’s stencil, spread by ' +
      'the iterations): linear 1/4, 1/2, 1/4; cubic −1/12, 1/3, 1/2, 1/3, −1/12 in one pass.';
  }
}

// ---- controls -----------------------------------------------------------------------

function buildControls() {
  const on = () => changed();
  const dataBox = document.getElementById('data-controls');
  const methodBox = document.getElementById('method-controls');
  const add = (box, c) => { controls.push(c); box.append(c.el); return c; };
  add(dataBox, select(state, 'd', { label: 'Data', options: [{ value: 'path', label: '2D path' }, { value: 'signal', label: '1D signal' }], onChange: () => { state.i = -1; on(); } }));
  add(dataBox, toggle(state, 'closed', { label: 'Closed path', onChange: on }));
  add(dataBox, select(state, 'ab', { label: 'Abscissa', options: [{ value: 'index', label: 'sample index (uniform)' }, { value: 'chord', label: 'chord length (non-uniform)' }], onChange: on }));
  add(dataBox, select(state, 'c', { label: 'Step view shows', options: [{ value: 'x', label: 'x coordinate' }, { value: 'y', label: 'y coordinate' }], onChange: on }));
  const presets = document.getElementById('presets');
  for (const p of PRESETS) presets.append(button(p.label, () => {
    Object.assign(state, p.apply(), { i: -1 });
    refreshControls();
    changed();
    url.flush(state);
  }));
  add(methodBox, select(state, 'm', { label: 'Method', options: METHODS, onChange: on }));
  add(methodBox, slider(state, 'it', { label: 'Iterations', min: 0, max: 60, step: 1, onChange: on }));
  add(methodBox, select(state, 'ends', { label: 'Open ends', options: [{ value: 'parabolic', label: 'parabolic (Fig. 68a)' }, { value: 'fixed', label: 'fixed (Fig. 68b)' }], onChange: on }));
  add(methodBox, select(state, 'k', { label: 'Kernel', options: [{ value: 'box', label: 'box' }, { value: 'tent', label: 'tent' }, { value: 'gaussian', label: 'Gaussian (σ = width / 3)' }], onChange: on }));
  add(methodBox, slider(state, 'w', { label: 'Width (half-width s)', min: 0.1, max: 40, step: 0.1, format: (v) => v.toFixed(1), onChange: on }));
  add(methodBox, select(state, 'e', { label: 'Edges', options: [{ value: 'clamp', label: 'clamp' }, { value: 'reflect', label: 'reflect' }, { value: 'shrink', label: 'shrink' }], onChange: on }));
}

function refreshControls() {
  for (const c of controls) c.refresh();
}

function updateControls() {
  const byKey = Object.fromEntries(controls.map((c) => [c.key, c]));
  const conv = state.m === 'convolve';
  byKey.closed.show(isPath());
  byKey.ab.show(isPath());
  byKey.c.show(isPath());
  byKey.it.show(!conv);
  byKey.ends.show(state.m === 'cubic');
  byKey.ends.enable(!(isPath() && state.closed));
  byKey.k.show(conv);
  byKey.w.show(conv);
  byKey.e.show(conv);
  byKey.e.enable(!(isPath() && state.closed));
  byKey.ab.enable(state.m !== 'linear');
  const kernelHead = document.getElementById('sec-kernel').querySelector('h2');
  kernelHead.firstChild.textContent = conv ? 'Kernel ' : 'Stencil ';
  kernelHead.querySelector('.figure-ref').textContent = conv ? 'Fig. 71, 72' : state.m === 'linear' ? 'EQ 59' : 'EQ 60-62, Fig. 67';
  document.getElementById('method-about').textContent = ABOUT[state.m];
  document.getElementById('method-ref').textContent = { linear: 'EQ 59, Fig. 63', cubic: 'EQ 60-62, Figs. 64-68', convolve: 'EQ 63, Figs. 69-73' }[state.m];
  const how = page.touch ? 'Turn on Draw, then drag a finger on the canvas' : 'Press and drag on the canvas';
  document.getElementById('data-about').textContent = isPath()
    ? `${how} to draw a new path (a point every 2 units); Undo takes a stroke back. Chord length makes the samples non-uniform: the cubic fit and the step function use the distances between points.`
    : `${how} to paint the signal values (one sample per column); Undo takes a stroke back.`;
  document.getElementById('hint').textContent = 'Below: the step function of the data (Fig. 70), the smoothed values (teal), and, for convolution, the ' +
    'kernel over the selected sample with the area over each step shaded (Fig. 72). Drag on it, or use ← →, to select a sample.';
}

function renderLegend() {
  const items = [['original data', COLORS.originalDot], ['smoothed', COLORS.smoothed], ['selected sample / kernel', COLORS.selected]];
  const el = document.getElementById('legend');
  el.replaceChildren(...items.map(([label, color]) => {
    const s = document.createElement('span');
    s.className = 'item';
    const sw = document.createElement('span');
    sw.className = 'swatch';
    sw.style.background = color;
    s.append(sw, label);
    return s;
  }));
}

// ---- input: drawing on the stage, choosing a sample in the step view --------------------

function localXY(canvas, ev) {
  const r = canvas.getBoundingClientRect();
  return [ev.clientX - r.left, ev.clientY - r.top];
}

// Pointer capture keeps a drag going outside the canvas; a pointer the browser no longer
// tracks (or a synthetic one) cannot be captured, which must not break the drag.
function capture(canvas, ev) {
  try {
    canvas.setPointerCapture(ev.pointerId);
  } catch {
    /* not capturable: the drag still works while the pointer stays over the canvas */
  }
}

let drawingNow = false;  // a stroke is being drawn: Undo takes the whole stroke back at once

// Mouse and pen draw at once; a finger draws only with the Draw button on, so that a swipe
// over the canvas scrolls the page (touch-action: pan-y) instead of replacing the data.
function setupDrawing(canvas) {
  let drawing = null; // { pointerId, lastIndex }
  canvas.style.touchAction = 'pan-y pinch-zoom';
  canvas.addEventListener('touchstart', (ev) => {
    if (draw.on && ev.touches.length === 1) ev.preventDefault();
  }, { passive: false });
  const clampWorld = (p) => [ROUND(Math.max(WORLD[0], Math.min(WORLD[2], p[0]))), ROUND(Math.max(WORLD[1], Math.min(WORLD[3], p[1])))];
  const signalAt = (px, py) => {
    const [x, y] = stageView.toData(px, py);
    const n = state.s.length;
    return [Math.max(0, Math.min(n - 1, Math.round(x))), ROUND(Math.max(SIGNAL_RANGE[0], Math.min(SIGNAL_RANGE[1], y)))];
  };
  canvas.addEventListener('pointerdown', (ev) => {
    if (ev.button !== 0 || !stageView) return;
    if (ev.pointerType === 'touch' && !draw.on) return;
    capture(canvas, ev);
    drawingNow = true;
    ev.preventDefault();
    const [px, py] = localXY(canvas, ev);
    if (isPath()) {
      state.p = [clampWorld(stageView.toWorld(px, py))];
      state.i = -1;
      drawing = { pointerId: ev.pointerId };
    } else {
      const [j, v] = signalAt(px, py);
      state.s = state.s.map((r, q) => (q === j ? [v] : r));
      drawing = { pointerId: ev.pointerId, last: [j, v] };
    }
    changed();
  });
  canvas.addEventListener('pointermove', (ev) => {
    if (!drawing || ev.pointerId !== drawing.pointerId) return;
    const [px, py] = localXY(canvas, ev);
    if (isPath()) {
      const p = clampWorld(stageView.toWorld(px, py));
      const last = state.p[state.p.length - 1];
      if (Math.hypot(p[0] - last[0], p[1] - last[1]) < MIN_STEP || state.p.length >= MAX_POINTS) return;
      state.p = [...state.p, p];
    } else {
      const [j, v] = signalAt(px, py);
      const [j0, v0] = drawing.last;
      const s = state.s.slice();
      const steps = Math.abs(j - j0);
      for (let q = 0; q <= steps; q++) {
        const jj = j0 + Math.sign(j - j0) * q;
        s[jj] = [ROUND(steps ? v0 + ((v - v0) * q) / steps : v)];
      }
      state.s = s;
      drawing.last = [j, v];
    }
    changed();
  });
  const end = (ev) => {
    if (!drawing || ev.pointerId !== drawing.pointerId) return;
    drawing = null;
    drawingNow = false;
    undo?.commit();
    url.flush(state);
  };
  canvas.addEventListener('pointerup', end);
  canvas.addEventListener('pointercancel', end);
}

function setupSampleSelection(canvas) {
  let dragging = null;
  const pick = (ev) => {
    if (!stepsMap || !model || model.n === 0) return;
    const [px, py] = localXY(canvas, ev);
    const [x] = stepsMap.toData(px, py);
    let best = 0, bestD = Infinity;
    for (let j = 0; j < model.n; j++) {
      const d = Math.abs(abscissa(j) - x);
      if (d < bestD) { bestD = d; best = j; }
    }
    if (best !== model.sel) {
      state.i = best;
      changed();
    }
  };
  canvas.addEventListener('pointerdown', (ev) => {
    if (ev.button !== 0) return;
    capture(canvas, ev);
    dragging = ev.pointerId;
    pick(ev);
  });
  canvas.addEventListener('pointermove', (ev) => { if (dragging === ev.pointerId) pick(ev); });
  const end = (ev) => { if (dragging === ev.pointerId) { dragging = null; url.flush(state); } };
  canvas.addEventListener('pointerup', end);
  canvas.addEventListener('pointercancel', end);
  canvas.addEventListener('keydown', (ev) => {
    if (!model || model.n === 0) return;
    const d = ev.key === 'ArrowLeft' ? -1 : ev.key === 'ArrowRight' ? 1 : 0;
    if (!d) return;
    ev.preventDefault();
    state.i = Math.max(0, Math.min(model.n - 1, model.sel + d * (ev.shiftKey ? 10 : 1)));
    changed();
  });
}

function reset() {
  page.resetState();
  refreshControls();
  changed({ writeUrl: false });
}

async function main() {
  renderLegend();
  buildControls();
  document.getElementById('reset').addEventListener('click', reset);
  const canvas = document.getElementById('stage');
  stage = setupCanvas(canvas, drawStage);
  const steps = document.getElementById('steps');
  stepsCanvas = setupCanvas(steps, drawSteps);
  kernelCanvas = setupCanvas(document.getElementById('kernel'), drawKernel);
  const booted = await boot({ status, load });
  if (!booted) return;
  ib = booted.ib;
  setupDrawing(canvas);
  setupSampleSelection(steps);
  const tools = document.getElementById('stage-tools');
  const lock = document.createElement('button');
  lock.type = 'button';
  lock.className = 'draw-lock';
  lock.title = 'With a finger: draw on the canvas while this is on (a swipe scrolls the page while it is off). The mouse and a pen always draw.';
  lock.id = 'draw-lock';
  draw = drawLock(lock, { target: canvas });
  tools.append(lock);
  undo = page.undo({
    capture: () => Object.fromEntries(EDITED.map((k) => [k, state[k]])),
    restore: (snap) => {
      Object.assign(state, snap, { i: -1 });
      refreshControls();
      changed();
    },
    into: tools,
  });
  page.expose({
    setDrawLock: (on) => draw.set(on),
    get undoSize() { return undo.size; },
    get model() {
      return model && {
        n: model.n, dim: model.dim, method: model.method, sel: model.sel, closed: model.closed,
        smoothed: model.smoothed && Array.from(model.smoothed),
        weights: model.weights && { indices: Array.from(model.weights.indices), weights: Array.from(model.weights.weights) },
        times: model.times, error: model.error ? model.error.message : null,
      };
    },
    // CSS pixels inside the stage canvas of a world point (path mode) / of (i, value) (signal mode).
    toScreen: (p) => (isPath() ? stageView.toScreen(p) : stageView.toScreen(p[0], p[1])),
    // CSS pixels inside the step canvas of sample j's abscissa (x) at the plot's middle (y).
    // CSS pixels inside the step canvas of sample j's (abscissa, value) point.
    stepPoint: (j) => stepsMap.toScreen(abscissa(j), dataValue(j)),
    stepScreen: (j) => {
      const [x] = stepsMap.toScreen(abscissa(j), 0);
      return [x, stepsMap.area.top + stepsMap.area.height / 2];
    },
    liveInstances: () => ib.liveInstances(),
  });
  codePanel(() => code(state));
  changed({ writeUrl: false });
  page.ready();
}

main();
