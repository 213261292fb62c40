// SPDX-License-Identifier: MIT
// Float64Buffer and Float32Buffer: typed arrays that live in the WASM heap, the zero-copy path
// of the batch calls. The usual batch call copies its input into the heap and its result out
// of it (three passes over memory besides the work); with a buffer for the input and one for
// `out`, the core reads and writes the buffers in place, as a native caller's arrays. A
// Float32Buffer (three.js / WebGL geometry) goes through a Float64 scratch buffer in the heap,
// reused from call to call: the core computes in doubles, the buffer gets them rounded to float.
//
// The view: growing the WASM memory (any call that allocates may) replaces its ArrayBuffer and
// leaves earlier views empty, so `buffer.array` makes a new view whenever the memory has moved.
// Read `buffer.array` after each call instead of keeping the typed array it returned.
// In the threaded module the memory is a SharedArrayBuffer that another thread may have grown:
// currentHeapBuffer() (wasm/glue/threads.pre.js) is its buffer as it is now.
import { disposeSymbol } from './owned.js';
import { describe, heapBufferBrand, integer, isTypedArray, numbers } from './args.js';

const registry = typeof FinalizationRegistry === 'function'
  ? new FinalizationRegistry(({ m, address }) => m.heapFree(address))
  : null;

// What Float64Buffer and Float32Buffer share; ArrayType is the element type.
class HeapBuffer {
  #m;
  #address;
  #ArrayType;
  #view = null;
  /** Number of elements. */
  length;

  constructor(m, length, ArrayType) {
    const address = m.heapAlloc(Math.ceil((length * ArrayType.BYTES_PER_ELEMENT) / 8));  // heapAlloc counts doubles
    if (!address) throw new RangeError(`${lowerFirst(new.target.name)}: cannot allocate ${length} numbers in the WASM heap`);
    this.#m = m;
    this.#address = address;
    this.#ArrayType = ArrayType;
    this.length = length;
    Object.freeze(this);
    registry?.register(this, { m, address }, this);
  }

  /** A typed-array view of the buffer (a new view after the WASM memory has grown). */
  get array() {
    return this.#arrayFor(`${this.constructor.name}.array`);
  }

  #arrayFor(fn) {
    const name = this.constructor.name;
    if (this.#address === 0) throw new Error(`${fn}: this ${name} has been disposed`);
    const heap = this.#m.currentHeapBuffer?.() ?? this.#m.HEAPF64.buffer;
    if (this.#view === null || this.#view.buffer !== heap) this.#view = new this.#ArrayType(heap, this.#address, this.length);
    return this.#view;
  }

  /** Copies `values` in at `offset` (default 0), like `TypedArray.prototype.set`. */
  set(values, offset = 0) {
    const fn = `${this.constructor.name}.set`;
    const view = this.#arrayFor(fn);
    const v = numbers(fn, 'values', values);
    integer(fn, 'offset', offset, 0);
    if (offset + v.length > this.length)
      throw new RangeError(`${fn}: values (${v.length} numbers) at offset ${offset} run past the buffer's length ${this.length}`);
    view.set(v, offset);
    return this;
  }

  /** A plain typed-array copy of the contents (it stays valid after dispose()). */
  slice(begin, end) {
    const fn = `${this.constructor.name}.slice`;
    const view = this.#arrayFor(fn);
    if (begin !== undefined) integer(fn, 'begin', begin);
    if (end !== undefined) integer(fn, 'end', end);
    return view.slice(begin, end);
  }

  /** Frees the heap memory now; the buffer is unusable afterwards. Calling it again does nothing. */
  dispose() {
    if (this.#address === 0) return;
    registry?.unregister(this);
    this.#m.heapFree(this.#address);
    this.#address = 0;
    this.#view = null;
  }

  get disposed() {
    return this.#address === 0;
  }

  [disposeSymbol]() {
    this.dispose();
  }

  /**
   * @internal The heap address for a batch call, or an Error naming the call. `owner` is the
   * module the call runs in, or an Embind handle of it: a buffer of another module instance
   * (a second load() through another URL of this package) is a TypeError, since its address
   * means nothing in this heap. Another copy of the package has other classes: its buffers
   * reach the copying path and are refused there by type.
   */
  static addressOf(buffer, fn, name, owner) {
    if (buffer.#address === 0) throw new Error(`${fn}: ${name} is a disposed ${buffer.constructor.name}`);
    if (moduleOfOwner(owner) !== buffer.#m)
      throw new TypeError(`${fn}: ${name} is a ${buffer.constructor.name} of another inbetween module instance ` +
        '(a buffer works only with the module whose load() made it)');
    return buffer.#address;
  }

  /** @internal The module a buffer lives in (for the scratch buffers of Float32 staging). */
  static moduleOf(buffer) {
    return buffer.#m;
  }
}

HeapBuffer.prototype[heapBufferBrand] = true;

const lowerFirst = (s) => s[0].toLowerCase() + s.slice(1);

// Every module instance made through this copy of the package, with the prototypes of its
// Embind classes: a batch call knows its module, or only a handle of it (methods), and each
// instance has classes of its own, so a handle's prototype tells its module.
const modules = [];
function registerModule(m) {
  const prototypes = new Set();
  for (const v of Object.values(m)) if (typeof v === 'function' && v.prototype) prototypes.add(v.prototype);
  modules.push({ m, prototypes });
}
function moduleOfOwner(owner) {
  for (const r of modules) if (r.m === owner || r.prototypes.has(Object.getPrototypeOf(owner))) return r.m;
  return undefined;
}

export class Float64Buffer extends HeapBuffer {
  /** @internal Buffers come from `ib.float64Buffer(...)`. */
  constructor(m, length) {
    super(m, length, Float64Array);
  }
}

export class Float32Buffer extends HeapBuffer {
  /** @internal Buffers come from `ib.float32Buffer(...)`. */
  constructor(m, length) {
    super(m, length, Float32Array);
  }
}

/** @internal Whether `v` is a Float64Buffer or a Float32Buffer. */
export const isHeapBuffer = (v) => v instanceof HeapBuffer;

// Float64 scratch buffers in the heap for Float32Buffers, one per argument slot (inputs, then
// `out`), per module; each keeps the largest size asked for, so a steady batch allocates nothing.
const scratchByModule = new WeakMap();
function scratch(m, slot, length) {
  let slots = scratchByModule.get(m);
  if (!slots) scratchByModule.set(m, (slots = []));
  if (!slots[slot] || slots[slot].length < length) {
    slots[slot]?.dispose();
    slots[slot] = new Float64Buffer(m, length);
  }
  return slots[slot];
}

/**
 * A batch call with inputs [[name, value], ...] -> `out` (outLength numbers, from the inputs'
 * lengths):
 * - every input and `out` heap buffers (and a heapCall): zero copy,
 *   heapCall(addresses, lengths, outAddress) on doubles; a Float32Buffer is staged through a
 *   Float64 scratch buffer; returns `out`;
 * - otherwise the copying path, copyCall(values, outArray | undefined), which returns the
 *   result array (a Float64Array or Float32Array `out` is filled by the binding); a heap
 *   buffer on some sides only is copied through (correct, not faster).
 * `out` must hold outLength(lengths) numbers and, as a Float64Buffer, must not overlap a
 * Float64Buffer input.
 */
export function batchWithBuffers(owner, fn, inputs, out, outLength, heapCall, copyCall) {
  const isBuf = inputs.map(([, v]) => v instanceof HeapBuffer);
  const outBuf = out instanceof HeapBuffer;
  if (!outBuf && !isBuf.includes(true)) return copyCall(inputs.map(([, v]) => v), out);
  const addresses = inputs.map(([name, v], k) => (isBuf[k] ? HeapBuffer.addressOf(v, fn, name, owner) : 0));
  const outAddress = outBuf ? HeapBuffer.addressOf(out, fn, 'out', owner) : 0;
  if (heapCall && outBuf && !isBuf.includes(false)) {
    const lengths = inputs.map(([, v]) => v.length);
    const need = outLength(lengths);
    if (out.length < need) throw new RangeError(`${fn}: out holds ${out.length} numbers, needs ${need}`);
    const direct = out instanceof Float64Buffer;
    inputs.forEach(([name, v], k) => {
      const a = addresses[k];
      if (direct && v instanceof Float64Buffer && a < outAddress + 8 * out.length && outAddress < a + 8 * v.length)
        throw new RangeError(`${fn}: out must not overlap ${name} (the results would overwrite the input)`);
    });
    const m = HeapBuffer.moduleOf(out);
    const staged = inputs.map(([, v], k) => {
      if (v instanceof Float64Buffer) return addresses[k];
      const s = scratch(m, k, v.length);
      s.array.set(v.array);
      return HeapBuffer.addressOf(s, fn, 'scratch', m);
    });
    const result = direct ? null : scratch(m, inputs.length, need);
    heapCall(staged, lengths, direct ? outAddress : HeapBuffer.addressOf(result, fn, 'scratch', m));
    if (!direct) out.array.set(result.array.subarray(0, need));
    return out;
  }
  // Some sides only: copy buffer inputs out of the heap first (a heap view dies if the call
  // grows the memory), and write a buffer `out` through a fresh view after the call.
  const values = inputs.map(([, v], k) => (isBuf[k] ? v.slice() : v));
  if (!outBuf) return copyCall(values, out);
  const result = copyCall(values, undefined);
  if (out.length < result.length) throw new RangeError(`${fn}: out holds ${out.length} numbers, needs ${result.length}`);
  out.array.set(result);
  return out;
}

// The contents of a new buffer: `length` zeros or a copy of `values` (numbers or a typed array).
function makeBuffer(m, Buffer, fn, lengthOrValues) {
  if (typeof lengthOrValues === 'number') {
    const n = lengthOrValues;
    if (!Number.isInteger(n) || n < 1) throw new RangeError(`${fn}: length must be an integer >= 1 (got ${n})`);
    const b = new Buffer(m, n);
    b.array.fill(0);
    return b;
  }
  const v = lengthOrValues;
  if (v instanceof BigInt64Array || v instanceof BigUint64Array) throw new TypeError(`${fn}: values must hold numbers, not BigInts`);
  if (!Array.isArray(v) && !isTypedArray(v)) throw new TypeError(`${fn}: expected a length or an array of numbers (got ${describe(v)})`);
  if (v.length < 1) throw new RangeError(`${fn}: values must hold at least 1 number (got 0)`);
  if (Array.isArray(v))
    for (let i = 0; i < v.length; i++)
      if (typeof v[i] !== 'number') throw new TypeError(`${fn}: values[${i}] must be a number (got ${describe(v[i])})`);
  const b = new Buffer(m, v.length);
  b.array.set(v);
  return b;
}

export function heapApi(m) {
  registerModule(m);
  return {
    /** A Float64Buffer of `length` zeros, or holding a copy of `values` (numbers or a typed array). */
    float64Buffer(lengthOrValues) {
      return makeBuffer(m, Float64Buffer, 'float64Buffer', lengthOrValues);
    },

    /** A Float32Buffer of `length` zeros, or holding `values` rounded to float. */
    float32Buffer(lengthOrValues) {
      return makeBuffer(m, Float32Buffer, 'float32Buffer', lengthOrValues);
    },
  };
}

