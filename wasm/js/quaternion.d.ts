// SPDX-License-Identifier: MIT
/// <reference lib="esnext.disposable" />
// Orientation (C++ inbetween/quaternion.hpp): unit quaternions [x, y, z, w], slerp (EQ 54),
// conversions, and curves through key orientations (Bezier Figs. 52-56, squad, Catmull-Rom).
import type { BatchNumbers, BatchOut, NumbersInput } from './args.js';

/** A quaternion out: `[x, y, z, w]` (the three.js / gl-matrix order; w is the scalar part). */
export type Quat = [number, number, number, number];
/** A quaternion in: `[x, y, z, w]` as an array or typed array (gl-matrix's Float32Array works). */
export type QuatInput = readonly [number, number, number, number] | Float64Array | Float32Array;
/** A 3-vector in. */
export type Vec3Input = readonly [number, number, number] | Float64Array | Float32Array;
/** A 3-vector out. */
export type Vec3 = [number, number, number];
/** Euler orders, applied intrinsically in the order named: 'XYZ' is R = Rx(a) Ry(b) Rz(c) (three.js's convention). */
export type EulerOrder = 'XYZ' | 'XZY' | 'YXZ' | 'YZX' | 'ZXY' | 'ZYX';
/**
 * A 3x3 rotation matrix in: 9 numbers **row-major** (`[m00, m01, m02, m10, ...]`, acting on
 * column vectors), or 3 rows of 3. three.js: `new Matrix3().set(...m)` takes this order;
 * `Matrix3.elements` is column-major (its transpose).
 */
export type Matrix3Input = readonly number[] | Float64Array | Float32Array | readonly (readonly number[])[];

export interface AxisAngle {
  /** Unit axis; `[1, 0, 0]` for the identity. */
  axis: Vec3;
  /** In [0, pi] radians (for the quaternion with w >= 0). */
  angle: number;
}

export interface InterpolationOptions {
  /** Take the shorter arc (q2 replaced by -q2 when q1 . q2 < 0, Fig. 51). Default true. */
  shortest?: boolean;
}

export type QuaternionMethod = 'bezier' | 'squad' | 'catmullRom';

export interface QuaternionCurveOptions {
  /**
   * 'bezier' (default): Figs. 52-55 control points `a_n = slerp(q_n, Bisect(Double(q_n-1, q_n),
   * q_n+1), k)`, `b_n = Double(a_n, q_n)`, evaluated by de Casteljau with slerps (Fig. 56).
   * 'squad': Shoemake's spherical quadrangle. 'catmullRom': the Barry-Goldman pyramid with slerps.
   */
  method?: QuaternionMethod;
  /** EQ 55's factor for the Bezier control points. Default 1/3. */
  k?: number;
  /** Add a segment from the last key back to the first (needs >= 3 keys). Default false. */
  closed?: boolean;
}

/**
 * A curve of orientations through key quaternions, owning C++ state: call `dispose()` (or
 * `using`). Segment i covers u in [i, i + 1]; u outside `[0, segments]` throws a RangeError.
 */
export declare class QuaternionCurve implements Disposable {
  private constructor();
  readonly method: QuaternionMethod;
  readonly k: number;
  readonly closed: boolean;
  /** Number of segments: keys - 1 (open) or keys (closed). */
  readonly segments: number;
  /** `[0, segments]`. */
  readonly domain: readonly [number, number];
  /** Total turning angle (radians) along the curve: the integral of |angular velocity| du. */
  readonly totalAngle: number;
  /** Whether `dispose()` has been called. */
  readonly disposed: boolean;

  /** The keys as used: each made the closer of q / -q to the one before (Fig. 51). */
  keys(): Quat[];
  /** The two inner control quaternions of segment i (a_i, b_i+1 for Bezier; s_i, s_i+1 for squad). */
  controlPoints(i: number): Quat[];
  /** The orientation at u (unit). */
  at(u: number): Quat;
  /** The fast path: orientations at every u, 4 numbers each (x, y, z, w), new or into `out` (>= 4 * us.length numbers). */
  sample(us: BatchNumbers): Float64Array;
  /** Into `out` (any BatchOut); returns `out`. */
  sample<O extends BatchOut>(us: BatchNumbers, out: O): O;
  /** Angular velocity (world frame, radians per unit u): dq/du = omega q / 2. */
  angularVelocity(u: number): Vec3;
  /** The u at which `fraction` (in [0, 1]) of `totalAngle` has been turned: constant angular speed. */
  parameterAtFraction(fraction: number): number;
  dispose(): void;
  [Symbol.dispose](): void;
}

/** Conversions and quaternion algebra (`ib.quaternion.*`). Orientations must be unit (within 1e-6). */
export interface QuaternionFunctions {
  /** `[0, 0, 0, 1]`. */
  identity(): Quat;
  /** Rotation by `angle` radians about `axis` (non-zero, any length). */
  fromAxisAngle(axis: Vec3Input, angle: number): Quat;
  toAxisAngle(q: QuatInput): AxisAngle;
  /** Euler angles `[a, b, c]` (radians) about the axes of `order` (default 'XYZ'), intrinsic. */
  fromEuler(angles: Vec3Input, order?: EulerOrder): Quat;
  /** The inverse of `fromEuler`; at gimbal lock c = 0. */
  toEuler(q: QuatInput, order?: EulerOrder): Vec3;
  /** From a rotation matrix (orthonormal, det +1 within 1e-6): 9 numbers row-major or 3 rows. */
  fromMatrix(m: Matrix3Input): Quat;
  /** The rotation matrix, 9 numbers row-major. */
  toMatrix(q: QuatInput): number[];
  /** EQ 53: the 4D dot product, cos of the angle between the quaternions. */
  dot(a: QuatInput, b: QuatInput): number;
  /** q or -q, whichever has dot >= 0 with `reference` (Fig. 51). */
  closer(reference: QuatInput, q: QuatInput): Quat;
  /** exp of a pure quaternion `[x, y, z, 0]`: a unit quaternion. */
  exp(pure: QuatInput): Quat;
  /** log of a unit quaternion: the pure quaternion `[angle/2 * axis, 0]`. */
  log(q: QuatInput): Quat;
  /** q^t (unit). */
  pow(q: QuatInput, t: number): Quat;
  /** q / |q| (computed in JS): make a nearly-unit quaternion acceptable. */
  normalize(q: QuatInput): Quat;
  /** The Hamilton product a b (rotate by b, then by a), in JS. */
  multiply(a: QuatInput, b: QuatInput): Quat;
  /** `[-x, -y, -z, w]`: the inverse of a unit quaternion, in JS. */
  conjugate(q: QuatInput): Quat;
  /** q v q* (unit q), in JS. */
  rotate(q: QuatInput, v: Vec3Input): Vec3;
}

export interface QuaternionApi {
  /** Conversions and algebra. */
  readonly quaternion: QuaternionFunctions;
  /** EQ 54: unit and NaN-free for equal, nearly equal and opposite inputs; any finite u (extrapolates outside [0, 1]). */
  slerp(q1: QuatInput, q2: QuatInput, u: number, options?: InterpolationOptions): Quat;
  /** Normalized linear interpolation (cheaper, not constant angular speed). */
  nlerp(q1: QuatInput, q2: QuatInput, u: number, options?: InterpolationOptions): Quat;
  /**
   * The fast path: `slerp(q1s[i], q2s[i], us[i])` (shortest arc) for every i; `q1s`, `q2s` hold
   * `us.length` quadruples `[x, y, z, w]` each (unit: checked by the core). One result
   * quadruple per u, new or written into `out` (>= 4 * us.length numbers).
   */
  slerpBatch(q1s: BatchNumbers, q2s: BatchNumbers, us: BatchNumbers): Float64Array;
  /** Into `out`; zero copy when q1s, q2s, us and out are heap buffers (see Float64Buffer); returns `out`. */
  slerpBatch<O extends BatchOut>(q1s: BatchNumbers, q2s: BatchNumbers, us: BatchNumbers, out: O): O;
  /** A curve through >= 2 unit keys (>= 3 closed): an array of `[x, y, z, w]` or flat quadruples. */
  quaternionCurve(keys: readonly QuatInput[] | Float64Array | readonly number[], options?: QuaternionCurveOptions): QuaternionCurve;
}
