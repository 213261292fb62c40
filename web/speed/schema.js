// SPDX-License-Identifier: MIT
// speed/schema.js: the Speed page's constants, URL schema and presets.
import { load } from 'inbetween';
import { WORLD } from '../kit/units.js';
import { field } from '../kit/urlstate.js';

// ---- constants ----------------------------------------------------------------------

export const MAX_POINTS = 40;
export const MAX_KEYS = 24;
export const PLOT_SAMPLES = 321;

export const PATH_FAMILIES = [
  { value: 'catmullRom', label: 'Catmull-Rom (centripetal)' },
  { value: 'naturalCubic', label: 'Natural cubic' },
  { value: 'bspline', label: 'B-spline (cubic)' },
  { value: 'bezier', label: 'Bezier (piecewise cubic)' },
  { value: 'polyline', label: 'Polyline (B-spline degree 1)' },
];

export const EASES = [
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

export const ABOUT = {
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
export const PENNER_NAMES = await load().then((lib) => lib.pennerNames(), () => []);

export const COLORS = {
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
  cmp: '#8a8f98',
};

export const DEFAULT_POINTS = [[18, 74], [40, 26], [76, 22], [92, 60], [120, 82], [144, 40]];
export const DEFAULT_PINS = [[0, 18, 74], [0.2, 38, 30], [0.45, 84, 30], [0.75, 110, 80], [1, 144, 40]];
export const DEFAULT_DKEYS = [[0, 0], [0.25, 0.1], [0.5, 0.5], [0.75, 0.9], [1, 1]];
export const DEFAULT_VKEYS = [[0, 0], [0.2, 1.4], [0.6, 1.4], [1, 0]];
export const TOLERANCES = ['0.01', '0.003', '0.001', '0.0003', '0.0001'];

export const inWorld = (p) => p[0] >= WORLD[0] && p[0] <= WORLD[2] && p[1] >= WORLD[1] && p[1] <= WORLD[3];
export const increasing = (rows) => rows.every((r, i) => i === 0 || r[0] > rows[i - 1][0]);

export function pointsField(def) {
  const base = field.points(def, { minCount: 0, maxCount: MAX_POINTS, digits: 2 });
  return { ...base, parse: (s) => { const v = base.parse(s); return v && v.every(inWorld) ? v : undefined; } };
}

// The gallery of built-in eases (and the "compare with" choices): each entry's settings.
export const GALLERY = [
  { id: 'sine', label: 'sine (EQ 44)', set: { e: 'sine' } },
  { id: 'sineConstant', label: 'sine-constant-sine', set: { e: 'sineConstant', k1: 0.25, k2: 0.75 } },
  { id: 'constAccel', label: 'constant acceleration', set: { e: 'constAccel', t1: 0.25, t2: 0.75 } },
  { id: 'ease', label: 'CSS ease', set: { e: 'cubicBezier', x1: 0.25, y1: 0.1, x2: 0.25, y2: 1 } },
  { id: 'ease-in', label: 'CSS ease-in', set: { e: 'cubicBezier', x1: 0.42, y1: 0, x2: 1, y2: 1 } },
  { id: 'ease-out', label: 'CSS ease-out', set: { e: 'cubicBezier', x1: 0, y1: 0, x2: 0.58, y2: 1 } },
  { id: 'ease-in-out', label: 'CSS ease-in-out', set: { e: 'cubicBezier', x1: 0.42, y1: 0, x2: 0.58, y2: 1 } },
  { id: 'steps', label: 'steps(4, end)', set: { e: 'steps', n: 4, jump: 'end' } },
  { id: 'spring', label: 'spring (motion.dev)', set: { e: 'spring', sm: 'perceptual', sd: 0.8, sb: 0.25 } },
  ...PENNER_NAMES.map((pn) => ({ id: pn, label: pn, set: { e: 'penner', pn } })),
];

export const SCHEMA = {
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
  cmp: field.choice('none', ['none', ...GALLERY.map((g) => g.id)]),
};

// Presets: every family has some; each sets the family and its parameters.
export const PRESETS = {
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
