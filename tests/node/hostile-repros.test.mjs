// The hostile-input classes, one repro each and their fixes checked against values that can
// be justified: bounded cost (limits named in RangeErrors), only RangeError / TypeError out of
// the library with the JS names in the messages, no silent non-finite output (closed forms:
// exp of a pure quaternion, unit axes; an independent Cox-de Boor sum for B-splines), the
// stack restored after a million failed calls, and exactly the registered bindings wrapped.
import assert from 'node:assert/strict';
import { describe, test } from 'node:test';
import { ib, checkNoLeaks, disposing } from './helpers.mjs';

checkNoLeaks();

function throwsExactly(f, cls, pattern) {
  assert.throws(f, (e) => {
    assert.equal(e.constructor, cls, `expected ${cls.name}, got ${e?.constructor?.name}: ${e?.message ?? e}`);
    assert.match(e.message, pattern);
    return true;
  });
}

describe('bounded cost: limits named in the error', () => {
  test('B-spline degree above 64', () => {
    const pts = Array.from({ length: 300 }, (_, i) => [i, (i * 7919) % 13]);
    throwsExactly(() => ib.bspline(pts, { degree: 200 }), RangeError, /^bspline: degree must be <= 64 \(got 200\)/);
  });

  test('toCssLinear: tolerance range, stop count, value range', () => {
    disposing(ib.easeSine(), (e) => {
      throwsExactly(() => e.toCssLinear({ tolerance: 1e-12 }), RangeError, /^Ease\.toCssLinear: tolerance must be in \[0\.0000001, 0\.5\] \(got (1e-12|0\.000000000001)\)/);
      throwsExactly(() => e.toCssLinear({ tolerance: 5e-324 }), RangeError, /^Ease\.toCssLinear: tolerance must be in/);
    });
    disposing(ib.steps(1e6), (e) => throwsExactly(() => e.toCssLinear(), RangeError, /^Ease\.toCssLinear: the export needs more than 20000 stops/));
    disposing(ib.cubicBezierEase(0.25, 1e300, 0.25, 1), (e) =>
      throwsExactly(() => e.toCssLinear(), RangeError, /^Ease\.toCssLinear: the ease reaches s = .* linear\(\) exports values within \[-1000000, 1000000\]/));
  });

  test('toKeyframes samples, deformChain steps, latticeKeys keys, uniformKnots count', () => {
    disposing(ib.catmullRom([[0, 0], [1, 1], [2, 0]]), (c) => disposing(ib.motion(c), (m) =>
      throwsExactly(() => m.toKeyframes({ mode: 'transform', samples: 1e9 }), RangeError, /^Motion\.toKeyframes: options\.samples must be <= 100000 \(got 1000000000\)/)));
    const steps = Array.from({ length: 1001 }, () => ({ type: 'twist', rate: 0.1 }));
    throwsExactly(() => ib.deformChain([[0, 0, 0]], steps), RangeError, /^deformChain: steps must number <= 1000 \(got 1001\)/);
    disposing(ib.lattice(), (l) => {
      const many = Array.from({ length: 10001 }, () => l);
      throwsExactly(() => ib.latticeKeys(many.map((_, i) => i), many), RangeError, /^latticeKeys: lattices must number <= 10000/);
    });
    throwsExactly(() => ib.uniformKnots(1e9, 3, true), RangeError, /^uniformKnots: /);
  });

  test('an allocation too large is a RangeError naming the call; the module keeps working', () => {
    // steps() itself now refuses such an n (n <= 1e6); either way a RangeError naming the call.
    throwsExactly(() => ib.steps(2 ** 31 - 1).discontinuities(), RangeError, /^(steps|Ease\.discontinuities): /);
    disposing(ib.catmullRom([[0, 0], [1, 2], [3, 1]]), (c) => assert.deepEqual(c.point(1), [1, 2]));
  });
});

describe('only RangeError / TypeError; no leaked instance', () => {
  test('denormal ease parameters (the name printed them through stod)', () => {
    const before = ib.liveInstances();
    for (const make of [() => ib.easeSineConstant({ k1: 5e-324, k2: 0.75 }), () => ib.easeConstantAcceleration({ t1: 5e-324, t2: 0.75 }),
      () => ib.cubicBezierEase(5e-324, 0.1, 0.25, 1)]) {
      const e = make();
      // A denormal k1 makes a piece of width 5e-324: the ease still runs from 0 to 1.
      assert.equal(e.at(0), 0);
      assert.ok(Math.abs(e.at(1) - 1) < 1e-12);
      assert.match(e.name, /5e-324|4\.94/);
      e.dispose();
    }
    assert.equal(ib.liveInstances(), before);
  });

  test('every registered binding is wrapped, and nothing else: registry = module exports', async () => {
    const { default: create } = await import('../../dist/inbetween.mjs');
    const { readFileSync } = await import('node:fs');
    const raw = await create({ wasmBinary: readFileSync(new URL('../../dist/inbetween.wasm', import.meta.url)) });
    const { functions, methods } = raw.registeredBindings();
    const exported = Object.keys(raw).filter((k) => typeof raw[k] === 'function' && 'argCount' in raw[k]);
    const classes = exported.filter((k) => raw[k].prototype && Object.getOwnPropertyNames(raw[k].prototype).some((n) => n !== 'constructor'));
    const plain = exported.filter((k) => !classes.includes(k) && k !== 'registeredBindings');
    assert.deepEqual([...plain].sort(), [...functions].sort(), 'bound functions vs registered');
    const bound = classes.flatMap((c) => Object.getOwnPropertyNames(raw[c].prototype)
      .filter((n) => n !== 'constructor' && typeof raw[c].prototype[n] === 'function').map((n) => `${c}.${n}`));
    assert.deepEqual(bound.sort(), [...methods].sort(), 'bound methods vs registered');
  });

  test('a million failing calls leave the module healthy (the stack pointer is restored per call)', () => {
    disposing(ib.easeSine(), (e) => {
      const before = ib.liveInstances();
      let caught = 0;
      for (let i = 0; i < 1e6; i++) {
        try {
          e.at(2);  // the core throws: t outside [0, 1]
        } catch (err) {
          if (err instanceof RangeError) caught++;
        }
      }
      assert.equal(caught, 1e6);
      assert.equal(ib.liveInstances(), before);
      assert.ok(Math.abs(e.at(0.5) - 0.5) < 1e-15);  // the sine ease is symmetric about (0.5, 0.5)
      disposing(ib.bspline(Array.from({ length: 40 }, (_, i) => [i, i % 3]), { degree: 5 }), (c) => assert.equal(c.dim, 2));
    });
  });

  test('messages name the JS call, not the C++ one', () => {
    disposing(ib.easeSine(), (e) => throwsExactly(() => e.at(2), RangeError, /^Ease\.at: t must/));
    disposing(ib.catmullRom([[0, 0], [1, 2], [3, 1]]), (c) => disposing(c.arcLength(), (t) =>
      throwsExactly(() => t.parameter(-5), RangeError, /^ArcLengthTable\.parameter: s must lie/)));
    throwsExactly(() => ib.morphGrid(20, 10, 1, 3), RangeError, /^morphGrid: cols and rows must be >= 2/);
    throwsExactly(() => ib.hermite([[0, 0], [1e308, 1e308], [2, 0]], [[1, 0], [1, 0], [1, 0]]), RangeError, /^hermite: points\[1\]\[0\] must lie within \+-1e150/);
    throwsExactly(() => ib.taper([[0, 0, 0]], { axis: [0, 0, 0] }), RangeError, /^taper: options\.axis must be a non-zero direction/);
  });

  test('BigInt arrays and Proxies of typed arrays are TypeErrors naming the argument', () => {
    disposing(ib.catmullRom([[0, 0], [1, 2], [3, 1]]), (c) => {
      throwsExactly(() => c.points(new BigInt64Array([0n, 1n])), TypeError, /^Curve\.points: us must be/);
      throwsExactly(() => c.points(new Proxy(new Float64Array([0, 1]), {})), TypeError, /^Curve\.points: us must be/);
    });
    throwsExactly(() => ib.catmullRom([new Proxy(new Float64Array([0, 0]), {}), [1, 2]]), TypeError, /^catmullRom: points\[0\] must be an \[x, y\]/);
    throwsExactly(() => ib.float64Buffer(new BigInt64Array([1n])), TypeError, /^float64Buffer: values must hold numbers/);
  });
});

describe('no silent non-finite or wrong output', () => {
  test('coordinates beyond +-1e150 are rejected with the range stated', () => {
    throwsExactly(() => ib.bezier([[0, 0], [1e307, 1e307], [-1e307, 1e307], [1e307, 0]]), RangeError, /^bezier: controlPoints\[1\]\[0\] must lie within \+-1e150/);
    throwsExactly(() => ib.lattice({ origin: [1e308, 1e308, 1e308] }), RangeError, /^lattice: origin must have finite coordinates within \+-1e150/);
    throwsExactly(() => ib.gridDeformer({ size: [1e308, 1e308] }), RangeError, /^gridDeformer: size must have finite coordinates within \+-1e150/);
    // Inside the range the answers are scale-covariant: a square of side 1e149 has perimeter 4e149.
    disposing(ib.bspline([[0, 0], [1e149, 0], [1e149, 1e149], [0, 1e149], [0, 0]], { degree: 1 }), (c) =>
      assert.ok(Math.abs(c.length() / 4e149 - 1) < 1e-12));
  });

  test('high-degree B-splines: Cox-de Boor agreement and the convex hull, up to degree 64', () => {
    const n = 120;
    const pts = Array.from({ length: n }, (_, i) => [i, (i * 7919) % 13]);
    for (const degree of [4, 10, 30, 64]) {
      disposing(ib.bspline(pts, { degree }), (c) => {
        const knots = ib.uniformKnots(n, degree, true);
        const us = Float64Array.from({ length: 401 }, (_, k) => (c.domain[1] * k) / 400);
        const xy = c.points(us);
        for (let k = 0; k < us.length; k += 20) {
          // Independent: the sum of the control points times the basis functions (EQ 48).
          let x = 0, y = 0;
          for (let i = 0; i < n; i++) {
            const N = ib.bsplineBasis(knots, degree, i, us[k]);
            x += N * pts[i][0];
            y += N * pts[i][1];
          }
          assert.ok(Math.hypot(xy[2 * k] - x, xy[2 * k + 1] - y) < 1e-9, `degree ${degree} at u = ${us[k]}`);
        }
        for (let k = 0; k < us.length; k++) {
          // The hull of the control points lies in [0, 119] x [0, 12].
          assert.ok(xy[2 * k] >= -1e-9 && xy[2 * k] <= 119 + 1e-9 && xy[2 * k + 1] >= -1e-9 && xy[2 * k + 1] <= 12 + 1e-9,
            `degree ${degree}: point ${k} (${xy[2 * k]}, ${xy[2 * k + 1]}) outside the convex hull`);
        }
        // The length lies between the chord polyline through 40001 points (a lower bound) and
        // the control polygon (an upper bound for a B-spline: variation diminishing).
        const many = c.points(Float64Array.from({ length: 40001 }, (_, k) => (c.domain[1] * k) / 40000));
        let chords = 0;
        for (let k = 1; k < 40001; k++) chords += Math.hypot(many[2 * k] - many[2 * k - 2], many[2 * k + 1] - many[2 * k - 1]);
        let polygon = 0;
        for (let i = 1; i < n; i++) polygon += Math.hypot(pts[i][0] - pts[i - 1][0], pts[i][1] - pts[i - 1][1]);
        const L = c.length();
        assert.ok(L >= chords - 1e-9 && L <= polygon && L - chords < 1e-5 * L, `degree ${degree}: length ${L}, chords ${chords}, polygon ${polygon}`);
      });
    }
  });

  test('quaternion exp and fromAxisAngle near the double range, pow overflow', () => {
    const q = ib.quaternion.exp([1e308, 0, 0, 0]);
    // exp of the pure quaternion (v, 0) is (sin|v| v/|v|, cos|v|).
    assert.deepEqual(q, [Math.sin(1e308), 0, 0, Math.cos(1e308)]);
    const r = ib.quaternion.fromAxisAngle([1e308, 1e308, 1e308], 0.7);
    const s = Math.sin(0.35) / Math.sqrt(3);
    for (let k = 0; k < 3; k++) assert.ok(Math.abs(r[k] - s) < 1e-15);
    assert.ok(Math.abs(r[3] - Math.cos(0.35)) < 1e-15);
    const tiny = ib.quaternion.fromAxisAngle([1e-300, 0, 0], 0.7);
    assert.ok(Math.abs(tiny[0] - Math.sin(0.35)) < 1e-15 && tiny[1] === 0 && tiny[2] === 0);
    // pow(q, t) = exp(t log q): a huge t still gives a unit quaternion about the same axis.
    const p = ib.quaternion.pow([0, 0.7071067811865476, 0, 0.7071067811865476], -1e308);
    assert.ok(p[0] === 0 && p[2] === 0);  // +-0: about y still
    assert.ok(Math.abs(Math.hypot(...p) - 1) < 1e-15);
    // ... until t times the half angle (pi / 2 here) overflows: then a RangeError, not NaN.
    throwsExactly(() => ib.quaternion.pow([0, 1, 0, 0], 1.7e308), RangeError, /^quaternion\.pow: t times the half angle/);
  });

  test('terrain seeds to 2^32 - 1; denormal sizes and widths rejected; tiny axes normalized', () => {
    disposing(ib.terrain({ seed: 2 ** 31, resolution: 4 }), (t) => assert.equal(t.vertexCount, 25));
    disposing(ib.terrain({ seed: 2 ** 32 - 1, resolution: 4 }), (t) => assert.equal(t.vertexCount, 25));
    throwsExactly(() => ib.terrain({ seed: 2 ** 32 }), RangeError, /^terrain: options\.seed must be an integer in \[0, 2\^32\)/);
    throwsExactly(() => ib.terrainHeight({ size: 5e-324 }, 0, 0), RangeError, /^terrainHeight: size must lie in \[1e-100, 1e\+100\]/);
    throwsExactly(() => ib.smoothingKernel('gaussian', 5e-324), RangeError, /^smoothingKernel: width must lie in \[1e-100, 1e\+100\]/);
    // A taper about the axis 1e-300 x is the taper about x: the same vertices.
    const v = [[1, 2, 3], [0.5, -1, 2]];
    const opts = { profile: [[0, 1], [1, 0.5]] };
    assert.deepEqual(ib.taper(v, { ...opts, axis: [1e-300, 0, 0] }), ib.taper(v, { ...opts, axis: [1, 0, 0] }));
    assert.deepEqual(ib.twist(v, { axis: [0, 1e-300, 0], rate: 0.3 }), ib.twist(v, { axis: [0, 1, 0], rate: 0.3 }));
  });

  test('a 1e-200-sized triangle has its unit normal', () => {
    disposing(ib.mesh([0, 0, 0, 1e-200, 0, 0, 0, 1e-200, 0], [0, 1, 2]), (m) => {
      assert.deepEqual(Array.from(m.faceNormals()), [0, 0, 1]);  // (x, y) counter-clockwise: +z
      assert.deepEqual(Array.from(m.vertexNormals()), [0, 0, 1, 0, 0, 1, 0, 0, 1]);
    });
  });

  test('documented rejections: a projective transform', () => {
    disposing(ib.lattice(), (l) => {
      const projective = [1, 0, 0, 0.5, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
      throwsExactly(() => l.deform([[0.5, 0.5, 0.5]], { transform: projective }), RangeError, /^Lattice\.deform: options\.transform must be affine \(last row 0 0 0 1/);
    });
  });
});
