// SPDX-License-Identifier: MIT
/// <reference lib="esnext.disposable" />
// Motion along a path (C++ inbetween/motion.hpp, css.hpp): curve + arc length + ease, and
// Web Animations keyframes.
import type { Curve } from './curves.js';
import type { Ease } from './easing.js';
import type { BatchNumbers, BatchOut, NumbersInput } from './args.js';

export interface MotionOptions {
  /** Tolerance of the arc-length table, relative to the length, > 0. Default 1e-10. */
  tolerance?: number;
}

export interface KeyframesOptions {
  /**
   * 'offset-path': two keyframes moving `offset-distance` 0% -> 100% along `path()` (exact),
   * easing = the ease as CSS linear(); 2D curves of degree <= 3 only (else a RangeError).
   * 'transform': `samples` keyframes of `translate(x, y)` at even times, linear easing; any
   * curve (1D: translateX, 3D: translate3d). Default 'offset-path'.
   */
  mode?: 'offset-path' | 'transform';
  /** 'transform': number of keyframes, in [2, 100000]. Default 61. */
  samples?: number;
  /** 'offset-path': tolerance of the linear() easing (distance fraction), > 0. Default 1e-3. */
  tolerance?: number;
}

export interface OffsetPathKeyframe {
  /** `path("M ... C ...")` */
  offsetPath: string;
  /** `'0%'` or `'100%'` */
  offsetDistance: string;
}

export interface TransformKeyframe {
  /** In [0, 1], increasing. */
  offset: number;
  /** `translate(xpx, ypx)` (1D `translateX`, 3D `translate3d`). */
  transform: string;
}

/** Pass to `element.animate(keyframes, { duration, ...options })`. */
export interface Keyframes<K = OffsetPathKeyframe | TransformKeyframe> {
  keyframes: K[];
  /** `easing`: CSS linear() (offset-path) or 'linear' (transform: the ease is in the samples). */
  options: { easing: string };
}

/**
 * Motion along a path: at time t in [0, 1] the object is at arc length `ease(t) * length`
 * (clamped to [0, length] for an ease that overshoots).
 * Derivatives are per unit t (divide by the duration for seconds). Owns copies of its curve
 * and ease (valid after those are disposed) and C++ state: call `dispose()`.
 */
export declare class Motion implements Disposable {
  private constructor();
  /** Dimension of the curve (1, 2 or 3). */
  readonly dim: 1 | 2 | 3;
  /** Degree of the curve. */
  readonly degree: number;
  /** Arc length of the path. */
  readonly length: number;
  /** The ease's name. */
  readonly easeName: string;
  /** Whether `dispose()` has been called. */
  readonly disposed: boolean;

  /** The point at time t. */
  position(t: number): number[];
  /** dP/dt = T L ease'(t). */
  velocity(t: number): number[];
  /** |velocity| = L |ease'(t)|. */
  speed(t: number): number;
  /** d2P/dt2 = T L ease''(t) + kappa N (L ease'(t))^2. */
  acceleration(t: number): number[];
  /** Arc length at time t: ease(t) * length, unclamped (position() holds an overshooting ease at the path's ends). */
  distance(t: number): number;
  /** The curve parameter u at time t. */
  parameter(t: number): number;
  /** The fast path: positions at every t, interleaved (`dim` numbers each), new or written into `out`. */
  sample(ts: BatchNumbers): Float64Array;
  /** Into `out` (any BatchOut); returns `out`. */
  sample<O extends BatchOut>(ts: BatchNumbers, out: O): O;
  /** Keyframes for the Web Animations API. */
  toKeyframes(options: KeyframesOptions & { mode: 'transform' }): Keyframes<TransformKeyframe>;
  toKeyframes(options?: KeyframesOptions & { mode?: 'offset-path' }): Keyframes<OffsetPathKeyframe>;
  toKeyframes(options?: KeyframesOptions): Keyframes;
  /** Frees the C++ object now; calling it again does nothing. */
  dispose(): void;
  [Symbol.dispose](): void;
}

export interface SvgPathOptions {
  /** Significant digits of the numbers. Default 8. */
  digits?: number;
}

export interface MotionApi {
  /** A motion along `curve` timed by `ease` (omitted: constant speed). */
  motion(curve: Curve<1 | 2 | 3>, ease?: Ease, options?: MotionOptions): Motion;
  /** The distance-time function of a curve whose parameter is time (e.g. a fit): s(t) = length(uMin, u) / length, u mapped linearly from t. */
  impliedDistanceTime(curve: Curve<1 | 2 | 3>): Ease;
  /** The exact SVG / CSS path data (M, L, Q or C commands) of a 2D curve of degree <= 3. */
  svgPath(curve: Curve<1 | 2 | 3>, options?: SvgPathOptions): string;
}
