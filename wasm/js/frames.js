// SPDX-License-Identifier: MIT
// Frames along a path (inbetween/frames.hpp): Frenet, rotation-minimizing and
// center-of-interest frames at many parameters at once, as interleaved Float64Arrays, or
// written into the caller's `out` (Float64Array / Float32Array / heap buffer of 12 numbers
// per u: the position, tangent, normal and binormal blocks one after the other).
// Options are checked here (an option that belongs to another method is a TypeError, so it
// is never silently ignored); the value rules (us in the domain, non-decreasing for the
// rotation-minimizing frame, degenerate set-ups) are the core's, arriving as RangeErrors.
import { Curve } from './curves.js';
import { boolean, choice, describe, finite, instanceHandle, isTypedArray, numbers, options, output, vector } from './args.js';
import { isHeapBuffer } from './heap.js';

const METHODS = ['frenet', 'rotationMinimizing', 'centerOfInterest'];  // the binding takes these names
const ONLY = {  // options that apply to one method only
  center: 'centerOfInterest', up: 'centerOfInterest',
  initialNormal: 'rotationMinimizing', closeTwist: 'rotationMinimizing', bank: 'rotationMinimizing',
};
const NONE = new Float64Array(0);
const BLOCKS = ['position', 'tangent', 'normal', 'binormal'];  // their order in out

const curveHandle = (fn, name, curve) => instanceHandle(fn, name, curve, Curve);

// A point or direction of 3 numbers (2 allowed: z = 0, for 2D scenes).
function vec3(fn, name, v) {
  const n = Array.isArray(v) || isTypedArray(v) ? (v.length === 2 ? 2 : 3) : 3;
  const a = vector(fn, name, v, n, '[x, y, z]');
  return new Float64Array(n === 2 ? [a[0], a[1], 0] : a);
}

// A fixed vector or a Curve: [vector, handle or null].
function pointOrPath(fn, name, v, fallback) {
  if (v === undefined) return [new Float64Array(fallback), null];
  if (v instanceof Curve) return [new Float64Array(3), curveHandle(fn, name, v)];
  if (!Array.isArray(v) && !isTypedArray(v))
    throw new TypeError(`${fn}: ${name} must be an [x, y, z] array or a Curve (got ${describe(v)})`);
  return [vec3(fn, name, v), null];
}

export function framesApi(m) {
  return {
    frames(curve, us, opts, out) {
      const fn = 'frames';
      const c = curveHandle(fn, 'curve', curve);
      // A heap buffer of us is read through a copy (the call may grow the memory under a view).
      const u = isHeapBuffer(us) ? us.slice() : numbers(fn, 'us', us);
      const o = options(fn, opts, {
        method: 'frenet', center: undefined, up: undefined, initialNormal: undefined, closeTwist: false, bank: 0,
      });
      const method = choice(fn, 'options.method', o.method, METHODS);
      for (const [key, only] of Object.entries(ONLY))
        if (opts?.[key] !== undefined && METHODS[method] !== only)
          throw new TypeError(`${fn}: options.${key} applies to method '${only}' only (method is '${METHODS[method]}')`);
      const [center, centerPath] = pointOrPath(fn, 'options.center', o.center, [0, 0, 0]);
      const [up, upPath] = pointOrPath(fn, 'options.up', o.up, [0, 1, 0]);
      const initialNormal = o.initialNormal === undefined ? NONE : vec3(fn, 'options.initialNormal', o.initialNormal);
      const closeTwist = boolean(fn, 'options.closeTwist', o.closeTwist), bank = finite(fn, 'options.bank', o.bank);
      const n3 = 3 * u.length;
      const heapOut = isHeapBuffer(out);
      if (heapOut && out.disposed) throw new Error(`${fn}: out is a disposed ${out.constructor.name}`);
      if (heapOut && out.length < 4 * n3) throw new RangeError(`${fn}: out holds ${out.length} numbers, needs ${4 * n3}`);
      const target = heapOut ? undefined : output(fn, out, 4 * n3);
      const r = m.frames(c, u, METHODS[method], center, centerPath, up, upPath, initialNormal, closeTwist, bank, target);
      if (heapOut) {
        // Written through a view made after the call (which may have grown the memory).
        const a = out.array;
        BLOCKS.forEach((key, k) => a.set(r[key], k * n3));
      }
      // With out, the four arrays are views of its blocks (of out.array for a heap buffer).
      const flat = heapOut ? out.array : target;
      if (flat) BLOCKS.forEach((key, k) => { r[key] = flat.subarray(k * n3, (k + 1) * n3); });
      r.filled = Object.freeze(r.filled.map((s) => Object.freeze(s)));
      return Object.freeze(r);
    },
  };
}
