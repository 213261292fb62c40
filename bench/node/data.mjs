// SPDX-License-Identifier: MIT
// Data sets and the independent references of the early topics' Node benches
// (bench/node/topics/curves, arclength, easing, quaternion, frames). This file mirrors
// bench/native/topics/ of the same names operation by operation, so both sides see
// bit-identical data (the PRNG is integer-exact; the transforms use only + - * / and sqrt,
// which IEEE 754 rounds the same way everywhere); each topic checks the sums against its
// native run.

export const EVAL_POINTS = 1_000_000;
export const LENGTH_CURVES = 1000;
export const QUERIES = 1_000_000;
const LENGTH_SEED = 12345;
export const QUERY_SEED = 777;

import { mulberry32 } from './common.mjs';

export { mulberry32 };

// Batch evaluation: 4-segment piecewise cubic Bezier, 13 control points.
export const EVAL_CONTROL = [
  [0, 0], [1, 2], [3, 3], [4, 1], [5, -1], [7, -1], [8, 1],
  [9, 3], [11, 2], [12, 0], [13, -2], [15, -1], [16, 1],
];
// Parameter(s) queries: one cubic segment with a large speed variation (no cusp).
export const PARAM_CUBIC = [[0, 0], [2, 20], [40, 25], [50, 0]];

export const isNearCusp = (i) => i % 10 === 9;

// Polar form of a cubic Bezier: de Casteljau with t1, t2, t3 at the three levels.
const lerp = (p, q, t) => [p[0] + (q[0] - p[0]) * t, p[1] + (q[1] - p[1]) * t];
function blossom(c, t1, t2, t3) {
  const a0 = lerp(c[0], c[1], t1), a1 = lerp(c[1], c[2], t1), a2 = lerp(c[2], c[3], t1);
  const b0 = lerp(a0, a1, t2), b1 = lerp(a1, a2, t2);
  return lerp(b0, b1, t3);
}

// Arc length: 1000 cubics ([[x,y] x 4]); every 10th is near-cusp (see bench/native/topics/arclength.cpp).
export function lengthSet() {
  const r = mulberry32(LENGTH_SEED);
  const out = [];
  for (let i = 0; i < LENGTH_CURVES; i++) {
    if (!isNearCusp(i)) {
      const c = [];
      for (let k = 0; k < 4; k++) {
        const x = 100 * r();
        const y = 100 * r();
        c.push([x, y]);
      }
      out.push(c);
    } else {
      const delta = Math.pow(10, -2 - 6 * r());
      let dx = 2 * r() - 1, dy = 2 * r() - 1;
      const dh = Math.sqrt(dx * dx + dy * dy);
      dx /= dh; dy /= dh;
      const scale = 10 + 90 * r();
      let cs = 2 * r() - 1, sn = 2 * r() - 1;
      const rh = Math.sqrt(cs * cs + sn * sn);
      cs /= rh; sn /= rh;
      const tx = 100 * r(), ty = 100 * r();
      let base = [[0, 0], [1, 1], [delta * dx, 1 + delta * dy], [1, 0]];
      // Every other one: the piece over [a, b] (a in [0, 0.4], b in [0.6, 1]), so that the
      // near-cusp sits at a random t instead of t = 1/2.
      if (Math.floor(i / 10) % 2 === 1) {
        const a = 0.4 * r(), b = 0.6 + 0.4 * r();
        base = [blossom(base, a, a, a), blossom(base, a, a, b), blossom(base, a, b, b), blossom(base, b, b, b)];
      }
      out.push(base.map(([x, y]) => [scale * (cs * x - sn * y) + tx, scale * (sn * x + cs * y) + ty]));
    }
  }
  return out;
}

// ---- independent reference arc length ----------------------------------------------------

export function gaussLegendre(n) {
  const x = new Float64Array(n), w = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    let z = Math.cos((Math.PI * (i + 0.75)) / (n + 0.5)), pp = 1;
    for (let it = 0; it < 100; it++) {
      let p1 = 1, p2 = 0;
      for (let j = 1; j <= n; j++) {
        const p3 = p2;
        p2 = p1;
        p1 = ((2 * j - 1) * z * p2 - (j - 1) * p3) / j;
      }
      pp = (n * (z * p1 - p2)) / (z * z - 1);
      const z1 = z;
      z = z1 - p1 / pp;
      if (Math.abs(z - z1) < 1e-16) break;
    }
    x[i] = z;
    w[i] = 2 / ((1 - z * z) * pp * pp);
  }
  return { x, w };
}
const GL20 = gaussLegendre(20);
const GL12 = gaussLegendre(12);

class Speed {
  constructor(c) {
    this.d0x = c[1][0] - c[0][0]; this.d0y = c[1][1] - c[0][1];
    this.d1x = c[2][0] - c[1][0]; this.d1y = c[2][1] - c[1][1];
    this.d2x = c[3][0] - c[2][0]; this.d2y = c[3][1] - c[2][1];
  }
  at(t) {
    const m = 1 - t, a = 3 * m * m, b = 6 * m * t, c = 3 * t * t;
    const x = a * this.d0x + b * this.d1x + c * this.d2x;
    const y = a * this.d0y + b * this.d1y + c * this.d2y;
    return Math.sqrt(x * x + y * y);
  }
  g(t) {
    const m = 1 - t, a = 3 * m * m, b = 6 * m * t, c = 3 * t * t;
    const x = a * this.d0x + b * this.d1x + c * this.d2x;
    const y = a * this.d0y + b * this.d1y + c * this.d2y;
    const ex = 6 * (m * (this.d1x - this.d0x) + t * (this.d2x - this.d1x));
    const ey = 6 * (m * (this.d1y - this.d0y) + t * (this.d2y - this.d1y));
    return x * ex + y * ey;
  }
}

function glPanel(f, a, b, g) {
  const h = 0.5 * (b - a), m = 0.5 * (a + b);
  let s = 0;
  for (let i = 0; i < g.x.length; i++) s += g.w[i] * f.at(m + h * g.x[i]);
  return s * h;
}

class Neumaier {
  s = 0; c = 0;
  add(v) {
    const t = this.s + v;
    if (Math.abs(this.s) >= Math.abs(v)) this.c += this.s - t + v;
    else this.c += v - t + this.s;
    this.s = t;
  }
  value() { return this.s + this.c; }
}

// Length over [0, 1]: split at the speed's extrema (roots of P'.P''), panels graded
// geometrically towards both ends of each piece (50 halvings), `sub` parts per panel,
// 20-point Gauss-Legendre on each. Same algorithm as referenceLength in
// bench/native/topics/arclength.cpp.
export function referenceLength(c, sub = 2) {
  const f = new Speed(c);
  const br = [0];
  const samples = 256;
  let ta = 0, ga = f.g(0);
  for (let k = 1; k <= samples; k++) {
    const tb = k / samples, gb = f.g(tb);
    if ((ga < 0 && gb > 0) || (ga > 0 && gb < 0)) {
      let lo = ta, hi = tb, glo = ga;
      for (let it = 0; it < 80; it++) {
        const mid = 0.5 * (lo + hi), gm = f.g(mid);
        if (gm < 0 === glo < 0) { lo = mid; glo = gm; } else hi = mid;
      }
      const root = 0.5 * (lo + hi);
      if (root > br[br.length - 1] && root < 1) br.push(root);
    }
    ta = tb; ga = gb;
  }
  br.push(1);
  const sum = new Neumaier();
  const addPanel = (a, b) => {
    const w = (b - a) / sub;
    for (let j = 0; j < sub; j++) sum.add(glPanel(f, a + j * w, j + 1 === sub ? b : a + (j + 1) * w, GL20));
  };
  for (let k = 0; k + 1 < br.length; k++) {
    const a = br[k], b = br[k + 1], m = 0.5 * (a + b);
    let hiL = m, hiR = m;
    for (let l = 1; l <= 50; l++) {
      const loL = a + (m - a) * 2 ** -l;
      addPanel(loL, hiL); hiL = loL;
      const loR = b - (b - m) * 2 ** -l;
      addPanel(hiR, loR); hiR = loR;
    }
    addPanel(a, hiL);
    addPanel(hiR, b);
  }
  return sum.value();
}

// s(t) from 0 for a smooth cubic: cumulative lengths at K equal panels plus one short
// 12-point panel. Returns a function t -> s.
export function referenceDistance(c, K = 4096) {
  const f = new Speed(c);
  const cum = new Float64Array(K + 1);
  const s = new Neumaier();
  for (let k = 0; k < K; k++) {
    s.add(glPanel(f, k / K, (k + 1) / K, GL20));
    cum[k + 1] = s.value();
  }
  return (t) => {
    let k = Math.floor(t * K);
    if (k >= K) k = K - 1;
    if (k < 0) k = 0;
    return cum[k] + glPanel(f, k / K, t, GL12);
  };
}

// ---- eases (mirrors bench/native/topics/easing.cpp) -------------------------------------

export const EASE_SAMPLES = 1_000_000;
const EASE_SEED = 4242;
export const ACCURACY_GRID = 50_000;

// 1M times, random in [0, 1).
export function easeTimes() {
  const r = mulberry32(EASE_SEED);
  const ts = new Float64Array(EASE_SAMPLES);
  for (let i = 0; i < EASE_SAMPLES; i++) ts[i] = r();
  return ts;
}

// Dense t for the accuracy check: an even grid plus t clustered geometrically at 0, 1/2, 1.
export function accuracyTimes() {
  const ts = [];
  for (let i = 0; i <= ACCURACY_GRID; i++) ts.push(i / ACCURACY_GRID);
  for (let k = 2; k <= 60; k++) {
    const h = 2 ** -k;
    ts.push(h, 1 - h, 0.5 - h, 0.5 + h);
  }
  return Float64Array.from(ts);
}

// Double-double arithmetic (error-free transformations, no FMA), the same operations as
// bench/native/topics/easing.cpp. Results go to H (high part) and L (low part) to avoid allocating pairs.
let H = 0, L = 0;
function twoSum(a, b) { const s = a + b, bb = s - a; H = s; L = (a - (s - bb)) + (b - bb); }
function quickTwoSum(a, b) { const s = a + b; H = s; L = b - (s - a); }
function twoProd(a, b) {
  const p = a * b;
  const ca = 134217729 * a, ah = ca - (ca - a), al = a - ah;
  const cb = 134217729 * b, bh = cb - (cb - b), bl = b - bh;
  H = p; L = ((ah * bh - p) + ah * bl + al * bh) + al * bl;
}
function ddAdd(xh, xl, yh, yl) {
  twoSum(xh, yh); const sh = H, sl = L;
  twoSum(xl, yl); const th = H, tl = L;
  quickTwoSum(sh, sl + th);
  quickTwoSum(H, L + tl);
}
function ddMulD(xh, xl, u) { twoProd(xh, u); quickTwoSum(H, L + xl * u); }
const pair = () => [H, L];
function coefficients(p1, p2) { // power basis of a 1D cubic Bezier 0, p1, p2, 1 (exact in DD)
  twoProd(3, p1); const c = pair();
  twoProd(3, p2); const t3 = pair(); twoProd(-6, p1); ddAdd(t3[0], t3[1], H, L); const b = pair();
  twoProd(3, p1); ddAdd(1, 0, H, L); const t1 = pair(); twoProd(-3, p2); ddAdd(t1[0], t1[1], H, L);
  return [H, L, b[0], b[1], c[0], c[1]];
}
function horner(k, u) {
  ddMulD(k[0], k[1], u); ddAdd(H, L, k[2], k[3]);
  ddMulD(H, L, u); ddAdd(H, L, k[4], k[5]);
  ddMulD(H, L, u);
}

// The independent reference for cubic-bezier(x1, y1, x2, y2) (see bench/native/topics/easing.cpp): bisection on
// x(u) = t over the doubles, the sign of x(u) - t decided in double-double, y interpolated
// between the bracketing u in double-double. Returns t -> y.
export function referenceCubicBezier(x1, y1, x2, y2) {
  const kx = coefficients(x1, x2), ky = coefficients(y1, y2);
  return (t) => {
    if (t <= 0) return 0;
    if (t >= 1) return 1;
    let lo = 0, hi = 1;
    for (let it = 0; it < 2000; it++) {
      const mid = lo + 0.5 * (hi - lo);
      if (mid <= lo || mid >= hi) break;
      horner(kx, mid); ddAdd(H, L, -t, 0);
      if (H < 0 || (H === 0 && L < 0)) lo = mid; else hi = mid;
    }
    horner(kx, lo); ddAdd(H, L, -t, 0); const dl = H + L;
    horner(kx, hi); ddAdd(H, L, -t, 0); const dh = H + L;
    const f = dh - dl > 0 ? -dl / (dh - dl) : 0;
    horner(ky, lo); const ylh = H, yll = L;
    horner(ky, hi); ddAdd(H, L, -ylh, -yll);
    ddMulD(H, L, f);
    ddAdd(ylh, yll, H, L);
    return H + L;
  };
}

// Closed form of cubic-bezier(1, 0, 0, 1), the reference's self-check on that curve.
export function hostileClosedForm(t) {
  const v = Math.cbrt((t - 0.5) / 4);
  return 0.5 + 1.5 * v - 2 * v * v * v;
}

// A CSS linear() easing string -> its control points [[input, output], ...], canonicalised as
// CSS Easing Level 2 says (missing first/last inputs 0 / 1, inputs made non-decreasing, runs
// of missing inputs spread evenly). Independent of the library.
export function parseCssLinear(css) {
  const m = /^\s*linear\((.*)\)\s*$/s.exec(css);
  if (!m) throw new Error(`not a linear() easing: ${css.slice(0, 60)}`);
  const pts = [];
  for (const entry of m[1].split(',')) {
    const tok = entry.trim().split(/\s+/);
    const out = Number(tok[0]);
    const pcts = tok.slice(1).map((p) => {
      if (!p.endsWith('%')) throw new Error(`bad linear() stop '${entry}'`);
      return Number(p.slice(0, -1)) / 100;
    });
    if (!Number.isFinite(out) || pcts.length > 2 || pcts.some((p) => !Number.isFinite(p))) throw new Error(`bad linear() stop '${entry}'`);
    if (pcts.length === 0) pts.push([undefined, out]);
    for (const p of pcts) pts.push([p, out]);
  }
  if (pts[0][0] === undefined) pts[0][0] = 0;
  if (pts[pts.length - 1][0] === undefined) pts[pts.length - 1][0] = 1;
  let maxIn = -Infinity;
  for (const p of pts) if (p[0] !== undefined) { if (p[0] < maxIn) p[0] = maxIn; maxIn = p[0]; }
  for (let i = 1; i < pts.length; i++) {
    if (pts[i][0] !== undefined) continue;
    let j = i;
    while (pts[j][0] === undefined) j++;
    const a = pts[i - 1][0], b = pts[j][0];
    for (let k = i; k < j; k++) pts[k][0] = a + ((b - a) * (k - i + 1)) / (j - i + 1);
    i = j;
  }
  return pts;
}

// Evaluates the canonical control points at x in [0, 1] (the last point whose input is <= x
// and the next one; equal inputs: the later point's output).
export function evalCssLinear(pts, x) {
  let lo = 0, hi = pts.length - 1;
  if (x <= pts[0][0]) return pts[0][1];
  if (x >= pts[hi][0]) return pts[hi][1];
  while (hi - lo > 1) { const m = (lo + hi) >> 1; if (pts[m][0] <= x) lo = m; else hi = m; }
  const [x0, y0] = pts[lo], [x1, y1] = pts[lo + 1];
  return x1 > x0 ? y0 + ((y1 - y0) * (x - x0)) / (x1 - x0) : y1;
}

// ---- orientation (mirrors bench/native/topics/quaternion.cpp and frames.cpp) ------------

export const SLERP_PAIRS = 1_000_000;
const SLERP_SEED = 5150;
export const FRAME_SAMPLES = 100_000; // frames at FRAME_SAMPLES + 1 even u (three: segments)
const FRAME_SEED = 2024;
const FRAME_POINTS = 16;

// A random unit quaternion [x, y, z, w] into q at offset o: uniform in [-1, 1]^4, rejected
// outside the unit ball and inside radius 1e-2, normalised (the same operations as
// bench/native/topics/quaternion.cpp).
function randomUnitQuat(r, q, o) {
  for (;;) {
    const x = 2 * r() - 1;
    const y = 2 * r() - 1;
    const z = 2 * r() - 1;
    const w = 2 * r() - 1;
    const s = x * x + y * y + z * z + w * w;
    if (s > 1 || s < 1e-4) continue;
    const h = Math.sqrt(s);
    q[o] = x / h; q[o + 1] = y / h; q[o + 2] = z / h; q[o + 3] = w / h;
    return;
  }
}

// 1M pairs: per pair q1, then q2, then u in [0, 1), from one PRNG. Flat [x, y, z, w] arrays.
export function slerpSet() {
  const r = mulberry32(SLERP_SEED);
  const q1s = new Float64Array(4 * SLERP_PAIRS), q2s = new Float64Array(4 * SLERP_PAIRS);
  const us = new Float64Array(SLERP_PAIRS);
  for (let i = 0; i < SLERP_PAIRS; i++) {
    randomUnitQuat(r, q1s, 4 * i);
    randomUnitQuat(r, q2s, 4 * i);
    us[i] = r();
  }
  return { q1s, q2s, us };
}

// 16 points of a 3D path for the frames ([[x, y, z], ...]): a loose helix (radius 10, 4 points per
// turn, rising 3 per point), every coordinate jittered by up to +-3.
export function framePoints() {
  const r = mulberry32(FRAME_SEED);
  const c = [1, 0, -1, 0], sn = [0, 1, 0, -1];
  const p = [];
  for (let i = 0; i < FRAME_POINTS; i++) {
    const jx = 6 * r() - 3;
    const jy = 6 * r() - 3;
    const jz = 6 * r() - 3;
    p.push([10 * c[i % 4] + jx, 10 * sn[i % 4] + jy, 3 * i + jz]);
  }
  return p;
}
