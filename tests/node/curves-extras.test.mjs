// SPDX-License-Identifier: MIT
// The Curves page's teaching extras (web/curves/pointu.js) against independent values: the
// basis functions sum to 1 (partition of unity) and rebuild the curve, the Bezier ones are
// Bernstein polynomials and the clamped B-spline ones Cox-de Boor's; the de Casteljau point is
// curve.point(u); the comb's teeth are scale x curvature long, curvature from finite
// differences of the curve's points, normal to the curve and away from the centre.
import assert from 'node:assert/strict';
import { describe, test } from 'node:test';
import { ib } from './helpers.mjs';
import { basisFunctions, curvatureComb, deCasteljau, familyMaker, pointAt, BASIS_SAMPLES } from '../../web/curves/pointu.js';

const PTS = [[18, 72], [38, 26], [66, 18], [82, 52], [98, 84], [128, 80], [143, 34]];
const TANGENTS = PTS.map((_, i) => [30 * Math.cos(i), 25 * Math.sin(2 * i)]);
const base = { tension: 0.3, alpha: 0, T: 0.2, C: -0.4, B: 0.5, degree: 3, clamped: true, closed: false };
const STATES = [
  { f: 'catmullRom' }, { f: 'catmullRom', closed: true }, { f: 'cardinal' }, { f: 'kochanekBartels' },
  { f: 'kochanekBartels', closed: true }, { f: 'hermite' }, { f: 'naturalCubic' }, { f: 'naturalCubic', closed: true },
  { f: 'bezier' }, { f: 'bspline' }, { f: 'bspline', degree: 2, clamped: false }, { f: 'bspline', degree: 5 },
  { f: 'bspline', degree: 3, closed: true },
].map((s) => ({ ...base, ...s }));
const name = (s) => `${s.f}${s.closed ? ' closed' : ''}${s.f === 'bspline' ? ` degree ${s.degree}${s.clamped ? ' clamped' : ''}` : ''}`;

function withCurve(s, fn) {
  const make = familyMaker(ib, s);
  const c = make(PTS, s.f === 'hermite' ? TANGENTS : undefined);
  try {
    return fn(c, make);
  } finally {
    c.dispose();
  }
}

describe('basis functions', () => {
  for (const s of STATES) {
    test(`${name(s)}: sum to 1 and rebuild the curve`, () => withCurve(s, (c, make) => {
      const b = basisFunctions(make, PTS.length, { domain: c.domain, hermite: s.f === 'hermite' });
      assert.equal(b.points.length, PTS.length);
      const curve = c.points(b.us);
      for (let j = 0; j < BASIS_SAMPLES; j++) {
        const sum = b.points.reduce((a, w) => a + w[j], 0);
        assert.ok(Math.abs(sum - 1) < 1e-9, `sum ${sum} at u = ${b.us[j]}`);
        for (const axis of [0, 1]) {
          let v = b.points.reduce((a, w, i) => a + w[j] * PTS[i][axis], 0);
          if (b.tangents) v += b.tangents.reduce((a, w, i) => a + w[j] * TANGENTS[i][axis], 0);
          assert.ok(Math.abs(v - curve[2 * j + axis]) < 1e-9 * 160, `rebuilt ${v}, curve ${curve[2 * j + axis]}`);
        }
      }
    }));
  }

  test('Bezier: the weights are the Bernstein polynomials of each segment', () => withCurve({ ...base, f: 'bezier' }, (c, make) => {
    const b = basisFunctions(make, PTS.length, { domain: c.domain });
    const bern = [(t) => (1 - t) ** 3, (t) => 3 * t * (1 - t) ** 2, (t) => 3 * t * t * (1 - t), (t) => t ** 3];
    for (let j = 0; j < BASIS_SAMPLES; j++) {
      const u = b.us[j];
      const k = Math.min(1, Math.floor(u));
      const t = u - k;
      for (let i = 0; i < PTS.length; i++) {
        let want = 0;
        for (const seg of [0, 1]) if (seg === k && i >= 3 * seg && i <= 3 * seg + 3) want += bern[i - 3 * seg](t);
        assert.ok(Math.abs(b.points[i][j] - want) < 1e-12, `w${i}(${u}) = ${b.points[i][j]}, Bernstein ${want}`);
      }
    }
  }));

  test('clamped B-spline: the weights are Cox-de Boor on the open uniform knots', () => {
    for (const p of [1, 2, 3, 4]) {
      withCurve({ ...base, f: 'bspline', degree: p }, (c, make) => {
        const n = PTS.length;
        assert.deepEqual([...c.domain], [0, n - p]);
        const knots = [...Array(p + 1).fill(0), ...Array.from({ length: n - p - 1 }, (_, i) => i + 1), ...Array(p + 1).fill(n - p)];
        const N = (i, q, u) => {
          if (q === 0) return (knots[i] <= u && u < knots[i + 1]) || (u === knots[knots.length - 1] && knots[i] < u && u === knots[i + 1]) ? 1 : 0;
          const a = knots[i + q] > knots[i] ? ((u - knots[i]) / (knots[i + q] - knots[i])) * N(i, q - 1, u) : 0;
          const d = knots[i + q + 1] > knots[i + 1] ? ((knots[i + q + 1] - u) / (knots[i + q + 1] - knots[i + 1])) * N(i + 1, q - 1, u) : 0;
          return a + d;
        };
        const b = basisFunctions(make, n, { domain: c.domain });
        for (let j = 0; j < BASIS_SAMPLES; j += 3) {
          for (let i = 0; i < n; i++) {
            const want = N(i, p, b.us[j]);
            assert.ok(Math.abs(b.points[i][j] - want) < 1e-9, `degree ${p}: N${i}(${b.us[j]}) = ${want}, page ${b.points[i][j]}`);
          }
        }
      });
    }
  });
});

describe('de Casteljau and the point at u', () => {
  for (const s of STATES) {
    test(`${name(s)}: the last level is curve.point(u); the vectors are the curve's`, () => withCurve(s, (c) => {
      for (const a of [0, 0.13, 0.5, 0.77, 1]) {
        const u = c.domain[0] + a * (c.domain[1] - c.domain[0]);
        const dc = deCasteljau(c, u);
        assert.deepEqual(dc.levels.map((l) => l.length), Array.from({ length: c.degree + 1 }, (_, k) => c.degree + 1 - k));
        const [p] = dc.levels[c.degree];
        const want = c.point(u);
        assert.ok(Math.hypot(p[0] - want[0], p[1] - want[1]) < 1e-9 * 160, `${p} vs ${want}`);
        const at = pointAt(c, u);
        assert.ok(Math.abs(at.curvature - c.curvature(u)) <= 1e-9 * Math.max(1, c.curvature(u)));
      }
      if (s.f === 'bezier') assert.deepEqual(deCasteljau(c, 0.4).levels[0], PTS.slice(0, 4));
    }));
  }
});

describe('curvature comb', () => {
  for (const s of [STATES[0], STATES[6], STATES[8], STATES[9]]) {
    test(`${name(s)}: teeth are scale x curvature long, normal, away from the centre`, () => withCurve(s, (c) => {
      const scale = 250;
      const comb = curvatureComb(c, scale);
      const h = 1e-4;
      const breaks = Array.from(c.breakpoints());
      let checked = 0;
      for (let i = 0; i < comb.us.length; i++) {
        const u = comb.us[i];
        // inside a segment, so that the central differences see one polynomial
        if (breaks.some((b) => Math.abs(u - b) < 2 * h)) continue;
        const [a, m, b] = [u - h, u, u + h].map((x) => c.point(x));
        const d1 = [(b[0] - a[0]) / (2 * h), (b[1] - a[1]) / (2 * h)];
        const d2 = [(b[0] - 2 * m[0] + a[0]) / (h * h), (b[1] - 2 * m[1] + a[1]) / (h * h)];
        const kappa = Math.abs(d1[0] * d2[1] - d1[1] * d2[0]) / Math.hypot(...d1) ** 3;
        const tooth = [comb.tip[2 * i] - comb.base[2 * i], comb.tip[2 * i + 1] - comb.base[2 * i + 1]];
        const len = Math.hypot(...tooth);
        assert.ok(Math.abs(len - scale * kappa) <= 1e-4 * Math.max(1, scale * kappa), `tooth ${len}, scale x curvature ${scale * kappa}`);
        if (len > 1e-6) {
          assert.ok(Math.abs(tooth[0] * d1[0] + tooth[1] * d1[1]) <= 1e-6 * len * Math.hypot(...d1), 'normal to the curve');
          // the chord midpoint of a short arc lies on the centre's side
          const inward = [(a[0] + b[0]) / 2 - m[0], (a[1] + b[1]) / 2 - m[1]];
          if (Math.hypot(...inward) > 1e-9) assert.ok(tooth[0] * inward[0] + tooth[1] * inward[1] < 0, 'away from the centre');
        }
        checked++;
      }
      assert.ok(checked > 20);
    }));
  }
});
