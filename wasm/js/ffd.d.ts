// SPDX-License-Identifier: MIT
/// <reference lib="esnext.disposable" />
// Free-form deformation (C++ inbetween/ffd.hpp; EQ 67-72, Figs. 93-103).
import type { BatchOut, BatchPoints } from './args.js';

/** Three numbers. */
export type LatticeVec3 = [number, number, number] | readonly number[] | Float64Array;
/** Points in: a flat Float64Array / number[] of 3n numbers, or an array of [x, y, z]. */
export type LatticeVertices = Float64Array | ArrayLike<number> | ReadonlyArray<readonly number[]>;
/** A 4 x 4 affine matrix as 16 numbers, column-major (three.js `Matrix4.elements` order). */
export type LatticeMatrix = ArrayLike<number>;

export type LatticeKind = 'box' | 'cylinder';
/** Points outside the lattice: left alone (`'keep'`) or mapped by the continued polynomial. */
export type LatticeOutside = 'keep' | 'extrapolate';

export interface LatticeOptions {
  /** `'box'` (default): a parallelepiped; `'cylinder'` (Fig. 96): control points in (r, theta, z). */
  kind?: LatticeKind;
  /** P0: the box's corner (s = t = u = 0), the cylinder's base centre. Default [0, 0, 0]. */
  origin?: LatticeVec3;
  /** Box: edge vector S (default [1, 0, 0]). Cylinder: the radius vector at theta = 0. */
  s?: LatticeVec3;
  /** Box: edge vector T (default [0, 1, 0]). Cylinder: the radius vector at theta = 90 degrees. */
  t?: LatticeVec3;
  /** Box: edge vector U (default [0, 0, 1]). Cylinder: the axis, base to top. */
  u?: LatticeVec3;
  /**
   * Box: (l, m, n), (l + 1)(m + 1)(n + 1) control points, each 1..64; one number for all
   * three. Default [3, 3, 3]. Cylinder: [radial divisions (rings - 1), control points
   * around (3..64), axial divisions]; default [2, 8, 2].
   */
  divisions?: number | readonly [number, number, number];
  /**
   * Per axis, 1 <= degree <= divisions (around a cylinder: <= points around - 1), <= 20.
   * degree = divisions is the classic Bernstein lattice (EQ 72); lower makes that axis a
   * uniform clamped B-spline (local edits). Default: the divisions (box); [l, min(3, m - 1), n] (cylinder).
   */
  degree?: number | readonly [number, number, number];
  /** Default `'keep'`. */
  outside?: LatticeOutside;
}

export interface LatticeDeformOptions {
  /**
   * An affine matrix applied to the vertices before deforming (the object placed in the
   * lattice's space: an object passing through a fixed deformed space, Fig. 101).
   */
  transform?: LatticeMatrix;
}

/**
 * A free-form deformation lattice owning C++ state: `dispose()` it (or `using`). Control
 * point (i, j, k) has the flat index `(i * counts[1] + j) * counts[2] + k`.
 */
export declare class Lattice implements Disposable {
  private constructor();
  readonly kind: LatticeKind;
  readonly origin: readonly number[];
  readonly s: readonly number[];
  readonly t: readonly number[];
  readonly u: readonly number[];
  readonly divisions: readonly number[];
  readonly degree: readonly number[];
  readonly outside: LatticeOutside;
  /** Control points per axis: divisions + 1 (around a cylinder: divisions[1]). */
  readonly counts: readonly [number, number, number];
  readonly controlPointCount: number;
  /** Whether dispose() has been called. */
  readonly disposed: boolean;
  /** The flat index of control point (i, j, k); RangeError out of range. */
  index(i: number, j: number, k: number): number;
  /** All control points, interleaved x y z, in index order (a copy). */
  controlPoints(): Float64Array;
  /** The undeformed control points (EQ 71 at the Greville abscissae), interleaved. */
  restPoints(): Float64Array;
  controlPoint(i: number, j: number, k: number): number[];
  setControlPoint(i: number, j: number, k: number, p: LatticeVec3): void;
  /** All control points at once: `controlPointCount` points. */
  setControlPoints(points: LatticeVertices): void;
  /** Every control point back to rest. */
  reset(): void;
  /** (s, t, u) by EQ 67-69 for a box; (r, theta in [0, 1), z) for a cylinder. */
  localCoordinates(p: LatticeVec3): number[];
  /** Inside the lattice (1e-12 margin). */
  contains(p: LatticeVec3): boolean;
  /** The deformed vertices (3 numbers each): EQ 72 (B-spline per axis when degree < divisions). */
  deform(vertices: LatticeVertices | BatchPoints, options?: LatticeDeformOptions): Float64Array;
  /**
   * Into `out` (at least the input's length; a Float32Array for three.js geometry) and
   * returned. Zero copy when `vertices` and `out` are both Float64Buffers or both
   * Float32Buffers (not overlapping) and there is no `transform` (see Float64Buffer).
   */
  deform<O extends BatchOut>(vertices: LatticeVertices | BatchPoints, options: LatticeDeformOptions | undefined, out: O): O;
  /** dX'/dX at p as 3 rows of 3 (the identity outside with `'keep'`). */
  jacobian(p: LatticeVec3): number[][];
  /** A new lattice: frame, rest and control points carried by an affine matrix (the tool moved, Figs. 99-100). */
  transformed(matrix: LatticeMatrix): Lattice;
  /** `transformed()` by a translation. */
  translated(offset: LatticeVec3): Lattice;
  /** Hierarchical FFD (Fig. 98): a new lattice, this one's control points deformed by `parent`, its frame unchanged. */
  deformedBy(parent: Lattice): Lattice;
  dispose(): void;
  [Symbol.dispose](): void;
}

/** Control points interpolated over time between key lattices (Figs. 102-103). */
export declare class LatticeKeys implements Disposable {
  private constructor();
  readonly times: readonly number[];
  readonly disposed: boolean;
  /** The lattice at time t (clamped to the key times): a new Lattice to dispose. */
  at(t: number): Lattice;
  /** `at(t).deform(vertices, options)`, disposing the lattice. */
  deform(t: number, vertices: LatticeVertices, options?: LatticeDeformOptions): Float64Array;
  dispose(): void;
  [Symbol.dispose](): void;
}

export interface LatticeJoinOptions {
  /** a's face at 1 along this axis meets b's face at 0. Default `'s'`. */
  face?: 's' | 't' | 'u';
  /** true: a is kept, b's first two planes are set; false (default): the shared plane moves. */
  keepA?: boolean;
  /** samples x samples points on the shared face for the report, 2..64. Default 9. */
  samples?: number;
}

/** Continuity measured on the shared face of two lattices. */
export interface LatticeContinuityReport {
  samples: number;
  /** Max |Fa(x) - Fb(x)| over the samples. */
  positionGap: number;
  /** Max entry of |Ja(x) - Jb(x)|, the one-sided Jacobians dX'/dX. */
  derivativeJump: number;
  /** derivativeJump over the largest Jacobian entry. */
  relativeJump: number;
  /** 'C1': gap <= 1e-9 size and relativeJump <= 1e-9; 'C0': only the gap; else 'none'. */
  continuity: 'C1' | 'C0' | 'none';
}

/** The ffd part of the API object. */
export interface FfdApi {
  /** A Sederberg-Parry lattice (EQ 67-72) or a cylindrical one (Fig. 96), at rest. */
  lattice(options?: LatticeOptions): Lattice;
  /**
   * C1 between adjacent box lattices (Fig. 95): b.origin = a.origin + a's axis along the face,
   * the other axes equal, b's face axis parallel to a's, the same counts and degrees across
   * the face. Sets the shared planes (and, with keepA, b's next plane) and reports.
   */
  joinLattices(a: Lattice, b: Lattice, options?: LatticeJoinOptions): LatticeContinuityReport;
  /** The same measurement, changing nothing. */
  latticeContinuity(a: Lattice, b: Lattice, options?: Omit<LatticeJoinOptions, 'keepA'>): LatticeContinuityReport;
  /** Sequential FFDs (Fig. 97): lattices[0] first, then lattices[1] on its result, ... */
  deformSequential(lattices: readonly Lattice[], vertices: LatticeVertices): Float64Array;
  /** Hierarchical FFDs (Fig. 98): points inside a child by the child carried by the parent, the rest by the parent. */
  deformHierarchical(parent: Lattice, children: readonly Lattice[], vertices: LatticeVertices): Float64Array;
  /** Key-framed lattices (Figs. 102-103): >= 2 keys of the same kind, frame and counts; times increasing. */
  latticeKeys(times: ArrayLike<number>, lattices: readonly Lattice[]): LatticeKeys;
}
