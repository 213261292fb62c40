// SPDX-License-Identifier: MIT
// Springs: a damped harmonic oscillator from 0 to 1 as an Ease (inbetween/spring.hpp).
import { Ease } from './easing.js';

/**
 * Options of `spring()`: either the physical form `{ mass, stiffness, damping, velocity }`
 * (SI units, time in seconds; motion.dev's defaults 1, 100, 10, 0) or the perceptual form
 * `{ duration, bounce }` (motion.dev's names and mapping: damping ratio 1 - bounce, mass 1,
 * stiffness from the decay envelope meeting 0.001 at `duration`; defaults 0.8 s, 0.25).
 * Giving `bounce` together with `mass`, `stiffness` or `damping` is a TypeError.
 */
export interface SpringOptions {
  /** > 0, kg. */
  mass?: number;
  /** > 0, N/m. */
  stiffness?: number;
  /** > 0, N s/m (an undamped spring never settles). */
  damping?: number;
  /** Initial velocity towards the target, distance fraction per second. Default 0. */
  velocity?: number;
  /** In (0, 1): the band |x - 1| <= restDelta that counts as settled. Default 1e-3. */
  restDelta?: number;
  /**
   * Perceptual form: the spring's duration in [0.01, 10] seconds. Physical form: optional
   * time span (> 0 s) instead of the settling time.
   */
  duration?: number;
  /** Perceptual form only: in [0, 0.95]; 0 is critically damped, larger bounces more. */
  bounce?: number;
}

/**
 * A spring ease: `at(t)` is the position at time `t * duration` seconds, moving from 0 towards
 * 1 and overshooting when under-damped; `velocity(t)` and `acceleration(t)` are d/dt of that
 * (so `velocity(t) / duration` is the physical velocity). Closed form in every damping regime.
 */
export declare class Spring extends Ease {
  protected constructor();
  readonly mass: number;
  readonly stiffness: number;
  readonly damping: number;
  /** The `velocity` option (velocity(t) is the ease's method). */
  readonly initialVelocity: number;
  readonly restDelta: number;
  /** Only for the perceptual form. */
  readonly bounce?: number;
  /**
   * Seconds that `at(t)` spans: the settling time for the physical form (unless given), the
   * given duration for the perceptual one.
   */
  readonly duration: number;
  /**
   * Seconds after which |x - 1| <= restDelta forever: the crossing of the band's edge on the
   * monotone piece after the last extremum outside the band (not the first entry).
   */
  readonly settleTime: number;
  /** damping / (2 sqrt(stiffness mass)): < 1 under-damped (bounces), 1 critical, > 1 over-damped. */
  readonly dampingRatio: number;
  /** sqrt(stiffness / mass), rad/s. */
  readonly naturalFrequency: number;
}

export interface SpringApi {
  /** A spring as an Ease (see SpringOptions for the two forms). */
  spring(options?: SpringOptions): Spring;
}
