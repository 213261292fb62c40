// SPDX-License-Identifier: MIT
// curves/schema.js: the Curves page's families, texts, colours, default points and URL schema.
import { field } from '../kit/urlstate.js';
import { WORLD } from '../kit/units.js';

export const MAX_POINTS = 60;

export const FAMILIES = [
  { value: 'catmullRom', label: 'Catmull-Rom' },
  { value: 'cardinal', label: 'Cardinal' },
  { value: 'kochanekBartels', label: 'Kochanek-Bartels (TCB)' },
  { value: 'hermite', label: 'Hermite (tangent handles)' },
  { value: 'naturalCubic', label: 'Natural cubic' },
  { value: 'bezier', label: 'Bezier (piecewise cubic)' },
  { value: 'bspline', label: 'B-spline' },
];

export const ABOUT = {
  catmullRom:
    'Interpolating, local control. Barry-Goldman form with knot spacing |ΔP|^α: 0 uniform, ' +
    '0.5 centripetal (no cusps), 1 chordal. Each segment is mapped to one unit of u, so for ' +
    'α > 0 the joints are G1: same direction, different speed.',
  cardinal:
    'Interpolating, local control. Tangent (1 − tension)/2 · (P[i+1] − P[i−1]); tension 0 is ' +
    'the uniform Catmull-Rom spline, 1 gives zero tangents. Joints are C1.',
  kochanekBartels:
    'Interpolating, local control. Tension tightens or slackens the curve at the keys, ' +
    'continuity ≠ 0 gives different incoming and outgoing tangents (corners), bias shifts ' +
    'the overshoot towards the next or the previous key.',
  hermite:
    'Interpolating, local control, tangents given by you: drag the square handle of a point ' +
    '(it sits at P + T/3). New points get a Catmull-Rom tangent; Delete on a selected ' +
    'handle resets it. One tangent per point makes the joints C1.',
  naturalCubic:
    'Interpolating, global control (Fig. 30b): one tridiagonal solve for all the tangents ' +
    'makes every joint C2, with zero curvature at the ends (periodic when closed). Moving ' +
    'one point moves the whole curve a little.',
  bezier:
    'Approximating: the curve passes through every third point (filled) and is pulled ' +
    'towards the others (hollow). 3n + 1 points make n segments (3n when closed). Joints ' +
    'are C0 unless the handles on either side line up (G1) or mirror each other (C1).',
  bspline:
    'Approximating, local control. Degree k joins its segments with C(k−1) continuity; ' +
    'clamped knots make the curve start and end at the end points, closed makes it periodic.',
};

export const CONTINUITY = [
  { key: 'none', label: 'gap', color: '#c2413b' },
  { key: 'C0', label: 'C0 position', color: '#d97a26' },
  { key: 'G1', label: 'G1 direction', color: '#a88a12' },
  { key: 'C1', label: 'C1 velocity', color: '#3f6fc1' },
  { key: 'C2', label: 'C2 acceleration', color: '#2f8a57' },
];
export const CONT_COLOR = Object.fromEntries(CONTINUITY.map((c) => [c.key, c.color]));

export const COLORS = {
  curve: '#1d2430',
  polygon: '#a3abb6',
  point: '#ffffff',
  pointStroke: '#1d2430',
  selected: '#2b6f75',
  tangent: '#b8612c',
  compare: '#c2413b',
  dotU: '#8a63c9',
  dotS: '#2b8a8f',
  grid: '#e9e7e0',
};

export const DEFAULT_POINTS = [
  [18, 72], [38, 26], [66, 18], [82, 52], [98, 84], [128, 80], [143, 34],
];

export const inWorld = (p) => p[0] >= WORLD[0] && p[0] <= WORLD[2] && p[1] >= WORLD[1] && p[1] <= WORLD[3];

export function pointsField(def) {
  const base = field.points(def, { minCount: 0, maxCount: MAX_POINTS, digits: 2 });
  return { ...base, parse: (s) => { const v = base.parse(s); return v && v.every(inWorld) ? v : undefined; } };
}

export const SCHEMA = {
  f: field.choice('catmullRom', FAMILIES.map((f) => f.value)),
  p: pointsField(DEFAULT_POINTS),
  t: field.points([], { minCount: 0, maxCount: MAX_POINTS, lo: -1000, hi: 1000, digits: 2 }),
  tension: field.number(0, { min: -1, max: 1 }),
  alpha: field.number(0.5, { min: 0, max: 1 }),
  T: field.number(0, { min: -1, max: 1 }),
  C: field.number(0, { min: -1, max: 1 }),
  B: field.number(0, { min: -1, max: 1 }),
  degree: field.number(3, { min: 1, max: 7, integer: true }),
  clamped: field.boolean(true),
  closed: field.boolean(false),
  n: field.number(13, { min: 2, max: 60, integer: true }),
  du: field.boolean(true),
  ds: field.boolean(true),
  method: field.choice('adaptive', ['adaptive', 'forward']),
  samples: field.number(20, { min: 1, max: 256, integer: true }),
  // A second curve drawn dashed for comparison (Figs. 28, 30): another family through the
  // same points (vs), and/or the curve before the last move of one point (was: i, x, y).
  vs: field.choice('none', ['none', ...FAMILIES.filter((f) => f.value !== 'hermite').map((f) => f.value)]),
  // The teaching extras at a point (curves/extras.js): u as a share of the domain, tangent and
  // acceleration vectors, curvature comb and its scale, de Casteljau, basis functions.
  at: field.number(0.35, { min: 0, max: 1, digits: 3 }),
  tv: field.boolean(false),
  comb: field.boolean(false),
  cs: field.number(300, { min: 20, max: 2000, step: 10 }),
  dc: field.boolean(false),
  basis: field.boolean(false),
  was: field.tuples([], { arity: 3, minCount: 0, maxCount: 1, digits: 2,
    ranges: [[0, MAX_POINTS - 1], [WORLD[0], WORLD[2]], [WORLD[1], WORLD[3]]],
    check: (rows) => rows.every((r) => Number.isInteger(r[0])) }),
};
