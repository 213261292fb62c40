// SPDX-License-Identifier: MIT
// Argument checking and conversion for every topic module (the one place for them): points
// to flat Float64Arrays, numbers, vectors, string choices, options, wrapped C++ objects.
// Wrong types throw TypeError, bad values RangeError; messages name the function and the
// argument ("catmullRom: points[3] has 3 coordinates, expected 2"). Inputs are read, never
// modified. Rules that depend on the maths (how many points a family needs, u inside the
// domain) are checked once, by the core.
import { handleOf } from './owned.js';

/** How a bad argument is shown in a message: `string "1"`, `an array`, `null`, ... */
export function describe(v) {
  if (v === null || v === undefined) return String(v);
  if (Array.isArray(v)) return 'an array';
  if (ArrayBuffer.isView(v)) return `a ${v.constructor.name}`;
  // A buffer of this copy carries heapBufferBrand; one of the same name without it comes from
  // another copy of the package, i.e. another module instance and heap.
  const name = typeof v === 'object' ? v.constructor?.name : undefined;
  if (name === 'Float64Buffer' || name === 'Float32Buffer')
    return v[heapBufferBrand] === true ? 'an object' : `a ${name} of another copy of the inbetween package (another module instance)`;
  return typeof v === 'object' ? 'an object' : `${typeof v} ${JSON.stringify(String(v))}`;
}

/**
 * A typed array of numbers (Float64Array, Uint8Array, ...): an ArrayBuffer view other than a
 * DataView and the BigInt arrays (their entries are BigInts, not numbers: a TypeError names the
 * argument, as for any other non-number input).
 */
export const isTypedArray = (v) => ArrayBuffer.isView(v) && !(v instanceof DataView) &&
  !(v instanceof BigInt64Array) && !(v instanceof BigUint64Array);

/**
 * `v` is a `Type` (Float64Array, Uint8Array, ...) itself: `instanceof` alone also accepts a
 * Proxy of one, whose length and contents the typed-array methods cannot read.
 */
export const isArrayOf = (v, Type) => ArrayBuffer.isView(v) && v instanceof Type;

// Set on Float64Buffer / Float32Buffer (heap.js), so an `out` buffer put where options go is
// recognized here without importing heap.js.
export const heapBufferBrand = Symbol('inbetween.heapBuffer');
const isOutLike = (v) => isTypedArray(v) || (v !== null && typeof v === 'object' && v[heapBufferBrand] === true);

/** Numbers given flat: a typed array, or an array whose first entry is a number. */
export const isFlatNumbers = (v) => isTypedArray(v) || (Array.isArray(v) && v.length > 0 && typeof v[0] === 'number');

/** A finite number, else TypeError (not a number) / RangeError (NaN, Infinity). */
export function finite(fn, name, v) {
  if (typeof v !== 'number') throw new TypeError(`${fn}: ${name} must be a number (got ${describe(v)})`);
  if (!Number.isFinite(v)) throw new RangeError(`${fn}: ${name} must be finite (got ${v})`);
  return v;
}

/** An integer (optionally >= min). */
export function integer(fn, name, v, min = -Infinity) {
  finite(fn, name, v);
  if (!Number.isInteger(v)) throw new RangeError(`${fn}: ${name} must be an integer (got ${v})`);
  if (v < min) throw new RangeError(`${fn}: ${name} must be >= ${min} (got ${v})`);
  if (Math.abs(v) > 0x7fffffff) throw new RangeError(`${fn}: ${name} is too large (got ${v})`);
  return v;
}

export function boolean(fn, name, v) {
  if (typeof v !== 'boolean') throw new TypeError(`${fn}: ${name} must be a boolean (got ${describe(v)})`);
  return v;
}

/**
 * Options merged over defaults. Unknown keys throw a TypeError: a misspelt option
 * ({ tenson: 0.5 }) would otherwise be silently ignored.
 */
export function options(fn, opts, defaults) {
  if (opts === undefined) return { ...defaults };
  if (isOutLike(opts))
    throw new TypeError(`${fn}: options must be an object (got ${describe(opts)}); out is the last argument, after the options (which may be undefined)`);
  if (opts === null || typeof opts !== 'object' || Array.isArray(opts))
    throw new TypeError(`${fn}: options must be an object (got ${describe(opts)})`);
  for (const key of Object.keys(opts)) {
    if (key === 'out' && !('out' in defaults))
      throw new TypeError(`${fn}: out is not an option: pass it as the last argument`);
    if (!(key in defaults))
      throw new TypeError(`${fn}: unknown option '${key}' (known: ${Object.keys(defaults).join(', ')})`);
  }
  const out = { ...defaults };
  for (const key of Object.keys(opts)) if (opts[key] !== undefined) out[key] = opts[key];
  return out;
}

/**
 * Numbers (parameters, knots, distances) as a Float64Array or Float32Array. Those two are
 * passed through untouched (the bindings copy them into the heap as doubles, TypedArray.set;
 * their values are checked by the core). Arrays and other typed arrays are copied into a
 * Float64Array; array entries must be numbers.
 */
export function numbers(fn, name, values) {
  if ((isArrayOf(values, Float64Array) || isArrayOf(values, Float32Array))) return values;
  if (isTypedArray(values)) return Float64Array.from(values);
  if (!Array.isArray(values))
    throw new TypeError(`${fn}: ${name} must be an array of numbers, a Float64Array or a Float32Array (got ${describe(values)})`);
  const out = new Float64Array(values.length);
  for (let i = 0; i < values.length; i++) {
    const v = values[i];
    if (typeof v !== 'number') throw new TypeError(`${fn}: ${name}[${i}] must be a number (got ${describe(v)})`);
    out[i] = v;
  }
  return out;
}

/**
 * An optional output Float64Array or Float32Array holding at least `n` numbers; undefined
 * passes through. The bindings fill it with TypedArray.set, which rounds doubles to float for
 * a Float32Array (round to nearest, as Math.fround).
 */
export function output(fn, out, n) {
  if (out === undefined) return undefined;
  if (out !== null && typeof out === 'object' && !isTypedArray(out) && 'out' in out)
    throw new TypeError(`${fn}: out is the array itself, as the last argument, not an { out } option`);
  if (!isArrayOf(out, Float64Array) && !isArrayOf(out, Float32Array))
    throw new TypeError(`${fn}: out must be a Float64Array or a Float32Array (got ${describe(out)})`);
  if (out.length < n) throw new RangeError(`${fn}: out holds ${out.length} numbers, needs ${n}`);
  return out;
}

/** A string option among `choices`, as its index: TypeError for a non-string, RangeError for another one. */
export function choice(fn, name, v, choices) {
  const list = choices.map((c) => `'${c}'`).join(', ');
  if (typeof v !== 'string') throw new TypeError(`${fn}: ${name} must be one of ${list} (got ${describe(v)})`);
  const i = choices.indexOf(v);
  if (i < 0) throw new RangeError(`${fn}: ${name} must be one of ${list} (got '${v}')`);
  return i;
}

/** A string option among `choices`, as the string itself (the bindings take enums by name). */
export function choiceName(fn, name, v, choices) {
  choice(fn, name, v, choices);
  return v;
}

/** A fixed-length vector of finite numbers as a plain array (TypeError / RangeError). */
export function vector(fn, name, v, n, what = `[${'xyzw'.slice(0, n).split('').join(', ')}]`) {
  if (!Array.isArray(v) && !isTypedArray(v))
    throw new TypeError(`${fn}: ${name} must be an array ${what} (got ${describe(v)})`);
  if (v.length !== n) throw new RangeError(`${fn}: ${name} must have ${n} numbers ${what} (got ${v.length})`);
  const out = new Array(n);
  for (let k = 0; k < n; k++) {
    const x = v[k];
    if (typeof x !== 'number') throw new TypeError(`${fn}: ${name}[${k}] must be a number (got ${describe(x)})`);
    if (!Number.isFinite(x)) throw new RangeError(`${fn}: ${name}[${k}] must be finite (got ${x})`);
    out[k] = x;
  }
  return out;
}

/** The live Embind handle of `v`, an instance of the wrapper class `Class` (TypeError otherwise). */
export function instanceHandle(fn, name, v, Class) {
  if (!(v instanceof Class)) {
    const article = /^[AEIOU]/.test(Class.name) ? 'an' : 'a';
    throw new TypeError(`${fn}: ${name} must be ${article} ${Class.name} (got ${describe(v)})`);
  }
  return handleOf(v, fn);
}

function checkDim(fn, dim) {
  if (typeof dim !== 'number') throw new TypeError(`${fn}: options.dim must be 2 or 3 (got ${describe(dim)})`);
  if (dim !== 2 && dim !== 3) throw new RangeError(`${fn}: options.dim must be 2 or 3 (got ${dim})`);
  return dim;
}

/**
 * Points as { flat: Float64Array (x0 y0 [z0] x1 ...), dim, count }. Accepts an array of
 * [x, y] / [x, y, z] (all the same length; `dim`, when given, must agree) or a flat
 * Float64Array / number[] with `dim`. Every coordinate must be a finite number.
 */
export function toPoints(fn, name, points, dim) {
  if (dim !== undefined) checkDim(fn, dim);
  if (isFlatNumbers(points)) {
    if (dim === undefined)
      throw new TypeError(`${fn}: ${name} is a flat array of numbers: pass options.dim (2 or 3)`);
    const flat = numbers(fn, name, points);
    if (flat.length % dim !== 0)
      throw new RangeError(`${fn}: ${name} has ${flat.length} numbers, not a multiple of dim = ${dim}`);
    for (let i = 0; i < flat.length; i++)
      if (!Number.isFinite(flat[i]))
        throw new RangeError(`${fn}: ${name}[${i}] (point ${Math.floor(i / dim)}) must be finite (got ${flat[i]})`);
    return { flat, dim, count: flat.length / dim };
  }
  if (!Array.isArray(points))
    throw new TypeError(`${fn}: ${name} must be an array of [x, y] / [x, y, z] points, or flat numbers (Float64Array, Float32Array) with dim (got ${describe(points)})`);
  const n = points.length;
  if (n === 0) return { flat: new Float64Array(0), dim: dim ?? 2, count: 0 };  // the core says how many it needs
  // The first point's type before its length (a Proxy of a typed array has no readable length).
  if (!Array.isArray(points[0]) && !isTypedArray(points[0]))
    throw new TypeError(`${fn}: ${name}[0] must be an [x, y] or [x, y, z] array (got ${describe(points[0])})`);
  const d = dim ?? points[0].length;
  const out = new Float64Array(n * (d === 2 || d === 3 ? d : 0));
  for (let i = 0; i < n; i++) {
    const p = points[i];
    if (!Array.isArray(p) && !isTypedArray(p))
      throw new TypeError(`${fn}: ${name}[${i}] must be an [x, y] or [x, y, z] array (got ${describe(p)})`);
    if (i === 0 && dim === undefined && p.length !== 2 && p.length !== 3)
      throw new RangeError(`${fn}: ${name}[0] has ${p.length} coordinates, expected 2 or 3`);
    if (p.length !== d)
      throw new RangeError(`${fn}: ${name}[${i}] has ${p.length} coordinates, expected ${d}`);
    for (let k = 0; k < d; k++) {
      const v = p[k];
      if (typeof v !== 'number') throw new TypeError(`${fn}: ${name}[${i}][${k}] must be a number (got ${describe(v)})`);
      if (!Number.isFinite(v)) throw new RangeError(`${fn}: ${name}[${i}][${k}] must be finite (got ${v})`);
      out[i * d + k] = v;
    }
  }
  return { flat: out, dim: d, count: n };
}

/**
 * Points of exactly `dim` coordinates as a flat Float64Array: flat input has that dim implied,
 * an array of points must have it (RangeError naming the dimension otherwise).
 */
export function pointsOfDim(fn, name, v, dim) {
  const p = toPoints(fn, name, v, isFlatNumbers(v) ? dim : undefined);
  if (p.count > 0 && p.dim !== dim)
    throw new RangeError(`${fn}: ${name} must be ${dim}D points (got ${p.dim} coordinates)`);
  return p.flat;
}

/** Interleaved numbers back to an array of points (small results: segment()). */
export function toPointArrays(flat, dim) {
  const out = [];
  for (let i = 0; i < flat.length; i += dim) out.push(Array.from(flat.subarray(i, i + dim)));
  return out;
}
