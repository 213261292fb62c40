// SPDX-License-Identifier: MIT
// curves.js: the Curves demo (method text Figs. 28-36).
//
// The user edits control points on a canvas; the page builds one Curve of the chosen
// family with the package (`import { load } from 'inbetween'`), draws the control polygon,
// the curve, its joints coloured by `curve.continuity()` (Fig. 29), two rows of dots at
// equal steps of u and at equal arc length (`table.spacedPoints(n)`, Fig. 31), and the
// live (u, s) table of `curve.arcLength()` (Fig. 34). All state is in the query string.
//
// Hermite tangents: every point carries a tangent handle, drawn at P + T/3 (where the inner
// Bezier control point of the segment sits), so dragging the handle sets T = 3 (H - P).
// Points added in Hermite mode, and points without a stored tangent, get the Catmull-Rom
// tangent (P[i+1] - P[i-1]) / 2 (one-sided at the ends of an open curve). Delete on a
// selected tangent handle resets it to that derived tangent.
import { load } from 'inbetween';
import { setupCanvas, fitView } from './kit/canvas.js';
import { strokeCurve, pointHandle } from './kit/draw2d.js';
import { editor2d } from './kit/editor2d.js';
import { slider, select, toggle } from './kit/controls.js';
import { plot } from './kit/plot.js';
import { readState, defaults, urlWriter } from './kit/urlstate.js';
import { statusLine } from './kit/status.js';
import { frameLoop } from './kit/loop.js';
import { boot, markReady } from './kit/boot.js';
import { undoStack, undoButtons } from './kit/undo.js';
import { WORLD, ROUND } from './kit/units.js';

import { MAX_POINTS, FAMILIES, ABOUT, CONTINUITY, CONT_COLOR, COLORS, SCHEMA } from './curves/schema.js';
import { derivedTangent, pill } from './curves/draw.js';
import { renderPanel, renderLegend } from './curves/panel.js';
import { buildExtraControls, computeExtras, drawBasis, drawExtras, extrasReadout } from './curves/extras.js';
import { codePanel } from './kit/code.js';
import { code } from './curves/code.js';

// ---- state --------------------------------------------------------------------------

const state = readState(SCHEMA);
const url = urlWriter(SCHEMA, 250);
const urlState = () => (state.f === 'hermite' ? state : { ...state, t: [] });
const status = statusLine(document.getElementById('status'));

let ib = null;
let curve = null;
let table = null;
let model = null; // what the last build produced, for drawing
let view = null;
let plotCanvas = null;
let basisCanvas = null;

function ensureTangents() {
  if (state.t.length !== state.p.length) {
    state.t = state.p.map((_, i) => derivedTangent(state.p, i, state.closed));
  }
}

// ---- building the curve -------------------------------------------------------------

function disposeAll() {
  table?.dispose();
  curve?.dispose();
  table = null;
  curve = null;
}

// Which points a family can use, with a friendly note when they do not fit.
function usablePoints() {
  const pts = state.p;
  const n = pts.length;
  const f = state.f;
  if (n === 0) return { pts, note: 'Click on the canvas to add control points.' };
  if (f === 'bezier') {
    if (state.closed) {
      const use = n - (n % 3);
      if (use < 3) return { pts: [], note: `A closed Bezier curve needs 3n control points (3, 6, 9, …); you have ${n}. Add ${3 - n} more.` };
      if (use < n) {
        return {
          pts: pts.slice(0, use),
          note: `A closed Bezier curve needs 3n control points (3, 6, 9, …). You have ${n}: the last ${n - use} ${n - use === 1 ? 'is' : 'are'} not used yet; add ${3 - (n % 3)} more for another segment.`,
        };
      }
    } else {
      const use = n < 4 ? 0 : n - ((n - 1) % 3);
      if (use < 4) return { pts: [], note: `An open Bezier curve needs 3n + 1 control points (4, 7, 10, …); you have ${n}. Add ${4 - n} more.` };
      if (use < n) {
        return {
          pts: pts.slice(0, use),
          note: `An open Bezier curve needs 3n + 1 control points (4, 7, 10, …). You have ${n}: the last ${n - use} ${n - use === 1 ? 'is' : 'are'} not used yet; add ${3 - ((n - 1) % 3)} more for another segment.`,
        };
      }
    }
    return { pts, note: '' };
  }
  if (f === 'bspline') {
    if (n < state.degree + 1) {
      return { pts: [], note: `A degree-${state.degree} B-spline needs at least ${state.degree + 1} control points; you have ${n}. Add ${state.degree + 1 - n} more or lower the degree.` };
    }
    return { pts, note: '' };
  }
  const min = state.closed ? 3 : 2;
  if (n < min) return { pts: [], note: `This curve needs at least ${min} points${state.closed ? ' when closed' : ''}; you have ${n}. Click to add ${min - n} more.` };
  return { pts, note: '' };
}

function makeCurve(pts, family = state.f) {
  const closed = state.closed;
  switch (family) {
    case 'hermite':
      ensureTangents();
      return ib.hermite(pts, state.t, { closed });
    case 'cardinal':
      return ib.cardinal(pts, { tension: state.tension, closed });
    case 'catmullRom':
      return ib.catmullRom(pts, { alpha: state.alpha, closed });
    case 'kochanekBartels':
      return ib.kochanekBartels(pts, { tension: state.T, continuity: state.C, bias: state.B, closed });
    case 'naturalCubic':
      return ib.naturalCubic(pts, { closed });
    case 'bezier':
      return ib.bezier(pts, { closed });
    case 'bspline':
      return ib.bspline(pts, { degree: state.degree, clamped: state.clamped, closed });
    default:
      throw new RangeError(`unknown family ${family}`);
  }
}

// The dashed comparison curve's samples, or null when there is none or it cannot be built
// (too few points for that family: the comparison is an aside, it shows no message).
function comparisonSamples(pts) {
  const moved = state.was.length === 1 && state.was[0][0] < pts.length ? state.was[0] : null;
  if (state.vs === 'none' && !moved) return null;
  const family = state.vs === 'none' ? state.f : state.vs;
  const use = moved ? pts.map((p, i) => (i === moved[0] ? [moved[1], moved[2]] : p)) : pts;
  if (family === 'bezier' && (use.length - (state.closed ? 0 : 1)) % 3 !== 0) return null;
  if (family === 'bspline' && use.length < state.degree + 1) return null;
  let other = null;
  try {
    other = makeCurve(use, family);
    const [u0, u1] = other.domain;
    const n = 48 * other.segments;
    return other.points(linspace(u0, u1, n + 1));
  } catch {
    return null;
  } finally {
    other?.dispose();
  }
}

const linspace = (a, b, n) => {
  const out = new Float64Array(n);
  for (let i = 0; i < n; i++) out[i] = n === 1 ? a : a + ((b - a) * i) / (n - 1);
  out[n - 1] = b;
  return out;
};

function build() {
  disposeAll();
  model = null;
  const { pts, note } = usablePoints();
  if (note) status.warn(note);
  else status.clear();
  if (!pts.length) return;
  try {
    curve = makeCurve(pts);
    table = curve.arcLength(
      state.method === 'forward' ? { method: 'forward', samples: state.samples } : { method: 'adaptive' },
    );
    const [u0, u1] = curve.domain;
    const breaks = Array.from(curve.breakpoints());
    // Curve samples: 48 per segment, breakpoints included exactly.
    const us = [];
    for (let i = 0; i + 1 < breaks.length; i++) {
      for (let k = 0; k < 48; k++) us.push(breaks[i] + ((breaks[i + 1] - breaks[i]) * k) / 48);
    }
    us.push(u1);
    const samples = curve.points(Float64Array.from(us));
    const joints = curve.continuity();
    const jointPts = joints.length ? curve.points(Float64Array.from(joints.map((j) => j.u))) : new Float64Array(0);
    const n = state.n;
    const uEq = linspace(u0, u1, n);
    const uPts = curve.points(uEq);
    const uDer = curve.derivatives(uEq, 1);
    const sPts = table.spacedPoints(n);
    const sPar = table.spacedParameters(n);
    const sDer = curve.derivatives(sPar, 1);
    const entries = table.entries();
    let exact = null;
    if (state.method === 'forward') {
      exact = new Float64Array(entries.u.length);
      for (let i = 0; i < entries.u.length; i++) exact[i] = table.distance(entries.u[i]);
    }
    model = {
      pts, samples, compare: comparisonSamples(pts), joints, jointPts, uPts, uDer, sPts, sDer, entries, exact, breaks,
      domain: [u0, u1], length: table.length, errorEstimate: table.errorEstimate,
      certifiedShare: table.certifiedShare,
      tolerance: table.tolerance, segments: curve.segments, degree: curve.degree,
    };
    model.extras = computeExtras(ib, curve, state, pts);
  } catch (err) {
    disposeAll();
    model = null;
    status.error(err);
  }
}

// ---- drawing --------------------------------------------------------------------------

function dotRow(ctx, pts, ders, offset, color, radius) {
  const n = pts.length / 2;
  ctx.fillStyle = color;
  let nx = 0;
  let ny = 0;
  for (let i = 0; i < n; i++) {
    const dx = ders[2 * i];
    const dy = ders[2 * i + 1];
    const len = Math.hypot(dx, dy);
    if (len > 1e-12) {
      nx = -dy / len;
      ny = dx / len;
    }
    const [x, y] = view.toScreen([pts[2 * i], pts[2 * i + 1]]);
    ctx.beginPath();
    ctx.arc(x + nx * offset, y + ny * offset, radius, 0, 2 * Math.PI);
    ctx.fill();
  }
}

// The stage, back to front: grid, control polygon, the comparison curve, the curve and its
// dots, Hermite tangent handles, control points, joints.
function drawStage(ctx, { width, height }) {
  view = fitView(WORLD, width, height, 14);
  // Decorations shrink a little on small canvases (phones); hit radii do not.
  const k = Math.max(0.7, Math.min(1, width / 760));
  const pts = state.p;
  const sel = handles ? handles.selected : null;
  const hov = handles ? handles.hovered : null;
  drawGrid(ctx);
  drawControlPolygon(ctx, pts);
  if (model?.compare) drawComparison(ctx, model.compare, pts, k);
  if (model) drawCurve(ctx, k);
  if (state.f === 'hermite' && state.t.length === pts.length) drawTangentHandles(ctx, pts, sel, hov, k);
  drawControlPoints(ctx, pts, sel, hov, k);
  if (model) drawJoints(ctx, k);
  if (model) drawExtras(ctx, (p) => view.toScreen(p), model.extras, state, k);
}

// A quiet dot grid every 10 units inside the world box, and the box.
function drawGrid(ctx) {
  const [gx0, gy0] = view.toScreen([WORLD[0], WORLD[1]]);
  const [gx1, gy1] = view.toScreen([WORLD[2], WORLD[3]]);
  ctx.fillStyle = COLORS.grid;
  for (let x = WORLD[0]; x <= WORLD[2]; x += 10) {
    for (let y = WORLD[1]; y <= WORLD[3]; y += 10) {
      const [px, py] = view.toScreen([x, y]);
      ctx.fillRect(px - 1, py - 1, 2, 2);
    }
  }
  ctx.strokeStyle = COLORS.grid;
  ctx.lineWidth = 1;
  ctx.strokeRect(gx0 + 0.5, gy0 + 0.5, gx1 - gx0 - 1, gy1 - gy0 - 1);
}

// Control polygon: the points the curve uses (closed if the curve is), then a fainter
// dotted tail through points a Bezier curve cannot use yet.
function drawControlPolygon(ctx, pts) {
  const used = model ? model.pts.length : pts.length;
  const polyline = (from, to, close) => {
    ctx.beginPath();
    for (let i = from; i < to; i++) {
      const [x, y] = view.toScreen(pts[i]);
      if (i === from) ctx.moveTo(x, y);
      else ctx.lineTo(x, y);
    }
    if (close) ctx.closePath();
    ctx.stroke();
  };
  if (pts.length > 1) {
    ctx.strokeStyle = COLORS.polygon;
    ctx.lineWidth = 1.2;
    ctx.setLineDash([5, 4]);
    polyline(0, Math.max(used, Math.min(2, pts.length)), state.closed && used > 2);
    if (used < pts.length && used > 0) {
      ctx.globalAlpha = 0.6;
      ctx.setLineDash([1.5, 4]);
      polyline(used - 1, pts.length, false);
      ctx.globalAlpha = 1;
    }
    ctx.setLineDash([]);
  }
}

// The dashed comparison curve (another family through the same points, and/or the curve
// before the last move of one point), and a ring where that point was.
function drawComparison(ctx, c, pts, k) {
  ctx.strokeStyle = COLORS.compare;
  ctx.lineWidth = 1.8;
  ctx.setLineDash([7, 5]);
  ctx.beginPath();
  for (let i = 0; i < c.length / 2; i++) {
    const [x, y] = view.toScreen([c[2 * i], c[2 * i + 1]]);
    if (i === 0) ctx.moveTo(x, y);
    else ctx.lineTo(x, y);
  }
  ctx.stroke();
  ctx.setLineDash([]);
  if (state.was.length === 1 && state.was[0][0] < pts.length) {
    const [x, y] = view.toScreen([state.was[0][1], state.was[0][2]]);
    ctx.strokeStyle = COLORS.compare;
    ctx.lineWidth = 1.5;
    ctx.beginPath();
    ctx.arc(x, y, 5 * k, 0, 2 * Math.PI);
    ctx.stroke();
  }
}

// The curve, and (Fig. 31) equal steps of u on one side, equal arc length on the other.
function drawCurve(ctx, k) {
  strokeCurve(ctx, model.samples, (p) => view.toScreen(p), COLORS.curve);
  if (state.du) dotRow(ctx, model.uPts, model.uDer, 11 * k, COLORS.dotU, 3.6 * k);
  if (state.ds) dotRow(ctx, model.sPts, model.sDer, -11 * k, COLORS.dotS, 3.6 * k);
}

// Hermite tangent handles: a line from each point to a square at a third of its tangent.
function drawTangentHandles(ctx, pts, sel, hov, k) {
  pts.forEach((p, i) => {
    const t = state.t[i];
    const [x, y] = view.toScreen(p);
    const [hx, hy] = view.toScreen([p[0] + t[0] / 3, p[1] + t[1] / 3]);
    ctx.strokeStyle = COLORS.tangent;
    ctx.lineWidth = 1.5;
    ctx.beginPath();
    ctx.moveTo(x, y);
    ctx.lineTo(hx, hy);
    ctx.stroke();
    const id = `t${i}`;
    const r = (id === sel ? 6 : 5) * k;
    if (id === sel || id === hov) {
      ctx.fillStyle = 'rgba(184,97,44,0.16)';
      ctx.beginPath();
      ctx.arc(hx, hy, 13, 0, 2 * Math.PI);
      ctx.fill();
    }
    ctx.fillStyle = id === sel ? COLORS.tangent : '#fff';
    ctx.strokeStyle = COLORS.tangent;
    ctx.lineWidth = 1.75;
    ctx.beginPath();
    ctx.rect(hx - r, hy - r, 2 * r, 2 * r);
    ctx.fill();
    ctx.stroke();
  });
}

// Control points (Bezier anchors filled dark), the selected one labelled.
function drawControlPoints(ctx, pts, sel, hov, k) {
  pts.forEach((p, i) => {
    const [x, y] = view.toScreen(p);
    const id = `p${i}`;
    const unused = model ? i >= model.pts.length : false;
    const anchor = state.f !== 'bezier' || i % 3 === 0;
    pointHandle(ctx, x, y, {
      selected: id === sel,
      hovered: id === hov,
      radius: (anchor ? 6 : 5) * k,
      stroke: unused ? COLORS.polygon : id === sel ? COLORS.selected : COLORS.pointStroke,
      fill: id === sel ? COLORS.selected : state.f === 'bezier' && anchor && !unused ? COLORS.pointStroke : COLORS.point,
    });
    if (id === sel) {
      ctx.font = '600 11px system-ui, sans-serif';
      ctx.fillStyle = COLORS.selected;
      ctx.textAlign = 'left';
      ctx.textBaseline = 'bottom';
      ctx.fillText(`P${i}`, x + 9, y - 7);
    }
  });
}

// Joints with their continuity class (Fig. 29).
function drawJoints(ctx, k) {
  model.joints.forEach((j, idx) => {
    const color = CONT_COLOR[j.continuity] || '#666';
    const [x, y] = view.toScreen([model.jointPts[2 * idx], model.jointPts[2 * idx + 1]]);
    ctx.strokeStyle = color;
    ctx.lineWidth = 2.5 * k;
    ctx.beginPath();
    ctx.arc(x, y, 10 * k, 0, 2 * Math.PI);
    ctx.stroke();
    pill(ctx, x, y - 24 * k, j.continuity === 'none' ? 'gap' : j.continuity, color, k);
  });
}

// The s(u) graph of the table.
function drawPlot(ctx, { width, height }) {
  if (!model) {
    ctx.fillStyle = '#98a2b0';
    ctx.font = '13px system-ui, sans-serif';
    ctx.textAlign = 'center';
    ctx.textBaseline = 'middle';
    ctx.fillText('no curve', width / 2, height / 2);
    return;
  }
  const { entries, domain, length, breaks } = model;
  const xs = Array.from(entries.u);
  const ys = Array.from(entries.s);
  plot(ctx, { x: 0, y: 0, width, height }, {
    xRange: domain,
    yRange: [0, Math.max(length, 1e-9)],
    xLabel: 'u (parameter)',
    yLabel: 's (arc length)',
    vlines: breaks.slice(1, -1).map((b) => ({ x: b, color: '#d9d6cc' })),
    series: [
      { xs: [domain[0], domain[1]], ys: [0, length], color: '#c9c5b9', dash: [4, 4], width: 1 },
      { xs, ys, color: COLORS.dotS, width: 1.8, dots: xs.length <= 120 ? 2.4 : 0 },
    ],
  });
}

// ---- wiring ------------------------------------------------------------------------

let stage = null;
let handles = null;
let controls = [];
let dirty = true;

function changed({ structural = true, writeUrl = true } = {}) {
  if (structural) dirty = true;
  if (writeUrl) url.write(urlState());
  if (!handles?.dragging) undo?.commit();
  loop.request();
}

// Undo / Redo of the curve (points, tangents, family and its parameters).
let undo = null;
function setupUndo() {
  const b = undoButtons();
  document.getElementById('stage-tools').append(b.el);
  undo = undoStack({
    capture: () => ({ ...state, was: [] }),
    restore: (snap) => {
      Object.assign(state, snap);
      handles?.select(null);
      for (const c of controls) c.refresh();
      updateControlVisibility();
      changed();
    },
    undoButton: b.undo,
    redoButton: b.redo,
  });
}

const loop = frameLoop(renderNow);

function renderNow() {
  if (!ib) return;
  if (dirty) {
    dirty = false;
    build();
    renderPanel(model, state, ib);
    plotCanvas?.drawNow();
    document.getElementById('basis-wrap').hidden = !(state.basis && model?.extras?.basis);
    basisCanvas?.drawNow();
    extrasReadout(document.getElementById('point-readout'), model?.extras, state);
  }
  stage.drawNow();
  markReady('__curvesReady');
}

function updateControlVisibility() {
  const f = state.f;
  const vis = {
    tension: f === 'cardinal',
    alpha: f === 'catmullRom',
    T: f === 'kochanekBartels',
    C: f === 'kochanekBartels',
    B: f === 'kochanekBartels',
    degree: f === 'bspline',
    clamped: f === 'bspline',
    samples: state.method === 'forward',
    cs: state.comb,
  };
  for (const c of controls) {
    if (c.key in vis) c.show(vis[c.key]);
    if (c.key === 'clamped') c.enable(!state.closed);
  }
  document.getElementById('family-about').textContent = ABOUT[f] || '';
  document.getElementById('family-hint').textContent =
    f === 'hermite' ? 'Square handles set the tangents.' : f === 'bezier' ? 'Filled points lie on the curve.' : '';
}

function buildControls() {
  const onChange = (key) => {
    if (key === 'f' || key === 'closed' || key === 'method') updateControlVisibility();
    if (key === 'f' && state.f === 'hermite') ensureTangents();
    changed();
  };
  const num2 = (v) => Number(v).toFixed(2);
  const fam = document.getElementById('family-controls');
  const spacing = document.getElementById('spacing-controls');
  const tab = document.getElementById('table-controls');
  const make = (parent, c) => {
    parent.append(c.el);
    controls.push(c);
    return c;
  };
  make(fam, select(state, 'f', { label: 'Family', options: FAMILIES, onChange }));
  make(fam, slider(state, 'tension', { label: 'Tension', min: -1, max: 1, step: 0.05, format: num2, onChange }));
  make(fam, slider(state, 'alpha', { label: 'Alpha (knot spacing)', min: 0, max: 1, step: 0.05, format: num2, onChange }));
  make(fam, slider(state, 'T', { label: 'Tension T', min: -1, max: 1, step: 0.05, format: num2, onChange }));
  make(fam, slider(state, 'C', { label: 'Continuity C', min: -1, max: 1, step: 0.05, format: num2, onChange }));
  make(fam, slider(state, 'B', { label: 'Bias B', min: -1, max: 1, step: 0.05, format: num2, onChange }));
  make(fam, slider(state, 'degree', { label: 'Degree', min: 1, max: 7, step: 1, onChange }));
  const tg = document.createElement('div');
  tg.className = 'toggles';
  fam.append(tg);
  make(tg, toggle(state, 'closed', { label: 'Closed', onChange }));
  make(tg, toggle(state, 'clamped', { label: 'Clamped knots', onChange, title: 'Open uniform knots: the curve starts and ends at the end control points' }));
  make(fam, select(state, 'vs', {
    label: 'Compare with (dashed)',
    options: [{ value: 'none', label: 'none' }, ...FAMILIES.filter((f) => f.value !== 'hermite')],
    onChange,
  }));
  make(fam, toggle(ghost, 'on', {
    label: 'Dashed: before the last move',
    title: 'Keep the curve as it was before the last point you moved (local or global control, Fig. 30)',
    onChange: () => { if (!ghost.on) state.was = []; changed(); },
  }));

  make(spacing, slider(state, 'n', { label: 'Dots n', min: 2, max: 60, step: 1, onChange }));
  const tg2 = document.createElement('div');
  tg2.className = 'toggles';
  spacing.append(tg2);
  make(tg2, toggle(state, 'du', { label: 'Equal steps of u', onChange: () => changed({ structural: false }) }));
  make(tg2, toggle(state, 'ds', { label: 'Equal arc length', onChange: () => changed({ structural: false }) }));

  make(tab, select(state, 'method', {
    label: 'Method',
    options: [
      { value: 'adaptive', label: 'Adaptive integration (Gauss-Legendre)' },
      { value: 'forward', label: 'Forward differences (equal steps of u)' },
    ],
    onChange,
  }));
  buildExtraControls(document.getElementById('point-controls'), state, make, (key) => {
    if (key === 'comb') updateControlVisibility();
    changed();
  });
  make(tab, slider(state, 'samples', { label: 'Samples (steps of u)', min: 1, max: 256, step: 1, onChange }));
  updateControlVisibility();
}

const clampWorld = (p) => [
  ROUND(Math.min(WORLD[2], Math.max(WORLD[0], p[0]))),
  ROUND(Math.min(WORLD[3], Math.max(WORLD[1], p[1]))),
];

// With the "before the last move" toggle on, the first move of a drag keeps the point's
// old place in state.was.
const ghost = { on: state.was.length > 0 };
let ghostDrag = null;

const hasTangents = () => state.f === 'hermite' && state.t.length === state.p.length;

// The editor's two lists: the control points, and (Hermite) the tangent handles at
// P + T/3, which set T = 3 (H - P); Delete on a tangent handle resets it to Catmull-Rom's.
function editorLists() {
  return [
    {
      prefix: 'p',
      points: () => state.p,
      closed: () => state.closed,
      clamp: clampWorld,
      max: MAX_POINTS,
      onFull: () => status.warn(`At most ${MAX_POINTS} points; delete one first.`),
    },
    {
      prefix: 't',
      points: () => state.t,
      active: hasTangents,
      canAdd: () => false,
      get: (t, i) => [state.p[i][0] + t[0] / 3, state.p[i][1] + t[1] / 3],
      set: (t, h, i) => [ROUND(3 * (h[0] - state.p[i][0])), ROUND(3 * (h[1] - state.p[i][1]))],
      minStep: 0.1 / 3,
      remove: (ts, i) => {
        ts[i] = derivedTangent(state.p, i, state.closed);
        return true;
      },
    },
  ];
}

function willChange(kind, id) {
  if (kind !== 'move' || id[0] !== 'p' || !ghost.on || ghostDrag === id) return;
  ghostDrag = id;
  state.was = [[Number(id.slice(1)), ...state.p[Number(id.slice(1))]]];
}

// After an edit: a point added or deleted renumbers the points (the dashed "before" curve
// would name another one) and takes its tangent along.
function edited(kind, id) {
  const i = Number(id.slice(1));
  if (id[0] === 'p' && kind === 'add') {
    state.was = [];
    if (state.t.length === state.p.length - 1 && state.t.length > 0) {
      state.t.splice(i, 0, derivedTangent(state.p, i, state.closed));
    } else if (state.f === 'hermite') ensureTangents();
  } else if (id[0] === 'p' && kind === 'delete') {
    state.was = [];
    if (state.t.length === state.p.length + 1) state.t.splice(i, 1);
  }
  changed();
}

function reset() {
  Object.assign(state, defaults(SCHEMA));
  ghost.on = false;
  for (const c of controls) c.refresh();
  updateControlVisibility();
  handles?.select(null);
  url.flush(urlState());
  changed({ writeUrl: false });
}

async function main() {
  renderLegend();
  buildControls();
  document.getElementById('reset').addEventListener('click', reset);
  const canvas = document.getElementById('stage');
  stage = setupCanvas(canvas, drawStage);
  plotCanvas = setupCanvas(document.getElementById('plot'), drawPlot);
  basisCanvas = setupCanvas(document.getElementById('basis'), (ctx, size) => drawBasis(ctx, size, model?.extras, model?.domain));
  if (state.f === 'hermite') ensureTangents();
  const booted = await boot({ status, load });
  if (!booted) return;
  ib = booted.ib;
  setupUndo();
  codePanel(() => code(state));
  handles = editor2d(canvas, {
    view: () => view,
    lists: editorLists(),
    willChange,
    onChange: edited,
    onSelect: () => loop.request(),
    onHover: () => loop.request(),
    onDragEnd: () => { ghostDrag = null; url.flush(urlState()); },
    undo,
  });
  window.__curves = {
    get state() { return JSON.parse(JSON.stringify(state)); },
    get model() { return model; },
    liveInstances: () => ib.liveInstances(),
    // CSS pixels inside the canvas of a world point, and CSS pixels per world unit.
    toScreen: (p) => view.toScreen(p),
    get scale() { return view.scale; },
    flushUrl: () => url.flush(urlState()),
    ib,
  };
  window.addEventListener('pagehide', () => {
    url.flush(urlState());
    disposeAll();
  });
  changed({ writeUrl: false });
}

main();
