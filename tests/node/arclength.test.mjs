// SPDX-License-Identifier: MIT
// Arc length through the package: lengths against closed forms, the table's round trips.
import assert from 'node:assert/strict';
import { describe, test } from 'node:test';
import { ib, checkNoLeaks, close, disposing, norm, sub, range } from './helpers.mjs';

checkNoLeaks();

// y = x^2 on [0, 1] as a cubic Bezier; its length is sqrt(5)/2 + asinh(2)/4.
const parabola = () => ib.bezier([[0, 0], [1 / 3, 0], [2 / 3, 1 / 3], [1, 1]]);
const parabolaLength = Math.sqrt(5) / 2 + Math.asinh(2) / 4;
const wiggly = () => ib.catmullRom([[0, 0], [1, 3], [2, -1], [4, 2], [5, 0], [7, 4]]);

describe('length', () => {
  test('straight cubic with uneven speed', () => {
    disposing(ib.bezier([[0, 0], [2, 0], [2.5, 0], [3, 0]]), (c) => {
      close(c.length(), 3, 1e-12, 'length');
      close(c.length(0, 0.5), c.point(0.5)[0], 1e-12, 'partial length');
    });
    disposing(ib.bezier([[0, 0, 0], [1, 2, 2], [2, 4, 4], [3, 6, 6]]), (c) => close(c.length(), 9, 1e-12, '3D length'));
  });

  test('parabola against the closed form', () => {
    disposing(parabola(), (c) => {
      close(c.length(), parabolaLength, 1e-12, 'length');
      const x = 0.6;
      close(c.length(0, x), (x * Math.sqrt(1 + 4 * x * x)) / 2 + Math.asinh(2 * x) / 4, 1e-12, 'length to 0.6');
      close(c.length({ tolerance: 1e-6 }), parabolaLength, 1e-6 * parabolaLength, 'looser tolerance');
    });
  });

  test('signed, additive, measured', () => {
    disposing(wiggly(), (c) => {
      const total = c.length();
      close(c.length(0, 2.3) + c.length(2.3, 5), total, 1e-9, 'additive');
      close(c.length(3, 1), -c.length(1, 3), 1e-12, 'signed');
      assert.equal(c.length(2, 2), 0);
      const m = c.measure();
      close(m.length, total, 1e-9, 'measure');
      assert.ok(m.panels >= c.segments && Number.isInteger(m.panels));
      assert.ok(m.errorEstimate >= 0 && m.errorEstimate < 1e-8, `errorEstimate ${m.errorEstimate}`);
      assert.deepEqual(Object.keys(c.measure(1, 2, { tolerance: 1e-6 })).sort(), ['errorEstimate', 'length', 'panels']);
    });
  });
});

describe('ArcLengthTable', () => {
  for (const method of ['adaptive', 'forward']) {
    test(`${method}: round trips |distance(parameter(s)) - s| <= tolerance`, () => {
      disposing(wiggly(), (c) => {
        disposing(c.arcLength({ method, samples: 64 }), (t) => {
          assert.equal(t.method, method);
          assert.equal(t.dim, 2);
          close(t.length, c.length(), 1e-9, 'length');
          assert.ok(t.tolerance > 0 && t.tolerance <= 1e-9 * t.length);
          for (const s of range(101, 0, t.length)) {
            const u = t.parameter(s);
            assert.ok(Math.abs(t.distance(u) - s) <= t.tolerance, `s = ${s}: ${t.distance(u)}`);
            close(t.distance(u), c.length(0, u), 1e-8, 'distance is the exact length');
          }
          // the O(1) pieces cover most of a smooth curve; every answer above met the tolerance
          assert.ok(t.certifiedShare >= 0.9 && t.certifiedShare <= 1, `certifiedShare ${t.certifiedShare}`);
          close(t.parameter(0), 0, 1e-12, 'start');
          close(t.parameter(t.length), c.domain[1], 1e-9, 'end');
          close(t.parameterAtFraction(0.5), t.parameter(t.length / 2), 1e-12, 'fraction');
        });
      });
    });
  }

  test('parameters() equals parameter(); pointAt = point(parameter)', () => {
    disposing(parabola(), (c) => {
      disposing(c.arcLength(), (t) => {
      const ss = new Float64Array(range(50, 0, t.length));
      const us = t.parameters(ss);
      assert.ok(us instanceof Float64Array && us.length === ss.length);
      ss.forEach((s, i) => assert.equal(us[i], t.parameter(s)));
      close(t.parameters(Array.from(ss)), us, 0, 'number[]');
      close(t.pointAt(0.7), c.point(t.parameter(0.7)), 1e-15, 'pointAt');
      close(t.pointAtFraction(1), [1, 1], 1e-12, 'pointAtFraction(1)');
      // The parabola's point at arc length s has x solving the closed form.
      const [x] = t.pointAt(1);
      close((x * Math.sqrt(1 + 4 * x * x)) / 2 + Math.asinh(2 * x) / 4, 1, 1e-9, 'closed form at s = 1');
      });
    });
  });

  test('spacedPoints are equally spaced along the curve', () => {
    disposing(wiggly(), (c) => {
      disposing(c.arcLength(), (t) => {
      const n = 21;
      const us = t.spacedParameters(n);
      const pts = t.spacedPoints(n);
      assert.equal(pts.length, n * 2);
      close(pts, c.points(us), 1e-12, 'spacedPoints = points(spacedParameters)');
      close(us[0], 0, 0, 'first');
      close(us[n - 1], c.domain[1], 1e-12, 'last');
      const step = t.length / (n - 1);
      for (let i = 1; i < n; i++) close(c.length(us[i - 1], us[i]), step, 1e-8, `gap ${i}`);
      // Chords are never longer than the arcs.
      for (let i = 1; i < n; i++) {
        const chord = norm(sub([pts[2 * i], pts[2 * i + 1]], [pts[2 * i - 2], pts[2 * i - 1]]));
        assert.ok(chord <= step + 1e-9 && chord > 0, `chord ${i}: ${chord} vs ${step}`);
      }
      });
    });
  });

  test('entries() are monotone and span the curve', () => {
    disposing(wiggly(), (c) => {
      for (const [method, samples] of [['adaptive', 256], ['forward', 40]]) {
        disposing(c.arcLength({ method, samples }), (t) => {
        const { u, s } = t.entries();
        assert.equal(u.length, s.length);
        if (method === 'forward') assert.equal(u.length, samples + 1);
        assert.equal(u[0], 0);
        assert.equal(s[0], 0);
        close(u.at(-1), c.domain[1], 1e-12, 'last u');
        for (let i = 1; i < u.length; i++) {
          assert.ok(u[i] > u[i - 1], `u not increasing at ${i}`);
          assert.ok(s[i] >= s[i - 1], `s not monotone at ${i}`);
        }
        // Adaptive entries are exact; forward entries are chord sums, a little short.
        if (method === 'adaptive') close(s.at(-1), t.length, 1e-9, 'last s');
        else assert.ok(s.at(-1) <= t.length && s.at(-1) > 0.99 * t.length);
        // interpolate() is the table's own estimate: at the entries it returns them.
        for (let i = 0; i < u.length; i += 7) close(t.interpolate(u[i]), s[i], 1e-12, `interpolate(u[${i}])`);
        close(t.interpolate(1.5), t.distance(1.5), (method === 'adaptive' ? 1e-4 : 1e-2) * t.length, 'interpolate ~ distance');
        });
      }
    });
  });

  test('the table keeps its own curve', () => {
    const c = parabola();
    disposing(c.arcLength({ tolerance: 1e-8 }), (t) => {
      c.dispose();
      close(t.pointAtFraction(1), [1, 1], 1e-12, 'after curve.dispose()');
      close(t.length, parabolaLength, 1e-7, 'length');
    });
  });

  test('3D table', () => {
    disposing(ib.catmullRom([[0, 0, 0], [1, 1, 1], [2, 0, 2], [3, 1, 0]]), (c) => {
      disposing(c.arcLength(), (t) => {
      assert.equal(t.dim, 3);
      assert.equal(t.pointAt(t.length / 2).length, 3);
      assert.equal(t.spacedPoints(5).length, 15);
      });
    });
  });
});
