// SPDX-License-Identifier: MIT
// Types shared by every topic: how points and numbers go in (checked by args.js).

/** One point: `[x, y]` or `[x, y, z]`. */
export type Point = readonly number[];

/**
 * Points in: an array of `[x, y]` or `[x, y, z]` (all the same length), or a flat
 * `Float64Array` / `number[]` (`x0, y0, [z0,] x1, ...`) together with `{ dim }` in the
 * options. Coordinates must be finite numbers. Inputs are never modified.
 */
export type PointsInput = readonly Point[] | Float64Array | readonly number[];

/** Parameters, distances or knots in: a `Float64Array` (passed without conversion) or numbers. */
export type NumbersInput = Float64Array | readonly number[];

/** Dimension of flat point input. */
export interface DimOption {
  /** Required for flat input (2 or 3); when given with an array of points, it must agree. */
  dim?: 2 | 3;
}
