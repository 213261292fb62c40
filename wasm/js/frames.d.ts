// SPDX-License-Identifier: MIT
// Frames along a path (C++ inbetween/frames.hpp): Frenet (EQ 56), center of interest
// (EQ 57-58) and rotation-minimizing frames.
import type { Curve } from './curves.js';
import type { BatchNumbers } from './args.js';
import type { Float32Buffer, Float64Buffer } from './heap.js';
import type { Vec3Input } from './quaternion.js';

export type FrameMethod = 'frenet' | 'rotationMinimizing' | 'centerOfInterest';

export interface FramesOptions {
  /** Default 'frenet'. */
  method?: FrameMethod;
  /** 'centerOfInterest': the point looked at, fixed `[x, y, z]` (default the origin) or a COI path evaluated at the same u. */
  center?: Vec3Input | readonly [number, number] | Curve;
  /** 'centerOfInterest': the up vector (default `[0, 1, 0]`), or an up path U(u): up = U(u) - P(u) (EQ 58). */
  up?: Vec3Input | readonly [number, number] | Curve;
  /** 'rotationMinimizing': the first frame's normal (projected normal to the first tangent). Default: the Frenet normal there (any perpendicular where undefined). */
  initialNormal?: Vec3Input | readonly [number, number];
  /** 'rotationMinimizing', closed curve sampled over its whole domain: spread the leftover twist so the frame closes. Default false. */
  closeTwist?: boolean;
  /** 'rotationMinimizing': lean into turns by bank * signed curvature (radians per unit curvature). Default 0. */
  bank?: number;
}

/**
 * One frame per u, each vector interleaved (3 numbers per u, 2D curves in z = 0). Every frame
 * is right-handed and orthonormal: binormal = tangent x normal. EQ 56's names: w = tangent,
 * u = binormal, v = -normal.
 */
export interface Frames {
  position: Float64Array;
  /** Frenet / RMF: the unit direction of motion; center of interest: the view direction. */
  tangent: Float64Array;
  /** Frenet: towards the centre of curvature; center of interest: the camera's up. */
  normal: Float64Array;
  /** tangent x normal (center of interest: the camera's right). */
  binormal: Float64Array;
  /** Frenet: the u spans `[u0, u1]` where the frame was undefined (straight runs, inflections) and filled in by interpolating the angle about the tangent (Fig. 60). */
  readonly filled: readonly (readonly [number, number])[];
  /** Rotation-minimizing with closeTwist: the twist angle spread over the curve (radians), else 0. */
  closingTwist: number;
}

/** Frames written into an `out` of type `A`: the four arrays are views of it. */
export interface FramesIn<A extends Float64Array | Float32Array> extends Omit<Frames, 'position' | 'tangent' | 'normal' | 'binormal'> {
  position: A;
  tangent: A;
  normal: A;
  binormal: A;
}

export interface FramesApi {
  /** Frames of a 2D or 3D curve at every u (in its domain; non-decreasing for 'rotationMinimizing'). */
  frames(curve: Curve, us: BatchNumbers, options?: FramesOptions): Frames;
  /**
   * The same, written into `out` (at least 12 numbers per u: the position, tangent, normal and
   * binormal blocks one after the other); the result's four arrays are views of those blocks
   * (of `out.array` for a heap buffer). A Float32 `out` gets each double rounded to float.
   */
  frames<Out extends Float64Array | Float32Array>(curve: Curve, us: BatchNumbers, options: FramesOptions | undefined, out: Out): FramesIn<Out>;
  frames(curve: Curve, us: BatchNumbers, options: FramesOptions | undefined, out: Float64Buffer): Frames;
  frames(curve: Curve, us: BatchNumbers, options: FramesOptions | undefined, out: Float32Buffer): FramesIn<Float32Array>;
}
