// SPDX-License-Identifier: MIT
// curves/pointu.js: what the Curves page's teaching extras compute (no drawing, no DOM): the
// curve at a chosen u with its first and second derivatives, a curvature comb, the de
// Casteljau construction of the segment holding u, and the family's basis (blending)
// functions. tests/node/curves-extras.test.mjs checks them against independent values.

export const COMB_PER_SEGMENT = 24;
export const BASIS_SAMPLES = 241;

// The family as a function of (points, tangents) with the state's options, for the basis.
export function familyMaker(ib, state) {
  const closed = state.closed;
  switch (state.f) {
    case 'hermite': return (p, t) => ib.hermite(p, t, { closed });
    case 'cardinal': return (p) => ib.cardinal(p, { tension: state.tension, closed });
    case 'catmullRom': return (p) => ib.catmullRom(p, { alpha: 0, closed });
    case 'kochanekBartels': return (p) => ib.kochanekBartels(p, { tension: state.T, continuity: state.C, bias: state.B, closed });
    case 'naturalCubic': return (p) => ib.naturalCubic(p, { closed });
    case 'bezier': return (p) => ib.bezier(p, { closed });
    default: return (p) => ib.bspline(p, { degree: state.degree, clamped: state.clamped, closed });
  }
}

// The parameter of the slider position a in [0, 1].
export const paramOf = (curve, a) => curve.domain[0] + (curve.domain[1] - curve.domain[0]) * a;

// Position, P'(u), P''(u) and the curvature |x'y'' - y'x''| / |P'|^3 at u.
export function pointAt(curve, u) {
  const p = curve.point(u);
  const d1 = curve.derivative(u, 1);
  const d2 = curve.derivative(u, 2);
  const speed = Math.hypot(d1[0], d1[1]);
  const cross = d1[0] * d2[1] - d1[1] * d2[0];
  return { u, p, d1, d2, curvature: speed > 0 ? Math.abs(cross) / speed ** 3 : 0 };
}

// Teeth of the curvature comb: at COMB_PER_SEGMENT steps of u per segment, from the curve
// point along the normal away from the centre of curvature, scale * curvature long.
// Returns { base, tip, curvature } (flat x, y arrays and one curvature per tooth).
export function curvatureComb(curve, scale) {
  const breaks = Array.from(curve.breakpoints());
  const us = [];
  for (let i = 0; i + 1 < breaks.length; i++) {
    for (let k = 0; k < COMB_PER_SEGMENT; k++) us.push(breaks[i] + ((breaks[i + 1] - breaks[i]) * k) / COMB_PER_SEGMENT);
  }
  us.push(breaks[breaks.length - 1]);
  const at = Float64Array.from(us);
  const base = curve.points(at);
  const d1 = curve.derivatives(at, 1);
  const d2 = curve.derivatives(at, 2);
  const n = us.length;
  const tip = new Float64Array(2 * n);
  const curvature = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    const vx = d1[2 * i], vy = d1[2 * i + 1];
    const speed = Math.hypot(vx, vy);
    const cross = vx * d2[2 * i + 1] - vy * d2[2 * i];
    const kappa = speed > 0 ? cross / speed ** 3 : 0;  // signed: the centre lies along the left normal when > 0
    curvature[i] = Math.abs(kappa);
    // The left normal (-vy, vx) / speed points to the centre when kappa > 0: go the other way.
    const len = speed > 0 ? (-scale * kappa) / speed : 0;
    tip[2 * i] = base[2 * i] - vy * len;
    tip[2 * i + 1] = base[2 * i + 1] + vx * len;
  }
  return { us: at, base, tip, curvature };
}

// De Casteljau at the local parameter t of the segment holding u, on that segment's Bezier
// control points (for the Bezier family its own control points, for the others their Bezier
// form): levels[0] the control polygon, each next level the points (1 - t) a + t b of the
// previous, the last a single point, the curve at u.
export function deCasteljau(curve, u) {
  const seg = curve.segmentAt(u);
  const t = curve.localParameter(u, seg);
  const levels = [curve.segment(seg).bezier.map((q) => [q[0], q[1]])];
  while (levels[levels.length - 1].length > 1) {
    const prev = levels[levels.length - 1];
    const next = [];
    for (let i = 0; i + 1 < prev.length; i++) next.push([(1 - t) * prev[i][0] + t * prev[i + 1][0], (1 - t) * prev[i][1] + t * prev[i + 1][1]]);
    levels.push(next);
  }
  return { segment: seg, t, levels };
}

// The basis functions w_i(u) with P(u) = sum_i w_i(u) P_i (and, for Hermite, + sum_i h_i(u) T_i):
// every family here is linear in its control points for a fixed parameterization, so w_i is
// the x coordinate of the same family's curve through the one-hot points (x = 1 at point i,
// 0 elsewhere), built with the same options. Catmull-Rom with alpha > 0 spaces its knots by
// the points' distances, so its weights depend on the points: it is shown with the uniform
// knots of alpha = 0 (uniform: true in the result). make(points, tangents) builds the family.
export function basisFunctions(make, count, { domain, hermite = false, uniform = false }) {
  const us = new Float64Array(BASIS_SAMPLES);
  for (let j = 0; j < BASIS_SAMPLES; j++) us[j] = domain[0] + ((domain[1] - domain[0]) * j) / (BASIS_SAMPLES - 1);
  const zeros = Array.from({ length: count }, () => [0, 0]);
  const weights = (points, tangents) => {
    const c = make(points, tangents);
    try {
      const xy = c.points(us);
      return Float64Array.from({ length: BASIS_SAMPLES }, (_, j) => xy[2 * j]);
    } finally {
      c.dispose();
    }
  };
  const oneHot = (i) => zeros.map((z, k) => (k === i ? [1, 0] : z));
  const points = Array.from({ length: count }, (_, i) => weights(oneHot(i), hermite ? zeros : undefined));
  const tangents = hermite ? Array.from({ length: count }, (_, i) => weights(zeros, oneHot(i))) : null;
  return { us, points, tangents, uniform };
}
