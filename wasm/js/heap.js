// SPDX-License-Identifier: MIT
// Float64Buffer: a Float64Array that lives in the WASM heap, the zero-copy path of the batch
// calls. The usual batch call copies its input into the heap and its result out of it (three
// passes over memory besides the work); with a buffer for the input and one for `out`, the
// core reads and writes the buffers in place, as a native caller's arrays.
//
// The view: growing the WASM memory (any call that allocates may) replaces its ArrayBuffer and
// leaves earlier views empty, so `buffer.array` makes a new view whenever the memory has moved.
// Read `buffer.array` after each call instead of keeping the Float64Array it returned.
import { disposeSymbol } from './owned.js';
import { describe, isTypedArray } from './args.js';

const registry = typeof FinalizationRegistry === 'function'
  ? new FinalizationRegistry(({ m, address }) => m.heapFree(address))
  : null;


export class Float64Buffer {
  #m;
  #address;
  #view = null;
  /** Number of doubles. */
  length;

  /** @internal Buffers come from `ib.float64Buffer(...)`. */
  constructor(m, length) {
    const address = m.heapAlloc(length);
    if (!address) throw new RangeError(`float64Buffer: cannot allocate ${length} doubles in the WASM heap`);
    this.#m = m;
    this.#address = address;
    this.length = length;
    Object.freeze(this);
    registry?.register(this, { m, address }, this);
  }

  /** A Float64Array view of the buffer (a new view after the WASM memory has grown). */
  get array() {
    if (this.#address === 0) throw new Error('Float64Buffer.array: this Float64Buffer has been disposed');
    const heap = this.#m.HEAPF64.buffer;
    if (this.#view === null || this.#view.buffer !== heap) this.#view = new Float64Array(heap, this.#address, this.length);
    return this.#view;
  }

  /** Copies `values` in at `offset` (default 0), like `Float64Array.prototype.set`. */
  set(values, offset = 0) {
    this.array.set(values, offset);
    return this;
  }

  /** A plain Float64Array copy of the contents (it stays valid after dispose()). */
  slice(begin, end) {
    return this.array.slice(begin, end);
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
   * @internal The heap address for a batch call, or an Error naming the call. One copy of the
   * package holds one module (load() is a singleton), so a buffer of this class belongs to the
   * module the call runs in; another copy's buffers are another class and are rejected as
   * "not a Float64Array" by the copying path.
   */
  static addressOf(buffer, fn, name) {
    if (buffer.#address === 0) throw new Error(`${fn}: ${name} is a disposed Float64Buffer`);
    return buffer.#address;
  }
}

/**
 * A batch call with inputs [[name, value], ...] -> `out` (outLength doubles, from the inputs'
 * lengths):
 * - every input and `out` Float64Buffers: zero copy, heapCall(addresses, lengths, outAddress);
 *   returns `out`;
 * - otherwise the copying path, copyCall(values, outArray | undefined), which returns the
 *   result array; a Float64Buffer on some sides only is copied through (correct, not faster).
 * `out` must hold outLength(lengths) doubles and, as a buffer, must not overlap an input.
 */
export function batchWithBuffers(fn, inputs, out, outLength, heapCall, copyCall) {
  const isBuf = inputs.map(([, v]) => v instanceof Float64Buffer);
  const outBuf = out instanceof Float64Buffer;
  if (!outBuf && !isBuf.includes(true)) return copyCall(inputs.map(([, v]) => v), out);
  const addresses = inputs.map(([name, v], k) => (isBuf[k] ? Float64Buffer.addressOf(v, fn, name) : 0));
  const outAddress = outBuf ? Float64Buffer.addressOf(out, fn, 'out') : 0;
  if (outBuf && !isBuf.includes(false)) {
    const lengths = inputs.map(([, v]) => v.length);
    const need = outLength(lengths);
    if (out.length < need) throw new RangeError(`${fn}: out holds ${out.length} numbers, needs ${need}`);
    inputs.forEach(([name, v], k) => {
      const a = addresses[k];
      if (a < outAddress + 8 * out.length && outAddress < a + 8 * v.length)
        throw new RangeError(`${fn}: out must not overlap ${name} (the results would overwrite the input)`);
    });
    heapCall(addresses, lengths, outAddress);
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

export function heapApi(m) {
  return {
    /**
     * A Float64Buffer of `length` zeros, or holding a copy of `values` (an array of numbers or
     * a typed array).
     */
    float64Buffer(lengthOrValues) {
      const fn = 'float64Buffer';
      if (typeof lengthOrValues === 'number') {
        const n = lengthOrValues;
        if (!Number.isInteger(n) || n < 1) throw new RangeError(`${fn}: length must be an integer >= 1 (got ${n})`);
        const b = new Float64Buffer(m, n);
        b.array.fill(0);
        return b;
      }
      const v = lengthOrValues;
      const ok = Array.isArray(v) || isTypedArray(v);
      if (v instanceof BigInt64Array || v instanceof BigUint64Array) throw new TypeError(`${fn}: values must hold numbers, not BigInts`);
      if (!ok) throw new TypeError(`${fn}: expected a length or an array of numbers (got ${describe(v)})`);
      if (v.length < 1) throw new RangeError(`${fn}: values must hold at least 1 number (got 0)`);
      if (Array.isArray(v))
        for (let i = 0; i < v.length; i++)
          if (typeof v[i] !== 'number') throw new TypeError(`${fn}: values[${i}] must be a number (got ${describe(v[i])})`);
      const b = new Float64Buffer(m, v.length);
      b.array.set(v);
      return b;
    },
  };
}

export const heapBindings = { functions: ['heapAlloc', 'heapFree'], classes: [] };
