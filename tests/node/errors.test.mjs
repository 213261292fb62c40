// SPDX-License-Identifier: MIT
// Bad input: RangeError for bad values, TypeError for wrong types, Error after dispose; the
// message names the function and the argument. A failed call leaks nothing.
import assert from 'node:assert/strict';
import { describe, test } from 'node:test';
import { ib, checkNoLeaks, disposing } from './helpers.mjs';

checkNoLeaks();

const P = [[0, 0], [1, 2], [3, 3], [4, 1]];

// assert.throws with the class and a message pattern, and that the class is exact
// (a RangeError is not reported as a plain Error or the other way round).
function throwsExactly(f, cls, pattern) {
  assert.throws(f, (e) => {
    assert.equal(e.constructor, cls, `expected ${cls.name}, got ${e.constructor.name}: ${e.message}`);
    assert.match(e.message, pattern);
    return true;
  });
}

describe('bad points', () => {
  test('NaN and Infinity', () => {
    throwsExactly(() => ib.catmullRom([[0, 0], [1, NaN], [2, 0]]), RangeError, /^catmullRom: points\[1\]\[1\] must be finite \(got NaN\)/);
    throwsExactly(() => ib.cardinal([[0, 0], [Infinity, 1]]), RangeError, /^cardinal: points\[1\]\[0\] must be finite/);
    throwsExactly(() => ib.bezier(new Float64Array([0, 0, 1, 1, 2, -Infinity, 3, 0]), { dim: 2 }), RangeError, /^bezier: controlPoints\[5\] \(point 2\) must be finite/);
    throwsExactly(() => ib.hermite(P, [[1, 0], [1, 0], [NaN, 0], [1, 0]]), RangeError, /^hermite: tangents\[2\]\[0\]/);
  });

  test('too few points', () => {
    throwsExactly(() => ib.catmullRom([[0, 0]]), RangeError, /^catmullRom: points needs at least 2 points \(got 1\)/);
    throwsExactly(() => ib.naturalCubic([]), RangeError, /^naturalCubic: points needs at least/);
    throwsExactly(() => ib.bezier([[0, 0], [1, 1], [2, 0]]), RangeError, /^bezier: controlPoints needs at least 4 points \(got 3\)/);
    throwsExactly(() => ib.bezier([[0, 0], [1, 1], [2, 0], [3, 1], [4, 0]]), RangeError, /^bezier: controlPoints must number 3n \+ 1 \(got 5\)/);
    throwsExactly(() => ib.bezier([[0, 0], [1, 1], [2, 0], [3, 1]], { closed: true }), RangeError, /^bezier: controlPoints of a closed curve must number 3n/);
  });

  test('mixed dimensions and bad dim', () => {
    throwsExactly(() => ib.catmullRom([[0, 0], [1, 1], [2, 2], [3, 3, 3]]), RangeError, /^catmullRom: points\[3\] has 3 coordinates, expected 2$/);
    throwsExactly(() => ib.catmullRom([[0], [1]]), RangeError, /^catmullRom: points\[0\] has 1 coordinates, expected 2 or 3/);
    throwsExactly(() => ib.catmullRom(P, { dim: 3 }), RangeError, /^catmullRom: points\[0\] has 2 coordinates, expected 3/);
    throwsExactly(() => ib.catmullRom(new Float64Array(6), { dim: 4 }), RangeError, /^catmullRom: options.dim must be 2 or 3 \(got 4\)/);
    throwsExactly(() => ib.catmullRom(new Float64Array(7), { dim: 2 }), RangeError, /^catmullRom: points has 7 numbers, not a multiple of dim = 2/);
    throwsExactly(() => ib.catmullRom(new Float64Array(6)), TypeError, /^catmullRom: points is a flat array of numbers: pass options.dim/);
  });

  test('mismatched tangents', () => {
    throwsExactly(() => ib.hermite(P, [[1, 0], [1, 0]]), RangeError, /^hermite: tangents must have one tangent per point \(got 2 for 4 points\)/);
    throwsExactly(() => ib.hermite(P, P.map(() => [1, 0, 0])), RangeError, /^hermite: tangents\[0\] has 3 coordinates, expected 2/);
  });

  test('wrong types', () => {
    throwsExactly(() => ib.catmullRom('0,0,1,1'), TypeError, /^catmullRom: points must be an array .* \(got string "0,0,1,1"\)/);
    throwsExactly(() => ib.catmullRom([[0, 0], '1,1']), TypeError, /^catmullRom: points\[1\] must be an \[x, y\] or \[x, y, z\] array \(got string/);
    throwsExactly(() => ib.catmullRom([[0, 0], [1, '1']]), TypeError, /^catmullRom: points\[1\]\[1\] must be a number \(got string "1"\)/);
    throwsExactly(() => ib.catmullRom(null), TypeError, /^catmullRom: points must be .* \(got null\)/);
    throwsExactly(() => ib.catmullRom(P, 'closed'), TypeError, /^catmullRom: options must be an object/);
    throwsExactly(() => ib.catmullRom(P, { closed: 'yes' }), TypeError, /^catmullRom: options.closed must be a boolean/);
    throwsExactly(() => ib.cardinal(P, { tension: '0.5' }), TypeError, /^cardinal: options.tension must be a number \(got string "0.5"\)/);
    throwsExactly(() => ib.cardinal(P, { tenson: 0.5 }), TypeError, /^cardinal: unknown option 'tenson'/);
  });
});

describe('bad options', () => {
  test('B-spline degree and knots', () => {
    throwsExactly(() => ib.bspline(P, { degree: 4 }), RangeError, /^bspline: degree must be <= controlPoints - 1 = 3 \(got 4\)/);
    throwsExactly(() => ib.bspline(P, { degree: 0 }), RangeError, /^bspline: degree must be >= 1/);
    throwsExactly(() => ib.bspline(P, { degree: 2.5 }), RangeError, /^bspline: options.degree must be an integer/);
    throwsExactly(() => ib.bspline(P, { degree: 2, knots: [0, 0, 0, 2, 1, 3, 3] }), RangeError, /^bspline: knots must be non-decreasing/);
    throwsExactly(() => ib.bspline(P, { degree: 2, knots: [0, 0, 0, 1, 1, 1] }), RangeError, /^bspline: knots must number controlPoints \+ degree \+ 1 = 7 \(got 6\)/);
    throwsExactly(() => ib.bspline(P, { knots: 'uniform' }), TypeError, /^bspline: options.knots must be an array of numbers/);
    throwsExactly(() => ib.uniformKnots(2, 3), RangeError, /^uniformKnots: count must be >= degree \+ 1/);
    throwsExactly(() => ib.bsplineBasis([0, 1, 0.5, 2], 1, 0, 0.5), RangeError, /^bsplineBasis: knots must be non-decreasing/);
  });

  test('Catmull-Rom alpha', () => {
    throwsExactly(() => ib.catmullRom(P, { alpha: 2 }), RangeError, /^catmullRom: alpha must lie in \[0, 1\] \(got 2\)/);
    throwsExactly(() => ib.catmullRom(P, { alpha: NaN }), RangeError, /^catmullRom: options.alpha must be finite/);
  });

  test('tolerance <= 0 and bad table options', () => {
    disposing(ib.catmullRom(P), (c) => {
      throwsExactly(() => c.length({ tolerance: 0 }), RangeError, /tolerance must be a finite number > 0 \(got 0\)/);
      throwsExactly(() => c.measure(0, 1, { tolerance: -1 }), RangeError, /tolerance must be a finite number > 0/);
      throwsExactly(() => c.arcLength({ tolerance: 0 }), RangeError, /^Curve\.arcLength: tolerance must be a finite number > 0/);
      throwsExactly(() => c.arcLength({ method: 'forward', samples: 0 }), RangeError, /samples must lie in \[1, /);
      throwsExactly(() => c.arcLength({ method: 'simpson' }), RangeError, /^Curve.arcLength: options.method must be 'adaptive' or 'forward' \(got 'simpson'\)/);
      throwsExactly(() => c.arcLength({ method: 1 }), TypeError, /^Curve.arcLength: options.method must be/);
      throwsExactly(() => c.continuity({ relTolerance: 'x' }), TypeError, /^Curve.continuity: options.relTolerance must be a number/);
    });
  });
});

describe('bad parameters', () => {
  test('u out of range, NaN, not a number', () => {
    disposing(ib.catmullRom(P), (c) => {
      throwsExactly(() => c.point(3.5), RangeError, /u must lie in \[0, 3\] \(got 3.5\)/);
      throwsExactly(() => c.point(-0.1), RangeError, /u must lie in \[0, 3\]/);
      throwsExactly(() => c.derivative(4), RangeError, /u must lie in \[0, 3\]/);
      throwsExactly(() => c.point(NaN), RangeError, /^Curve.point: u must be finite \(got NaN\)/);
      throwsExactly(() => c.curvature(Infinity), RangeError, /^Curve.curvature: u must be finite/);
      throwsExactly(() => c.point('1'), TypeError, /^Curve.point: u must be a number \(got string "1"\)/);
      throwsExactly(() => c.point(), TypeError, /^Curve.point: u must be a number \(got undefined/);
      throwsExactly(() => c.points([0, 1, 7]), RangeError, /must lie in \[0, 3\] \(got 7\)/);
      throwsExactly(() => c.points(new Float64Array([0, NaN])), RangeError, /must be finite/);
      throwsExactly(() => c.points([0, '1']), TypeError, /^Curve.points: us\[1\] must be a number/);
      throwsExactly(() => c.points('0 1'), TypeError, /^Curve.points: us must be an array of numbers, a Float64Array or a Float32Array/);
      throwsExactly(() => c.length(0, 9), RangeError, /must lie in \[0, 3\] \(got 9\)/);
      throwsExactly(() => c.derivative(1, -1), RangeError, /^Curve.derivative: order must be >= 0 \(got -1\)/);
      throwsExactly(() => c.segment(3), RangeError, /segment must lie in \[0, 2\] \(got 3\)/);
      throwsExactly(() => c.segment(1.5), RangeError, /^Curve.segment: i must be an integer/);
      // Round-off past the ends is clamped, not an error.
      assert.deepEqual(c.point(3 + 1e-14), c.point(3));
    });
  });

  test('table arguments', () => {
    disposing(ib.catmullRom(P), (c) => disposing(c.arcLength(), (t) => {
      throwsExactly(() => t.parameter(-1), RangeError, /^ArcLengthTable\.parameter: s must lie in \[0, length = /);
      throwsExactly(() => t.parameter(t.length * 1.01), RangeError, /s must lie in/);
      throwsExactly(() => t.parameters([0, t.length * 2]), RangeError, /^ArcLengthTable\.parameters: s\[1\] must lie in \[0, length = /);  // the batch names the index
      throwsExactly(() => t.parameterAtFraction(1.5), RangeError, /fraction must lie in \[0, 1\]/);
      throwsExactly(() => t.distance(5), RangeError, /u must lie in \[0, 3\]/);
      throwsExactly(() => t.spacedPoints(1), RangeError, /^ArcLengthTable\.spacedPoints: n must lie in \[2, /);
      throwsExactly(() => t.pointAt('1'), TypeError, /^ArcLengthTable.pointAt: s must be a number/);
    }));
  });
});

describe('lifetime errors', () => {
  test('use after dispose throws a clear Error; double dispose is harmless', () => {
    const c = ib.catmullRom(P);
    const t = c.arcLength();
    c.dispose();
    c.dispose();
    c[Symbol.dispose]();
    assert.equal(c.disposed, true);
    throwsExactly(() => c.point(0), Error, /^Curve.point: this Curve has been disposed$/);
    throwsExactly(() => c.points([0]), Error, /^Curve.points: this Curve has been disposed$/);
    throwsExactly(() => c.arcLength(), Error, /^Curve.arcLength: this Curve has been disposed$/);
    throwsExactly(() => c.length(), Error, /^Curve.length: this Curve has been disposed$/);
    assert.equal(c.dim, 2, 'shape stays readable');
    assert.equal(t.disposed, false);
    t.dispose();
    t.dispose();
    throwsExactly(() => t.parameter(0), Error, /^ArcLengthTable.parameter: this ArcLengthTable has been disposed$/);
  });

  test('many caught errors do not exhaust the WASM stack', () => {
    // Each error once leaked ~32 bytes of the 5 MB C stack: ~160k errors broke the module.
    disposing(ib.catmullRom(P), (c) => {
      for (let i = 0; i < 170_000; i++) {
        try {
          c.point(99);
        } catch {
          // expected
        }
      }
      assert.deepEqual(c.point(1), P[1]);
      assert.throws(() => c.point(99), RangeError);
    });
  });

  test('failed factories and failed calls leak nothing', () => {
    const before = ib.liveInstances();
    for (let i = 0; i < 100; i++) {
      assert.throws(() => ib.catmullRom([[0, 0]]));
      assert.throws(() => ib.bspline(P, { degree: 9 }));
    }
    disposing(ib.catmullRom(P), (c) => {
      for (let i = 0; i < 100; i++) {
        assert.throws(() => c.points([0, 99]));
        assert.throws(() => c.arcLength({ tolerance: 0 }));
      }
      assert.equal(ib.liveInstances(), before + 1);
    });
    assert.equal(ib.liveInstances(), before);
  });
});
