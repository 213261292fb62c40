// SPDX-License-Identifier: MIT
// speed.js: the Speed demo (method text EQ 44-52, Figs. 40-49).
//
// A path (edited like the Curves page, or fitted to position-time pins) and a distance-time
// function ("ease") make a Motion: at time t the object is at arc length ease(t) * L. The page
// plots distance, velocity and acceleration against time with one shared cursor, moves the
// object's dot in step, marks the path at equal steps of time, edits distance or velocity
// keys (showing what normalization did), and exports the ease to CSS (linear(),
// cubic-bezier(), element.animate keyframes) with a live preview driven by that CSS beside
// one driven by the library. All state is in the query string.
import { load } from 'inbetween';
import { setupCanvas, fitView } from './kit/canvas.js';
import { dragHandles } from './kit/handles.js';
import { insertionIndex } from './kit/polygon.js';
import { slider, select, toggle, button } from './kit/controls.js';
import { plot } from './kit/plot.js';
import { field, readState, defaults, urlWriter } from './kit/urlstate.js';
import { statusLine, describeError } from './kit/status.js';
import { frameLoop, playClock, onSpace } from './kit/loop.js';
import { boot, markReady } from './kit/boot.js';
import { copyField } from './kit/copy.js';
import { WORLD, ROUND, R3 } from './kit/units.js';

// ---- constants ----------------------------------------------------------------------

const MAX_POINTS = 40;
const MAX_KEYS = 24;
const PLOT_SAMPLES = 321;

const PATH_FAMILIES = [
  { value: 'catmullRom', label: 'Catmull-Rom (centripetal)' },
  { value: 'naturalCubic', label: 'Natural cubic' },
  { value: 'bspline', label: 'B-spline (cubic)' },
  { value: 'bezier', label: 'Bezier (piecewise cubic)' },
  { value: 'polyline', label: 'Polyline (B-spline degree 1)' },
];

const EASES = [
  { value: 'sine', label: 'Sine ease-in / ease-out (EQ 44)', ref: 'EQ 44, Fig. 39' },
  { value: 'sineConstant', label: 'Sine – constant – sine (EQ 45)', ref: 'EQ 45, Figs. 40-41' },
  { value: 'constAccel', label: 'Constant acceleration (EQ 46-47)', ref: 'EQ 46-47, Figs. 43-45' },
  { value: 'cubicBezier', label: 'CSS cubic-bezier()', ref: 'CSS Easing' },
  { value: 'steps', label: 'CSS steps()', ref: 'CSS Easing' },
  { value: 'penner', label: "Penner's easing equations", ref: 'Penner 2002' },
  { value: 'keys', label: 'Distance-time keys', ref: 'Fig. 47' },
  { value: 'velocity', label: 'Velocity-time keys', ref: 'Fig. 46' },
  { value: 'spring', label: 'Spring (damped oscillator)', ref: 'motion.dev springs' },
];

const ABOUT = {
  sine: 'EQ 44: s(t) = (sin(tπ − π/2) + 1) / 2, the sine curve from −π/2 to π/2 shifted and scaled into [0, 1]. Velocity is a half sine: zero at both ends, largest in the middle; acceleration is never constant.',
  sineConstant: 'EQ 45: a quarter sine accelerates the object up to speed on [0, k1], it coasts at constant speed to k2, and a quarter sine brings it to rest on [k2, 1]; the pieces are normalized by f = 2k1/π + k2 − k1 + 2(1 − k2)/π so that s(1) = 1.',
  constAccel: 'EQ 46-47: constant acceleration on [0, t1], constant velocity v0 = 2 / (t2 − t1 + 1) in the middle, constant deceleration on [t2, 1]: velocity is a trapezoid of area 1, distance is parabola – line – parabola, acceleration is piecewise constant.',
  cubicBezier: 'CSS cubic-bezier(x1, y1, x2, y2): the Bezier curve from (0, 0) to (1, 1) with those two inner control points, read as s against t (x is time, so x1 and x2 stay in [0, 1]; y may overshoot).',
  steps: 'CSS steps(n, jump): n jumps, at the start or the end of each interval, at both ends or at neither. Velocity is zero between the jumps (the jumps are impulses).',
  penner: "Robert Penner's equations, the ones most animation libraries ship: polynomial, sine, exponential and circular ease-in / ease-out, plus Back (overshoot), Elastic and Bounce.",
  keys: 'Fig. 47: a general distance-time function through (t, s) keys. Monotone (Fritsch-Carlson) never overshoots and needs s not to decrease; otherwise a Catmull-Rom curve through the keys may back up. s is held before the first and after the last key.',
  spring: 'A mass on a damped spring released towards 1: m x″ + c x′ + k (x − 1) = 0, in closed form. Physical: mass, stiffness, damping, initial velocity; it lasts until it settles within 0.001 of 1 for good. Perceptual (motion.dev): duration and bounce, damping ratio 1 − bounce. Under-damped springs overshoot; export to linear() keeps the bounces.',
  velocity: 'Fig. 46: draw the velocity instead. The distance covered is the area under v(t), which is rarely exactly 1: normalization scales every velocity (scale), or keeps the fixed keys and scales the ones after them (adjust end).',
};

// The Penner equations the library has (the URL's `pn` is checked against them). load() is
// the package's one shared instance, which boot() in main() awaits again; if it fails, the
// list is empty and boot() reports why.
const PENNER_NAMES = await load().then((lib) => lib.pennerNames(), () => []);

const COLORS = {
  curve: '#1d2430',
  polygon: '#a3abb6',
  point: '#ffffff',
  pointStroke: '#1d2430',
  selected: '#2b6f75',
  accent: '#2b6f75',
  tick: '#8a63c9',
  dot: '#b8612c',
  s: '#2b6f75',
  v: '#3f6fc1',
  a: '#8a63c9',
  user: '#b8612c',
  pin: '#b8612c',
  residual: '#c2413b',
  grid: '#e9e7e0',
};

const DEFAULT_POINTS = [[18, 74], [40, 26], [76, 22], [92, 60], [120, 82], [144, 40]];
const DEFAULT_PINS = [[0, 18, 74], [0.2, 38, 30], [0.45, 84, 30], [0.75, 110, 80], [1, 144, 40]];
const DEFAULT_DKEYS = [[0, 0], [0.25, 0.1], [0.5, 0.5], [0.75, 0.9], [1, 1]];
const DEFAULT_VKEYS = [[0, 0], [0.2, 1.4], [0.6, 1.4], [1, 0]];
const TOLERANCES = ['0.01', '0.003', '0.001', '0.0003', '0.0001'];

const inWorld = (p) => p[0] >= WORLD[0] && p[0] <= WORLD[2] && p[1] >= WORLD[1] && p[1] <= WORLD[3];
const increasing = (rows) => rows.every((r, i) => i === 0 || r[0] > rows[i - 1][0]);

function pointsField(def) {
  const base = field.points(def, { minCount: 0, maxCount: MAX_POINTS, digits: 2 });
  return { ...base, parse: (s) => { const v = base.parse(s); return v && v.every(inWorld) ? v : undefined; } };
}

const SCHEMA = {
  src: field.choice('editor', ['editor', 'pins']),
  pf: field.choice('catmullRom', PATH_FAMILIES.map((f) => f.value)),
  p: pointsField(DEFAULT_POINTS),
  closed: field.boolean(false),
  ticks: field.number(17, { min: 2, max: 61, integer: true }),
  pins: field.tuples(DEFAULT_PINS, {
    arity: 3, minCount: 0, maxCount: MAX_POINTS, ranges: [[0, 1], [WORLD[0], WORLD[2]], [WORLD[1], WORLD[3]]], digits: 3,
  }),
  deg: field.number(3, { min: 1, max: 5, integer: true }),
  cp: field.number(0, { min: 0, max: 16, integer: true }),
  pt: field.number(0.5, { min: 0, max: 1 }),
  e: field.choice('sineConstant', EASES.map((e) => e.value)),
  k1: field.number(0.25, { min: 0, max: 1 }),
  k2: field.number(0.75, { min: 0, max: 1 }),
  t1: field.number(0.25, { min: 0, max: 1 }),
  t2: field.number(0.75, { min: 0, max: 1 }),
  x1: field.number(0.25, { min: 0, max: 1 }),
  y1: field.number(0.1, { min: -1, max: 2 }),
  x2: field.number(0.25, { min: 0, max: 1 }),
  y2: field.number(1, { min: -1, max: 2 }),
  n: field.number(4, { min: 1, max: 20, integer: true }),
  jump: field.choice('end', ['start', 'end', 'none', 'both']),
  pn: field.choice('easeInOutCubic', PENNER_NAMES),
  dk: field.tuples(DEFAULT_DKEYS, { arity: 2, minCount: 2, maxCount: MAX_KEYS, ranges: [[0, 1], [-1, 2]], check: increasing }),
  mono: field.boolean(true),
  vk: field.tuples(DEFAULT_VKEYS, {
    arity: 2, minCount: 2, maxCount: MAX_KEYS, ranges: [[0, 1], [-3, 6]],
    check: (r) => increasing(r) && r[0][0] === 0 && r[r.length - 1][0] === 1,
  }),
  norm: field.choice('scale', ['scale', 'adjustEnd', 'none']),
  vi: field.choice('linear', ['linear', 'spline']),
  vfix: field.number(2, { min: 0, max: 8, integer: true }),
  sm: field.choice('perceptual', ['perceptual', 'physical']),
  sd: field.number(0.8, { min: 0.05, max: 10 }),
  sb: field.number(0.25, { min: 0, max: 0.95 }),
  smass: field.number(1, { min: 0.1, max: 10 }),
  sk: field.number(100, { min: 1, max: 1000 }),
  sc: field.number(10, { min: 0.2, max: 100 }),
  sv: field.number(0, { min: -20, max: 20 }),
  dur: field.number(2, { min: 0.5, max: 6, step: 0.25 }),
  t: field.number(0.4, { min: 0, max: 1 }),
  tol: field.choice('0.001', TOLERANCES),
  km: field.choice('offset-path', ['offset-path', 'transform']),
};

// Presets: every family has some; each sets the family and its parameters.
const PRESETS = {
  sine: [{ label: 'EQ 44', set: {} }],
  sineConstant: [
    { label: 'k 0.25 / 0.75', set: { k1: 0.25, k2: 0.75 } },
    { label: 'gentle 0.1 / 0.9', set: { k1: 0.1, k2: 0.9 } },
    { label: 'all sine 0.5 / 0.5', set: { k1: 0.5, k2: 0.5 } },
    { label: 'ease in only 0.4 / 1', set: { k1: 0.4, k2: 1 } },
  ],
  constAccel: [
    { label: 't 0.25 / 0.75', set: { t1: 0.25, t2: 0.75 } },
    { label: 'triangle 0.5 / 0.5', set: { t1: 0.5, t2: 0.5 } },
    { label: 'accelerate 1 / 1', set: { t1: 1, t2: 1 } },
    { label: 'quick 0.1 / 0.6', set: { t1: 0.1, t2: 0.6 } },
  ],
  cubicBezier: [
    { label: 'ease', set: { x1: 0.25, y1: 0.1, x2: 0.25, y2: 1 } },
    { label: 'ease-in', set: { x1: 0.42, y1: 0, x2: 1, y2: 1 } },
    { label: 'ease-out', set: { x1: 0, y1: 0, x2: 0.58, y2: 1 } },
    { label: 'ease-in-out', set: { x1: 0.42, y1: 0, x2: 0.58, y2: 1 } },
    { label: 'back', set: { x1: 0.68, y1: -0.55, x2: 0.27, y2: 1.55 } },
  ],
  steps: [
    { label: 'steps(4, end)', set: { n: 4, jump: 'end' } },
    { label: 'steps(4, start)', set: { n: 4, jump: 'start' } },
    { label: 'steps(5, both)', set: { n: 5, jump: 'both' } },
    { label: 'steps(3, none)', set: { n: 3, jump: 'none' } },
  ],
  penner: [
    { label: 'easeInOutCubic', set: { pn: 'easeInOutCubic' } },
    { label: 'easeOutBack', set: { pn: 'easeOutBack' } },
    { label: 'easeOutElastic', set: { pn: 'easeOutElastic' } },
    { label: 'easeOutBounce', set: { pn: 'easeOutBounce' } },
    { label: 'easeInExpo', set: { pn: 'easeInExpo' } },
  ],
  keys: [
    { label: 'smooth', set: { dk: DEFAULT_DKEYS, mono: true } },
    { label: 'wait, go, wait', set: { dk: [[0, 0], [0.25, 0], [0.75, 1], [1, 1]], mono: true } },
    { label: 'back up', set: { dk: [[0, 0], [0.35, 0.65], [0.6, 0.4], [1, 1]], mono: false } },
    { label: 'stop short', set: { dk: [[0, 0], [0.5, 0.6], [1, 0.8]], mono: true } },
    { label: 'start part way', set: { dk: [[0, 0.3], [0.6, 0.8], [1, 1]], mono: true } },
  ],
  spring: [
    { label: 'motion.dev default', set: { sm: 'perceptual', sd: 0.8, sb: 0.25 } },
    { label: 'bouncy', set: { sm: 'perceptual', sd: 1, sb: 0.6 } },
    { label: 'no bounce', set: { sm: 'perceptual', sd: 0.5, sb: 0 } },
    { label: 'k 100, c 10', set: { sm: 'physical', smass: 1, sk: 100, sc: 10, sv: 0 } },
    { label: 'over-damped, flicked', set: { sm: 'physical', smass: 1, sk: 100, sc: 40, sv: 15 } },
  ],
  velocity: [
    { label: 'trapezoid', set: { vk: DEFAULT_VKEYS, norm: 'scale', vi: 'linear' } },
    { label: 'smooth bump', set: { vk: [[0, 0], [0.3, 1.2], [0.7, 1.2], [1, 0]], norm: 'scale', vi: 'spline' } },
    { label: 'fast start', set: { vk: [[0, 3], [0.3, 1], [1, 0]], norm: 'scale', vi: 'linear' } },
    { label: 'adjust end', set: { vk: [[0, 0], [0.2, 1.5], [0.5, 1.5], [0.8, 1], [1, 0]], norm: 'adjustEnd', vfix: 3, vi: 'linear' } },
    { label: 'as drawn', set: { vk: [[0, 0.5], [0.5, 1.5], [1, 0.5]], norm: 'none', vi: 'linear' } },
  ],
};

// ---- state --------------------------------------------------------------------------

const state = readState(SCHEMA);
if (state.k1 > state.k2) state.k2 = state.k1;
if (state.t1 > state.t2) state.t2 = state.t1;
if (state.jump === 'none' && state.n < 2) state.n = 2;
const url = urlWriter(SCHEMA, 250);
const status = statusLine(document.getElementById('status'));

let ib = null;
// Library objects owned by the page (all disposed in disposeAll()).
let curve = null;   // the path (editor curve or fitted curve)
let ease = null;    // the ease driving the motion
let userEase = null; // velocity keys as drawn (normalize 'none'), for comparison
let motion = null;
let fit = null;     // fitPositionTime result (its curve is `curve`)
let model = null;   // what the last build produced, for drawing
let view = null;

let anims = [];     // the CSS-driven preview animations

// ---- building --------------------------------------------------------------------------

function disposeAll() {
  motion?.dispose();
  userEase?.dispose();
  ease?.dispose();
  curve?.dispose();
  motion = userEase = ease = curve = fit = null;
}

function usablePoints() {
  const pts = state.p;
  const n = pts.length;
  const f = state.pf;
  if (f === 'bezier') {
    if (state.closed) {
      const use = n - (n % 3);
      if (use < 3) return { pts: [], note: `A closed Bezier path needs 3n control points; you have ${n}. Add ${3 - n} more.` };
      return { pts: pts.slice(0, use), note: use < n ? `A closed Bezier path needs 3n control points: the last ${n - use} not used yet.` : '' };
    }
    const use = n < 4 ? 0 : n - ((n - 1) % 3);
    if (use < 4) return { pts: [], note: `An open Bezier path needs 3n + 1 control points (4, 7, 10, …); you have ${n}. Add ${4 - n} more.` };
    return { pts: pts.slice(0, use), note: use < n ? `An open Bezier path needs 3n + 1 control points: the last ${n - use} not used yet; add ${3 - ((n - 1) % 3)} more for another segment.` : '' };
  }
  const min = f === 'bspline' ? 4 : state.closed ? 3 : 2;
  if (n < min) return { pts: [], note: `This path needs at least ${min} points; you have ${n}. Click on the canvas to add ${min - n} more.` };
  return { pts, note: '' };
}

function makePath(pts) {
  const closed = state.closed;
  switch (state.pf) {
    case 'catmullRom': return ib.catmullRom(pts, { alpha: 0.5, closed });
    case 'naturalCubic': return ib.naturalCubic(pts, { closed });
    case 'bspline': return ib.bspline(pts, { degree: 3, clamped: true, closed });
    case 'bezier': return ib.bezier(pts, { closed });
    case 'polyline': return ib.bspline(pts, { degree: 1, clamped: true, closed });
    default: throw new RangeError(`unknown path family ${state.pf}`);
  }
}

function velocityKeys() {
  const fixedUpTo = state.norm === 'adjustEnd' ? Math.min(state.vfix, state.vk.length) : 0;
  return state.vk.map(([t, v], i) => ({ t, v, ...(i < fixedUpTo ? { fixed: true } : {}) }));
}

function makeEase() {
  switch (state.e) {
    case 'sine': return ib.easeSine();
    case 'sineConstant': return ib.easeSineConstant({ k1: state.k1, k2: state.k2 });
    case 'constAccel': return ib.easeConstantAcceleration({ t1: state.t1, t2: state.t2 });
    case 'cubicBezier': return ib.cubicBezierEase(state.x1, state.y1, state.x2, state.y2);
    case 'steps': return ib.steps(state.n, state.jump);
    case 'penner': return ib.penner(state.pn);
    case 'keys': return ib.distanceTimeFromKeys(state.dk.map(([t, s]) => ({ t, s })), { monotone: state.mono });
    case 'velocity': return ib.distanceTimeFromVelocity(velocityKeys(), { normalize: state.norm, interpolation: state.vi });
    case 'spring': return state.sm === 'physical'
      ? ib.spring({ mass: state.smass, stiffness: state.sk, damping: state.sc, velocity: state.sv })
      : ib.spring({ duration: state.sd, bounce: state.sb });
    default: throw new RangeError(`unknown ease ${state.e}`);
  }
}

const linspace = (n) => {
  const out = new Float64Array(n);
  for (let i = 0; i < n; i++) out[i] = i / (n - 1);
  out[n - 1] = 1;
  return out;
};

function curveSamples(c) {
  const breaks = Array.from(c.breakpoints());
  const us = [];
  const per = c.degree === 1 ? 1 : 40;
  for (let i = 0; i + 1 < breaks.length; i++) {
    for (let k = 0; k < per; k++) us.push(breaks[i] + ((breaks[i + 1] - breaks[i]) * k) / per);
  }
  us.push(breaks[breaks.length - 1]);
  return c.points(Float64Array.from(us));
}

function buildPath(m) {
  if (state.src === 'editor') {
    const { pts, note } = usablePoints();
    if (note) m.notes.push(note);
    if (!pts.length) return;
    curve = makePath(pts);
    m.usedPoints = pts.length;
  } else {
    const pins = state.pins;
    if (pins.length < Math.max(2, state.deg + 1)) {
      m.notes.push(`A degree-${state.deg} fit needs at least ${state.deg + 1} pins; you have ${pins.length}. Click on the canvas to place a pin at t = ${state.pt.toFixed(2)}.`);
      return;
    }
    if (state.cp > pins.length) {
      m.notes.push(`${state.cp} control points need at least ${state.cp} pins (distinct times); you have ${pins.length}.`);
      return;
    }
    const opts = { degree: state.deg, ...(state.cp > 0 ? { controlPoints: Math.max(state.cp, state.deg + 1) } : {}) };
    fit = ib.fitPositionTime(pins.map(([t, x, y]) => ({ t, position: [x, y] })), opts);
    curve = fit.curve;
    m.fit = {
      residuals: Array.from(fit.residuals),
      rms: fit.rms,
      exact: fit.exact,
      controlPoints: Array.from(fit.controlPoints),
      onCurve: curve.points(Float64Array.from(pins.map((p) => p[0]))),
    };
  }
  m.samples = curveSamples(curve);
}

function buildEase(m) {
  if (state.src === 'pins') {
    ease = ib.impliedDistanceTime(curve);
    return;
  }
  ease = makeEase();
  if (state.e === 'velocity') {
    m.report = ease.normalization;
    userEase = ib.distanceTimeFromVelocity(velocityKeys(), { normalize: 'none', interpolation: state.vi });
  }
  if (state.e === 'spring') {
    const kind = ease.dampingRatio < 1 ? 'under-damped' : ease.dampingRatio === 1 ? 'critically damped' : 'over-damped';
    m.springInfo = (`Spring: stiffness ${ease.stiffness.toFixed(1)}, damping ${ease.damping.toFixed(2)}, damping ratio ${ease.dampingRatio.toFixed(3)} (${kind}); `
      + `t = 1 is ${ease.duration.toFixed(3)} s of the spring, settled within 0.001 after ${ease.settleTime.toFixed(3)} s.`);
  }
}

function build() {
  disposeAll();
  const m = { notes: [], samples: null, plots: null, ticks: null, exports: null, fit: null, report: null, usedPoints: 0, springInfo: null };
  model = m;
  try {
    buildPath(m);
  } catch (err) {
    disposeAll();
    m.error = describeError(err);
    return;
  }
  if (!curve) return;
  try {
    buildEase(m);
    motion = ib.motion(curve, ease);
  } catch (err) {
    motion?.dispose();
    motion = null;
    m.error = describeError(err);
    return;
  }
  const ts = linspace(PLOT_SAMPLES);
  const s = ease.sample(ts);
  const v = new Float64Array(PLOT_SAMPLES);
  const a = new Float64Array(PLOT_SAMPLES);
  for (let i = 0; i < PLOT_SAMPLES; i++) {
    v[i] = ease.velocity(ts[i]);
    a[i] = ease.acceleration(ts[i]);
  }
  m.plots = { ts, s, v, a };
  if (userEase) {
    const uv = new Float64Array(PLOT_SAMPLES);
    for (let i = 0; i < PLOT_SAMPLES; i++) uv[i] = userEase.velocity(ts[i]);
    m.plots.userV = uv;
    m.plots.userS = userEase.sample(ts);
  }
  const tt = linspace(state.ticks);
  m.ticks = { ts: tt, pos: motion.sample(tt), s: ease.sample(tt), dir: [] };
  for (let i = 0; i < tt.length; i++) {
    const d = motion.velocity(tt[i]);
    let len = Math.hypot(d[0], d[1]);
    if (len < 1e-9) {
      // At rest (ends of an ease-in/out): the direction of the path at that parameter.
      const du = curve.derivative(motion.parameter(tt[i]), 1);
      len = Math.hypot(du[0], du[1]);
      m.ticks.dir.push(len > 1e-12 ? [du[0] / len, du[1] / len] : null);
    } else {
      m.ticks.dir.push([d[0] / len, d[1] / len]);
    }
  }
  m.length = motion.length;
  buildExports(m);
}

function buildExports(m) {
  const tol = Number(state.tol);
  const out = { linear: null, bezier: null, keyframes: null, errors: {} };
  try {
    out.linear = ease.toCssLinear({ tolerance: tol });
  } catch (err) {
    out.errors.linear = describeError(err);
  }
  try {
    out.bezier = ease.toCssCubicBezier();
  } catch (err) {
    out.errors.bezier = describeError(err);
  }
  let mode = state.km;
  try {
    out.keyframes = motion.toKeyframes(mode === 'offset-path' ? { mode, tolerance: tol } : { mode });
  } catch (err) {
    // offset-path needs a 2D curve of degree <= 3: fall back to sampled transforms.
    out.errors.keyframes = describeError(err);
    mode = 'transform';
    try {
      out.keyframes = motion.toKeyframes({ mode });
    } catch (err2) {
      out.errors.keyframes = describeError(err2);
    }
  }
  out.mode = mode;
  m.exports = out;
}

// ---- time -------------------------------------------------------------------------------

const durationMs = () => state.dur * 1000;
// The clock runs on the document timeline, like the CSS previews (its start is theirs).
const clock = playClock({
  durationMs, now: () => document.timeline.currentTime ?? performance.now(), button: document.getElementById('play'),
});
const loop = frameLoop(frame);

function setTime(t, { writeUrl = true } = {}) {
  state.t = Math.min(1, Math.max(0, t));
  if (clock.playing) clock.seek(state.t);
  else syncAnimations();
  if (writeUrl && !clock.playing) url.write(state);
  loop.request();
}

function setPlaying(on) {
  if (on === clock.playing) return;
  if (on) {
    if (state.t >= 1) state.t = 0;
    clock.play(state.t);
  } else {
    clock.pause();
    state.t = R3(state.t);
    url.write(state);
  }
  syncAnimations();
  loop.request();
}

// The CSS-driven previews run on the document timeline from the same start time as the
// page's clock, so both show the same t; paused, they are held at t.
function syncAnimations() {
  for (const a of anims) {
    if (clock.playing) {
      a.startTime = clock.start;
    } else {
      a.pause();
      a.currentTime = state.t * durationMs();
    }
  }
}

// ---- the CSS previews ------------------------------------------------------------------

function trackWidth() {
  const track = document.querySelector('.track');
  return Math.max(0, track.clientWidth - 22);
}

function rebuildAnimations() {
  for (const a of anims) a.cancel();
  anims = [];
  const ex = model?.exports;
  const puck = document.getElementById('puck-css');
  const obj = document.getElementById('obj-css');
  obj.style.offsetPath = '';
  if (!ex) return;
  const timing = { duration: durationMs(), iterations: Infinity, fill: 'both' };
  if (ex.linear) {
    const w = trackWidth();
    try {
      anims.push(puck.animate([{ transform: 'translateX(0px)' }, { transform: `translateX(${w}px)` }], { ...timing, easing: ex.linear.css }));
    } catch (err) {
      ex.errors.linear = `the browser refused this linear(): ${describeError(err)}`;
    }
  }
  if (ex.keyframes) {
    try {
      anims.push(obj.animate(ex.keyframes.keyframes, { ...timing, ...ex.keyframes.options }));
    } catch (err) {
      ex.errors.keyframes = `the browser refused these keyframes: ${describeError(err)}`;
    }
  }
  syncAnimations();
}

function renderExports() {
  const ex = model?.exports;
  const lin = document.getElementById('out-linear');
  const bez = document.getElementById('out-bezier');
  const kf = document.getElementById('out-keyframes');
  const info = document.getElementById('linear-info');
  const copyBez = document.getElementById('copy-bezier');
  if (!ex) {
    lin.value = bez.value = kf.value = '';
    info.textContent = '';
    copyBez.disabled = true;
    return;
  }
  lin.value = ex.linear ? ex.linear.css : ex.errors.linear || '';
  info.textContent = ex.linear
    ? `${ex.linear.stops.length} stops, max error ${ex.linear.maxError.toExponential(1)}`
    : '';
  bez.value = ex.bezier ?? (ex.errors.bezier || 'none: this ease is not a cubic Bézier (use linear())');
  copyBez.disabled = !ex.bezier;
  if (ex.keyframes) {
    const k = ex.keyframes;
    const frames = k.keyframes.map((f) => `  ${JSON.stringify(f)}`).join(',\n');
    const opts = JSON.stringify({ duration: durationMs(), iterations: Infinity, ...k.options });
    kf.value = (ex.errors.keyframes ? `// ${state.km} not possible (${ex.errors.keyframes}); transform instead\n` : '') +
      `element.animate([\n${frames}\n], ${opts});`;
  } else {
    kf.value = ex.errors.keyframes || '';
  }
  // The mini path of the preview.
  const svg = document.getElementById('mini-svg');
  const s = model.samples;
  let d = '';
  if (s) for (let i = 0; i < s.length / 2; i++) d += `${i ? 'L' : 'M'}${s[2 * i].toFixed(2)} ${s[2 * i + 1].toFixed(2)}`;
  svg.innerHTML = d ? `<path d="${d}" fill="none" stroke="#c9c5b9" stroke-width="0.8" vector-effect="non-scaling-stroke"/>` : '';
}

function layoutMini() {
  const mini = document.getElementById('mini');
  const k = mini.clientWidth / (WORLD[2] - WORLD[0]);
  document.getElementById('mini-world').style.transform = `scale(${k})`;
}

function updatePreviews() {
  const puck = document.getElementById('puck-lib');
  const obj = document.getElementById('obj-lib');
  const sync = document.getElementById('sync');
  if (!motion) {
    puck.style.transform = '';
    obj.style.transform = 'translate(-100px, -100px)';
    sync.textContent = '';
    return;
  }
  const t = state.t;
  const s = ease.at(t);
  puck.style.transform = `translateX(${(s * trackWidth()).toFixed(2)}px)`;
  const p = motion.position(t);
  obj.style.transform = `translate(${p[0].toFixed(3)}px, ${p[1].toFixed(3)}px)`;
  if (anims.length) {
    const gap = previewGap();
    sync.textContent = `CSS vs library now: ${gap.track.toFixed(1)} px on the track, ${gap.path.toFixed(1)} px on the path`;
  } else {
    sync.textContent = '';
  }
}

// How far apart the CSS-driven and the library-driven objects are right now (CSS pixels).
function previewGap() {
  const centre = (id) => {
    const r = document.getElementById(id).getBoundingClientRect();
    return [r.left + r.width / 2, r.top + r.height / 2];
  };
  const g = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1]);
  // The two pucks run on two tracks one above the other: compare along the track only.
  return { track: Math.abs(centre('puck-css')[0] - centre('puck-lib')[0]), path: g(centre('obj-css'), centre('obj-lib')) };
}

// ---- drawing: the path -----------------------------------------------------------------

function handleList() {
  if (!view) return [];
  if (state.src === 'pins') {
    return state.pins.map(([, x, y], i) => {
      const [sx, sy] = view.toScreen([x, y]);
      return { id: `q${i}`, x: sx, y: sy };
    });
  }
  return state.p.map((p, i) => {
    const [x, y] = view.toScreen(p);
    return { id: `p${i}`, x, y };
  });
}

function label(ctx, x, y, text, color, align = 'left') {
  ctx.font = '600 11px system-ui, sans-serif';
  ctx.textAlign = align;
  ctx.textBaseline = 'middle';
  ctx.lineWidth = 3;
  ctx.strokeStyle = 'rgba(253,253,251,0.92)';
  ctx.strokeText(text, x, y);
  ctx.fillStyle = color;
  ctx.fillText(text, x, y);
}

function arrow(ctx, x0, y0, x1, y1, color, width = 2) {
  const len = Math.hypot(x1 - x0, y1 - y0);
  if (len < 2) return;
  const ux = (x1 - x0) / len;
  const uy = (y1 - y0) / len;
  ctx.strokeStyle = color;
  ctx.fillStyle = color;
  ctx.lineWidth = width;
  ctx.beginPath();
  ctx.moveTo(x0, y0);
  ctx.lineTo(x1 - ux * 6, y1 - uy * 6);
  ctx.stroke();
  ctx.beginPath();
  ctx.moveTo(x1, y1);
  ctx.lineTo(x1 - ux * 9 - uy * 4.5, y1 - uy * 9 + ux * 4.5);
  ctx.lineTo(x1 - ux * 9 + uy * 4.5, y1 - uy * 9 - ux * 4.5);
  ctx.closePath();
  ctx.fill();
}

function drawStage(ctx, { width, height }) {
  view = fitView(WORLD, width, height, 14);
  const k = Math.max(0.7, Math.min(1, width / 760));
  ctx.fillStyle = COLORS.grid;
  for (let x = WORLD[0]; x <= WORLD[2]; x += 10) {
    for (let y = WORLD[1]; y <= WORLD[3]; y += 10) {
      const [px, py] = view.toScreen([x, y]);
      ctx.fillRect(px - 1, py - 1, 2, 2);
    }
  }
  const [gx0, gy0] = view.toScreen([WORLD[0], WORLD[1]]);
  const [gx1, gy1] = view.toScreen([WORLD[2], WORLD[3]]);
  ctx.strokeStyle = COLORS.grid;
  ctx.lineWidth = 1;
  ctx.strokeRect(gx0 + 0.5, gy0 + 0.5, gx1 - gx0 - 1, gy1 - gy0 - 1);
  const sel = handles ? handles.selected : null;
  const hov = handles ? handles.hovered : null;
  const m = model;

  if (state.src === 'editor' && state.p.length > 1) {
    ctx.strokeStyle = COLORS.polygon;
    ctx.lineWidth = 1.2;
    ctx.setLineDash([5, 4]);
    ctx.beginPath();
    state.p.forEach((p, i) => {
      const [x, y] = view.toScreen(p);
      if (i === 0) ctx.moveTo(x, y);
      else ctx.lineTo(x, y);
    });
    if (state.closed && state.p.length > 2) ctx.closePath();
    ctx.stroke();
    ctx.setLineDash([]);
  }
  if (state.src === 'pins' && m?.fit?.controlPoints.length) {
    // The fitted B-spline's control polygon, faint.
    const c = m.fit.controlPoints;
    ctx.strokeStyle = '#cfd4da';
    ctx.lineWidth = 1;
    ctx.setLineDash([3, 4]);
    ctx.beginPath();
    for (let i = 0; i < c.length / 2; i++) {
      const [x, y] = view.toScreen([c[2 * i], c[2 * i + 1]]);
      if (i === 0) ctx.moveTo(x, y);
      else ctx.lineTo(x, y);
    }
    ctx.stroke();
    ctx.setLineDash([]);
    ctx.strokeStyle = '#b9c0c8';
    for (let i = 0; i < c.length / 2; i++) {
      const [x, y] = view.toScreen([c[2 * i], c[2 * i + 1]]);
      ctx.strokeRect(x - 3, y - 3, 6, 6);
    }
  }

  if (m?.samples) {
    const s = m.samples;
    ctx.strokeStyle = COLORS.curve;
    ctx.lineWidth = 2.6;
    ctx.lineJoin = 'round';
    ctx.lineCap = 'round';
    ctx.beginPath();
    for (let i = 0; i < s.length / 2; i++) {
      const [x, y] = view.toScreen([s[2 * i], s[2 * i + 1]]);
      if (i === 0) ctx.moveTo(x, y);
      else ctx.lineTo(x, y);
    }
    ctx.stroke();
  }

  // Ticks at equal steps of time (Fig. 40): close together where the object is slow.
  if (m?.ticks) {
    const { pos, dir, ts } = m.ticks;
    let last = [0, -1];
    ctx.strokeStyle = COLORS.tick;
    ctx.lineCap = 'butt';
    for (let i = 0; i < ts.length; i++) {
      const d = dir[i] || last;
      last = d;
      const [x, y] = view.toScreen([pos[2 * i], pos[2 * i + 1]]);
      const major = i === 0 || i === ts.length - 1;
      const h = (major ? 9 : 6) * k;
      ctx.lineWidth = major ? 2.4 : 1.8;
      ctx.beginPath();
      ctx.moveTo(x - d[1] * h, y + d[0] * h);
      ctx.lineTo(x + d[1] * h, y - d[0] * h);
      ctx.stroke();
    }
  }

  // Residuals of the position-time fit: each pin to the fitted point at its time.
  if (state.src === 'pins' && m?.fit) {
    const on = m.fit.onCurve;
    state.pins.forEach(([, x, y], i) => {
      const [px, py] = view.toScreen([x, y]);
      const [cx, cy] = view.toScreen([on[2 * i], on[2 * i + 1]]);
      const r = m.fit.residuals[i];
      if (Math.hypot(px - cx, py - cy) > 1.5) {
        ctx.strokeStyle = COLORS.residual;
        ctx.lineWidth = 1.6;
        ctx.setLineDash([3, 3]);
        ctx.beginPath();
        ctx.moveTo(px, py);
        ctx.lineTo(cx, cy);
        ctx.stroke();
        ctx.setLineDash([]);
        ctx.fillStyle = COLORS.residual;
        ctx.beginPath();
        ctx.arc(cx, cy, 2.5, 0, 2 * Math.PI);
        ctx.fill();
      }
      if (r > 0.005) label(ctx, px + 11, py + 3, `Δ ${r.toFixed(2)}`, COLORS.residual);
    });
  }

  // Control points or pins.
  if (state.src === 'editor') {
    state.p.forEach((p, i) => {
      const [x, y] = view.toScreen(p);
      const id = `p${i}`;
      const unused = m && m.usedPoints ? i >= m.usedPoints : false;
      if (id === sel || id === hov) {
        ctx.fillStyle = id === sel ? 'rgba(43,111,117,0.18)' : 'rgba(29,36,48,0.08)';
        ctx.beginPath();
        ctx.arc(x, y, 15, 0, 2 * Math.PI);
        ctx.fill();
      }
      const anchor = state.pf !== 'bezier' || i % 3 === 0;
      ctx.lineWidth = 1.8;
      ctx.strokeStyle = unused ? COLORS.polygon : id === sel ? COLORS.selected : COLORS.pointStroke;
      ctx.fillStyle = id === sel ? COLORS.selected : COLORS.point;
      ctx.beginPath();
      ctx.arc(x, y, (anchor ? 6 : 5) * k, 0, 2 * Math.PI);
      ctx.fill();
      ctx.stroke();
    });
  } else {
    state.pins.forEach(([t, x, y], i) => {
      const [px, py] = view.toScreen([x, y]);
      const id = `q${i}`;
      if (id === sel || id === hov) {
        ctx.fillStyle = id === sel ? 'rgba(184,97,44,0.18)' : 'rgba(29,36,48,0.08)';
        ctx.beginPath();
        ctx.arc(px, py, 15, 0, 2 * Math.PI);
        ctx.fill();
      }
      const r = 7 * k;
      ctx.fillStyle = id === sel ? COLORS.pin : '#fff';
      ctx.strokeStyle = COLORS.pin;
      ctx.lineWidth = 2;
      ctx.beginPath();
      ctx.moveTo(px, py - r);
      ctx.lineTo(px + r, py);
      ctx.lineTo(px, py + r);
      ctx.lineTo(px - r, py);
      ctx.closePath();
      ctx.fill();
      ctx.stroke();
      label(ctx, px + 11, py - 11, `t ${t.toFixed(2)}`, COLORS.pin);
    });
  }

  // The object at time t, with its velocity.
  if (motion) {
    const t = state.t;
    const p = motion.position(t);
    const vel = motion.velocity(t);
    const [x, y] = view.toScreen(p);
    const scale = (view.scale * 0.12);
    let vx = vel[0] * scale;
    let vy = vel[1] * scale;
    const vl = Math.hypot(vx, vy);
    const cap = Math.min(120, width * 0.14);
    if (vl > cap) {
      vx *= cap / vl;
      vy *= cap / vl;
    }
    arrow(ctx, x, y, x + vx, y + vy, 'rgba(63,111,193,0.85)', 2);
    ctx.fillStyle = 'rgba(184,97,44,0.18)';
    ctx.beginPath();
    ctx.arc(x, y, 15 * k, 0, 2 * Math.PI);
    ctx.fill();
    ctx.fillStyle = COLORS.dot;
    ctx.strokeStyle = '#fff';
    ctx.lineWidth = 2.5;
    ctx.beginPath();
    ctx.arc(x, y, 8 * k, 0, 2 * Math.PI);
    ctx.fill();
    ctx.stroke();
    dotScreen = [x, y];
  } else {
    dotScreen = null;
  }

  if (!m?.samples) {
    ctx.fillStyle = '#98a2b0';
    ctx.font = '14px system-ui, sans-serif';
    ctx.textAlign = 'center';
    ctx.textBaseline = 'middle';
    ctx.fillText(state.src === 'pins' ? 'place pins: click on the canvas' : 'add points: click on the canvas', width / 2, height / 2);
  }
}
let dotScreen = null;

// ---- drawing: the three plots ------------------------------------------------------------

const plotInfo = { s: null, v: null, a: null }; // last plot() result per canvas, for pointer input

function range(arrays, lo, hi, pad = 0.08) {
  let a = lo;
  let b = hi;
  for (const arr of arrays) {
    if (!arr) continue;
    for (const v of arr) {
      if (Number.isFinite(v)) {
        if (v < a) a = v;
        if (v > b) b = v;
      }
    }
  }
  if (!(b > a)) b = a + 1;
  const p = (b - a) * pad;
  return [a - (a < lo ? p : 0), b + p];
}

function valueText(v) {
  if (!Number.isFinite(v)) return String(v);
  const a = Math.abs(v);
  return a >= 100 ? v.toFixed(0) : a >= 10 ? v.toFixed(1) : v.toFixed(3);
}

function drawPlot(which) {
  return (ctx, { width, height }) => {
    const m = model;
    if (!m?.plots) {
      plotInfo[which] = null;
      if (which === 's') {
        ctx.fillStyle = '#98a2b0';
        ctx.font = '13px system-ui, sans-serif';
        ctx.textAlign = 'center';
        ctx.textBaseline = 'middle';
        ctx.fillText('no motion', width / 2, height / 2);
      }
      return;
    }
    const { ts, s, v, a, userV, userS } = m.plots;
    const xs = ts;
    const t = state.t;
    let spec;
    let cur;
    if (which === 's') {
      cur = ease.at(t);
      spec = {
        yRange: range([s, userS], 0, 1),
        yLabel: 's / L',
        series: [
          { xs: [0, 1], ys: [0, 1], color: '#d6d2c6', dash: [4, 4], width: 1 },
          ...(userS ? [{ xs, ys: userS, color: COLORS.user, dash: [5, 4], width: 1.3 }] : []),
          { xs, ys: s, color: COLORS.s, width: 2 },
          { xs: m.ticks.ts, ys: m.ticks.s, color: COLORS.tick, width: 0, dots: 2.6 },
        ],
      };
    } else if (which === 'v') {
      cur = ease.velocity(t);
      spec = {
        yRange: range([v, userV], 0, 1),
        yLabel: 'v = ds/dt',
        series: [
          ...(userV ? [{ xs, ys: userV, color: COLORS.user, dash: [5, 4], width: 1.3 }] : []),
          { xs, ys: v, color: COLORS.v, width: 2 },
        ],
      };
    } else {
      cur = ease.acceleration(t);
      spec = {
        yRange: range([a], 0, 0.5),
        yLabel: 'a = d²s/dt²',
        xLabel: 't (normalized time)',
        series: [{ xs, ys: a, color: COLORS.a, width: 2 }],
      };
    }
    const color = which === 's' ? COLORS.s : which === 'v' ? COLORS.v : COLORS.a;
    const zero = spec.yRange[0] < 0 && spec.yRange[1] > 0;
    const info = plot(ctx, { x: 0, y: 0, width, height }, {
      xRange: [0, 1],
      ...spec,
      vlines: [{ x: t, color: COLORS.dot, dash: [] }],
    });
    if (zero) {
      const [, zy] = info.toScreen(0, 0);
      ctx.strokeStyle = '#c9c5b9';
      ctx.lineWidth = 1;
      ctx.beginPath();
      ctx.moveTo(info.area.left, Math.round(zy) + 0.5);
      ctx.lineTo(info.area.left + info.area.width, Math.round(zy) + 0.5);
      ctx.stroke();
    }
    const [cx, cy] = info.toScreen(t, cur);
    const inside = cy >= info.area.top - 4 && cy <= info.area.top + info.area.height + 4;
    if (inside) {
      ctx.fillStyle = color;
      ctx.strokeStyle = '#fff';
      ctx.lineWidth = 2;
      ctx.beginPath();
      ctx.arc(cx, cy, 4.5, 0, 2 * Math.PI);
      ctx.fill();
      ctx.stroke();
    }
    // Cursor handle on the top edge and the value read-out.
    ctx.fillStyle = COLORS.dot;
    ctx.beginPath();
    ctx.moveTo(cx - 5, info.area.top - 6);
    ctx.lineTo(cx + 5, info.area.top - 6);
    ctx.lineTo(cx, info.area.top);
    ctx.closePath();
    ctx.fill();
    const name = which === 's' ? 's' : which === 'v' ? 'v' : 'a';
    const text = `${name}(${t.toFixed(2)}) = ${valueText(cur)}`;
    ctx.font = '600 12px system-ui, sans-serif';
    const right = cx > info.area.left + info.area.width - 130;
    label(ctx, right ? cx - 10 : cx + 10, info.area.top + 9, text, color, right ? 'right' : 'left');
    plotInfo[which] = { ...info, cursorX: info.toScreen(t, 0)[0] };
  };
}

// ---- drawing: the key editor -------------------------------------------------------------

let keysInfo = null;

function keyRows() {
  return state.e === 'velocity' ? state.vk : state.dk;
}

function drawKeys(ctx, { width, height }) {
  keysInfo = null;
  const vel = state.e === 'velocity';
  const rows = keyRows();
  const m = model;
  const series = [];
  let ys = [rows.map((r) => r[1])];
  if (m?.plots) {
    if (vel) {
      if (m.plots.userV) series.push({ xs: m.plots.ts, ys: m.plots.userV, color: COLORS.user, dash: [5, 4], width: 1.5 });
      series.push({ xs: m.plots.ts, ys: m.plots.v, color: COLORS.v, width: 2 });
      ys.push(m.plots.v, m.plots.userV);
      if (m.report) {
        const nv = Array.from(m.report.velocities);
        series.push({ xs: rows.map((r) => r[0]), ys: nv, color: COLORS.v, width: 0, dots: 3 });
        ys.push(nv);
      }
    } else {
      series.push({ xs: m.plots.ts, ys: m.plots.s, color: COLORS.s, width: 2 });
      ys.push(m.plots.s);
    }
  }
  const yRange = range(ys, vel ? 0 : 0, vel ? 1 : 1, 0.12);
  const info = plot(ctx, { x: 0, y: 0, width, height }, {
    xRange: [0, 1],
    yRange,
    xLabel: 't',
    yLabel: vel ? 'v (drag the keys)' : 's (drag the keys)',
    series,
  });
  keysInfo = info;
  const sel = keyHandles ? keyHandles.selected : null;
  const fixedUpTo = vel && state.norm === 'adjustEnd' ? Math.min(state.vfix, rows.length) : 0;
  rows.forEach(([t, v], i) => {
    const [x, y] = info.toScreen(t, v);
    const id = `k${i}`;
    if (id === sel) {
      ctx.fillStyle = 'rgba(184,97,44,0.18)';
      ctx.beginPath();
      ctx.arc(x, y, 13, 0, 2 * Math.PI);
      ctx.fill();
    }
    ctx.lineWidth = 2;
    ctx.strokeStyle = COLORS.user;
    ctx.fillStyle = id === sel ? COLORS.user : '#fff';
    ctx.beginPath();
    if (i < fixedUpTo) ctx.rect(x - 5, y - 5, 10, 10);
    else ctx.arc(x, y, 5.5, 0, 2 * Math.PI);
    ctx.fill();
    ctx.stroke();
  });
}

function keyHandleList() {
  if (!keysInfo) return [];
  return keyRows().map(([t, v], i) => {
    const [x, y] = keysInfo.toScreen(t, v);
    return { id: `k${i}`, x, y };
  });
}

// ---- the side panel ------------------------------------------------------------------------

const fmt = (v, d = 3) => (Number.isFinite(v) ? v.toFixed(d) : String(v));

function renderPanel() {
  // Residuals of the fit.
  const wrap = document.getElementById('residuals-wrap');
  const table = document.getElementById('residuals');
  const fitM = model?.fit;
  wrap.hidden = !(state.src === 'pins' && fitM);
  if (fitM) {
    table.innerHTML = '<thead><tr><th>pin</th><th>t</th><th>x</th><th>y</th><th>residual</th></tr></thead><tbody>' +
      state.pins.map(([t, x, y], i) => `<tr><td>${i}</td><td>${fmt(t, 2)}</td><td>${fmt(x, 1)}</td><td>${fmt(y, 1)}</td><td class="${fitM.residuals[i] > 0.005 ? 'neg' : ''}">${fitM.residuals[i] < 1e-9 ? '0' : fitM.residuals[i].toFixed(3)}</td></tr>`).join('') +
      `</tbody><tfoot><tr><td colspan="4" style="text-align:left">${fitM.exact ? 'exact fit (EQ 51)' : 'least squares (EQ 52)'}, rms</td><td>${fitM.rms < 1e-9 ? '0' : fitM.rms.toFixed(3)}</td></tr></tfoot>`;
  }
  // Normalization report.
  const rep = document.getElementById('keys-report');
  if (state.e === 'velocity' && model?.report) {
    const r = model.report;
    const what = state.norm === 'scale' ? 'every key' : state.norm === 'adjustEnd' ? `keys ${r.firstAdjusted}…${state.vk.length - 1}` : 'none (as drawn)';
    rep.innerHTML =
      `<dt>distance covered as drawn</dt><dd id="orig-distance">${fmt(r.originalDistance, 4)}</dd>` +
      `<dt>factor applied</dt><dd id="norm-factor">× ${fmt(r.factor, 4)}</dd>` +
      `<dt>scaled</dt><dd>${what}</dd>` +
      `<dt>s(1) after</dt><dd>${fmt(model.plots.s[model.plots.s.length - 1], 4)}</dd>`;
  } else if (state.e === 'keys' && model?.plots) {
    rep.innerHTML = `<dt>keys</dt><dd>${state.dk.length}</dd><dt>s(1)</dt><dd>${fmt(model.plots.s[model.plots.s.length - 1], 4)}</dd>`;
  } else {
    rep.innerHTML = '';
  }
  const m = model;
  const len = m?.length;
  document.getElementById('path-about').textContent = state.src === 'pins'
    ? `Position-time pins (Figs. 48-49): a B-spline P(t) of degree ${state.deg} fitted so that P(t_j) ≈ P_j, exactly when there are as many control points as pins (EQ 51), in the least-squares sense otherwise (EQ 52). Its parameter is time, so the timing comes from the pins (the ease section does not apply).${len ? ` Length ${len.toFixed(1)}.` : ''}`
    : `Drag the points to reshape the path; the ticks mark equal steps of time, so they crowd where the object is slow.${len ? ` Length ${len.toFixed(1)}.` : ''}`;
  document.getElementById('live').textContent = ib ? `live C++ objects: ${ib.liveInstances()}` : '';
}

function renderStatus() {
  const m = model;
  if (m?.error) status.error(m.error);
  else if (m?.notes.length) status.warn(m.notes.join(' '));
  else if (m?.springInfo) status.info(m.springInfo);
  else if (model?.exports?.errors.keyframes && state.km === 'offset-path') status.info(`offset-path needs a 2D path of degree ≤ 3: the preview uses transform keyframes.`);
  else status.clear();
}

function renderLegend() {
  document.getElementById('legend').innerHTML =
    `<span class="item"><span class="swatch tick" style="background:${COLORS.tick}"></span>ticks at equal steps of time</span>` +
    `<span class="item"><span class="swatch" style="background:${COLORS.dot}"></span>the object at t</span>` +
    `<span class="item"><span class="swatch" style="background:${COLORS.v};border-radius:1px;height:3px"></span>velocity vector</span>` +
    `<span class="item"><span class="swatch" style="background:${COLORS.s}"></span>s(t)</span>` +
    `<span class="item"><span class="swatch" style="background:${COLORS.v}"></span>v(t)</span>` +
    `<span class="item"><span class="swatch" style="background:${COLORS.a}"></span>a(t)</span>`;
}

function renderHint() {
  document.getElementById('hint').innerHTML = state.src === 'pins'
    ? 'Click empty space to pin the object at (t, point), with t from the <b>Pin time</b> slider; drag a pin to move it; select one and the slider sets its time. <kbd>Delete</kbd> removes the selected pin. Drag on any plot to scrub; <kbd>Space</kbd> plays.'
    : 'Drag the points to reshape the path, click empty space to add one, <kbd>Delete</kbd> removes the selected point. Drag on any plot to scrub time; <kbd>Space</kbd> plays / pauses.';
}

// ---- wiring --------------------------------------------------------------------------------

let stage = null;
let plots = [];
let keysCanvas = null;
let handles = null;
let keyHandles = null;
let controls = [];
let dirty = true;

function changed({ structural = true, writeUrl = true } = {}) {
  if (structural) dirty = true;
  if (writeUrl) url.write(state);
  loop.request();
}

function frame(now) {
  if (!ib) return;
  if (clock.playing) state.t = clock.phase(now);
  if (dirty) {
    dirty = false;
    build();
    renderPanel();
    renderStatus();
    renderExports();
    rebuildAnimations();
    keysCanvas?.drawNow();
  }
  stage.drawNow();
  for (const p of plots) p.drawNow();
  updatePreviews();
  updateTimeUi();
  if (clock.playing) loop.request();
  markReady('__speedReady');
}

function updateTimeUi() {
  const slider = document.getElementById('time');
  if (document.activeElement !== slider || clock.playing) slider.value = state.t;
  document.getElementById('time-out').textContent = `t ${state.t.toFixed(3)} · ${(state.t * state.dur).toFixed(2)} s`;
}

function refreshControls() {
  for (const c of controls) c.refresh();
  updateVisibility();
}

function updateVisibility() {
  const e = state.e;
  const pins = state.src === 'pins';
  const vis = {
    pf: !pins, closed: !pins, deg: pins, cp: pins, pt: pins,
    k1: e === 'sineConstant', k2: e === 'sineConstant',
    t1: e === 'constAccel', t2: e === 'constAccel',
    x1: e === 'cubicBezier', y1: e === 'cubicBezier', x2: e === 'cubicBezier', y2: e === 'cubicBezier',
    n: e === 'steps', jump: e === 'steps', pn: e === 'penner',
    sm: e === 'spring', sd: e === 'spring' && state.sm === 'perceptual', sb: e === 'spring' && state.sm === 'perceptual',
    smass: e === 'spring' && state.sm === 'physical', sk: e === 'spring' && state.sm === 'physical',
    sc: e === 'spring' && state.sm === 'physical', sv: e === 'spring' && state.sm === 'physical',
    mono: e === 'keys', norm: e === 'velocity', vi: e === 'velocity', vfix: e === 'velocity' && state.norm === 'adjustEnd',
  };
  for (const c of controls) {
    if (c.key in vis) c.show(vis[c.key]);
    if (['e', 'k1', 'k2', 't1', 't2', 'x1', 'y1', 'x2', 'y2', 'n', 'jump', 'pn', 'sm', 'sd', 'sb', 'smass', 'sk', 'sc', 'sv'].includes(c.key) && pins) c.show(false);
  }
  const easeRef = EASES.find((x) => x.value === e);
  document.getElementById('ease-ref').textContent = pins ? 'from the pins' : easeRef.ref;
  document.getElementById('ease-about').textContent = pins
    ? 'The pins set the timing: the distance-time function plotted is the one the fitted curve implies, s(t) = length(t_min, t) / L (ib.impliedDistanceTime).'
    : ABOUT[e];
  document.getElementById('presets').hidden = pins;
  const keysSec = document.getElementById('sec-keys');
  keysSec.hidden = pins || !(e === 'keys' || e === 'velocity');
  document.getElementById('keys-title').firstChild.textContent = e === 'velocity' ? 'Velocity-time keys ' : 'Distance-time keys ';
  document.getElementById('keys-about').textContent = e === 'velocity'
    ? `Dashed: your velocity curve as drawn; solid: after normalization (${state.norm === 'none' ? 'none' : state.norm === 'scale' ? 'every velocity scaled' : `the first ${state.vfix} keys fixed (squares), the rest scaled`}). Drag keys up and down (the end keys stay at t = 0 and 1), click to add, Delete removes.`
    : 'Drag the keys, click to add one, Delete removes the selected key. Plotted: the distance-time curve through them.';
  renderPresets();
  renderHint();
  if (!keysSec.hidden) keysCanvas?.drawNow();
}

function presetMatches(set) {
  return Object.entries(set).every(([k, v]) => JSON.stringify(state[k]) === JSON.stringify(v));
}

function renderPresets() {
  const el = document.getElementById('presets');
  el.innerHTML = '';
  for (const p of PRESETS[state.e] || []) {
    const b = button(p.label, () => applyPreset(p));
    b.dataset.preset = p.label;
    if (presetMatches(p.set)) b.classList.add('on');
    el.append(b);
  }
}

function applyPreset(p) {
  for (const [k, v] of Object.entries(p.set)) state[k] = JSON.parse(JSON.stringify(v));
  keyHandles?.select(null);
  refreshControls();
  changed();
}

function buildControls() {
  const make = (parent, c) => {
    parent.append(c.el);
    controls.push(c);
    return c;
  };
  const n2 = (v) => Number(v).toFixed(2);
  const onChange = (key) => {
    if (key === 'k1' && state.k1 > state.k2) state.k2 = state.k1;
    if (key === 'k2' && state.k2 < state.k1) state.k1 = state.k2;
    if (key === 't1' && state.t1 > state.t2) state.t2 = state.t1;
    if (key === 't2' && state.t2 < state.t1) state.t1 = state.t2;
    if (key === 'jump' && state.jump === 'none' && state.n < 2) state.n = 2;
    if (key === 'n' && state.jump === 'none' && state.n < 2) state.jump = 'end';
    if (key === 'src') handles?.select(null);
    refreshControls();
    changed();
  };
  const path = document.getElementById('path-controls');
  make(path, select(state, 'src', {
    label: 'Source',
    options: [{ value: 'editor', label: 'Path editor + ease' }, { value: 'pins', label: 'Position-time pins (fitted)' }],
    onChange,
  }));
  make(path, select(state, 'pf', { label: 'Family', options: PATH_FAMILIES, onChange }));
  const tg = document.createElement('div');
  tg.className = 'toggles';
  path.append(tg);
  make(tg, toggle(state, 'closed', { label: 'Closed', onChange }));
  make(path, slider(state, 'ticks', { label: 'Time ticks', min: 2, max: 61, step: 1, onChange }));
  const pin = document.getElementById('pin-controls');
  make(pin, slider(state, 'pt', {
    label: 'Pin time t', min: 0, max: 1, step: 0.01, format: n2,
    onChange: () => {
      const id = handles?.selected;
      if (id && id[0] === 'q') {
        const i = Number(id.slice(1));
        if (i < state.pins.length) {
          state.pins[i][0] = state.pt;
          changed();
          return;
        }
      }
      changed({ structural: false });
    },
  }));
  make(pin, slider(state, 'deg', { label: 'Degree', min: 1, max: 5, step: 1, onChange }));
  make(pin, slider(state, 'cp', {
    label: 'Control points', min: 0, max: 16, step: 1, format: (v) => (v === 0 ? 'exact' : String(v)), onChange,
    title: '0: as many as pins (exact fit); fewer: least squares',
  }));

  const ez = document.getElementById('ease-controls');
  make(ez, select(state, 'e', { label: 'Family', options: EASES, onChange: (k) => { keyHandles?.select(null); onChange(k); } }));
  make(ez, slider(state, 'k1', { label: 'k1 (end of ease-in)', min: 0, max: 1, step: 0.01, format: n2, onChange }));
  make(ez, slider(state, 'k2', { label: 'k2 (start of ease-out)', min: 0, max: 1, step: 0.01, format: n2, onChange }));
  make(ez, slider(state, 't1', { label: 't1 (end of acceleration)', min: 0, max: 1, step: 0.01, format: n2, onChange }));
  make(ez, slider(state, 't2', { label: 't2 (start of deceleration)', min: 0, max: 1, step: 0.01, format: n2, onChange }));
  make(ez, slider(state, 'x1', { label: 'x1', min: 0, max: 1, step: 0.01, format: n2, onChange }));
  make(ez, slider(state, 'y1', { label: 'y1', min: -1, max: 2, step: 0.01, format: n2, onChange }));
  make(ez, slider(state, 'x2', { label: 'x2', min: 0, max: 1, step: 0.01, format: n2, onChange }));
  make(ez, slider(state, 'y2', { label: 'y2', min: -1, max: 2, step: 0.01, format: n2, onChange }));
  make(ez, slider(state, 'n', { label: 'Steps n', min: 1, max: 20, step: 1, onChange }));
  make(ez, select(state, 'jump', {
    label: 'Jump',
    options: [{ value: 'end', label: 'jump-end (end)' }, { value: 'start', label: 'jump-start (start)' },
      { value: 'both', label: 'jump-both' }, { value: 'none', label: 'jump-none' }],
    onChange,
  }));
  make(ez, select(state, 'pn', { label: 'Equation', options: PENNER_NAMES.map((n) => ({ value: n, label: n })), onChange }));
  make(ez, select(state, 'sm', {
    label: 'Spring given by',
    options: [{ value: 'perceptual', label: 'Duration + bounce (motion.dev)' }, { value: 'physical', label: 'Mass, stiffness, damping' }],
    onChange,
  }));
  make(ez, slider(state, 'sd', { label: 'Duration (s)', min: 0.05, max: 10, step: 0.05, format: n2, onChange }));
  make(ez, slider(state, 'sb', { label: 'Bounce', min: 0, max: 0.95, step: 0.01, format: n2, onChange }));
  make(ez, slider(state, 'smass', { label: 'Mass', min: 0.1, max: 10, step: 0.1, format: n2, onChange }));
  make(ez, slider(state, 'sk', { label: 'Stiffness', min: 1, max: 1000, step: 1, onChange }));
  make(ez, slider(state, 'sc', { label: 'Damping', min: 0.2, max: 100, step: 0.1, format: (v) => Number(v).toFixed(1), onChange }));
  make(ez, slider(state, 'sv', { label: 'Initial velocity (1/s)', min: -20, max: 20, step: 0.5, format: (v) => Number(v).toFixed(1), onChange }));

  const kc = document.getElementById('keys-controls');
  make(kc, toggle(state, 'mono', { label: 'Monotone (no overshoot)', onChange }));
  make(kc, select(state, 'norm', {
    label: 'Normalization',
    options: [{ value: 'scale', label: 'Scale every velocity' }, { value: 'adjustEnd', label: 'Keep fixed keys, adjust the end' },
      { value: 'none', label: 'None (as drawn)' }],
    onChange,
  }));
  make(kc, select(state, 'vi', { label: 'Between keys', options: [{ value: 'linear', label: 'Linear' }, { value: 'spline', label: 'Natural cubic spline' }], onChange }));
  make(kc, slider(state, 'vfix', { label: 'Fixed keys (from the start)', min: 0, max: 8, step: 1, onChange }));

  const exc = document.getElementById('export-controls');
  make(exc, select(state, 'tol', {
    label: 'linear() tolerance', options: TOLERANCES.map((t) => ({ value: t, label: t })), onChange,
  }));
  make(exc, select(state, 'km', {
    label: 'Keyframes', options: [{ value: 'offset-path', label: 'offset-path + linear() (exact path)' },
      { value: 'transform', label: 'transform samples (any path)' }], onChange,
  }));
  make(exc, slider(state, 'dur', { label: 'Duration', min: 0.5, max: 6, step: 0.25, format: (v) => `${Number(v).toFixed(2)} s`, onChange: () => {
    clock.seek(state.t);
    changed();
  } }));
  updateVisibility();
}

// ---- editing: points and pins ---------------------------------------------------------------

const clampWorld = (p) => [
  ROUND(Math.min(WORLD[2], Math.max(WORLD[0], p[0]))),
  ROUND(Math.min(WORLD[3], Math.max(WORLD[1], p[1]))),
];

function addHandle(x, y) {
  const w = clampWorld(view.toWorld(x, y));
  if (state.src === 'pins') {
    if (state.pins.length >= MAX_POINTS) return null;
    state.pins.push([state.pt, w[0], w[1]]);
    changed();
    return `q${state.pins.length - 1}`;
  }
  if (state.p.length >= MAX_POINTS) {
    status.warn(`At most ${MAX_POINTS} points; delete one first.`);
    return null;
  }
  const pts = state.p;
  const scr = pts.map((p) => view.toScreen(p));
  const at = insertionIndex(scr, [x, y], state.closed);
  pts.splice(at, 0, w);
  changed();
  return `p${at}`;
}

function moveHandle(id, x, y) {
  const i = Number(id.slice(1));
  const w = clampWorld(view.toWorld(x, y));
  if (id[0] === 'p' && i < state.p.length) state.p[i] = w;
  else if (id[0] === 'q' && i < state.pins.length) state.pins[i] = [state.pins[i][0], w[0], w[1]];
  else return;
  changed();
}

function nudgeHandle(id, dx, dy) {
  const i = Number(id.slice(1));
  const list = id[0] === 'p' ? state.p : state.pins;
  if (i >= list.length) return;
  const k = 1 / view.scale;
  const step = (v, d) => (d === 0 ? v : ROUND(v + Math.sign(d) * Math.max(0.1, Math.abs(d) * k)));
  if (id[0] === 'p') state.p[i] = clampWorld([step(state.p[i][0], dx), step(state.p[i][1], dy)]);
  else {
    const [t, x, y] = state.pins[i];
    const w = clampWorld([step(x, dx), step(y, dy)]);
    state.pins[i] = [t, w[0], w[1]];
  }
  changed();
}

function deleteHandle(id) {
  const i = Number(id.slice(1));
  if (id[0] === 'p' && i < state.p.length) state.p.splice(i, 1);
  else if (id[0] === 'q' && i < state.pins.length) state.pins.splice(i, 1);
  else return;
  changed();
}

function selectHandle(id) {
  if (id && id[0] === 'q') {
    const i = Number(id.slice(1));
    if (i < state.pins.length) {
      state.pt = state.pins[i][0];
      controls.find((c) => c.key === 'pt')?.refresh();
    }
  }
  loop.request();
}

// ---- editing: keys ------------------------------------------------------------------------

function keyLimits(rows, i) {
  const vel = state.e === 'velocity';
  if (vel && i === 0) return [0, 0];
  if (vel && i === rows.length - 1) return [1, 1];
  const lo = i > 0 ? rows[i - 1][0] + 0.01 : 0;
  const hi = i < rows.length - 1 ? rows[i + 1][0] - 0.01 : 1;
  return [lo, hi];
}

function clampKeyValue(v) {
  return state.e === 'velocity' ? Math.min(6, Math.max(-3, v)) : Math.min(2, Math.max(-1, v));
}

function setKeys(rows) {
  if (state.e === 'velocity') state.vk = rows;
  else state.dk = rows;
}

function addKey(x, y) {
  if (!keysInfo) return null;
  const rows = keyRows().map((r) => r.slice());
  if (rows.length >= MAX_KEYS) return null;
  const [t, v] = keysInfo.toData(x, y);
  if (!(t > 0 && t < 1)) return null;
  const tt = R3(t);
  if (rows.some((r) => Math.abs(r[0] - tt) < 0.01)) return null;
  let at = rows.findIndex((r) => r[0] > tt);
  if (at < 0) at = rows.length;
  rows.splice(at, 0, [tt, R3(clampKeyValue(v))]);
  setKeys(rows);
  changed();
  return `k${at}`;
}

function moveKey(id, x, y) {
  if (!keysInfo) return;
  const i = Number(id.slice(1));
  const rows = keyRows().map((r) => r.slice());
  if (i >= rows.length) return;
  const [t, v] = keysInfo.toData(x, y);
  const [lo, hi] = keyLimits(rows, i);
  rows[i] = [R3(Math.min(hi, Math.max(lo, t))), R3(clampKeyValue(v))];
  setKeys(rows);
  changed();
}

function nudgeKey(id, dx, dy) {
  const i = Number(id.slice(1));
  const rows = keyRows();
  if (i >= rows.length || !keysInfo) return;
  const [x, y] = keysInfo.toScreen(rows[i][0], rows[i][1]);
  moveKey(id, x + dx, y + dy);
}

function deleteKey(id) {
  const i = Number(id.slice(1));
  const rows = keyRows().map((r) => r.slice());
  const vel = state.e === 'velocity';
  if (rows.length <= 2 || i >= rows.length) return;
  if (vel && (i === 0 || i === rows.length - 1)) return;
  rows.splice(i, 1);
  setKeys(rows);
  changed();
}

// ---- plots: scrubbing -----------------------------------------------------------------------

function scrubbable(canvas, which) {
  let active = null;
  let resume = false;
  const toT = (ev) => {
    const info = plotInfo[which];
    const r = canvas.getBoundingClientRect();
    if (!info) return state.t;
    return info.toData(ev.clientX - r.left, ev.clientY - r.top)[0];
  };
  canvas.addEventListener('pointerdown', (ev) => {
    if (ev.button !== undefined && ev.button !== 0) return;
    ev.preventDefault();
    active = ev.pointerId;
    resume = clock.playing;
    setPlaying(false);
    try {
      canvas.setPointerCapture(ev.pointerId);
    } catch {
      /* synthetic events */
    }
    setTime(toT(ev));
  });
  canvas.addEventListener('pointermove', (ev) => {
    if (ev.pointerId !== active) return;
    ev.preventDefault();
    setTime(toT(ev));
  });
  const end = (ev) => {
    if (ev.pointerId !== active) return;
    active = null;
    state.t = R3(state.t);
    url.write(state);
    if (resume) setPlaying(true);
    else setTime(state.t);
  };
  canvas.addEventListener('pointerup', end);
  canvas.addEventListener('pointercancel', end);
}

// ---- reset, copy, start ---------------------------------------------------------------------

function reset() {
  setPlaying(false);
  Object.assign(state, defaults(SCHEMA));
  handles?.select(null);
  keyHandles?.select(null);
  refreshControls();
  url.flush(state);
  changed({ writeUrl: false });
}

function wireCopy(buttonId, textareaId, feedbackId) {
  document.getElementById(buttonId).addEventListener('click', () => {
    copyField(document.getElementById(textareaId), document.getElementById(feedbackId));
  });
}

async function main() {
  renderLegend();
  buildControls();
  document.getElementById('reset').addEventListener('click', reset);
  document.getElementById('play').addEventListener('click', () => setPlaying(!clock.playing));
  const timeSlider = document.getElementById('time');
  timeSlider.addEventListener('input', () => {
    setPlaying(false);
    setTime(Number(timeSlider.value));
  });
  wireCopy('copy-linear', 'out-linear', 'copied-linear');
  wireCopy('copy-bezier', 'out-bezier', 'copied-bezier');
  wireCopy('copy-keyframes', 'out-keyframes', 'copied-keyframes');
  onSpace(() => setPlaying(!clock.playing));

  const canvas = document.getElementById('stage');
  stage = setupCanvas(canvas, drawStage);
  plots = ['s', 'v', 'a'].map((w) => {
    const c = document.getElementById(`plot-${w}`);
    scrubbable(c, w);
    return setupCanvas(c, drawPlot(w));
  });
  const kc = document.getElementById('keys');
  keysCanvas = setupCanvas(kc, drawKeys);
  const mini = document.getElementById('mini');
  new ResizeObserver(() => {
    layoutMini();
    if (ib) {
      rebuildAnimations();
      loop.request();
    }
  }).observe(mini);
  layoutMini();
  const booted = await boot({ status, load });
  if (!booted) return;
  ib = booted.ib;
  handles = dragHandles(canvas, {
    handles: handleList,
    onAdd: addHandle,
    onMove: moveHandle,
    onNudge: nudgeHandle,
    onDelete: deleteHandle,
    onSelect: selectHandle,
    onHover: () => loop.request(),
    onDragEnd: () => url.flush(state),
  });
  keyHandles = dragHandles(kc, {
    handles: keyHandleList,
    onAdd: addKey,
    onMove: moveKey,
    onNudge: nudgeKey,
    onDelete: deleteKey,
    onSelect: () => keysCanvas.redraw(),
    onDragEnd: () => url.flush(state),
    hitRadius: 16,
  });
  window.__speed = {
    get state() { return JSON.parse(JSON.stringify(state)); },
    get model() { return model; },
    get playing() { return clock.playing; },
    get t() { return state.t; },
    play: () => setPlaying(true),
    pause: () => setPlaying(false),
    setTime: (t) => setTime(t),
    liveInstances: () => ib.liveInstances(),
    // Page x (CSS pixels) of the cursor on each plot, and the dot on the path.
    cursorXs: () => ['s', 'v', 'a'].map((w) => {
      const r = document.getElementById(`plot-${w}`).getBoundingClientRect();
      return plotInfo[w] ? r.left + plotInfo[w].cursorX : null;
    }),
    dot: () => {
      if (!dotScreen) return null;
      const r = canvas.getBoundingClientRect();
      return [r.left + dotScreen[0], r.top + dotScreen[1]];
    },
    toScreen: (p) => view.toScreen(p),
    // CSS pixels inside the key editor canvas of key i.
    keyScreen: (i) => {
      const r = keyRows()[i];
      return r && keysInfo ? keysInfo.toScreen(r[0], r[1]) : null;
    },
    previewGap,
    position: (t) => motion?.position(t) ?? null,
    flushUrl: () => url.flush(state),
    ib,
  };
  window.addEventListener('pagehide', () => {
    url.flush(state);
    disposeAll();
  });
  changed({ writeUrl: false });
}

main();
