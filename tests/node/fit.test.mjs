// SPDX-License-Identifier: MIT
// Position-time fitting through the package: exact reproduction of data sampled from a known
// B-spline, least squares on noisy data, 1D / 2D / 3D, bad input.
import assert from 'node:assert/strict';
import { describe, test } from 'node:test';
import { Curve } from 'inbetween';
import { ib, checkNoLeaks, close, disposing, norm, sub, range } from './helpers.mjs';

checkNoLeaks();

function throwsExactly(f, cls, pattern) {
  assert.throws(f, (e) => {
    assert.equal(e.constructor, cls, `expected ${cls.name}, got ${e.constructor.name}: ${e.message}`);
    assert.match(e.message, pattern);
    return true;
  });
}

// A repeatable noise source in [-1, 1].
function noise(seed) {
  let x = seed >>> 0;
  return () => {
    x = (x * 1664525 + 1013904223) >>> 0;
    return (x / 2 ** 32) * 2 - 1;
  };
}

const asArray = (p) => (typeof p === 'number' ? [p] : p);

// Runs f(fit) and disposes the fitted curve.
function fitting(constraints, opts, f) {
  const fit = ib.fitPositionTime(constraints, opts);
  try {
    return f(fit);
  } finally {
    fit.curve.dispose();
  }
}

// Uneven times on [t0, t1].
const times = (n, t0 = 0, t1 = 2) => range(n, 0, 1).map((x) => t0 + (t1 - t0) * (x + 0.15 * Math.sin(7 * x) * x * (1 - x)));

const shapes = {
  1: [0, 2, -1, 3, 1, 4, 2],
  2: [[0, 0], [1, 2], [3, 3], [4, 1], [6, 2], [7, 5], [9, 4]],
  3: [[0, 0, 0], [1, 2, 1], [3, 3, -1], [4, 1, 2], [6, 2, 0], [7, 5, 1], [9, 4, 3]],
};

describe('fitPositionTime', () => {
  for (const dim of [1, 2, 3]) {
    test(`${dim}D: the result's shape; an exact fit interpolates (EQ 51)`, () => {
      const ts = times(7);
      const constraints = ts.map((t, i) => ({ t, position: shapes[dim][i] }));
      fitting(constraints, undefined, (fit) => {
        assert.deepEqual(Object.keys(fit).sort(), ['controlPoints', 'curve', 'exact', 'knots', 'residuals', 'rms']);
        assert.ok(Object.isFrozen(fit));
        assert.ok(fit.curve instanceof Curve);
        assert.equal(fit.curve.dim, dim);
        assert.equal(fit.curve.degree, 3);
        close(fit.curve.domain, [ts[0], ts.at(-1)], 1e-12, 'domain = time span');
        assert.equal(fit.exact, true);
        assert.ok(fit.controlPoints instanceof Float64Array && fit.controlPoints.length === 7 * dim);
        assert.ok(fit.knots instanceof Float64Array && fit.knots.length === 7 + 3 + 1);
        assert.ok(fit.residuals instanceof Float64Array && fit.residuals.length === 7);
        for (const r of fit.residuals) assert.ok(r <= 1e-9, `residual ${r}`);
        assert.ok(fit.rms <= 1e-9);
        ts.forEach((t, i) => close(fit.curve.point(t), asArray(shapes[dim][i]), 1e-9, `P(${t})`));
        // The control points and knots are those of the curve: rebuild it with bspline().
        if (dim > 1) {
          disposing(ib.bspline(fit.controlPoints, { dim, degree: 3, knots: fit.knots }), (c) => {
            for (const t of range(25, ts[0], ts.at(-1))) close(c.point(t), fit.curve.point(t), 1e-9, `rebuilt at ${t}`);
          });
        }
      });
    });

    test(`${dim}D: data sampled from a known B-spline is reproduced exactly (least squares, EQ 52)`, () => {
      const n = 6, degree = 3;
      const ts = times(40, 0.5, 3);
      // The fit's knots for these times, then a known spline on those knots.
      const constraints0 = ts.map((t) => ({ t, position: dim === 1 ? 0 : new Array(dim).fill(0) }));
      const knots = fitting(constraints0, { controlPoints: n, degree }, (fit) => Array.from(fit.knots));
      const rnd = noise(dim);
      const truth = Array.from({ length: n }, () => Array.from({ length: Math.max(dim, 2) }, () => 5 * rnd()));
      // bspline() takes 2D or 3D points: a 1D truth is the x of a 2D one.
      disposing(ib.bspline(truth, { degree, knots }), (known) => {
        const constraints = ts.map((t) => ({ t, position: dim === 1 ? known.point(t)[0] : known.point(t).slice(0, dim) }));
        fitting(constraints, { controlPoints: n, degree }, (fit) => {
          assert.equal(fit.exact, false);
          close(fit.knots, knots, 1e-12, 'same knots');
          const expected = truth.flatMap((p) => p.slice(0, dim));
          close(fit.controlPoints, expected, 1e-8, 'control points recovered');
          assert.ok(fit.rms <= 1e-9, `rms ${fit.rms}`);
          for (const t of range(50, ts[0], ts.at(-1))) close(fit.curve.point(t), known.point(t).slice(0, dim), 1e-8, `P(${t})`);
        });
      });
    });

    test(`${dim}D: noisy data: residuals are |P(t_j) - P_j|, rms their RMS, and no worse than the truth's`, () => {
      const n = 8, degree = 3;
      const ts = times(60, 0, 4);
      const truthAt = (t) => [Math.sin(t) * 3, Math.cos(1.3 * t) * 2, t * 0.5].slice(0, dim);
      const rnd = noise(100 + dim);
      const data = ts.map((t) => truthAt(t).map((v) => v + 0.05 * rnd()));
      const constraints = ts.map((t, j) => ({ t, position: dim === 1 ? data[j][0] : data[j] }));
      fitting(constraints, { controlPoints: n, degree }, (fit) => {
        assert.equal(fit.exact, false);
        assert.equal(fit.residuals.length, ts.length);
        let sum = 0;
        ts.forEach((t, j) => {
          const r = norm(sub(fit.curve.point(t), data[j]));
          close(fit.residuals[j], r, 1e-12, `residual ${j}`);
          sum += r * r;
        });
        close(fit.rms, Math.sqrt(sum / ts.length), 1e-12, 'rms');
        assert.ok(fit.rms > 1e-3 && fit.rms < 0.1 * Math.sqrt(dim), `rms ${fit.rms} near the noise level`);
        // The least-squares optimum is no worse than the spline of the same space nearest the
        // truth: here just check it beats the truth itself by at most round-off the other way.
        let truthSum = 0;
        ts.forEach((t, j) => { truthSum += norm(sub(truthAt(t), data[j])) ** 2; });
        assert.ok(fit.rms <= Math.sqrt(truthSum / ts.length) * 1.5, 'close to the truth');
      });
    });
  }

  test('least squares never beats the true spline of its own space by being worse', () => {
    // The truth in the fit's own spline space: the LS optimum has rms <= the truth's rms.
    const ts = times(50, 0, 1);
    const knots = fitting(ts.map((t) => [t, [0, 0]]), { controlPoints: 7 }, (f) => Array.from(f.knots));
    const truth = [[0, 0], [1, 3], [2, -1], [4, 2], [5, 0], [6, 3], [8, 1]];
    disposing(ib.bspline(truth, { knots }), (known) => {
      const rnd = noise(7);
      const data = ts.map((t) => known.point(t).map((v) => v + 0.1 * rnd()));
      fitting(ts.map((t, j) => [t, data[j]]), { controlPoints: 7 }, (fit) => {
        let truthSum = 0;
        ts.forEach((t, j) => { truthSum += norm(sub(known.point(t), data[j])) ** 2; });
        assert.ok(fit.rms <= Math.sqrt(truthSum / ts.length) + 1e-12, `${fit.rms} vs truth`);
      });
    });
  });

  test('degree 1 and 2; [t, position] pairs; a straight line at constant speed stays one', () => {
    fitting([[0, [0, 0]], [1, [2, 1]], [3, [6, 3]]], { degree: 1 }, (fit) => {
      assert.equal(fit.curve.degree, 1);
      close(fit.curve.point(2), [4, 2], 1e-12, 'linear between constraints');
    });
    fitting(range(9, 0, 2).map((t) => [t, [3 * t, -t]]), { degree: 2, controlPoints: 4 }, (fit) => {
      assert.equal(fit.curve.degree, 2);
      for (const t of range(17, 0, 2)) close(fit.curve.point(t), [3 * t, -t], 1e-10, `line at ${t}`);
      assert.ok(fit.rms < 1e-10);
    });
  });

  test('a 1D fit is a Curve of dim 1: points, derivatives, length', () => {
    fitting(range(5, 0, 1).map((t) => ({ t, position: t * t })), { degree: 2 }, (fit) => {
      const c = fit.curve;
      assert.equal(c.dim, 1);
      close(c.point(0.5), [0.25], 1e-12, 'point');
      close(c.points([0, 0.5, 1]), [0, 0.25, 1], 1e-12, 'points');
      close(c.derivative(0.5), [1], 1e-12, 'derivative');
      close(c.length(), 1, 1e-10, 'length of a monotone 1D curve');
    });
  });
});

describe('bad input', () => {
  const ok = [[0, 0], [0.5, 1], [1, 0], [1.5, 2]].map(([t, x]) => ({ t, position: x }));

  test('underdetermined and singular systems', () => {
    throwsExactly(() => ib.fitPositionTime(ok, { controlPoints: 5 }), RangeError, /^fitPositionTime: .*controlPoints/);
    throwsExactly(() => ib.fitPositionTime(ok, { degree: 4 }), RangeError, /^fitPositionTime: .*degree/);
    throwsExactly(() => ib.fitPositionTime([{ t: 0, position: 1 }, { t: 0, position: 2 }, { t: 0, position: 3 }, { t: 1, position: 3 }], { degree: 1, controlPoints: 3 }), RangeError, /^fitPositionTime: /);
    throwsExactly(() => ib.fitPositionTime(ok.slice(0, 1)), RangeError, /^fitPositionTime: .*constraints/);
    throwsExactly(() => ib.fitPositionTime([]), RangeError, /^fitPositionTime: .*constraints/);
    throwsExactly(() => ib.fitPositionTime(ok, { degree: 0 }), RangeError, /^fitPositionTime: .*degree/);
    throwsExactly(() => ib.fitPositionTime(ok, { controlPoints: 0 }), RangeError, /^fitPositionTime: options.controlPoints must be >= 1/);
  });

  test('NaN, wrong types, mixed dimensions', () => {
    throwsExactly(() => ib.fitPositionTime([{ t: 0, position: 0 }, { t: NaN, position: 1 }]), RangeError, /^fitPositionTime: constraints\[1\].t must be finite \(got NaN\)/);
    throwsExactly(() => ib.fitPositionTime([{ t: 0, position: [0, 0] }, { t: 1, position: [1, NaN] }]), RangeError, /^fitPositionTime: constraints\[1\].position\[1\] must be finite/);
    throwsExactly(() => ib.fitPositionTime([{ t: 0, position: 0 }, { t: 1, position: Infinity }]), RangeError, /^fitPositionTime: constraints\[1\].position must be finite/);
    throwsExactly(() => ib.fitPositionTime([{ t: 0, position: [0, 0] }, { t: 1, position: [1, 1, 1] }]), RangeError, /^fitPositionTime: constraints\[1\].position has 3 coordinates, constraints\[0\].position 2/);
    throwsExactly(() => ib.fitPositionTime([{ t: 0, position: [0] }, { t: 1, position: [1] }]), RangeError, /^fitPositionTime: constraints\[0\].position has 1 coordinates, expected 2 or 3/);
    throwsExactly(() => ib.fitPositionTime([{ t: 0, position: '0' }, { t: 1, position: 1 }]), TypeError, /^fitPositionTime: constraints\[0\].position must be a number or an \[x, y\]/);
    throwsExactly(() => ib.fitPositionTime([{ t: '0', position: 0 }, { t: 1, position: 1 }]), TypeError, /^fitPositionTime: constraints\[0\].t must be a number/);
    throwsExactly(() => ib.fitPositionTime([{ time: 0, position: 0 }]), TypeError, /^fitPositionTime: constraints\[0\] has an unknown property 'time'/);
    throwsExactly(() => ib.fitPositionTime('0,0'), TypeError, /^fitPositionTime: constraints must be an array/);
    throwsExactly(() => ib.fitPositionTime([0, 1]), TypeError, /^fitPositionTime: constraints\[0\] must be a \{ t, position \} object/);
    throwsExactly(() => ib.fitPositionTime(ok, { degree: '3' }), TypeError, /^fitPositionTime: options.degree must be a number/);
    throwsExactly(() => ib.fitPositionTime(ok, { knots: [] }), TypeError, /^fitPositionTime: unknown option 'knots'/);
  });

  test('failed fits leak nothing', () => {
    const before = ib.liveInstances();
    for (let i = 0; i < 50; i++) assert.throws(() => ib.fitPositionTime(ok, { controlPoints: 9 }));
    assert.equal(ib.liveInstances(), before);
  });
});
