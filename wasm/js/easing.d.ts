// SPDX-License-Identifier: MIT
/// <reference lib="esnext.disposable" />
// Speed control (C++ inbetween/easing.hpp, css.hpp): distance-time functions ("eases").
import type { BatchNumbers, BatchOut, NumbersInput } from './args.js';

/** One stop of a CSS `linear()` easing: output `s` at input `t`. */
export interface CssStop {
  t: number;
  s: number;
}

/** The result of `Ease.toCssLinear()`. */
export interface CssLinear {
  /** `"linear(0, 0.2 10%, ..., 1)"`: a value for CSS `animation-timing-function` / WAAPI `easing`. */
  css: string;
  /** Every stop, in order (a jump gives two stops at the same t). */
  stops: CssStop[];
  /**
   * Max |s(t) - linear(t)| found on a dense check of `css` parsed back and evaluated as CSS
   * Easing Level 2 does (only a jump's own input, and the ulps to its printed input where no
   * decimal reads back exactly, are not measured): always <= tolerance.
   */
  maxError: number;
}

export interface CssLinearOptions {
  /**
   * Max allowed |s(t) - linear(t)| in distance-fraction units, in [1e-7, 0.5]. Default 1e-3.
   * An export needing more than 20000 stops (steps(n) with n > 9999, or a tolerance too tight
   * for the ease), or an ease with |s| beyond 1e6, throws a RangeError.
   */
  tolerance?: number;
}

/** What `distanceTimeFromVelocity` did to make the distance covered come out as 1. */
export interface NormalizationReport {
  /** Distance covered by the velocity curve as given. */
  readonly originalDistance: number;
  /** The factor applied (to every key for 'scale', to the keys from `firstAdjusted` on for 'adjustEnd'; 1 for 'none'). */
  readonly factor: number;
  /** Index of the first key whose velocity was scaled. */
  readonly firstAdjusted: number;
  /** The key velocities after normalization. */
  readonly velocities: Float64Array;
}

/**
 * A distance-time function s(t): normalized time t in [0, 1] to the fraction of the distance
 * covered (usually s(0) = 0, s(1) = 1; key-based ones may back up, wait, start part way or
 * stop short), with its analytic derivatives. t outside [0, 1] (by more than 1e-12) throws a
 * RangeError. Owns C++ state: call `dispose()` (or declare it with `using`); after it every
 * method throws an Error.
 */
export declare class Ease implements Disposable {
  protected constructor();
  /** A short description, e.g. `"easeSine"`, `"cubicBezier(0.25, 0.1, 0.25, 1)"`. */
  readonly name: string;
  /** Only on eases from `distanceTimeFromVelocity()`. */
  readonly normalization?: NormalizationReport;
  /** Whether `dispose()` has been called. */
  readonly disposed: boolean;

  /** s(t). */
  at(t: number): number;
  /** ds/dt (+-Infinity at a vertical tangent, e.g. cubic-bezier(1, 0, 0, 1) at 1/2; never NaN). */
  velocity(t: number): number;
  /** d2s/dt2 (0 at a kink, where it is a Dirac). */
  acceleration(t: number): number;
  /** The fast path: s(t) for every t, in a new array or written into `out` (at least `ts.length` numbers; returned). */
  sample(ts: BatchNumbers): Float64Array;
  /** Into `out`; zero copy when `ts` and `out` are heap buffers (see Float64Buffer); returns `out`. */
  sample<O extends BatchOut>(ts: BatchNumbers, out: O): O;
  /** Times in (0, 1) where s jumps (`steps()`); empty for continuous eases. */
  discontinuities(): Float64Array;
  /** A CSS `linear()` easing within `tolerance` of s(t), with few stops (jumps get a double stop). */
  toCssLinear(options?: CssLinearOptions): CssLinear;
  /** `"cubic-bezier(x1, y1, x2, y2)"` when this ease is exactly one (cubicBezierEase, the Penner/CSS ones that are), else null. */
  toCssCubicBezier(): string | null;
  /** Frees the C++ object now; calling it again does nothing. */
  dispose(): void;
  [Symbol.dispose](): void;
}

/** An ease from `distanceTimeFromVelocity()`: always carries its normalization report. */
export interface VelocityEase extends Ease {
  readonly normalization: NormalizationReport;
}

export interface EaseSineConstantOptions {
  /** End of the sinusoidal ease-in, 0 <= k1 <= k2. Default 0.25. */
  k1?: number;
  /** Start of the sinusoidal ease-out, k1 <= k2 <= 1. Default 0.75. */
  k2?: number;
}

export interface EaseConstantAccelerationOptions {
  /** End of the constant acceleration, 0 <= t1 <= t2. Default 0.25. */
  t1?: number;
  /** Start of the constant deceleration, t1 <= t2 <= 1. Default 0.75. */
  t2?: number;
}

/** CSS `steps()` jump terms; the CSS spellings `jump-start` etc. are accepted too. */
export type StepJump = 'start' | 'end' | 'none' | 'both' | 'jump-start' | 'jump-end' | 'jump-none' | 'jump-both';

/** Robert Penner's easing names (`ib.pennerNames()` lists them at run time). */
export type PennerName =
  | 'linear'
  | `${'easeIn' | 'easeOut' | 'easeInOut'}${'Quad' | 'Cubic' | 'Quart' | 'Quint' | 'Sine' | 'Expo' | 'Circ' | 'Back' | 'Elastic' | 'Bounce'}`;

/** A distance key: s at time t. As `{ t, s }` or `[t, s]`. */
export type DistanceKey = { t: number; s: number } | readonly [t: number, s: number];

/** A velocity key: v (distance fraction per unit time) at time t. As `{ t, v, fixed? }` or `[t, v, fixed?]`. */
export type VelocityKey =
  | { t: number; v: number; fixed?: boolean }
  | readonly [t: number, v: number]
  | readonly [t: number, v: number, fixed: boolean];

export interface DistanceKeysOptions {
  /** true: monotone piecewise cubic (Fritsch-Carlson, no overshoot; keys non-decreasing in s); false: Catmull-Rom through the keys (may back up). Default true. */
  monotone?: boolean;
}

export interface VelocityOptions {
  /**
   * How the distance covered is made 1: 'scale' multiplies every velocity by 1 / distance;
   * 'adjustEnd' keeps the keys up to the last `fixed` one and scales those after it; 'none'
   * integrates as given. Default 'scale'.
   */
  normalize?: 'scale' | 'adjustEnd' | 'none';
  /** Velocity between keys: 'linear' or 'spline' (natural cubic). Default 'linear'. */
  interpolation?: 'linear' | 'spline';
}

/** The ease factories of the API object. */
export interface EasingApi {
  /** EQ 44: s(t) = (sin(t pi - pi/2) + 1) / 2. */
  easeSine(): Ease;
  /** EQ 45: sinusoidal ease-in on [0, k1], constant speed, sinusoidal ease-out on [k2, 1]. */
  easeSineConstant(options?: EaseSineConstantOptions): Ease;
  /** EQ 46-47: constant acceleration on [0, t1], constant velocity v0 = 2 / (t2 - t1 + 1), constant deceleration on [t2, 1]. */
  easeConstantAcceleration(options?: EaseConstantAccelerationOptions): Ease;
  /** CSS `cubic-bezier(x1, y1, x2, y2)`: x1, x2 in [0, 1], y1, y2 within +-1e300. */
  cubicBezierEase(x1: number, y1: number, x2: number, y2: number): Ease;
  /** CSS `steps(n, jump)`: n >= 1 (n >= 2 for 'none'); jump default 'end'. */
  steps(n: number, jump?: StepJump): Ease;
  /** Robert Penner's easing equation `name`, e.g. 'easeInOutCubic'; unknown names throw a RangeError listing the valid ones. */
  penner(name: PennerName | (string & {})): Ease;
  /** Every name `penner()` accepts. */
  pennerNames(): string[];
  /** Through (t, s) keys (>= 2, t in [0, 1] strictly increasing); s is held before the first and after the last key. */
  distanceTimeFromKeys(keys: readonly DistanceKey[], options?: DistanceKeysOptions): Ease;
  /** Integrates a velocity-time curve through the keys (first at t = 0, last at t = 1), normalized per `options.normalize`. */
  distanceTimeFromVelocity(keys: readonly VelocityKey[], options?: VelocityOptions): VelocityEase;
}
