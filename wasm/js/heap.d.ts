// SPDX-License-Identifier: MIT
/// <reference lib="esnext.disposable" />
// Float64Buffer and Float32Buffer: numbers in the WASM heap, the zero-copy path of the batch
// calls (heap.js).

/**
 * A Float64Array that lives in the WASM heap. Pass one as the input and one as `out` of a
 * batch call (`curve.points(us, out)`, `lattice.deform(vertices, options, out)`) and the core reads
 * and writes them in place: no copy into the heap, no copy out. A buffer on only one side
 * works too (it is copied through, which is correct but not faster).
 *
 * `array` is a view on the WASM memory; a call that grows the memory detaches earlier views,
 * so read `buffer.array` again after each call rather than keeping the view. The memory is
 * freed by `dispose()` (or `using`); a FinalizationRegistry frees forgotten buffers eventually.
 */
export class Float64Buffer {
  private constructor();
  /** Number of doubles. */
  readonly length: number;
  /** A view of the contents (a new view after the WASM memory has grown). Throws after dispose(). */
  readonly array: Float64Array;
  /** Whether dispose() has been called. */
  readonly disposed: boolean;
  /** Copies `values` in at `offset` (default 0); returns this buffer. */
  set(values: ArrayLike<number>, offset?: number): this;
  /** A plain Float64Array copy of the contents (or of [begin, end)). */
  slice(begin?: number, end?: number): Float64Array;
  /** Frees the heap memory now; calling it again does nothing. */
  dispose(): void;
  [Symbol.dispose](): void;
}

/**
 * A Float32Array that lives in the WASM heap: the zero-copy path for three.js / WebGL
 * geometry. Used like a Float64Buffer. The core computes in doubles: the float kernel of
 * `lattice.deform` converts blocks of points on the stack; the other batch calls stage a
 * Float32Buffer through a Float64 scratch buffer in the heap, reused from call to call (it
 * keeps the largest size used). Results are the double results rounded to float.
 *
 * For a three.js `BufferAttribute` on a buffer's memory, re-read `buffer.array` after each
 * call (the WASM memory may have grown) and hand the attribute the new view when it changed.
 */
export class Float32Buffer {
  private constructor();
  /** Number of floats. */
  readonly length: number;
  /** A view of the contents (a new view after the WASM memory has grown). Throws after dispose(). */
  readonly array: Float32Array;
  /** Whether dispose() has been called. */
  readonly disposed: boolean;
  /** Copies `values` in at `offset` (default 0), rounded to float; returns this buffer. */
  set(values: ArrayLike<number>, offset?: number): this;
  /** A plain Float32Array copy of the contents (or of [begin, end)). */
  slice(begin?: number, end?: number): Float32Array;
  /** Frees the heap memory now; calling it again does nothing. */
  dispose(): void;
  [Symbol.dispose](): void;
}

export interface HeapApi {
  /** A Float64Buffer of `length` zeros (an integer >= 1), or holding a copy of `values`. */
  float64Buffer(lengthOrValues: number | ArrayLike<number>): Float64Buffer;
  /** A Float32Buffer of `length` zeros (an integer >= 1), or holding `values` rounded to float. */
  float32Buffer(lengthOrValues: number | ArrayLike<number>): Float32Buffer;
}
