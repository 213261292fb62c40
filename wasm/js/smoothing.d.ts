// SPDX-License-Identifier: MIT
// Smoothing sampled data (C++ inbetween/smoothing.hpp): linear averaging (EQ 59), cubic
// estimates with parabolic ends (EQ 60-62, Figs. 64-68), convolution of the data's step
// function with a box, tent or Gaussian kernel (EQ 63, Figs. 69-72).
import type { NumbersInput, PointsInput } from './args.js';

/**
 * Data to smooth: 2D / 3D points as everywhere (`[[x, y], ...]`, or flat with `dim: 2 | 3`),
 * or a 1D signal as a flat `number[]` / `Float64Array` with `dim: 1`. Never modified.
 */
export type SmoothingInput = PointsInput;

export interface SmoothingDimOption {
  /** Required for flat input: 1 (a signal), 2 or 3; with an array of points it must agree. */
  dim?: 1 | 2 | 3;
}

export type SmoothingKernelName = 'box' | 'tent' | 'gaussian';
export type SmoothingEdges = 'clamp' | 'reflect' | 'shrink';
export type SmoothingEnds = 'parabolic' | 'fixed';

export interface SmoothLinearOptions extends SmoothingDimOption {
  /** Passes of EQ 59 (each from the previous pass), 0 .. 100000. Default 1. */
  iterations?: number;
  /** The last point joins the first (every point smoothed); open data keeps its two end points. Default false. */
  closed?: boolean;
}

export interface SmoothCubicOptions extends SmoothingDimOption {
  /**
   * Open data only. The next-to-end points always get the parabolic estimate (Fig. 67).
   * 'parabolic' (default): the end points too, from the parabola through their three neighbours (Fig. 68a);
   * 'fixed': the end points are kept (Fig. 68b).
   */
  ends?: SmoothingEnds;
  /** Passes, 0 .. 100000. Default 1. */
  iterations?: number;
  /** Default false. Needs at least 5 points either way. */
  closed?: boolean;
  /** The samples' parameters (one per point, strictly increasing): the cubic / parabola estimates are fitted at these. Default uniform. */
  times?: NumbersInput;
  /** Closed data with times: the period (> last - first time). Default: the span plus the mean spacing. */
  period?: number;
}

export interface SmoothingKernelOptions {
  /** Default 'gaussian'. */
  kernel?: SmoothingKernelName;
  /**
   * The kernel's HALF-width s (support [-s, s], EQ 63), in units of the abscissa: sample steps
   * without `times`. Gaussian: sigma = s / 3, truncated at s and renormalized. Default 3; > 0.
   * (Tent 1 is Fig. 72's 1/8, 3/4, 1/8; box 0.5 changes nothing.)
   */
  width?: number;
  /** Sample abscissae for non-uniform samples (one per point, strictly increasing). Default 0, 1, 2, ... */
  times?: NumbersInput;
  /**
   * Open data only. 'clamp' (default): the step function continues with the end values;
   * 'reflect': mirrored about the outer edges of the end steps; 'shrink': the kernel is cut
   * at the edges and renormalized.
   */
  edges?: SmoothingEdges;
  /** Periodic data (uniform: period n). Default false. */
  closed?: boolean;
  /** Closed data with times: the period (> last - first time). Default: the span plus the mean spacing. */
  period?: number;
}

export interface SmoothConvolveOptions extends SmoothingKernelOptions, SmoothingDimOption {}

export interface SmoothingKernelSampleOptions {
  /** Evenly spaced samples over [-width, width] (>= 2). Default 101. Not with `at`. */
  samples?: number;
  /** Evaluate at these u instead. */
  at?: NumbersInput;
  /** Sample G(u), the integral from -width to u (0 .. 1), instead of g(u). Default false. */
  integral?: boolean;
}

export interface SmoothingKernelSamples {
  /** The u values. */
  x: Float64Array;
  /** g(u) (normalized: integrates to 1) or G(u). */
  y: Float64Array;
}

/** The weight of each data sample in one smoothed value (Fig. 72c): indices increasing, weights > 0 summing to 1. */
export interface SmoothingStepWeights {
  indices: Int32Array;
  weights: Float64Array;
}

export interface SmoothingStepsOptions {
  times?: NumbersInput;
  closed?: boolean;
  period?: number;
}

export interface SmoothingApi {
  /** EQ 59, P'_i = (P_{i-1} + 2 P_i + P_{i+1}) / 4, iterated. At least 3 points. Interleaved result. */
  smoothLinear(points: SmoothingInput, options?: SmoothLinearOptions): Float64Array;
  /** Into `out` (at least n * dim numbers; may be the input array) and returned: no new array per call, the fastest path. */
  smoothLinear<O extends Float64Array | Float32Array>(points: SmoothingInput, options: SmoothLinearOptions | undefined, out: O): O;
  /**
   * EQ 60-62: each point averaged with the cubic through its two neighbours on each side
   * evaluated at its parameter, (-P_{i-2} + 4 P_{i-1} + 4 P_{i+1} - P_{i+2}) / 6 for uniform
   * samples; parabolic estimates near open ends. At least 5 points. Interleaved result.
   */
  smoothCubic(points: SmoothingInput, options?: SmoothCubicOptions): Float64Array;
  smoothCubic<O extends Float64Array | Float32Array>(points: SmoothingInput, options: SmoothCubicOptions | undefined, out: O): O;
  /** EQ 63: the step function of the data convolved with the kernel, at every sample. At least 2 points. Interleaved result. */
  smoothConvolve(points: SmoothingInput, options?: SmoothConvolveOptions): Float64Array;
  smoothConvolve<O extends Float64Array | Float32Array>(points: SmoothingInput, options: SmoothConvolveOptions | undefined, out: O): O;
  /** The normalized kernel g(u) (or its integral G(u)) sampled over [-width, width] or at given u. */
  smoothingKernel(kernel: SmoothingKernelName, width: number, options?: SmoothingKernelSampleOptions): SmoothingKernelSamples;
  /** The weights smoothConvolve gives each sample in its value at `index` of `count` samples, after the edge rule. */
  smoothingWeights(count: number, index: number, options?: SmoothingKernelOptions): SmoothingStepWeights;
  /** The step function's count + 1 edges (Fig. 70): step j is [e_j, e_j+1]; uniform: j - 1/2; else midpoints, half a spacing beyond the ends. */
  smoothingSteps(count: number, options?: SmoothingStepsOptions): Float64Array;
}
