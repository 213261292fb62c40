// SPDX-License-Identifier: MIT
// Curves through the package, as a user calls them: the same behaviour as the C++ suite.
import assert from 'node:assert/strict';
import { describe, test } from 'node:test';
import { ib, checkNoLeaks, close, disposing, lerp, range } from './helpers.mjs';

checkNoLeaks();

const P2 = [[0, 0], [1, 2], [3, 3], [4, 1], [6, 2]];
const P3 = [[0, 0, 0], [1, 2, 1], [3, 3, -1], [4, 1, 0.5], [6, 2, 2]];
const T2 = [[1, 0], [1, 1], [0, 1], [1, -1], [1, 0]];

// Every interpolating family, open and closed where supported.
const interpolating = {
  hermite: (p, o) => ib.hermite(p, p.map((q) => q.map((v) => v * 0.5 + 1)), o),
  'cardinal tension 0.3': (p, o) => ib.cardinal(p, { tension: 0.3, ...o }),
  'catmullRom uniform': (p, o) => ib.catmullRom(p, { alpha: 0, ...o }),
  'catmullRom centripetal': (p, o) => ib.catmullRom(p, o),
  'catmullRom chordal': (p, o) => ib.catmullRom(p, { alpha: 1, ...o }),
  kochanekBartels: (p, o) => ib.kochanekBartels(p, { tension: 0.2, continuity: -0.3, bias: 0.4, ...o }),
  naturalCubic: (p, o) => ib.naturalCubic(p, o),
};

describe('interpolation at the knots', () => {
  for (const [name, make] of Object.entries(interpolating)) {
    for (const [pts, closed] of [[P2, false], [P3, false], [P2, true]]) {
      test(`${name} ${pts[0].length}D${closed ? ' closed' : ''}`, () => {
        disposing(make(pts, { closed }), (c) => {
          assert.equal(c.dim, pts[0].length);
          assert.equal(c.degree, 3);
          assert.equal(c.closed, closed);
          assert.equal(c.segments, closed ? pts.length : pts.length - 1);
          assert.deepEqual(c.domain, [0, c.segments]);
          close(c.breakpoints(), range(c.segments + 1, 0, c.segments), 1e-15, 'breakpoints');
          pts.forEach((p, i) => close(c.point(i), p, 1e-12, `point(${i})`));
          if (closed) close(c.point(c.segments), pts[0], 1e-12, 'closing point');
        });
      });
    }
  }

  test('hermite takes the given tangents', () => {
    disposing(ib.hermite(P2, T2), (c) => {
      T2.forEach((t, i) => close(c.derivative(i), t, 1e-12, `derivative(${i})`));
    });
  });
});

describe('approximating families', () => {
  test('bezier: segment ends at every third control point', () => {
    const cp = [[0, 0], [1, 2], [2, 2], [3, 0], [4, -2], [5, -1], [6, 0]];
    disposing(ib.bezier(cp), (c) => {
      assert.equal(c.segments, 2);
      close(c.point(0), cp[0], 1e-15, 'start');
      close(c.point(1), cp[3], 1e-15, 'joint');
      close(c.point(2), cp[6], 1e-15, 'end');
      // End tangents: 3 (P1 - P0), 3 (P6 - P5).
      close(c.derivative(0), [3, 6], 1e-12, 'start tangent');
      close(c.derivative(2), [3, 3], 1e-12, 'end tangent');
      assert.deepEqual(c.segment(1).bezier, cp.slice(3, 7));
    });
  });

  test('closed bezier: 3n control points, back to the first', () => {
    const cp = [[0, 0], [1, 1], [2, 1], [3, 0], [2, -1], [1, -1]];
    disposing(ib.bezier(cp, { closed: true }), (c) => {
      assert.equal(c.segments, 2);
      close(c.point(2), cp[0], 1e-15, 'closing point');
    });
  });

  for (const degree of [1, 2, 3, 4]) {
    test(`clamped B-spline degree ${degree} interpolates its end points`, () => {
      disposing(ib.bspline(P3, { degree }), (c) => {
        assert.equal(c.degree, degree);
        assert.equal(c.segments, P3.length - degree);
        close(c.point(c.domain[0]), P3[0], 1e-12, 'start');
        close(c.point(c.domain[1]), P3.at(-1), 1e-12, 'end');
      });
    });
  }

  test('B-spline with user knots keeps the knot values as parameter', () => {
    const knots = [0, 0, 0, 0, 0.5, 2, 2, 2, 2];
    disposing(ib.bspline(P2, { knots }), (c) => {
      assert.deepEqual(c.domain, [0, 2]);
      close(c.breakpoints(), [0, 0.5, 2], 0, 'breakpoints');
      close(c.point(0), P2[0], 1e-12, 'start');
      close(c.point(2), P2.at(-1), 1e-12, 'end');
    });
  });

  test('B-spline equals the sum of basis functions times control points', () => {
    const knots = ib.uniformKnots(P2.length, 3, true);
    assert.equal(knots.length, P2.length + 4);
    disposing(ib.bspline(P2), (c) => {
      for (const u of [0, 0.3, 1, 1.7, 2]) {
        const expected = [0, 0];
        let sum = 0;
        P2.forEach((p, i) => {
          const b = ib.bsplineBasis(knots, 3, i, u);
          sum += b;
          expected[0] += b * p[0];
          expected[1] += b * p[1];
        });
        close(sum, 1, 1e-12, `partition of unity at ${u}`);
        close(c.point(u), expected, 1e-12, `point(${u})`);
      }
    });
  });

  test('unclamped and closed B-splines', () => {
    disposing(ib.bspline(P2, { clamped: false }), (c) => {
      assert.equal(c.segments, P2.length - 3);
      // A uniform cubic starts at (P0 + 4 P1 + P2) / 6.
      close(c.point(0), [0, 1, 2].map(() => 0).slice(0, 2).map((_, k) => (P2[0][k] + 4 * P2[1][k] + P2[2][k]) / 6), 1e-12, 'start');
    });
    disposing(ib.bspline(P2, { closed: true }), (c) => {
      assert.equal(c.segments, P2.length);
      close(c.point(0), c.point(c.segments), 1e-12, 'periodic');
    });
  });
});

describe('evaluation', () => {
  const makers = {
    ...interpolating,
    bezier: (p) => ib.bezier([...p, p[1], p[0]]),  // 7 points, 2 segments
    bspline: (p) => ib.bspline(p, { degree: 3 }),
  };

  for (const [name, make] of Object.entries(makers)) {
    test(`${name}: derivatives match finite differences`, () => {
      disposing(make(P3, {}), (c) => {
        const h = 1e-5;
        // Inside the segments: at a joint the one-sided derivatives may differ.
        const breaks = c.breakpoints();
        const us = [];
        for (let i = 0; i < c.segments; i++) for (const t of [0.1, 0.37, 0.9]) us.push(breaks[i] + t * (breaks[i + 1] - breaks[i]));
        for (const u of us) {
          const fd1 = c.point(u).map((_, k) => (c.point(u + h)[k] - c.point(u - h)[k]) / (2 * h));
          const fd2 = c.point(u).map((p, k) => (c.point(u + h)[k] - 2 * p + c.point(u - h)[k]) / (h * h));
          const fd3 = c.derivative(u, 2).map((_, k) => (c.derivative(u + h, 2)[k] - c.derivative(u - h, 2)[k]) / (2 * h));
          close(c.derivative(u), fd1, 1e-6 * (1 + Math.max(...fd1.map(Math.abs))), `P'(${u})`);
          close(c.derivative(u, 2), fd2, 1e-3 * (1 + Math.max(...fd2.map(Math.abs))), `P''(${u})`);
          close(c.derivative(u, 3), fd3, 1e-5 * (1 + Math.max(...fd3.map(Math.abs))), `P'''(${u})`);
          close(c.derivative(u, 0), c.point(u), 0, 'order 0');
          close(c.derivative(u, 4), [0, 0, 0], 0, 'order above the degree');
        }
      });
    });

    test(`${name}: points()/derivatives() equal point()/derivative()`, () => {
      disposing(make(P2, {}), (c) => {
        const us = new Float64Array(range(33, ...c.domain));
        const pts = c.points(us);
        const d2 = c.derivatives(us, 2);
        assert.ok(pts instanceof Float64Array && d2 instanceof Float64Array);
        assert.equal(pts.length, us.length * 2);
        us.forEach((u, i) => {
          close(pts.subarray(2 * i, 2 * i + 2), c.point(u), 0, `points[${i}]`);
          close(d2.subarray(2 * i, 2 * i + 2), c.derivative(u, 2), 0, `derivatives[${i}]`);
        });
        close(c.points(Array.from(us)), pts, 0, 'number[] input');
        assert.equal(c.points([]).length, 0);
      });
    });

    test(`${name}: segment() Bezier and power forms agree with the curve`, () => {
      disposing(make(P3, {}), (c) => {
        const breaks = c.breakpoints();
        for (let i = 0; i < c.segments; i++) {
          const { bezier, power } = c.segment(i);
          assert.equal(bezier.length, c.degree + 1);
          assert.equal(power.length, c.degree + 1);
          for (const t of [0, 0.25, 0.6, 1]) {
            const u = breaks[i] + t * (breaks[i + 1] - breaks[i]);
            const fromPower = [0, 1, 2].map((k) => power.reduceRight((acc, coef) => acc * t + coef[k], 0));
            let ctrl = bezier;  // de Casteljau
            while (ctrl.length > 1) ctrl = ctrl.slice(1).map((q, j) => lerp(ctrl[j], q, t));
            close(fromPower, c.point(u), 1e-12, `power ${i} at ${t}`);
            close(ctrl[0], c.point(u), 1e-12, `bezier ${i} at ${t}`);
          }
        }
      });
    });
  }

  test('segmentAt and localParameter', () => {
    disposing(ib.catmullRom(P2), (c) => {
      assert.equal(c.segmentAt(0), 0);
      assert.equal(c.segmentAt(2.5), 2);
      assert.equal(c.segmentAt(c.segments), c.segments - 1);
      close(c.localParameter(2.25, 2), 0.25, 1e-15, 'local t');
    });
  });

  test('curvature of a parabola and of a straight line', () => {
    // y = x^2 on [0, 1] as a cubic Bezier (degree-elevated quadratic).
    disposing(ib.bezier([[0, 0], [1 / 3, 0], [2 / 3, 1 / 3], [1, 1]]), (c) => {
      for (const x of [0, 0.3, 0.8, 1]) {
        close(c.point(x), [x, x * x], 1e-14, `point(${x})`);
        close(c.curvature(x), 2 / (1 + 4 * x * x) ** 1.5, 1e-12, `curvature(${x})`);
      }
    });
    disposing(ib.bezier([[0, 0], [1, 1], [2, 2], [3, 3]]), (c) => assert.equal(c.curvature(0.5), 0));
    // Degenerate: all control points equal, P' = 0 -> 0 rather than NaN.
    disposing(ib.bezier([[1, 1], [1, 1], [1, 1], [1, 1]]), (c) => assert.equal(c.curvature(0.5), 0));
  });
});

describe('continuity', () => {
  const classes = (c) => c.continuity().map((k) => k.continuity);

  test('natural cubic is C2 everywhere, closed too', () => {
    disposing(ib.naturalCubic(P2), (c) => {
      assert.deepEqual(c.continuity().map((k) => k.u), [1, 2, 3]);
      assert.deepEqual(classes(c), ['C2', 'C2', 'C2']);
    });
    disposing(ib.naturalCubic(P2, { closed: true }), (c) => {
      assert.deepEqual(classes(c), Array(P2.length).fill('C2'));
      assert.equal(c.continuity().at(-1).u, c.domain[1]);
    });
  });

  test('uniform Catmull-Rom is C1, uniform cubic B-spline C2', () => {
    disposing(ib.catmullRom(P2, { alpha: 0 }), (c) => assert.deepEqual(classes(c), ['C1', 'C1', 'C1']));
    disposing(ib.bspline(P2, { clamped: false, degree: 3 }), (c) => assert.deepEqual(classes(c), ['C2']));
  });

  test('Bezier joints: mirrored handles C1, collinear unequal G1, a corner C0', () => {
    const make = (handle) => ib.bezier([[0, 0], [1, 1], [2, 1], [3, 0], handle, [5, 1], [6, 0]]);
    disposing(make([4, -1]), (c) => assert.deepEqual(classes(c), ['C1']));
    disposing(make([5, -2]), (c) => assert.deepEqual(classes(c), ['G1']));
    disposing(make([4, 1]), (c) => assert.deepEqual(classes(c), ['C0']));
  });

  test('Kochanek-Bartels with continuity != 0 breaks the tangent', () => {
    disposing(ib.kochanekBartels(P2, { continuity: 0.8 }), (c) => assert.deepEqual(classes(c), ['C0', 'C0', 'C0']));
  });

  test('a triple knot in a cubic B-spline leaves C0', () => {
    disposing(ib.bspline(P2.concat([[7, 0], [8, 3]]), { knots: [0, 0, 0, 0, 1, 1, 1, 2, 2, 2, 2] }), (c) => {
      assert.deepEqual(c.continuity().map((k) => [k.u, k.continuity]), [[1, 'C0']]);
    });
  });
});

describe('input forms', () => {
  test('flat Float64Array and flat number[] with dim equal the array form', () => {
    const flat2 = new Float64Array(P2.flat());
    const flat3 = new Float64Array(P3.flat());
    const us = new Float64Array(range(17, 0, 4));
    const ref2 = disposing(ib.catmullRom(P2), (c) => c.points(us));
    const ref3 = disposing(ib.catmullRom(P3), (c) => c.points(us));
    close(disposing(ib.catmullRom(flat2, { dim: 2 }), (c) => c.points(us)), ref2, 0, 'Float64Array 2D');
    close(disposing(ib.catmullRom(P2.flat(), { dim: 2 }), (c) => c.points(us)), ref2, 0, 'number[] 2D');
    close(disposing(ib.catmullRom(flat3, { dim: 3 }), (c) => c.points(us)), ref3, 0, 'Float64Array 3D');
    close(disposing(ib.catmullRom(P2, { dim: 2 }), (c) => c.points(us)), ref2, 0, 'dim agreeing with arrays');
    const t = disposing(ib.hermite(flat2, new Float64Array(T2.flat()), { dim: 2 }), (c) => c.points(us));
    close(t, disposing(ib.hermite(P2, T2), (c) => c.points(us)), 0, 'hermite flat');
    const points32 = P2.map((p) => new Float64Array(p));
    close(disposing(ib.catmullRom(points32), (c) => c.points(us)), ref2, 0, 'typed array per point');
  });

  test('inputs are not modified and results are fresh copies', () => {
    const pts = P3.map((p) => [...p]);
    const flat = new Float64Array(P2.flat());
    const knots = [0, 0, 0, 0, 0.5, 2, 2, 2, 2];
    const us = new Float64Array(range(9, 0, 2));
    const snapshot = [structuredClone(pts), flat.slice(), [...knots], us.slice()];
    disposing(ib.catmullRom(pts), (c) => c.points(us));
    disposing(ib.bspline(flat, { dim: 2, knots }), (c) => {
      const a = c.points(us);
      assert.equal(a.buffer.byteLength, a.byteLength, 'not a view of the WASM heap');
      a.fill(42);
      assert.notEqual(c.points(us)[0], 42);
      const b = c.breakpoints();
      b[0] = 99;
      assert.equal(c.breakpoints()[0], 0);
      c.point(0)[0] = 99;
      assert.equal(c.point(0)[0], 0);
    });
    assert.deepEqual([pts, flat, knots, us], snapshot);
  });

  test('batch calls write into a given out array', () => {
    disposing(ib.catmullRom(P3), (c) => {
      const us = new Float64Array([0, 0.5, 2, 4]);
      const out = new Float64Array(14).fill(-1);
      assert.equal(c.points(us, out), out);
      close(out.subarray(0, 12), c.points(us), 0, 'points into out');
      assert.equal(out[12], -1, 'past n * dim untouched');
      assert.equal(c.derivatives(us, 2, out), out);
      close(out.subarray(0, 12), c.derivatives(us, 2), 0, 'derivatives into out');
      disposing(c.arcLength(), (t) => {
        const ss = [0, 1, 2];
        const o = new Float64Array(3);
        assert.equal(t.parameters(ss, o), o);
        close(o, t.parameters(ss), 0, 'parameters into out');
      });
      assert.throws(() => c.points(us, new Float64Array(11)), { name: 'RangeError', message: 'Curve.points: out holds 11 numbers, needs 12' });
      assert.throws(() => c.points(us, [0, 0]), { name: 'TypeError', message: /^Curve.points: out must be a Float64Array/ });
    });
  });

  test('results stay valid after the WASM memory grows', () => {
    disposing(ib.catmullRom(P2), (c) => {
      const small = c.points([0, 1, 2]);
      const copy = small.slice();
      c.points(new Float64Array(2_000_000).fill(1));  // forces the heap to grow
      assert.deepEqual(small, copy);
    });
  });
});
