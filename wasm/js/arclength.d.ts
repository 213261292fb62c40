// SPDX-License-Identifier: MIT
/// <reference lib="esnext.disposable" />
// Arc length (C++ inbetween/arclength.hpp): the parameter <-> distance table of a curve.
import type { BatchNumbers, BatchOut } from './args.js';

/** How the table's entries are made. */
export type ArcLengthMethod =
  /** Entries at the adaptive integration's subdivision points (exact lengths). */
  | 'adaptive'
  /** `samples` equal steps of u, s = sum of chord lengths. */
  | 'forward';

export interface ArcLengthTableOptions {
  /** Default 'adaptive'. */
  method?: ArcLengthMethod;
  /** 'forward': the number of steps of u, >= 1. Default 256. */
  samples?: number;
  /** Relative to the total length, > 0. Default 1e-10. */
  tolerance?: number;
}

/** The table itself: parameters and arc lengths from the start, both increasing. */
export interface ArcLengthEntries {
  u: Float64Array;
  s: Float64Array;
}

/**
 * Arc length s (in curve units, from the start) <-> parameter u, exact to `tolerance`. Owns
 * C++ state and its own copy of the curve (it stays valid after the curve is disposed): call
 * `dispose()` when done. After `dispose()` every method throws an Error.
 */
export declare class ArcLengthTable implements Disposable {
  private constructor();
  /** Dimension of the points returned. */
  readonly dim: 2 | 3;
  /** Total arc length. */
  readonly length: number;
  /** Absolute tolerance in curve units of `distance()` and `parameter()` (a relative tolerance below 64 ulps of the length acts as 64 ulps). */
  readonly tolerance: number;
  /** Error estimate of the exact lengths stored in the table. */
  readonly errorEstimate: number;
  /** The share of [0, length] (0 to 1) where `parameter(s)` answers from a certified polynomial piece in O(1). */
  readonly certifiedShare: number;
  readonly method: ArcLengthMethod;
  /** Whether `dispose()` has been called. */
  readonly disposed: boolean;

  /** s(u), the exact integral within `tolerance`; u inside the curve's domain. */
  distance(u: number): number;
  /** The table's own estimate of s(u): binary search and linear interpolation of the entries. */
  interpolate(u: number): number;
  /**
   * u(s) with |distance(u) - s| <= tolerance / 2; s in [0, length]. Mostly O(1): pieces of
   * equal length, each a polynomial certified at build time; a search and Newton elsewhere.
   */
  parameter(s: number): number;
  /** The fast path: u(s) for every s, in a new array or written into `out` (at least `ss.length` numbers; returned). */
  parameters(ss: BatchNumbers): Float64Array;
  /** Into `out`; zero copy when `ss` and `out` are heap buffers (see Float64Buffer); returns `out`. */
  parameters<O extends BatchOut>(ss: BatchNumbers, out: O): O;
  /** u at `fraction` (in [0, 1]) of the length. */
  parameterAtFraction(fraction: number): number;
  /** The point at arc length s. */
  pointAt(s: number): number[];
  /** The point at `fraction` (in [0, 1]) of the length. */
  pointAtFraction(fraction: number): number[];
  /** n >= 2 parameters at equal arc length, the first and last at the ends. */
  spacedParameters(n: number): Float64Array;
  /** n >= 2 points at equal arc length, interleaved like `Curve.points()`. */
  spacedPoints(n: number): Float64Array;
  /** A copy of the table's entries. */
  entries(): ArcLengthEntries;
  /** Frees the C++ table now; calling it again does nothing. */
  dispose(): void;
  [Symbol.dispose](): void;
}
