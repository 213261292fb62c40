// SPDX-License-Identifier: MIT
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
//   warp       Fig. 82: ib.warp on a flat grid mesh (ib.planeGrid) seen obliquely: the seed
//              vertex displaced, its neighbours up to `hops` edges away by EQ 64's S.
//   power      Fig. 83: EQ 64's attenuation ib.warpAttenuation(x, k) for k = -3 .. 3.
//   ffdjoin, ffdseq, ffdtree  Figs. 95, 97, 98: FFD lattices on a flat grid seen from the
//              front (every control point moves in x, y only): two lattices made C1 across
//              their shared face by ib.joinLattices, two lattices applied one after the
//              other (ib.deformSequential), a child lattice carried by its parent
//              (ib.deformHierarchical).
//   sequence   Fig. 109: two short animated sequences (a ball bouncing across, a bar
//              turning), morphed frame by frame by ib.sequenceMorph with the feature line
//              key-framed at the first, middle and last frame: row A, the morphed row (frame i
//              at t = i / (frames - 1)) and row B.
// State in the query string: v (view), step (1-3), k, n, a0, a1, u, hops and wk (the warp's
// neighbourhood and EQ 64's k), sf (the sequence view's frames), amt (the FFD views'
// edit, as a multiple of the default), p (4 points of the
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
import { WORLD, ROUND } from './kit/units.js';
import { SEQ_SIZE, buildSequence } from './figview/sequence.js';

const inWorld = (p) => p[0] >= WORLD[0] && p[0] <= WORLD[2] && p[1] >= WORLD[1] && p[1] <= WORLD[3];
const COLORS = { ink: '#1d2430', faint: '#a3abb6', lerp: '#8a63c9', slerp: '#2b8a8f', a: '#b8612c', b: '#3f6fc1', curve: '#1d2430', grid: '#e9e7e0' };

const VIEWS = [
  { value: 'lerp', label: 'Lerp versus slerp on the circle', refs: 'Fig. 50' },
  { value: 'bezier', label: 'Bezier control points of an interpolating curve', refs: 'Figs. 52, 53, 55' },
  { value: 'casteljau', label: 'De Casteljau construction', refs: 'Fig. 56' },
  { value: 'cubic', label: 'Cubic estimate of a data point', refs: 'Fig. 65' },
  { value: 'parabolic', label: 'Parabolic estimate next to an end', refs: 'Fig. 67' },
  { value: 'warp', label: 'Warping of object vertices', refs: 'Fig. 82' },
  { value: 'power', label: 'Warp attenuation (power functions)', refs: 'Fig. 83' },
  { value: 'ffdjoin', label: 'FFD: C1 between adjacent lattices', refs: 'Fig. 95' },
  { value: 'ffdseq', label: 'FFD: sequential lattices', refs: 'Fig. 97' },
  { value: 'ffdtree', label: 'FFD: hierarchical lattices', refs: 'Fig. 98' },
  { value: 'sequence', label: 'Morphing animated sequences', refs: 'Fig. 109' },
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
  ffdjoin: 'Two 3 x 3 lattices side by side share a face. Lattice A alone has a control point next to the face moved, so the grid kinks where it crosses into B (C0 only). ib.joinLattices(A, B) moves the shared plane of control points (dashed: before) so that the three planes around the face are collinear with the right spacing: the deformation is C1 across it. The panel reports ib.latticeContinuity before and after.',
  ffdseq: 'Sequential FFD: lattice A bulges the middle of the grid, then lattice B, on the same box, shears its top; ib.deformSequential([A, B], points) applies A first and B to its result. The order matters: B then A gives another shape.',
  ffdtree: 'Hierarchical FFD: the parent lattice bends the whole grid; a small child lattice inside it bulges one region. The child lives in the parent\'s undeformed space and is carried by it (child.deformedBy(parent), drawn solid): points inside the child follow the carried child, all others the parent (ib.deformHierarchical).',
  warp: 'ib.warp(mesh, seed, displacement, { hops, k }) on a flat 12 x 12 grid mesh: the seed vertex (orange) is moved up by the displacement; every vertex up to hops mesh edges away moves by S times it, S from EQ 64 with x = hops away / (hops + 1). Grey: the mesh at rest.',
  sequence: 'Two animated sequences of the same length: in A a ball bounces across, in B a bar turns. Frame i of A is morphed with frame i of B (ib.sequenceMorph) at t = i / (frames - 1), so the morphed row starts as A and ends as B while both keep moving. One feature line (across the ball, along the bar) is key-framed at the first, middle and last frame; at the frames between, the library interpolates it between the keys (drawn on every frame).',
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
  amt: field.number(1, { min: 0, max: 2, digits: 2 }),
  hops: field.number(4, { min: 1, max: 8, integer: true }),
  sf: field.number(5, { min: 3, max: 9, integer: true }),
  wk: field.number(1, { min: -3, max: 3, digits: 2 }),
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
  } else if (state.v === 'warp') {
    const mesh = ib.planeGrid({ width: 2, depth: 2, nx: 12, nz: 12 });
    try {
      const seed = 84; // the middle vertex of the 13 x 13
      const moved = ib.warp(mesh, seed, [0, 0.55, 0], { hops: state.hops, k: state.wk });
      const weights = ib.warpWeights(mesh, seed, { hops: state.hops, k: state.wk });
      const edges = new Set();
      const t = mesh.triangles;
      for (let q = 0; q < t.length; q += 3) {
        for (const [a, b] of [[t[q], t[q + 1]], [t[q + 1], t[q + 2]], [t[q + 2], t[q]]]) edges.add(a < b ? `${a},${b}` : `${b},${a}`);
      }
      model = { view: 'warp', rest: mesh.positions, moved, weights, seed, edges: [...edges].map((e) => e.split(',').map(Number)) };
    } finally {
      mesh.dispose();
    }
  } else if (state.v.startsWith('ffd')) {
    model = buildFfd();
  } else if (state.v === 'sequence') {
    model = buildSequence(ib, state.sf);
  } else {
    const ks = [-3, -2, -1, 0, 1, 2, 3];
    const xs = Array.from({ length: 101 }, (_, i) => i / 100);
    model = { view: 'power', ks, xs, ys: ks.map((k) => xs.map((x) => ib.warpAttenuation(x, k))) };
  }
}

// A grid of lines over the world's middle, as points with z = 0, and the lines' lengths.
function gridLines() {
  const lines = [];
  for (let y = 14; y <= 86; y += 8) lines.push(Array.from({ length: 121 }, (_, i) => [20 + i, y, 0]));
  for (let x = 20; x <= 140; x += 8) lines.push(Array.from({ length: 73 }, (_, i) => [x, 14 + i, 0]));
  return lines;
}
// A flat box lattice over [x0, x1] x [y0, y1] (z from -1 to 1), 3 x 3 divisions in the plane.
const flatLattice = ([x0, y0, x1, y1], div = 3) =>
  ib.lattice({ origin: [x0, y0, -1], s: [x1 - x0, 0, 0], t: [0, y1 - y0, 0], u: [0, 0, 2], divisions: [div, div, 1] });
// Control point (i, j) of the k = 0 layer and k = 1 layer moved together by d (x, y).
function moveControl(lat, i, j, [dx, dy]) {
  for (const k of [0, 1]) {
    const p = lat.controlPoint(i, j, k);
    lat.setControlPoint(i, j, k, [p[0] + dx * state.amt, p[1] + dy * state.amt, p[2]]);
  }
}
// The k = 0 layer of control points as rows and columns of the net, for drawing.
function net(lat, points = lat.controlPoints()) {
  const [ci, cj, ck] = lat.counts;
  const at = (i, j) => { const q = 3 * ((i * cj + j) * ck); return [points[q], points[q + 1]]; };
  const rows = [];
  for (let j = 0; j < cj; j++) rows.push(Array.from({ length: ci }, (_, i) => at(i, j)));
  for (let i = 0; i < ci; i++) rows.push(Array.from({ length: cj }, (_, j) => at(i, j)));
  return rows;
}
function splitLines(lines, flatOut) {
  const out = [];
  let q = 0;
  for (const l of lines) {
    out.push(l.map(() => { const p = [flatOut[q], flatOut[q + 1]]; q += 3; return p; }));
  }
  return out;
}

function buildFfd() {
  const lines = gridLines();
  const flatIn = Float64Array.from(lines.flat(2));
  const owned = [];
  const own = (l) => { owned.push(l); return l; };
  try {
    if (state.v === 'ffdjoin') {
      const a = own(flatLattice([20, 20, 80, 80]));
      const b = own(flatLattice([80, 20, 140, 80]));
      moveControl(a, 2, 1, [0, -14]);
      moveControl(a, 2, 2, [0, -14]);
      const before = ib.latticeContinuity(a, b, { face: 's' });
      const sharedBefore = net(a).slice(4).at(-1); // column i = 3 of a, before the join
      const after = ib.joinLattices(a, b, { face: 's' });
      const da = a.deform(flatIn);
      const db = b.deform(flatIn);
      const out = new Float64Array(flatIn.length);
      for (let q = 0; q < flatIn.length; q += 3) {
        const src = flatIn[q] <= 80 ? da : db;
        out[q] = src[q]; out[q + 1] = src[q + 1]; out[q + 2] = src[q + 2];
      }
      return { view: 'ffd', lines, deformed: splitLines(lines, out), nets: [net(a), net(b)], dashed: [sharedBefore], before, after };
    }
    if (state.v === 'ffdseq') {
      const a = own(flatLattice([28, 18, 132, 82]));
      const b = own(flatLattice([28, 18, 132, 82]));
      moveControl(a, 1, 1, [-10, 0]); moveControl(a, 1, 2, [-10, 0]); moveControl(a, 2, 1, [10, 0]); moveControl(a, 2, 2, [10, 0]);
      for (let i = 0; i <= 3; i++) { moveControl(b, i, 3, [18, 0]); moveControl(b, i, 2, [8, 0]); }
      const out = ib.deformSequential([a, b], flatIn);
      return { view: 'ffd', lines, deformed: splitLines(lines, out), nets: [net(a), net(b)], dashed: [] };
    }
    const parent = own(flatLattice([16, 10, 144, 90], 2));
    const child = own(flatLattice([58, 20, 102, 52]));
    moveControl(parent, 0, 2, [16, 0]); moveControl(parent, 1, 2, [16, 0]); moveControl(parent, 2, 2, [16, 0]);
    moveControl(parent, 1, 1, [0, 8]);
    moveControl(child, 1, 1, [-10, -7]); moveControl(child, 2, 1, [10, -7]); moveControl(child, 1, 2, [-10, 7]); moveControl(child, 2, 2, [10, 7]);
    const carried = own(child.deformedBy(parent));
    const out = ib.deformHierarchical(parent, [child], flatIn);
    return { view: 'ffd', lines, deformed: splitLines(lines, out), nets: [net(parent), net(carried)], dashed: [] };
  } finally {
    for (const l of owned) l.dispose();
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

function drawFfd(ctx) {
  const m = model;
  for (const l of m.lines) line(ctx, l, { color: COLORS.grid, width: 1 });
  for (const l of m.deformed) line(ctx, l, { color: COLORS.curve, width: 1.3 });
  const colours = [COLORS.a, COLORS.b];
  m.nets.forEach((rows, n) => {
    for (const r of rows) line(ctx, r, { color: colours[n], width: 1.6, dash: n === 1 && state.v === 'ffdseq' ? [6, 4] : [] });
    for (const r of rows.slice(0, rows.length / 2)) for (const q of r) dot(ctx, q, { color: colours[n], r: 3.5 });
  });
  for (const r of m.dashed) line(ctx, r, { color: COLORS.a, width: 1.2, dash: [3, 4] });
}

// Oblique view of the grid mesh: x to the right, z back and up a little, y up.
const oblique = (p, q) => [80 + 42 * p[q] + 20 * p[q + 2], 66 - 42 * p[q + 1] - 14 * p[q + 2]];

function drawWarp(ctx) {
  const m = model;
  for (const [a, b] of m.edges) line(ctx, [oblique(m.rest, 3 * a), oblique(m.rest, 3 * b)], { color: COLORS.grid, width: 1 });
  for (const [a, b] of m.edges) {
    const moving = m.weights[a] > 0 || m.weights[b] > 0;
    line(ctx, [oblique(m.moved, 3 * a), oblique(m.moved, 3 * b)], { color: moving ? COLORS.lerp : COLORS.faint, width: moving ? 1.4 : 1 });
  }
  m.weights.forEach((w, i) => { if (w > 0 && i !== m.seed) dot(ctx, oblique(m.moved, 3 * i), { color: COLORS.slerp, r: 1.5 + 2.5 * w }); });
  line(ctx, [oblique(m.rest, 3 * m.seed), oblique(m.moved, 3 * m.seed)], { color: COLORS.a, width: 1.6, dash: [4, 3] });
  dot(ctx, oblique(m.moved, 3 * m.seed), { color: COLORS.a, r: 5, label: 'seed' });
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

// Three rows of frames (A, the morph, B), each frame scaled to fit, its feature line on top.
function drawSequence(ctx, { width, height }) {
  const { n } = model;
  const labelW = 64;
  const gap = 8;
  const cell = Math.max(8, Math.min((width - labelW - gap * (n + 1)) / n, (height - gap * 4) / 3));
  const scratch = document.createElement('canvas');
  scratch.width = scratch.height = SEQ_SIZE;
  const sctx = scratch.getContext('2d');
  const rows = [['A', model.a, 'a', COLORS.ink], ['morph', model.frames, 'm', COLORS.lerp], ['B', model.b, 'b', COLORS.ink]];
  ctx.imageSmoothingEnabled = false;
  rows.forEach(([name, images, which, color], r) => {
    const y = gap + r * (cell + gap);
    ctx.fillStyle = color;
    ctx.font = '600 13px system-ui, sans-serif';
    ctx.textAlign = 'left';
    ctx.textBaseline = 'middle';
    ctx.fillText(name, 8, y + cell / 2);
    images.forEach((img, f) => {
      const x = labelW + gap + f * (cell + gap);
      sctx.putImageData(new ImageData(new Uint8ClampedArray(img.data), img.width, img.height), 0, 0);
      ctx.drawImage(scratch, x, y, cell, cell);
      const key = model.keyFrames.includes(f);
      ctx.strokeStyle = key ? COLORS.a : '#d6d3ca';
      ctx.lineWidth = key ? 2 : 1;
      ctx.strokeRect(x - 0.5, y - 0.5, cell + 1, cell + 1);
      const [[x1, y1], [x2, y2]] = model.lines[f][which];
      const k = cell / SEQ_SIZE;
      ctx.strokeStyle = COLORS.ink;
      ctx.lineWidth = 1.5;
      ctx.beginPath();
      ctx.moveTo(x + x1 * k, y + y1 * k);
      ctx.lineTo(x + x2 * k, y + y2 * k);
      ctx.stroke();
      if (r === 2) {
        ctx.fillStyle = COLORS.faint;
        ctx.font = '11px system-ui, sans-serif';
        ctx.textAlign = 'center';
        ctx.textBaseline = 'top';
        ctx.fillText(`${f}${key ? ' (key)' : ''}`, x + cell / 2, y + cell + 2);
      }
    });
  });
}

function drawStage(ctx, size) {
  view = fitView(WORLD, size.width, size.height, 14);
  if (!model) return;
  if (model.view === 'lerp') drawLerp(ctx, size);
  else if (model.view === 'bezier') drawBezier(ctx);
  else if (model.view === 'casteljau') drawCasteljau(ctx);
  else if (model.view === 'cubic' || model.view === 'parabolic') drawEstimate(ctx);
  else if (model.view === 'ffd') drawFfd(ctx);
  else if (model.view === 'warp') drawWarp(ctx);
  else if (model.view === 'sequence') drawSequence(ctx, size);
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
  } else if (model?.view === 'warp') {
    const moving = model.weights.filter((w) => w > 0).length;
    stats.innerHTML = `<dt>vertices moved</dt><dd>${moving} of ${model.weights.length}</dd><dt>S one edge from the seed</dt><dd>${ib.warpAttenuation(1 / (state.hops + 1), state.wk).toFixed(3)}</dd>`;
    legend.innerHTML = item(COLORS.a, 'the seed vertex and its displacement') + item(COLORS.slerp, 'moved vertices, sized by S') + item(COLORS.lerp, 'edges that moved');
    hint.textContent = 'Change the neighbourhood and k in the panel.';
  } else if (model?.view === 'ffd') {
    const rep = (r) => `${r.continuity} (jump ${r.relativeJump.toExponential(1)})`;
    stats.innerHTML = model.before
      ? `<dt>before ib.joinLattices</dt><dd>${rep(model.before)}</dd><dt>after</dt><dd>${rep(model.after)}</dd>`
      : `<dt>lattices</dt><dd>2</dd><dt>grid points</dt><dd>${model.lines.reduce((n, l) => n + l.length, 0)}</dd>`;
    const names = { ffdjoin: ['lattice A', 'lattice B'], ffdseq: ['A (first)', 'B (then, dashed)'], ffdtree: ['parent', 'child, carried by the parent'] }[state.v];
    legend.innerHTML = item(COLORS.a, names[0]) + item(COLORS.b, names[1]) + item(COLORS.curve, 'the grid, deformed');
    hint.textContent = 'Change the size of the edits with the slider.';
  } else if (model?.view === 'sequence') {
    stats.innerHTML = `<dt>frames</dt><dd>${model.n}</dd><dt>line keys at frames</dt><dd>${model.keyFrames.join(', ')}</dd>` +
      `<dt>morph frame 0 − A frame 0</dt><dd>${model.firstGap} (max byte difference)</dd>` +
      `<dt>last morph frame − last B frame</dt><dd>${model.lastGap}</dd>`;
    legend.innerHTML = item(COLORS.a, 'key frame of the feature line') + item(COLORS.ink, 'the feature line (interpolated between keys)') + item(COLORS.lerp, 'frame i of A morphed with frame i of B at t = i / (frames − 1)');
    hint.textContent = 'Change the number of frames in the panel.';
  } else if (model) {
    stats.innerHTML = model.ks.map((k, i) => `<dt>S(0.5), k = ${k}</dt><dd>${model.ys[i][50].toFixed(4)}</dd>`).join('');
    legend.innerHTML = '';
    hint.textContent = 'ib.warpAttenuation(x, k), sampled at 101 values of x.';
  }
  const vis = { step: state.v === 'bezier', k: state.v === 'bezier', n: state.v === 'lerp', a0: state.v === 'lerp', a1: state.v === 'lerp', u: state.v === 'casteljau', amt: state.v.startsWith('ffd'), sf: state.v === 'sequence', hops: state.v === 'warp', wk: state.v === 'warp' };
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
  make(slider(state, 'hops', { label: 'Neighbourhood (mesh edges)', min: 1, max: 8, step: 1, onChange: changed }));
  make(slider(state, 'wk', { label: 'k (EQ 64)', min: -3, max: 3, step: 0.1, format: (v) => v.toFixed(1), onChange: changed }));
  make(slider(state, 'sf', { label: 'Frames', min: 3, max: 9, step: 1, onChange: changed }));
  make(slider(state, 'amt', { label: 'Edit size', min: 0, max: 2, step: 0.05, format: (v) => `${v.toFixed(2)}×`, onChange: changed }));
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
  const booted = await boot({ status, load, needs: ['slerp', 'bezier', 'smoothCubic', 'warpAttenuation', 'lattice', 'joinLattices', 'deformSequential', 'deformHierarchical', 'planeGrid', 'warp', 'warpWeights', 'sequenceMorph'], api: 'figure view' });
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
