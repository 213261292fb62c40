// figview.js: small dedicated views for the chapter's diagrams that no demo page shows as
// such (figures.json kind "view"), each drawn from the library's results.
//   lerp       Fig. 50: equal steps on the chord between two points of the unit circle,
//              projected onto it, against ib.slerp's equal angles.
//   bezier     Figs. 52, 53, 55: the Bezier control points of an interpolating curve,
//              a_n = Bisect(Double(p_n-1, p_n), p_n+1) pulled to p_n by EQ 55's k, b_n =
//              Double(a_n, p_n), in the plane (the library applies the same construction to
//              quaternions); step 3 draws every segment with ib.bezier.
//   casteljau  Fig. 56: de Casteljau's three levels at u on a cubic segment, against
//              ib.bezier(...).point(u).
//   cubic      Fig. 65: the cubic estimate of a data point from its four neighbours (EQ 61),
//              against ib.smoothCubic.
//   parabolic  Fig. 67: the parabolic estimate next to an open end, P2 + (P0 - P3) / 3,
//              against ib.smoothCubic.
//   power      Fig. 83: EQ 64's attenuation ib.warpAttenuation(x, k) for k = -3 .. 3.
// State in the query string: v (view), step (1-3), k, n, a0, a1, u, p (4 points of the
// bezier view), c (4 control points of the casteljau view), d (5 data points of the
// smoothing views). Test hooks: window.__figviewReady,
// window.__figview (state, model, liveInstances(), flushUrl()).
import { load } from 'inbetween';
import { field, readState, defaults, urlWriter } from './kit/urlstate.js';
import { setupCanvas, fitView } from './kit/canvas.js';
import { dragHandles } from './kit/handles.js';
import { select, slider } from './kit/controls.js';
import { plot } from './kit/plot.js';
import { statusLine } from './kit/status.js';
import { boot, markReady } from './kit/boot.js';
import { frameLoop } from './kit/loop.js';

const WORLD = [0, 0, 160, 100]; // as on the Curves page: y down
const ROUND = (v) => Math.round(v * 10) / 10;
const inWorld = (p) => p[0] >= WORLD[0] && p[0] <= WORLD[2] && p[1] >= WORLD[1] && p[1] <= WORLD[3];
const COLORS = { ink: '#1d2430', faint: '#a3abb6', lerp: '#8a63c9', slerp: '#2b8a8f', a: '#b8612c', b: '#3f6fc1', curve: '#1d2430', grid: '#e9e7e0' };

const VIEWS = [
  { value: 'lerp', label: 'Lerp versus slerp on the circle', refs: 'Fig. 50' },
  { value: 'bezier', label: 'Bezier control points of an interpolating curve', refs: 'Figs. 52, 53, 55' },
  { value: 'casteljau', label: 'De Casteljau construction', refs: 'Fig. 56' },
  { value: 'cubic', label: 'Cubic estimate of a data point', refs: 'Fig. 65' },
  { value: 'parabolic', label: 'Parabolic estimate next to an end', refs: 'Fig. 67' },
  { value: 'power', label: 'Warp attenuation (power functions)', refs: 'Fig. 83' },
];
const STEPS = [
  { value: '1', label: '1. the control point after p_n (Fig. 52)' },
  { value: '2', label: '2. the control point before p_n (Fig. 53)' },
  { value: '3', label: '3. all segments and the curve (Fig. 55)' },
];
const ABOUT = {
  lerp: 'Two orientations as rotations about one axis: their quaternions lie on a great circle, drawn here as the unit circle. Equal steps on the straight line between them, projected back onto the circle (purple), bunch up in the middle: lerp-then-normalize does not turn at constant speed. ib.slerp (teal) gives equal angles.',
  bezier: 'To interpolate p_0 .. p_3 by cubic Bezier segments: reflect p_n-1 through p_n (Double), take the midpoint with p_n+1 (Bisect), and pull that point towards p_n by k (EQ 55; 1/3 gives the Catmull-Rom tangent): that is a_n, the control point after p_n. Its reflection through p_n is b_n, the one before. Open ends reflect the neighbouring point through the end point, as the library does.',
  casteljau: 'Interpolate between consecutive control points at u (level 1), between those (level 2) and once more (level 3): the last point is on the curve. The library evaluates Bezier quaternion curves this way, with slerp in place of the linear interpolation.',
  cubic: 'Smoothing a data point P2 by cubic interpolation (EQ 60-61): the cubic through its two neighbours on each side, P0, P1, P3, P4 (at u = 0, 1/4, 3/4, 1), evaluated at P2\'s place u = 1/2 gives the estimate E = (-P0 + 4 P1 + 4 P3 - P4) / 6; the smoothed point is the average of P2 and E. The panel compares it with ib.smoothCubic on the five points.',
  parabolic: 'Next to an open end P1 has only one neighbour before it: the parabola through P0, P2 and P3 evaluated at P1\'s place gives E = P2 + (P0 - P3) / 3 (one third of the vector from P3 to P0, added to P2); the smoothed point is the average of P1 and E. The panel compares it with ib.smoothCubic.',
  power: 'EQ 64 as the library implements it: S = 1 - x^(k+1) for k >= 0 (a rounded bulge), S = (1 - x)^(1-k) for k < 0 (a spike), x the distance from the seed vertex over the radius. The two branches mirror each other about the anti-diagonal.',
};

const DEFAULT_P = [[16, 86], [52, 58], [102, 74], [146, 30]];
const DEFAULT_C = [[20, 82], [40, 16], [118, 14], [142, 80]];
const DEFAULT_D = [[16, 64], [46, 36], [80, 70], [112, 30], [144, 52]];
const pointsField = (def) => {
  const base = field.points(def, { minCount: def.length, maxCount: def.length, digits: 1 });
  return { ...base, parse: (s) => { const v = base.parse(s); return v && v.every(inWorld) ? v : undefined; } };
};
const SCHEMA = {
  v: field.choice('lerp', VIEWS.map((v) => v.value)),
  step: field.choice('3', STEPS.map((s) => s.value)),
  k: field.number(1 / 3, { min: 0.05, max: 1, digits: 3 }),
  n: field.number(8, { min: 2, max: 24, integer: true }),
  a0: field.number(20, { min: -180, max: 180, digits: 1 }),
  a1: field.number(160, { min: -180, max: 180, digits: 1 }),
  u: field.number(1 / 3, { min: 0, max: 1, digits: 3 }),
  p: pointsField(DEFAULT_P),
  c: pointsField(DEFAULT_C),
  d: pointsField(DEFAULT_D),
};

const state = readState(SCHEMA);
const url = urlWriter(SCHEMA, 250);
const status = statusLine(document.getElementById('status'));
let ib = null;
let model = null;
let view = null;
let stage = null;
let handles = null;
const controls = [];

// ---- the constructions ------------------------------------------------------------------

const add = (a, b) => [a[0] + b[0], a[1] + b[1]];
const sub = (a, b) => [a[0] - b[0], a[1] - b[1]];
const mul = (a, s) => [a[0] * s, a[1] * s];
const double = (p, q) => sub(mul(q, 2), p); // p reflected through q
const bisect = (p, q) => mul(add(p, q), 0.5);

// The control points after (a) and before (b) every point, open ends by reflection.
function bezierControls(pts, k) {
  const n = pts.length;
  const a = [];
  const b = [];
  for (let i = 0; i < n; i++) {
    const prev = i > 0 ? pts[i - 1] : double(pts[1], pts[0]);
    const next = i < n - 1 ? pts[i + 1] : double(pts[n - 2], pts[n - 1]);
    const guide = bisect(double(prev, pts[i]), next);
    a.push(add(pts[i], mul(sub(guide, pts[i]), k)));
    b.push(double(a[i], pts[i]));
  }
  return { a, b, guide: bisect(double(pts[0], pts[1]), pts[2]), doubled: double(pts[0], pts[1]) };
}

// ib.bezier through the control points: samples of the whole curve and its point at u.
function bezierSamples(control, u = 0) {
  const curve = ib.bezier(control);
  try {
    const [u0, u1] = curve.domain;
    const count = 96 * curve.segments + 1;
    const us = Float64Array.from({ length: count }, (_, i) => u0 + ((u1 - u0) * i) / (count - 1));
    return { points: curve.points(us), at: curve.point(u0 + (u1 - u0) * u) };
  } finally {
    curve.dispose();
  }
}

const rotZ = (deg) => { const h = (deg * Math.PI) / 360; return [0, 0, Math.sin(h), Math.cos(h)]; };
const angleOf = (q) => (2 * Math.atan2(q[2], q[3]) * 180) / Math.PI;

function build() {
  status.clear();
  if (state.v === 'lerp') {
    const q0 = rotZ(state.a0);
    const q1 = rotZ(state.a1);
    const lerp = [];
    const slerp = [];
    for (let i = 0; i <= state.n; i++) {
      const u = i / state.n;
      // The chord between the two points of the circle at angles a0, a1.
      const p0 = [Math.cos((state.a0 * Math.PI) / 180), Math.sin((state.a0 * Math.PI) / 180)];
      const p1 = [Math.cos((state.a1 * Math.PI) / 180), Math.sin((state.a1 * Math.PI) / 180)];
      const on = add(mul(p0, 1 - u), mul(p1, u));
      lerp.push({ chord: on, angle: (Math.atan2(on[1], on[0]) * 180) / Math.PI });
      slerp.push(angleOf(ib.slerp(q0, q1, u, { shortest: false })));
    }
    const steps = (angles) => angles.slice(1).map((a, i) => Math.abs(((a - angles[i] + 540) % 360) - 180));
    model = { view: 'lerp', lerp, slerp, lerpSteps: steps(lerp.map((l) => l.angle)), slerpSteps: steps(slerp) };
  } else if (state.v === 'bezier') {
    const c = bezierControls(state.p, state.k);
    const control = [];
    state.p.forEach((p, i) => {
      if (i > 0) control.push(c.b[i]);
      control.push(p);
      if (i < state.p.length - 1) control.push(c.a[i]);
    });
    model = { view: 'bezier', ...c, control, curve: bezierSamples(control).points };
  } else if (state.v === 'casteljau') {
    const lerp = (p, q) => add(mul(p, 1 - state.u), mul(q, state.u));
    const [c0, c1, c2, c3] = state.c;
    const l1 = [lerp(c0, c1), lerp(c1, c2), lerp(c2, c3)];
    const l2 = [lerp(l1[0], l1[1]), lerp(l1[1], l1[2])];
    const l3 = lerp(l2[0], l2[1]);
    const curve = bezierSamples(state.c, state.u);
    const onCurve = curve.at;
    model = { view: 'casteljau', l1, l2, l3, curve: curve.points, onCurve, gap: Math.hypot(l3[0] - onCurve[0], l3[1] - onCurve[1]) };
  } else if (state.v === 'cubic' || state.v === 'parabolic') {
    const d = state.d;
    const i = state.v === 'cubic' ? 2 : 1;
    // Lagrange through (u_j, d_j): the cubic at u = 0, 1/4, 3/4, 1 (P2 at 1/2), or the
    // parabola through P0, P2, P3 at u = 0, 2/3, 1 (P1 at 1/3): uniform samples either way.
    const nodes = state.v === 'cubic' ? [[0, d[0]], [0.25, d[1]], [0.75, d[3]], [1, d[4]]] : [[0, d[0]], [2 / 3, d[2]], [1, d[3]]];
    const at = (u) => nodes.reduce((acc, [uj, pj], j) => {
      const w = nodes.reduce((prod, [um], m) => (m === j ? prod : (prod * (u - um)) / (uj - um)), 1);
      return add(acc, mul(pj, w));
    }, [0, 0]);
    const estimate = at(state.v === 'cubic' ? 0.5 : 1 / 3);
    const averaged = bisect(d[i], estimate);
    const lib = ib.smoothCubic(d, { ends: 'fixed' });
    const library = [lib[2 * i], lib[2 * i + 1]];
    const curve = Array.from({ length: 101 }, (_, k) => at(k / 100));
    model = { view: state.v, i, estimate, averaged, library, curve, gap: Math.hypot(averaged[0] - library[0], averaged[1] - library[1]) };
  } else {
    const ks = [-3, -2, -1, 0, 1, 2, 3];
    const xs = Array.from({ length: 101 }, (_, i) => i / 100);
    model = { view: 'power', ks, xs, ys: ks.map((k) => xs.map((x) => ib.warpAttenuation(x, k))) };
  }
}

// ---- drawing -----------------------------------------------------------------------------

function line(ctx, pts, { color, width = 1.5, dash = [] }) {
  ctx.strokeStyle = color;
  ctx.lineWidth = width;
  ctx.setLineDash(dash);
  ctx.beginPath();
  pts.forEach((p, i) => { const [x, y] = view.toScreen(p); if (i) ctx.lineTo(x, y); else ctx.moveTo(x, y); });
  ctx.stroke();
  ctx.setLineDash([]);
}
function dot(ctx, p, { color, r = 4, hollow = false, label = '', dx = 8, dy = -8 }) {
  const [x, y] = view.toScreen(p);
  ctx.beginPath();
  ctx.arc(x, y, r, 0, 2 * Math.PI);
  if (hollow) { ctx.fillStyle = '#fff'; ctx.fill(); ctx.strokeStyle = color; ctx.lineWidth = 1.8; ctx.stroke(); } else { ctx.fillStyle = color; ctx.fill(); }
  if (label) {
    ctx.fillStyle = color;
    ctx.font = '600 13px system-ui, sans-serif';
    ctx.textAlign = 'left';
    ctx.textBaseline = 'middle';
    ctx.fillText(label, x + dx, y + dy);
  }
}
const flat = (arr) => Array.from({ length: arr.length / 2 }, (_, i) => [arr[2 * i], arr[2 * i + 1]]);

function drawLerp(ctx, { width, height }) {
  // The unit circle in a world of its own: centre (80, 50), radius 40 (y up on screen).
  const toW = ([x, y]) => [80 + 40 * x, 50 - 40 * y];
  const circle = Array.from({ length: 181 }, (_, i) => toW([Math.cos((i * Math.PI) / 90), Math.sin((i * Math.PI) / 90)]));
  line(ctx, circle, { color: COLORS.faint, width: 1.2 });
  const { lerp, slerp } = model;
  line(ctx, [toW(lerp[0].chord), toW(lerp.at(-1).chord)], { color: COLORS.lerp, width: 1.2, dash: [5, 4] });
  for (const l of lerp) {
    const r = (l.angle * Math.PI) / 180;
    const onCircle = toW([Math.cos(r), Math.sin(r)]);
    line(ctx, [[80, 50], onCircle], { color: 'rgba(138,99,201,0.35)', width: 1 });
    dot(ctx, toW(l.chord), { color: COLORS.lerp, r: 3 });
    dot(ctx, onCircle, { color: COLORS.lerp, r: 4.5, hollow: true });
  }
  for (const a of slerp) {
    const r = (a * Math.PI) / 180;
    dot(ctx, toW([1.12 * Math.cos(r), 1.12 * Math.sin(r)]), { color: COLORS.slerp, r: 3.5 });
  }
  dot(ctx, [80, 50], { color: COLORS.ink, r: 2.5 });
}

function drawBezier(ctx) {
  const p = state.p;
  const m = model;
  const step = Number(state.step);
  if (step >= 3) {
    line(ctx, flat(m.curve), { color: COLORS.curve, width: 2.6 });
    for (let i = 0; i < p.length; i++) {
      if (i < p.length - 1) line(ctx, [p[i], m.a[i]], { color: COLORS.a, width: 1.4 });
      if (i > 0) line(ctx, [m.b[i], p[i]], { color: COLORS.b, width: 1.4 });
    }
    for (let i = 0; i < p.length; i++) {
      if (i < p.length - 1) dot(ctx, m.a[i], { color: COLORS.a, r: 4, label: `a${i}` });
      if (i > 0) dot(ctx, m.b[i], { color: COLORS.b, r: 4, label: `b${i}`, dy: 10 });
    }
  } else {
    // The construction at p_n = p1: Double(p0, p1), the midpoint with p2, a1 at k of the way.
    line(ctx, [p[0], p[1], m.doubled], { color: COLORS.faint, dash: [5, 4] });
    line(ctx, [m.doubled, p[2]], { color: COLORS.faint, dash: [2, 4] });
    line(ctx, [p[1], m.guide], { color: COLORS.faint, width: 1.2 });
    dot(ctx, m.doubled, { color: COLORS.faint, r: 3.5, label: 'Double(p0, p1)' });
    dot(ctx, m.guide, { color: COLORS.faint, r: 3.5, label: 'Bisect', dy: 12 });
    line(ctx, [p[1], m.a[1]], { color: COLORS.a, width: 2 });
    dot(ctx, m.a[1], { color: COLORS.a, r: 5, label: 'a1' });
    if (step === 2) {
      line(ctx, [m.b[1], p[1]], { color: COLORS.b, width: 2 });
      dot(ctx, m.b[1], { color: COLORS.b, r: 5, label: 'b1 = Double(a1, p1)', dy: 12 });
    }
  }
  line(ctx, p, { color: 'rgba(29,36,48,0.18)', width: 1, dash: [1.5, 4] });
  drawPoints(ctx, p, 'p');
}

function drawCasteljau(ctx) {
  const c = state.c;
  const m = model;
  line(ctx, flat(m.curve), { color: COLORS.curve, width: 2.6 });
  line(ctx, c, { color: COLORS.faint, dash: [5, 4] });
  line(ctx, m.l1, { color: COLORS.lerp, width: 1.4 });
  line(ctx, m.l2, { color: COLORS.slerp, width: 1.4 });
  m.l1.forEach((q) => dot(ctx, q, { color: COLORS.lerp, r: 4, label: '1' }));
  m.l2.forEach((q) => dot(ctx, q, { color: COLORS.slerp, r: 4, label: '2' }));
  dot(ctx, m.l3, { color: COLORS.a, r: 6, label: '3', dx: 10, dy: 12 });
  drawPoints(ctx, c, 'c');
}

function drawEstimate(ctx) {
  const d = state.d;
  const m = model;
  line(ctx, d, { color: COLORS.faint, dash: [5, 4] });
  line(ctx, m.curve, { color: COLORS.lerp, width: 1.8 });
  if (m.view === 'parabolic') {
    // P2 + (P0 - P3) / 3: the vector from P3 to P0, a third of it laid off from P2.
    line(ctx, [d[3], d[0]], { color: 'rgba(184,97,44,0.45)', width: 1.2, dash: [2, 4] });
    line(ctx, [d[2], m.estimate], { color: COLORS.a, width: 1.6 });
  }
  line(ctx, [d[m.i], m.estimate], { color: COLORS.faint, width: 1.2 });
  dot(ctx, m.estimate, { color: COLORS.lerp, r: 5, label: 'E', dx: 10, dy: 0 });
  dot(ctx, m.averaged, { color: COLORS.slerp, r: 6, label: `P${m.i}′`, dx: 10, dy: 12 });
  drawPoints(ctx, d, 'P');
}

function drawPoints(ctx, pts, name) {
  const sel = handles?.selected;
  pts.forEach((q, i) => {
    const id = `${name}${i}`;
    dot(ctx, q, { color: id === sel ? '#2b6f75' : COLORS.ink, r: 6, hollow: true, label: `${name}${i}`, dx: -22, dy: -12 });
  });
}

function drawPower(ctx, { width, height }) {
  const palette = ['#c2413b', '#d97a26', '#a88a12', '#1d2430', '#2f8a57', '#3f6fc1', '#8a63c9'];
  const area = plot(ctx, { x: 8, y: 8, width: width - 16, height: height - 16 }, {
    xRange: [0, 1], yRange: [0, 1], xLabel: 'x = distance / radius', yLabel: 'S (attenuation)',
    series: model.ks.map((k, i) => ({ xs: model.xs, ys: model.ys[i], color: palette[i], width: k === 0 ? 2.4 : 1.8 })),
  });
  ctx.font = '600 12px system-ui, sans-serif';
  ctx.textBaseline = 'middle';
  model.ks.forEach((k, i) => {
    const x = 0.5;
    const y = model.ys[i][50];
    const [px, py] = area.toScreen(x, y);
    ctx.fillStyle = palette[i];
    ctx.textAlign = 'left';
    ctx.fillText(`k = ${k}`, px + (k >= 0 ? 6 : -48), py + (k >= 0 ? -8 : 10));
  });
}

function drawStage(ctx, size) {
  view = fitView(WORLD, size.width, size.height, 14);
  if (!model) return;
  if (model.view === 'lerp') drawLerp(ctx, size);
  else if (model.view === 'bezier') drawBezier(ctx);
  else if (model.view === 'casteljau') drawCasteljau(ctx);
  else if (model.view === 'cubic' || model.view === 'parabolic') drawEstimate(ctx);
  else drawPower(ctx, size);
  markReady('__figviewReady');
}

// ---- panel -------------------------------------------------------------------------------

const deg = (v) => `${v.toFixed(1)}°`;
function renderPanel() {
  const info = VIEWS.find((v) => v.value === state.v);
  document.getElementById('refs').textContent = info.refs;
  document.getElementById('about').textContent = ABOUT[state.v];
  const stats = document.getElementById('stats');
  const legend = document.getElementById('legend');
  const hint = document.getElementById('hint');
  const item = (color, text) => `<span class="item"><span class="swatch" style="background:${color}"></span>${text}</span>`;
  if (model?.view === 'lerp') {
    const range = (s) => `${deg(Math.min(...s))} to ${deg(Math.max(...s))}`;
    stats.innerHTML = `<dt>lerp then project: steps</dt><dd>${range(model.lerpSteps)}</dd><dt>slerp: steps</dt><dd>${range(model.slerpSteps)}</dd>`;
    legend.innerHTML = item(COLORS.lerp, 'equal steps on the chord, projected onto the circle') + item(COLORS.slerp, 'ib.slerp at the same u');
    hint.textContent = 'Change the two angles and the number of steps in the panel.';
  } else if (model?.view === 'bezier') {
    stats.innerHTML = `<dt>k (EQ 55)</dt><dd>${state.k.toFixed(3)}</dd><dt>segments</dt><dd>${state.p.length - 1}</dd>`;
    legend.innerHTML = item(COLORS.a, 'a_n: control point after p_n') + item(COLORS.b, 'b_n: control point before p_n') + item(COLORS.faint, 'construction');
    hint.textContent = 'Drag the points p0 .. p3; arrow keys nudge the selected one.';
  } else if (model?.view === 'casteljau') {
    stats.innerHTML = `<dt>u</dt><dd>${state.u.toFixed(3)}</dd><dt>|level 3 − curve.point(u)|</dt><dd>${model.gap.toExponential(1)}</dd>`;
    legend.innerHTML = item(COLORS.lerp, 'level 1') + item(COLORS.slerp, 'level 2') + item(COLORS.a, 'level 3: the point on the curve');
    hint.textContent = 'Drag the control points c0 .. c3; the curve is ib.bezier through them.';
  } else if (model?.view === 'cubic' || model?.view === 'parabolic') {
    stats.innerHTML = `<dt>smoothed P${model.i}</dt><dd>${model.averaged.map((v) => v.toFixed(2)).join(', ')}</dd>` +
      `<dt>ib.smoothCubic, point ${model.i}</dt><dd>${model.library.map((v) => v.toFixed(2)).join(', ')}</dd>` +
      `<dt>difference</dt><dd>${model.gap.toExponential(1)}</dd>`;
    legend.innerHTML = item(COLORS.lerp, model.view === 'cubic' ? 'the cubic through P0, P1, P3, P4 and its estimate E' : 'the parabola through P0, P2, P3 and its estimate E') +
      item(COLORS.slerp, `the smoothed point: the average of P${model.i} and E`);
    hint.textContent = 'Drag the data points P0 .. P4.';
  } else if (model) {
    stats.innerHTML = model.ks.map((k, i) => `<dt>S(0.5), k = ${k}</dt><dd>${model.ys[i][50].toFixed(4)}</dd>`).join('');
    legend.innerHTML = '';
    hint.textContent = 'ib.warpAttenuation(x, k), sampled at 101 values of x.';
  }
  const vis = { step: state.v === 'bezier', k: state.v === 'bezier', n: state.v === 'lerp', a0: state.v === 'lerp', a1: state.v === 'lerp', u: state.v === 'casteljau' };
  for (const c of controls) if (c.key in vis) c.show(vis[c.key]);
  document.getElementById('live').textContent = ib ? `live C++ objects: ${ib.liveInstances()}` : '';
}

// ---- wiring ------------------------------------------------------------------------------

const loop = frameLoop(() => {
  if (!ib) return;
  try {
    build();
  } catch (err) {
    model = null;
    status.error(err);
  }
  renderPanel();
  stage.drawNow();
});
function changed() {
  url.write(state);
  loop.request();
}

function buildControls() {
  const host = document.getElementById('controls');
  const make = (c) => { host.append(c.el); controls.push(c); };
  make(select(state, 'v', { label: 'View', options: VIEWS, onChange: changed }));
  make(select(state, 'step', { label: 'Step', options: STEPS, onChange: changed }));
  make(slider(state, 'k', { label: 'k (EQ 55)', min: 0.05, max: 1, step: 0.005, format: (v) => v.toFixed(3), onChange: changed }));
  make(slider(state, 'n', { label: 'Steps', min: 2, max: 24, step: 1, onChange: changed }));
  make(slider(state, 'a0', { label: 'First angle', min: -180, max: 180, step: 1, format: deg, onChange: changed }));
  make(slider(state, 'a1', { label: 'Second angle', min: -180, max: 180, step: 1, format: deg, onChange: changed }));
  make(slider(state, 'u', { label: 'u', min: 0, max: 1, step: 0.001, format: (v) => v.toFixed(3), onChange: changed }));
}

function editable() {
  if (state.v === 'bezier') return { name: 'p', pts: state.p };
  if (state.v === 'casteljau') return { name: 'c', pts: state.c };
  if (state.v === 'cubic' || state.v === 'parabolic') return { name: 'P', pts: state.d };
  return null;
}

async function main() {
  buildControls();
  const canvas = document.getElementById('stage');
  stage = setupCanvas(canvas, drawStage);
  document.getElementById('reset').addEventListener('click', () => {
    Object.assign(state, defaults(SCHEMA), { v: state.v });
    for (const c of controls) c.refresh();
    changed();
  });
  const booted = await boot({ status, load, needs: ['slerp', 'bezier', 'smoothCubic', 'warpAttenuation'], api: 'figure view' });
  if (!booted) return;
  ib = booted.ib;
  const move = (id, p) => {
    const e = editable();
    const i = Number(id.slice(1));
    if (!e || id[0] !== e.name || !(i < e.pts.length)) return;
    e.pts[i] = [ROUND(Math.min(WORLD[2], Math.max(WORLD[0], p[0]))), ROUND(Math.min(WORLD[3], Math.max(WORLD[1], p[1])))];
    changed();
  };
  handles = dragHandles(canvas, {
    handles: () => { const e = editable(); return e && view ? e.pts.map((p, i) => { const [x, y] = view.toScreen(p); return { id: `${e.name}${i}`, x, y }; }) : []; },
    onMove: (id, x, y) => move(id, view.toWorld(x, y)),
    onNudge: (id, dx, dy) => {
      const e = editable();
      const p = e?.pts[Number(id.slice(1))];
      if (p) move(id, [p[0] + Math.sign(dx) * 0.5 * Math.max(1, Math.abs(dx)), p[1] + Math.sign(dy) * 0.5 * Math.max(1, Math.abs(dy))]);
    },
    onSelect: () => loop.request(),
    onDragEnd: () => url.flush(state),
  });
  window.__figview = {
    get state() { return JSON.parse(JSON.stringify(state)); },
    get model() { return model; },
    liveInstances: () => ib.liveInstances(),
    flushUrl: () => url.flush(state),
  };
  window.addEventListener('pagehide', () => url.flush(state));
  loop.request();
}

main();
