// SPDX-License-Identifier: MIT
// Types shared by every topic: how points and numbers go in (checked by args.js), and the
// `out` of the batch calls.
import type { Float32Buffer, Float64Buffer } from './heap.js';

/** One point: `[x, y]` or `[x, y, z]`. */
export type Point = readonly number[];

/**
 * Points in: an array of `[x, y]` or `[x, y, z]` (all the same length), or a flat
 * `Float64Array` / `Float32Array` / `number[]` (`x0, y0, [z0,] x1, ...`) together with
 * `{ dim }` in the options. Coordinates must be finite numbers. Inputs are never modified.
 */
export type PointsInput = readonly Point[] | Float64Array | Float32Array | readonly number[];

/**
 * Parameters, distances or knots in: a `Float64Array` or `Float32Array` (passed to the core
 * without a conversion in JS) or numbers.
 */
export type NumbersInput = Float64Array | Float32Array | readonly number[];

/** Numbers into a batch call: as `NumbersInput`, or a heap buffer (the zero-copy path). */
export type BatchNumbers = NumbersInput | Float64Buffer | Float32Buffer;

/** Points into a batch call: as `PointsInput`, or a heap buffer of flat coordinates. */
export type BatchPoints = PointsInput | Float64Buffer | Float32Buffer;

/**
 * Where a batch call writes its result: always the last argument, `out`, filled from its
 * start and returned. A `Float32Array` / `Float32Buffer` receives the double results rounded
 * to float (round to nearest). Without `out` the call returns a new `Float64Array`.
 */
export type BatchOut = Float64Array | Float32Array | Float64Buffer | Float32Buffer;

/** Dimension of flat point input. */
export interface DimOption {
  /** Required for flat input (2 or 3); when given with an array of points, it must agree. */
  dim?: 2 | 3;
}
