// SPDX-License-Identifier: MIT
/// <reference lib="esnext.disposable" />
// Curves (C++ inbetween/curves.hpp): seven families built into one piecewise polynomial type.
import type { ArcLengthTable, ArcLengthTableOptions } from './arclength.js';
import type { BatchNumbers, BatchOut, DimOption, NumbersInput, PointsInput } from './args.js';

/** Continuity at a joint, weakest to strongest: a gap, positions meet, tangent directions agree, first derivatives equal, first and second derivatives equal. */
export type ContinuityClass = 'none' | 'C0' | 'G1' | 'C1' | 'C2';

/** The strongest continuity class holding at one joint. */
export interface KnotContinuity {
  /** Parameter of the joint (a closed curve's closing joint is reported at `domain[1]`). */
  u: number;
  continuity: ContinuityClass;
}

/** One segment in two bases, in its local parameter t in [0, 1]. */
export interface Segment {
  /** `degree + 1` Bezier control points. */
  bezier: number[][];
  /** Power-basis coefficients, ascending: for a cubic `[d, c, b, a]`, P(t) = a t^3 + b t^2 + c t + d. */
  power: number[][];
}

export interface ContinuityOptions {
  /** Quantities agree when they differ by less than this times (their magnitude + the curve's size). Default 1e-9. */
  relTolerance?: number;
}

export interface LengthOptions {
  /** Relative tolerance of the adaptive Gauss-Legendre integration, > 0. Default 1e-10. */
  tolerance?: number;
}

/** The result of `Curve.measure()`. */
export interface LengthResult {
  /** Signed arc length (negative when u2 < u1). */
  length: number;
  /**
   * Error of `length`: for 2D curves of degree <= 3 a proven bound (Gauss-Legendre error
   * bounds of every panel plus round-off); otherwise an upper estimate (sum of
   * |whole - halves| over the accepted panels).
   */
  errorEstimate: number;
  /** Number of accepted integration panels. */
  panels: number;
}

/**
 * A piecewise polynomial curve in 2D or 3D (1D for `fitPositionTime()` of numbers: then `D`
 * is 1 and every point is `[x]`), owning C++ state: call `dispose()` (or declare it
 * with `using`) when done; a FinalizationRegistry frees forgotten curves eventually.
 * Segment i covers `[breakpoints()[i], breakpoints()[i + 1]]`; u outside `domain` (by more
 * than round-off) throws a RangeError. After `dispose()` every method throws an Error.
 */
export declare class Curve<D extends 1 | 2 | 3 = 2 | 3> implements Disposable {
  private constructor();
  /** 2 or 3 (1 for a 1D fit): the number of coordinates of every point this curve returns. */
  readonly dim: D;
  /** Polynomial degree of every segment (3 for the cubic families). */
  readonly degree: number;
  /** Number of segments. */
  readonly segments: number;
  /** Whether the last segment returns to the first point. */
  readonly closed: boolean;
  /** `[uMin, uMax]`: `[0, segments]` except for B-splines with user knots. */
  readonly domain: readonly [number, number];
  /** Bounding-box diagonal of the control data: the size scale tolerances use. */
  readonly sizeScale: number;
  /** Whether `dispose()` has been called. */
  readonly disposed: boolean;

  /** The `segments + 1` segment boundaries (a copy). */
  breakpoints(): Float64Array;
  /** The point at u, `dim` numbers. */
  point(u: number): number[];
  /**
   * The fast path: the points at every u, interleaved (`x0, y0, [z0,] x1, ...`), copied out of
   * the WASM heap into a new array, or into `out` (at least `us.length * dim` numbers; the
   * first ones are written and `out` is returned). Reusing `out` across calls is fastest.
   */
  points(us: BatchNumbers): Float64Array;
  /**
   * Into `out` (a Float64Array, Float32Array or heap buffer). The zero-copy form: `us` and
   * `out` both heap buffers (`out` not overlapping `us`), read and written in place; returns
   * `out`. One side a buffer: copied through (the same numbers, no faster). See `Float64Buffer`.
   */
  points<O extends BatchOut>(us: BatchNumbers, out: O): O;
  /** d^order P / du^order at u (order >= 0; default 1; 0 above the degree). */
  derivative(u: number, order?: number): number[];
  /** Derivatives at every u (order default 1), interleaved and written like `points()`. */
  derivatives(us: BatchNumbers, order?: number): Float64Array;
  /** Into `out`, as `points()`; returns `out`. */
  derivatives<O extends BatchOut>(us: BatchNumbers, order: number | undefined, out: O): O;
  /** |P' x P''| / |P'|^3 at u; 0 where P' vanishes. */
  curvature(u: number): number;
  /** Segment i (0 <= i < segments) as Bezier control points and power-basis coefficients. */
  segment(i: number): Segment;
  /** Index of the segment holding u. */
  segmentAt(u: number): number;
  /** The local parameter t in [0, 1] of u within `segment`. */
  localParameter(u: number, segment: number): number;
  /** The continuity class at every interior joint (and the closing joint of a closed curve). */
  continuity(options?: ContinuityOptions): KnotContinuity[];
  /** Arc length over the whole domain. */
  length(options?: LengthOptions): number;
  /** Signed arc length from u1 (default `domain[0]`) to u2 (default `domain[1]`). */
  length(u1?: number, u2?: number, options?: LengthOptions): number;
  /** Arc length with its error estimate and panel count. */
  measure(options?: LengthOptions): LengthResult;
  measure(u1?: number, u2?: number, options?: LengthOptions): LengthResult;
  /** A parameter <-> distance table over the whole curve; it keeps its own copy of the curve. */
  arcLength(options?: ArcLengthTableOptions): ArcLengthTable;
  /** Frees the C++ curve now; calling it again does nothing. */
  dispose(): void;
  [Symbol.dispose](): void;
}

export interface ClosedOption {
  /** Add a segment from the last point back to the first. Default false. */
  closed?: boolean;
}

export interface HermiteOptions extends ClosedOption, DimOption {}

export interface CardinalOptions extends ClosedOption, DimOption {
  /** 0 is Catmull-Rom, 1 gives zero tangents; any finite value. Default 0. */
  tension?: number;
}

export interface CatmullRomOptions extends ClosedOption, DimOption {
  /** Knot spacing exponent: 0 uniform, 0.5 centripetal (no cusps), 1 chordal. Default 0.5. */
  alpha?: number;
}

export interface KochanekBartelsOptions extends ClosedOption, DimOption {
  /** T: > 0 tightens, < 0 slackens. Default 0. */
  tension?: number;
  /** C: != 0 breaks tangent continuity at the keys. Default 0. */
  continuity?: number;
  /** B: > 0 overshoots towards the next key, < 0 towards the last. Default 0. */
  bias?: number;
}

/** `closed: true` gives a periodic C2 spline instead of zero end curvature. */
export interface NaturalCubicOptions extends ClosedOption, DimOption {}

/** `closed: true` takes 3n control points, the last segment ending at the first point. */
export interface BezierOptions extends ClosedOption, DimOption {}

export interface BSplineOptions extends ClosedOption, DimOption {
  /** 1 <= degree <= controlPoints - 1. Default 3. */
  degree?: number;
  /** n + degree + 1 non-decreasing knots for n control points; omitted: generated (see `clamped`, `closed`). The parameter then runs over `[knots[degree], knots[n]]`. */
  knots?: NumbersInput;
  /** Generated knots: open uniform (end points interpolated) when true, uniform when false. Default true. */
  clamped?: boolean;
}

/** The curve factories and B-spline helpers of the API object. */
export interface CurvesApi {
  /** Cubic Hermite segments through `points` with the derivative `tangents[i]` (per unit u) at each. */
  hermite(points: PointsInput, tangents: PointsInput, options?: HermiteOptions): Curve;
  /** Cardinal spline: tangent (1 - tension) / 2 * (P[i+1] - P[i-1]); open ends extended by reflection. */
  cardinal(points: PointsInput, options?: CardinalOptions): Curve;
  /** Catmull-Rom spline (Barry-Goldman form) with knot spacing |P[i+1] - P[i]|^alpha. */
  catmullRom(points: PointsInput, options?: CatmullRomOptions): Curve;
  /** Kochanek-Bartels (TCB) spline. */
  kochanekBartels(points: PointsInput, options?: KochanekBartelsOptions): Curve;
  /** C2 interpolating cubic (global tridiagonal solve); open ends have zero curvature. */
  naturalCubic(points: PointsInput, options?: NaturalCubicOptions): Curve;
  /** Piecewise cubic Bezier: 3n + 1 control points make n segments. */
  bezier(controlPoints: PointsInput, options?: BezierOptions): Curve;
  /** B-spline curve (Cox-de Boor). */
  bspline(controlPoints: PointsInput, options?: BSplineOptions): Curve;
  /** N_{i,degree}(t) for `knots` (t equal to the domain's last knot belongs to the last non-empty span). */
  bsplineBasis(knots: NumbersInput, degree: number, i: number, t: number): number;
  /** The knot vector `bspline()` generates for `count` control points (degree + 1 <= count <= 2^24). */
  uniformKnots(count: number, degree: number, clamped?: boolean): Float64Array;
}
