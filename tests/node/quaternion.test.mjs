// SPDX-License-Identifier: MIT
// Orientation through the package: slerp against an independent axis-angle computation,
// the batch path against the one-off, conversions round trip, quaternion curves through their
// keys with continuous angular velocity, and bad input.
import assert from 'node:assert/strict';
import { describe, test } from 'node:test';
import { QuaternionCurve } from 'inbetween';
import { ib, checkNoLeaks, close, disposing, range } from './helpers.mjs';

checkNoLeaks();

const Q = ib.quaternion;

function throwsExactly(f, cls, pattern) {
  assert.throws(f, (e) => {
    assert.equal(e.constructor, cls, `expected ${cls.name}, got ${e.constructor.name}: ${e.message}`);
    assert.match(e.message, pattern);
    return true;
  });
}

// Independent helpers (no library calls).
const qnorm = (q) => Math.hypot(...q);
const qdot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
const axisAngle = (axis, angle) => {
  const l = Math.hypot(...axis), s = Math.sin(angle / 2) / l;
  return [axis[0] * s, axis[1] * s, axis[2] * s, Math.cos(angle / 2)];
};
// Angle of the rotation taking a to b (in [0, pi]).
const angleBetween = (a, b) => 2 * Math.acos(Math.min(1, Math.abs(qdot(a, b))));
// Same rotation (q ~ -q).
const sameRotation = (a, b, tol, what) => {
  const s = qdot(a, b) < 0 ? -1 : 1;
  close(a, b.map((v) => s * v), tol, what);
};
const mul = (a, b) => [
  a[3] * b[0] + a[0] * b[3] + a[1] * b[2] - a[2] * b[1],
  a[3] * b[1] - a[0] * b[2] + a[1] * b[3] + a[2] * b[0],
  a[3] * b[2] + a[0] * b[1] - a[1] * b[0] + a[2] * b[3],
  a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2],
];
const conj = (q) => [-q[0], -q[1], -q[2], q[3]];

// A deterministic pseudo-random unit quaternion.
let seed = 12345;
const rnd = () => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648);
const randomQuat = () => {
  const q = [rnd() * 2 - 1, rnd() * 2 - 1, rnd() * 2 - 1, rnd() * 2 - 1];
  const l = qnorm(q);
  return q.map((v) => v / l);
};

const A = axisAngle([1, 2, 3], 0.4);
const B = axisAngle([-1, 0.5, 2], 2.1);

describe('slerp', () => {
  test('unit norm, endpoints, angle linear in u', () => {
    const total = angleBetween(A, B);
    for (const u of range(11, 0, 1)) {
      const q = ib.slerp(A, B, u);
      assert.equal(q.length, 4);
      close(qnorm(q), 1, 1e-12, `|slerp(${u})|`);
      close(angleBetween(A, q), u * total, 1e-9, `angle(A, slerp(${u}))`);
      close(angleBetween(q, B), (1 - u) * total, 1e-9, `angle(slerp(${u}), B)`);
    }
    sameRotation(ib.slerp(A, B, 0), A, 1e-12, 'u = 0');
    sameRotation(ib.slerp(A, B, 1), B, 1e-12, 'u = 1');
  });

  test('matches an independent axis-angle computation: q1 (q1* q2)^u', () => {
    for (let i = 0; i < 20; i++) {
      const a = randomQuat(), b0 = randomQuat();
      const b = qdot(a, b0) < 0 ? b0.map((v) => -v) : b0;  // shortest arc
      const d = mul(conj(a), b);  // relative rotation
      const half = Math.atan2(Math.hypot(d[0], d[1], d[2]), d[3]);
      const axis = half > 1e-12 ? [d[0], d[1], d[2]] : [1, 0, 0];
      for (const u of [0.1, 0.37, 0.5, 0.9]) {
        const expected = mul(a, axisAngle(axis, 2 * half * u));
        sameRotation(ib.slerp(a, b0, u), expected, 1e-10, `pair ${i}, u = ${u}`);
      }
    }
  });

  test('slerp(a, b, 1/2) is the normalized sum (Fig. 56, corrected)', () => {
    const sum = A.map((v, i) => v + B[i]);
    const l = qnorm(sum);
    close(ib.slerp(A, B, 0.5), sum.map((v) => v / l), 1e-12, 'midpoint');
  });

  test('shortest: false keeps the long way round', () => {
    const negB = B.map((v) => -v);
    const short = ib.slerp(A, negB, 0.5);
    const long = ib.slerp(A, negB, 0.5, { shortest: false });
    sameRotation(short, ib.slerp(A, B, 0.5), 1e-12, 'shortest ignores the sign');
    assert.ok(Math.abs(qdot(short, long)) < 1 - 1e-6, 'the long arc is another path');
    close(qnorm(long), 1, 1e-12, '|long|');
  });

  test('equal, nearly equal, opposite and 180-degree-apart inputs give no NaN', () => {
    const nearly = Q.normalize(A.map((v, i) => v + (i === 0 ? 1e-9 : 0)));
    const flip = axisAngle([0, 0, 1], Math.PI);  // 180 degrees from the identity
    const pairs = [[A, A], [A, nearly], [A, A.map((v) => -v)], [[0, 0, 0, 1], flip], [[0, 0, 0, 1], [0, 0, 0, -1]]];
    for (const [a, b] of pairs) {
      for (const shortest of [true, false]) {
        for (const u of [0, 0.25, 0.5, 1]) {
          for (const q of [ib.slerp(a, b, u, { shortest }), ib.nlerp(a, b, u, { shortest })]) {
            assert.ok(q.every(Number.isFinite), `finite: ${q}`);
            close(qnorm(q), 1, 1e-12, '|q|');
          }
        }
      }
    }
    sameRotation(ib.slerp(A, A, 0.3), A, 1e-12, 'slerp(A, A)');
    sameRotation(ib.slerp(A, A.map((v) => -v), 0.3), A, 1e-12, 'slerp(A, -A) is A');
  });

  test('nlerp: unit, endpoints, same great arc as slerp', () => {
    for (const u of range(5, 0, 1)) {
      const q = ib.nlerp(A, B, u);
      close(qnorm(q), 1, 1e-12, '|nlerp|');
      const total = angleBetween(A, B);
      close(angleBetween(A, q) + angleBetween(q, B), total, 1e-9, 'on the arc');
    }
    sameRotation(ib.nlerp(A, B, 1), B, 1e-12, 'u = 1');
  });

  test('slerpBatch equals the one-off slerp, new or into out', () => {
    const n = 257;
    const q1s = new Float64Array(4 * n), q2s = new Float64Array(4 * n), us = new Float64Array(n);
    for (let i = 0; i < n; i++) {
      q1s.set(randomQuat(), 4 * i);
      q2s.set(i % 17 === 0 ? q1s.subarray(4 * i, 4 * i + 4).map((v) => -v) : randomQuat(), 4 * i);
      us[i] = rnd();
    }
    const got = ib.slerpBatch(q1s, q2s, us);
    assert.ok(got instanceof Float64Array);
    assert.equal(got.length, 4 * n);
    for (let i = 0; i < n; i++) {
      const one = ib.slerp(Array.from(q1s.subarray(4 * i, 4 * i + 4)), Array.from(q2s.subarray(4 * i, 4 * i + 4)), us[i]);
      close(got.subarray(4 * i, 4 * i + 4), one, 1e-12, `pair ${i}`);
    }
    const out = new Float64Array(4 * n + 4).fill(7);
    assert.equal(ib.slerpBatch(q1s, q2s, us, out), out);
    close(out.subarray(0, 4 * n), got, 0, 'into out');
    assert.equal(out[4 * n], 7, 'past the result untouched');
    assert.equal(ib.slerpBatch([], [], []).length, 0);
    close(ib.slerpBatch([...A], [...B], [0.5]), ib.slerp(A, B, 0.5), 1e-15, 'number[] input');
  });

  // The binding copies in rounds of 8192 pairs: results across round boundaries, the
  // extrapolation pass in a later round, and error indices counted over the whole batch.
  test('slerpBatch over several copy rounds', () => {
    const n = 20000;
    const q1s = new Float64Array(4 * n), q2s = new Float64Array(4 * n), us = new Float64Array(n);
    for (let i = 0; i < n; i++) {
      q1s.set(randomQuat(), 4 * i);
      q2s.set(randomQuat(), 4 * i);
      us[i] = i === 17000 ? 1.5 : rnd();
    }
    const out = new Float64Array(4 * n);
    ib.slerpBatch(q1s, q2s, us, out);
    close(ib.slerpBatch(q1s, q2s, us), out, 0, 'fresh = into out');
    for (const i of [0, 8191, 8192, 16383, 16384, 17000, n - 1]) {
      const one = ib.slerp(Array.from(q1s.subarray(4 * i, 4 * i + 4)), Array.from(q2s.subarray(4 * i, 4 * i + 4)), us[i]);
      close(out.subarray(4 * i, 4 * i + 4), one, 1e-15, `pair ${i}`);
    }
    const bad = q1s.slice();
    bad[4 * 15000 + 1] += 0.5;
    throwsExactly(() => ib.slerpBatch(bad, q2s, us, out), RangeError, /^slerpBatch: q1s\[15000\] must be a unit quaternion/);
    us[9000] = NaN;
    throwsExactly(() => ib.slerpBatch(q1s, q2s, us), RangeError, /^slerpBatch: us\[9000\] must be finite/);
  });
});

describe('conversions', () => {
  test('axis-angle round trip', () => {
    const q = Q.fromAxisAngle([0, 3, 4], 1.2);
    close(q, axisAngle([0, 3, 4], 1.2), 1e-14, 'fromAxisAngle');
    const { axis, angle } = Q.toAxisAngle(q);
    close(axis, [0, 0.6, 0.8], 1e-12, 'axis');
    close(angle, 1.2, 1e-12, 'angle');
    const id = Q.toAxisAngle([0, 0, 0, 1]);
    close(id.angle, 0, 0, 'identity angle');
    close(qnorm(id.axis), 1, 1e-15, 'identity axis is unit');
    for (let i = 0; i < 20; i++) {
      const r = randomQuat();
      const aa = Q.toAxisAngle(r);
      assert.ok(aa.angle >= 0 && aa.angle <= Math.PI + 1e-12, `angle in [0, pi]: ${aa.angle}`);
      sameRotation(Q.fromAxisAngle(aa.axis, aa.angle), r, 1e-12, `random ${i}`);
    }
  });

  test('Euler round trips for every order; XYZ is Rx(a) Ry(b) Rz(c)', () => {
    const angles = [0.3, -0.7, 1.1];
    const rx = axisAngle([1, 0, 0], angles[0]), ry = axisAngle([0, 1, 0], angles[1]), rz = axisAngle([0, 0, 1], angles[2]);
    sameRotation(Q.fromEuler(angles), mul(mul(rx, ry), rz), 1e-12, 'XYZ');
    sameRotation(Q.fromEuler(angles, 'ZYX'), mul(mul(rz, ry), rx), 1e-12, 'ZYX');
    for (const order of ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX']) {
      const q = Q.fromEuler(angles, order);
      close(Q.toEuler(q, order), angles, 1e-10, order);
      for (let i = 0; i < 10; i++) {
        const r = randomQuat();
        sameRotation(Q.fromEuler(Q.toEuler(r, order), order), r, 1e-9, `${order} random ${i}`);
      }
    }
  });

  test('matrix round trip, row-major, acting on column vectors; rows form accepted', () => {
    const q = Q.fromAxisAngle([0, 0, 1], Math.PI / 2);  // x -> y
    const m = Q.toMatrix(q);
    assert.equal(m.length, 9);
    close(m, [0, -1, 0, 1, 0, 0, 0, 0, 1], 1e-15, 'Rz(90) row-major');
    sameRotation(Q.fromMatrix(m), q, 1e-14, 'fromMatrix(flat)');
    sameRotation(Q.fromMatrix([m.slice(0, 3), m.slice(3, 6), m.slice(6, 9)]), q, 1e-14, 'fromMatrix(rows)');
    for (let i = 0; i < 20; i++) {
      const r = randomQuat();
      const rm = Q.toMatrix(r);
      sameRotation(Q.fromMatrix(rm), r, 1e-12, `random ${i}`);
      const v = [0.3, -1, 2];
      const mv = [0, 1, 2].map((row) => rm[3 * row] * v[0] + rm[3 * row + 1] * v[1] + rm[3 * row + 2] * v[2]);
      close(Q.rotate(r, v), mv, 1e-12, `M v = q v q* (${i})`);
    }
  });

  test('dot, closer, exp, log, pow', () => {
    close(Q.dot(A, B), qdot(A, B), 1e-15, 'dot');
    const negB = B.map((v) => -v);
    const c = Q.closer(A, negB);
    assert.ok(qdot(A, c) >= 0);
    sameRotation(c, B, 0, 'closer is +-B');
    const lg = Q.log(A);
    close(lg[3], 0, 0, 'log is pure');
    close(Math.hypot(lg[0], lg[1], lg[2]), 0.2, 1e-12, '|log| = angle / 2');
    close(Q.exp(lg), A, 1e-12, 'exp(log(q)) = q');
    sameRotation(Q.pow(A, 2), mul(A, A), 1e-12, 'pow 2');
    sameRotation(Q.pow(B, 0.5), ib.slerp([0, 0, 0, 1], B, 0.5), 1e-12, 'pow 1/2 = slerp from identity');
    close(Q.multiply(A, Q.conjugate(A)), [0, 0, 0, 1], 1e-15, 'q q* = 1');
    close(Q.identity(), [0, 0, 0, 1], 0, 'identity');
  });
});

const KEYS = [
  [0, 0, 0, 1],
  axisAngle([0, 1, 0], 1.0),
  axisAngle([1, 1, 0], 2.0),
  axisAngle([0, 0, 1], -1.5),
  axisAngle([1, -2, 0.5], 0.7).map((v) => -v),  // the far sign: flipped to the closer one
];
const METHODS = ['bezier', 'squad', 'catmullRom'];

describe('quaternionCurve', () => {
  test('passes through its keys (as used, after the closer-flip) for every method, open and closed', () => {
    for (const method of METHODS) {
      for (const closed of [false, true]) {
        disposing(ib.quaternionCurve(KEYS, { method, closed }), (c) => {
          assert.ok(c instanceof QuaternionCurve);
          assert.equal(c.method, method);
          assert.equal(c.closed, closed);
          assert.equal(c.segments, closed ? KEYS.length : KEYS.length - 1);
          close(c.domain, [0, c.segments], 0, 'domain');
          const keys = c.keys();
          assert.equal(keys.length, KEYS.length);
          for (let i = 0; i < keys.length; i++) {
            sameRotation(keys[i], KEYS[i], 1e-15, `${method} key ${i} same rotation`);
            if (i > 0) assert.ok(qdot(keys[i - 1], keys[i]) >= 0, `${method}: key ${i} is the closer sign`);
            close(c.at(i), keys[i], 1e-9, `${method} closed=${closed} at(${i})`);
          }
          if (closed) sameRotation(c.at(c.segments), keys[0], 1e-9, `${method} closes`);
          const cp = c.controlPoints(0);
          assert.equal(cp.length, 2);
          for (const q of cp) close(qnorm(q), 1, 1e-9, 'control point unit');
          for (const u of range(41, 0, c.segments)) close(qnorm(c.at(u)), 1, 1e-12, `|at(${u})|`);
        });
      }
    }
  });

  test('sample() equals at(), new or into out', () => {
    disposing(ib.quaternionCurve(KEYS, { method: 'squad' }), (c) => {
      const us = range(33, 0, c.segments);
      const s = c.sample(us);
      assert.equal(s.length, 4 * us.length);
      us.forEach((u, i) => close(s.subarray(4 * i, 4 * i + 4), c.at(u), 1e-14, `sample ${u}`));
      const out = new Float64Array(4 * us.length);
      assert.equal(c.sample(new Float64Array(us), out), out);
      close(out, s, 0, 'into out');
    });
  });

  test('angular velocity: matches finite differences, finite, continuous at the keys (Bezier, squad)', () => {
    const h = 1e-6;
    for (const method of METHODS) {
      disposing(ib.quaternionCurve(KEYS, { method }), (c) => {
        for (const u of range(17, 0.03, c.segments - 0.03)) {
          const w = c.angularVelocity(u);
          assert.equal(w.length, 3);
          assert.ok(w.every(Number.isFinite));
          // omega = 2 dq/du q*
          const dq = c.at(u + h).map((v, i) => (v - c.at(u - h)[i]) / (2 * h));
          const fd = mul(dq, conj(c.at(u))).map((v) => 2 * v);
          close(w, fd.slice(0, 3), 1e-5, `${method} omega(${u})`);
        }
        for (let i = 0; i <= c.segments; i++) assert.ok(c.angularVelocity(i).every(Number.isFinite), `${method} finite at key ${i}`);
        if (method !== 'catmullRom') {
          for (let i = 1; i < c.segments; i++) {
            const before = c.angularVelocity(i - 1e-7), after = c.angularVelocity(i + 1e-7);
            const scale = Math.max(1, Math.hypot(...before));
            close(after, before, 1e-4 * scale, `${method} continuous at key ${i}`);
          }
        }
      });
    }
  });

  test('totalAngle and parameterAtFraction give constant angular speed', () => {
    disposing(ib.quaternionCurve(KEYS), (c) => {
      assert.ok(c.totalAngle > 0);
      close(c.parameterAtFraction(0), 0, 1e-12, 'f = 0');
      close(c.parameterAtFraction(1), c.segments, 1e-9, 'f = 1');
      // the key-to-key angles are a lower bound of the total turning
      const keys = c.keys();
      let chord = 0;
      for (let i = 1; i < keys.length; i++) chord += angleBetween(keys[i - 1], keys[i]);
      assert.ok(c.totalAngle >= chord - 1e-9, `${c.totalAngle} >= ${chord}`);
      // even fractions: equal turning between consecutive samples (fine steps: chord ~ arc)
      const n = 200;
      const qs = Array.from({ length: n + 1 }, (_, i) => c.at(c.parameterAtFraction(i / n)));
      const steps = qs.slice(1).map((q, i) => angleBetween(qs[i], q));
      for (const s of steps) close(s, c.totalAngle / n, 2e-3 * c.totalAngle / n + 1e-6, 'equal angle steps');
      let prev = -1;
      for (const f of range(11, 0, 1)) {
        const u = c.parameterAtFraction(f);
        assert.ok(u >= prev, 'monotone');
        prev = u;
      }
    });
  });

  test('flat keys and k', () => {
    const flat = new Float64Array(KEYS.flat());
    disposing(ib.quaternionCurve(flat, { k: 0.25 }), (c) => {
      assert.equal(c.k, 0.25);
      assert.equal(c.segments, KEYS.length - 1);
      close(c.at(2), c.keys()[2], 1e-9, 'through key 2');
    });
  });

  test('dispose: twice harmless, then methods throw; Symbol.dispose', () => {
    const start = ib.liveInstances();
    const c = ib.quaternionCurve(KEYS);
    assert.equal(ib.liveInstances(), start + 1);
    c[Symbol.dispose ?? Symbol.for('Symbol.dispose')]();
    c.dispose();
    assert.equal(c.disposed, true);
    assert.equal(ib.liveInstances(), start);
    throwsExactly(() => c.at(0), Error, /^QuaternionCurve\.at: this QuaternionCurve has been disposed/);
  });
});

describe('bad input', () => {
  test('non-unit, NaN, wrong length, wrong type', () => {
    throwsExactly(() => ib.slerp([0, 0, 0, 2], B, 0.5), RangeError, /^slerp: q1 must be a unit quaternion/);
    throwsExactly(() => ib.slerp(A, [0, 0, 1], 0.5), RangeError, /^slerp: q2 must have 4 numbers/);
    throwsExactly(() => ib.slerp(A, [0, 0, NaN, 1], 0.5), RangeError, /^slerp: q2\[2\] must be finite \(got NaN\)/);
    throwsExactly(() => ib.slerp(A, B, NaN), RangeError, /^slerp: u must be finite/);
    throwsExactly(() => ib.slerp(A, B, '0.5'), TypeError, /^slerp: u must be a number/);
    throwsExactly(() => ib.slerp('A', B, 0.5), TypeError, /^slerp: q1 must be an array/);
    throwsExactly(() => ib.slerp(A, B, 0.5, { shortst: true }), TypeError, /^slerp: unknown option 'shortst'/);
    throwsExactly(() => ib.nlerp(A, [1, 1, 0, 0], 0.5), RangeError, /^nlerp: q2 must be a unit quaternion/);
    throwsExactly(() => Q.toMatrix([0, 0, 0, 0.5]), RangeError, /^quaternion\.toMatrix: q must be a unit quaternion/);
    throwsExactly(() => Q.fromAxisAngle([0, 0, 0], 1), RangeError, /^quaternion\.fromAxisAngle: axis must be non-zero/);
    throwsExactly(() => Q.fromAxisAngle([0, 1], 1), RangeError, /^quaternion\.fromAxisAngle: axis must have 3 numbers/);
    throwsExactly(() => Q.fromEuler([0, 0, 0], 'XYX'), RangeError, /^quaternion\.fromEuler: order must be one of/);
    throwsExactly(() => Q.fromMatrix([1, 0, 0, 0, 1, 0, 0, 0]), RangeError, /^quaternion\.fromMatrix: m must have 9 numbers/);
    throwsExactly(() => Q.fromMatrix([2, 0, 0, 0, 1, 0, 0, 0, 1]), RangeError, /fromMatrix: rotation must be orthonormal/);
    throwsExactly(() => Q.exp([0, 0, 1, 1]), RangeError, /^quaternion\.exp: q must be a pure quaternion/);
  });

  test('slerpBatch: lengths, types', () => {
    throwsExactly(() => ib.slerpBatch(new Float64Array(8), new Float64Array(4), [0, 1]), RangeError, /^slerpBatch: q2s has 4 numbers, expected 4 \* us.length = 8/);
    throwsExactly(() => ib.slerpBatch(new Float64Array(7), new Float64Array(8), [0, 1]), RangeError, /^slerpBatch: q1s has 7 numbers/);
    throwsExactly(() => ib.slerpBatch('x', new Float64Array(4), [0]), TypeError, /^slerpBatch: q1s must be an array of numbers/);
    throwsExactly(() => ib.slerpBatch([...A], [...B], [0.5], new Float64Array(3)), RangeError, /^slerpBatch: out holds 3 numbers, needs 4/);
    throwsExactly(() => ib.slerpBatch([0, 0, 0, 3], [...B], [0.5]), RangeError, /^slerpBatch: q1s\[0\] must be a unit quaternion/);
    throwsExactly(() => ib.slerpBatch([...A], [...B], [NaN]), RangeError, /^slerpBatch: us\[0\] must be finite/);
  });

  test('quaternionCurve: keys, method, domain', () => {
    throwsExactly(() => ib.quaternionCurve([A, [0, 0, 0.5, 0.5]]), RangeError, /^quaternionCurve: keys\[1\] must be a unit quaternion/);
    throwsExactly(() => ib.quaternionCurve([A, [0, 0, NaN, 1]]), RangeError, /^quaternionCurve: keys\[1\]\[2\] must be finite/);
    throwsExactly(() => ib.quaternionCurve([A, [0, 0, 1]]), RangeError, /^quaternionCurve: keys\[1\] must have 4 numbers/);
    throwsExactly(() => ib.quaternionCurve(new Float64Array(7)), RangeError, /^quaternionCurve: keys has 7 numbers, not a multiple of 4/);
    throwsExactly(() => ib.quaternionCurve([A, B], { method: 'hermite' }), RangeError, /^quaternionCurve: options.method must be one of 'bezier', 'squad', 'catmullRom'/);
    throwsExactly(() => ib.quaternionCurve([A, B], { method: 3 }), TypeError, /^quaternionCurve: options.method/);
    throwsExactly(() => ib.quaternionCurve([A]), RangeError, /keys needs at least 2/);
    throwsExactly(() => ib.quaternionCurve([A, B], { closed: true }), RangeError, /keys needs at least 3 .* closed/);
    throwsExactly(() => ib.quaternionCurve([A, B], { k: -1 }), RangeError, /k must be a finite number > 0/);
    throwsExactly(() => ib.quaternionCurve('AB'), TypeError, /^quaternionCurve: keys must be an array/);
    disposing(ib.quaternionCurve([A, B, KEYS[2]]), (c) => {
      throwsExactly(() => c.at(2.5), RangeError, /u must lie in \[0, 2\] \(got 2.5\)/);
      throwsExactly(() => c.at(-0.1), RangeError, /u must lie in \[0, 2\]/);
      throwsExactly(() => c.sample([0, 1, 3]), RangeError, /u must lie in \[0, 2\] \(got 3\)/);
      throwsExactly(() => c.angularVelocity(NaN), RangeError, /^QuaternionCurve.angularVelocity: u must be finite/);
      throwsExactly(() => c.parameterAtFraction(1.5), RangeError, /fraction must lie in \[0, 1\]/);
      throwsExactly(() => c.controlPoints(5), RangeError, /segment must be in \[0, 1\]/);
      throwsExactly(() => c.sample([0], new Float64Array(2)), RangeError, /^QuaternionCurve.sample: out holds 2 numbers, needs 4/);
    });
  });
});
