// SPDX-License-Identifier: MIT
// Fitting (C++ inbetween/fit.hpp): a B-spline through position-time constraints.
import type { Curve } from './curves.js';

/** A position at time t: a number (1D), `[x, y]` or `[x, y, z]`. As `{ t, position }` or `[t, position]`. */
export type PositionConstraint<P extends number | readonly number[] = number | readonly number[]> =
  | { t: number; position: P }
  | readonly [t: number, position: P];

export interface FitOptions {
  /** B-spline degree, >= 1. Default 3. */
  degree?: number;
  /** Number of control points: omitted, as many as constraints (exact fit, EQ 51); else degree + 1 <= n <= distinct times (least squares, EQ 52). */
  controlPoints?: number;
}

/** The result of `fitPositionTime()`: the curve and how well it fits. */
export interface FitResult<D extends 1 | 2 | 3 = 1 | 2 | 3> {
  /** Clamped B-spline, parameter = time: `domain` is [t_min, t_max] of the constraints. Owns C++ state: dispose it. */
  readonly curve: Curve<D>;
  /** The B-spline control points, interleaved (`dim` numbers each). */
  readonly controlPoints: Float64Array;
  /** The knot vector used. */
  readonly knots: Float64Array;
  /** |P(t_j) - P_j| per constraint, in order. */
  readonly residuals: Float64Array;
  /** Root mean square of the residuals. */
  readonly rms: number;
  /** Whether the system was square (interpolation, EQ 51) rather than least squares. */
  readonly exact: boolean;
}

export interface FitApi {
  /**
   * Fits P(t) = sum B_i N_i,k(t) to (t_j, P_j) (EQ 48-52; least squares by Householder QR).
   * Throws a RangeError for NaN, fewer distinct times than control points (underdetermined)
   * or a singular system (Schoenberg-Whitney fails).
   */
  fitPositionTime(constraints: readonly PositionConstraint<number>[], options?: FitOptions): FitResult<1>;
  fitPositionTime(constraints: readonly PositionConstraint<readonly [number, number]>[], options?: FitOptions): FitResult<2>;
  fitPositionTime(constraints: readonly PositionConstraint<readonly [number, number, number]>[], options?: FitOptions): FitResult<3>;
  fitPositionTime(constraints: readonly PositionConstraint[], options?: FitOptions): FitResult;
}
