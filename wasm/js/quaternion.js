// SPDX-License-Identifier: MIT
// Orientation (inbetween/quaternion.hpp): quaternions as [x, y, z, w] (the three.js /
// gl-matrix order), slerp / nlerp one-offs and the batch fast path, conversions, and
// QuaternionCurve (Bezier, squad or Catmull-Rom through key orientations). Shapes, types,
// finiteness and unit length are checked here (messages name the argument); the maths and
// the remaining value rules are the core's, whose errors arrive as RangeErrors.
import { Owned, handleOf } from './owned.js';
import { batchWithBuffers } from './heap.js';
import { boolean, choice, choiceName, describe, finite, integer, isFlatNumbers, numbers, options, output, vector } from './args.js';

/** How far |q| may be from 1 (the core's rule too). */
export const UNIT_TOLERANCE = 1e-6;

export const EULER_ORDERS = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX'];  // the bindings take these names
const METHODS = ['bezier', 'squad', 'catmullRom'];

/** A unit quaternion [x, y, z, w] as a plain array; |q| more than 1e-6 from 1 is a RangeError. */
export function unitQuat(fn, name, q) {
  const v = vector(fn, name, q, 4, '[x, y, z, w]');
  checkUnit(fn, name, Math.hypot(v[0], v[1], v[2], v[3]));
  return v;
}

function checkUnit(fn, name, len) {
  if (!(Math.abs(len - 1) <= UNIT_TOLERANCE))
    throw new RangeError(`${fn}: ${name} must be a unit quaternion (|q| = ${len}, tolerance ${UNIT_TOLERANCE}); normalize it first (ib.quaternion.normalize)`);
}

function interpOptions(fn, opts) {
  const o = options(fn, opts, { shortest: true });
  return boolean(fn, 'options.shortest', o.shortest);
}

// A 3x3 matrix: 9 numbers row-major, or 3 rows of 3.
function matrix(fn, name, m) {
  if (Array.isArray(m) && m.length === 3 && typeof m[0] !== 'number') {
    const out = [];
    for (let i = 0; i < 3; i++) out.push(...vector(fn, `${name}[${i}]`, m[i], 3, '(a row)'));
    return out;
  }
  return vector(fn, name, m, 9, '(3x3, row-major, or 3 rows of 3)');
}

// Keys: an array of [x, y, z, w], or a flat Float64Array / number[] of quadruples.
function quatKeys(fn, name, keys) {
  let flat;
  if (isFlatNumbers(keys)) {
    flat = numbers(fn, name, keys);
    if (flat.length % 4 !== 0)
      throw new RangeError(`${fn}: ${name} has ${flat.length} numbers, not a multiple of 4 ([x, y, z, w] quadruples)`);
    for (let i = 0; i < flat.length; i++)
      if (!Number.isFinite(flat[i]))
        throw new RangeError(`${fn}: ${name}[${i}] (key ${i >> 2}) must be finite (got ${flat[i]})`);
  } else {
    if (!Array.isArray(keys))
      throw new TypeError(`${fn}: ${name} must be an array of [x, y, z, w] quaternions or a Float64Array (got ${describe(keys)})`);
    flat = new Float64Array(keys.length * 4);
    for (let i = 0; i < keys.length; i++) flat.set(vector(fn, `${name}[${i}]`, keys[i], 4, '[x, y, z, w]'), 4 * i);
  }
  for (let i = 0; i < flat.length; i += 4) {
    const len = Math.hypot(flat[i], flat[i + 1], flat[i + 2], flat[i + 3]);
    checkUnit(fn, `${name}[${i >> 2}]`, len);
  }
  return flat;
}

function quatArrays(flat) {
  const out = [];
  for (let i = 0; i < flat.length; i += 4) out.push([flat[i], flat[i + 1], flat[i + 2], flat[i + 3]]);
  return out;
}

export class QuaternionCurve extends Owned {
  /** @internal Quaternion curves come from ib.quaternionCurve(keys, options). */
  constructor(handle, method, k, closed) {
    super(handle);
    this.method = method;
    this.k = k;
    this.closed = closed;
    this.segments = handle.segments();
    this.domain = Object.freeze([0, this.segments]);
    this.totalAngle = handle.totalAngle();
    Object.freeze(this);
  }

  keys() {
    return quatArrays(handleOf(this, 'QuaternionCurve.keys').keys());
  }

  controlPoints(i) {
    const fn = 'QuaternionCurve.controlPoints';
    const h = handleOf(this, fn);
    return quatArrays(h.controlPoints(integer(fn, 'i', i)));
  }

  at(u) {
    const fn = 'QuaternionCurve.at';
    return handleOf(this, fn).at(finite(fn, 'u', u));
  }

  sample(us, out) {
    const fn = 'QuaternionCurve.sample';
    const h = handleOf(this, fn);
    return batchWithBuffers(h, fn, [['us', us]], out, null, null, ([u0], o) => {
      const u = numbers(fn, 'us', u0);
      return h.sample(u, output(fn, o, 4 * u.length));
    });
  }

  angularVelocity(u) {
    const fn = 'QuaternionCurve.angularVelocity';
    return handleOf(this, fn).angularVelocity(finite(fn, 'u', u));
  }

  parameterAtFraction(f) {
    const fn = 'QuaternionCurve.parameterAtFraction';
    return handleOf(this, fn).parameterAtFraction(finite(fn, 'fraction', f));
  }
}

// ib.quaternion: the operations on single quaternions.
function quaternionNamespace(m) {
  const order = (fn, o) => choiceName(fn, 'order', o, EULER_ORDERS);

  return Object.freeze({
    identity: () => [0, 0, 0, 1],

    fromAxisAngle(axis, angle) {
      const fn = 'quaternion.fromAxisAngle';
      const a = vector(fn, 'axis', axis, 3);
      if (a[0] === 0 && a[1] === 0 && a[2] === 0) throw new RangeError(`${fn}: axis must be non-zero (got [0, 0, 0])`);
      return m.quatFromAxisAngle(a, finite(fn, 'angle', angle));
    },

    toAxisAngle(q) {
      const fn = 'quaternion.toAxisAngle';
      return m.quatToAxisAngle(unitQuat(fn, 'q', q));
    },

    fromEuler(angles, ord = 'XYZ') {
      const fn = 'quaternion.fromEuler';
      return m.quatFromEuler(vector(fn, 'angles', angles, 3, '[a, b, c]'), order(fn, ord));
    },

    toEuler(q, ord = 'XYZ') {
      const fn = 'quaternion.toEuler';
      return m.quatToEuler(unitQuat(fn, 'q', q), order(fn, ord));
    },

    fromMatrix(rotation) {
      const fn = 'quaternion.fromMatrix';
      return m.quatFromMatrix(new Float64Array(matrix(fn, 'm', rotation)));
    },

    toMatrix(q) {
      const fn = 'quaternion.toMatrix';
      return m.quatToMatrix(unitQuat(fn, 'q', q));
    },

    dot(a, b) {
      const fn = 'quaternion.dot';
      return m.quatDot(unitQuat(fn, 'a', a), unitQuat(fn, 'b', b));
    },

    closer(reference, q) {
      const fn = 'quaternion.closer';
      return m.quatCloser(unitQuat(fn, 'reference', reference), unitQuat(fn, 'q', q));
    },

    exp(pure) {
      const fn = 'quaternion.exp';
      const v = vector(fn, 'q', pure, 4, '[x, y, z, 0]');
      if (Math.abs(v[3]) > 1e-12) throw new RangeError(`${fn}: q must be a pure quaternion [x, y, z, 0] (got w = ${v[3]})`);
      return m.quatExp(v);
    },

    log(q) {
      const fn = 'quaternion.log';
      return m.quatLog(unitQuat(fn, 'q', q));
    },

    pow(q, t) {
      const fn = 'quaternion.pow';
      return m.quatPow(unitQuat(fn, 'q', q), finite(fn, 't', t));
    },

    // Plain arithmetic, in JS (no call into WASM).
    normalize(q) {
      const fn = 'quaternion.normalize';
      const v = vector(fn, 'q', q, 4, '[x, y, z, w]');
      const len = Math.hypot(v[0], v[1], v[2], v[3]);
      if (len === 0) throw new RangeError(`${fn}: q must be non-zero`);
      return v.map((x) => x / len);
    },

    multiply(a, b) {
      const fn = 'quaternion.multiply';
      const [ax, ay, az, aw] = vector(fn, 'a', a, 4, '[x, y, z, w]');
      const [bx, by, bz, bw] = vector(fn, 'b', b, 4, '[x, y, z, w]');
      return [
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
        aw * bw - ax * bx - ay * by - az * bz,
      ];
    },

    conjugate(q) {
      const [x, y, z, w] = vector('quaternion.conjugate', 'q', q, 4, '[x, y, z, w]');
      return [-x, -y, -z, w];
    },

    rotate(q, v) {
      const fn = 'quaternion.rotate';
      const [x, y, z, w] = unitQuat(fn, 'q', q);
      const [vx, vy, vz] = vector(fn, 'v', v, 3);
      // v' = v + 2 w (r x v) + 2 r x (r x v), r = (x, y, z)
      const tx = 2 * (y * vz - z * vy), ty = 2 * (z * vx - x * vz), tz = 2 * (x * vy - y * vx);
      return [vx + w * tx + (y * tz - z * ty), vy + w * ty + (z * tx - x * tz), vz + w * tz + (x * ty - y * tx)];
    },
  });
}

export function quaternionApi(m) {
  return {
    quaternion: quaternionNamespace(m),

    slerp(q1, q2, u, opts) {
      const fn = 'slerp';
      return m.slerp(unitQuat(fn, 'q1', q1), unitQuat(fn, 'q2', q2), finite(fn, 'u', u), interpOptions(fn, opts));
    },

    nlerp(q1, q2, u, opts) {
      const fn = 'nlerp';
      return m.nlerp(unitQuat(fn, 'q1', q1), unitQuat(fn, 'q2', q2), finite(fn, 'u', u), interpOptions(fn, opts));
    },

    // The fast path: only lengths and types are checked here (O(1)); the values are the core's.
    slerpBatch(q1s, q2s, us, out) {
      const fn = 'slerpBatch';
      const lengths = (na, nb, n) => {
        if (na !== 4 * n) throw new RangeError(`${fn}: q1s has ${na} numbers, expected 4 * us.length = ${4 * n}`);
        if (nb !== 4 * n) throw new RangeError(`${fn}: q2s has ${nb} numbers, expected 4 * us.length = ${4 * n}`);
      };
      return batchWithBuffers(m, fn, [['q1s', q1s], ['q2s', q2s], ['us', us]], out,
        ([na, nb, n]) => {
          lengths(na, nb, n);
          return 4 * n;
        },
        ([a, b, u], [, , n], o) => m.slerpBatchHeap(a, b, u, n, o),
        ([q1, q2, u0], o) => {
          const a = numbers(fn, 'q1s', q1);
          const b = numbers(fn, 'q2s', q2);
          const u = numbers(fn, 'us', u0);
          lengths(a.length, b.length, u.length);
          return m.slerpBatch(a, b, u, output(fn, o, 4 * u.length));
        });
    },

    quaternionCurve(keys, opts) {
      const fn = 'quaternionCurve';
      const o = options(fn, opts, { method: 'bezier', k: 1 / 3, closed: false });
      const method = choice(fn, 'options.method', o.method, METHODS);
      const flat = quatKeys(fn, 'keys', keys);
      const k = finite(fn, 'options.k', o.k);
      const closed = boolean(fn, 'options.closed', o.closed);
      return new QuaternionCurve(m.quaternionCurve(flat, METHODS[method], k, closed), METHODS[method], k, closed);
    },
  };
}
