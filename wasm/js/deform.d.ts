// SPDX-License-Identifier: MIT
// Deformations (C++ inbetween/deform.hpp): warping a mesh from a seed vertex (Fig. 82,
// EQ 64), 2D grid deformation (Figs. 84-86, EQ 65), polyline deformation (Figs. 87-89) and
// Barr's global deformations taper, twist and bend (Figs. 90-92, EQ 66) about any axis.
//
// Vertices in: an array of points or a flat Float64Array / Float32Array / number[] interleaved
// (x, y, z for the 3D functions, x, y for the grid and polyline deformers; the dimension is
// implied). Vertices out: a fresh interleaved Float64Array, or the caller's `out` (the last
// argument). Inputs are never modified.
import type { BatchOut, BatchPoints, PointsInput } from './args.js';
import type { Vec3Input } from './quaternion.js';

/** An axis: a coordinate axis by name or a direction [x, y, z] (normalized; not zero). */
export type DeformAxis = 'x' | 'y' | 'z' | Vec3Input;

/** A mesh: positions (3n numbers, or [x, y, z] points) and triangles (3m indices, or [a, b, c]). */
export interface DeformMeshInput {
  positions: PointsInput;
  triangles: Uint32Array | readonly number[] | readonly (readonly number[])[];
}

// ---- warp (Fig. 82, EQ 64) -----------------------------------------------------------------

export interface WarpOptions {
  /**
   * Mesh neighbourhood: vertices up to `hops` edges from the seed move (default 1 when
   * `radius` is not given). A vertex i hops away moves by S(i / (hops + 1)) * displacement.
   * Needs the mesh's triangles. Give `hops` or `radius`, not both.
   */
  hops?: number;
  /** Distance neighbourhood: vertices within `radius` (> 0) of the seed move by S(d / radius) * displacement. */
  radius?: number;
  /** With `radius`: 'euclidean' (straight-line distance, default) or 'edges' (shortest path along mesh edges). */
  metric?: 'euclidean' | 'edges';
  /** EQ 64's shape parameter: k >= 0 gives 1 - x^(k+1) (rigid near the seed), k < 0 gives (1 - x)^(1-k) (sharp). Default 0 (linear). */
  k?: number;
}

// ---- global deformations (Barr 1984; Figs. 90-92, EQ 66) -------------------------------------

/** Where the deformation's axis line lies: `axis` through `origin`; the axial coordinate is measured from `origin`. */
export interface AxisOptions {
  /** Default 'z' for taper and twist, 'y' for bend (Barr's conventions). */
  axis?: DeformAxis;
  /** A point on the axis, where the axial coordinate is 0. Default [0, 0, 0]. */
  origin?: Vec3Input;
}

export interface TaperOptions extends AxisOptions {
  /**
   * The scale profile f(a) as keys [a, scale] in strictly increasing a (at least 1 key);
   * outside the keys the end scales hold. Coordinates across the axis are multiplied by
   * f(a). A linear taper from s0 at a0 to s1 at a1 is [[a0, s0], [a1, s1]]. Default
   * [[0, 1], [1, 0]] (a cone, full size at a = 0 to a point at a = 1).
   */
  profile?: readonly (readonly [number, number])[];
  /** 'linear' (default) or 'smooth' (monotone cubic through the keys: no overshoot). */
  interpolation?: 'linear' | 'smooth';
}

export interface TwistOptions extends AxisOptions {
  /** Twist rate in radians per unit along the axis: a point at axial coordinate a turns by rate * a about the axis (right-hand rule). Default 0. */
  rate?: number;
}

export interface BendOptions extends AxisOptions {
  /** The direction the axis bends towards (the centre of curvature side), made perpendicular to `axis`. Default 'z'. */
  direction?: DeformAxis;
  /** Bend rate k in radians per unit length (1/k is the bend radius; negative bends away from `direction`; 0 is no bend). Default 0. */
  rate?: number;
  /** The centre of the bend y0 (axial coordinate where the bend angle is 0). Default 0. */
  center?: number;
  /** The bend region [ymin, ymax] along the axis (ymin <= ymax); outside it the shape continues straight along the tangent. Default: unbounded. */
  region?: readonly [number, number];
}

/** One step of deformChain(). */
export type DeformStep =
  | ({ type: 'taper' } & TaperOptions)
  | ({ type: 'twist' } & TwistOptions)
  | ({ type: 'bend' } & BendOptions);

// ---- grid deformation (Figs. 84-86, EQ 65) ------------------------------------------------

export interface GridDeformerOptions {
  /** The rest grid's lower corner [x, y]. Default [0, 0]. */
  origin?: readonly [number, number];
  /** The rest grid's extent [width, height], both > 0. Default [1, 1]. */
  size?: readonly [number, number];
  /** Cells [nx, ny], each an integer 1..1024. Default [4, 4]. */
  cells?: readonly [number, number];
  /** Points outside the rest grid: 'keep' them where they are (default) or 'extrapolate' the nearest border cell's bilinear map. */
  outside?: 'keep' | 'extrapolate';
}

/**
 * A 2D grid of (nx + 1) x (ny + 1) vertices over a rectangle; points embedded in it follow
 * its moved vertices by bilinear interpolation in the rest cell they lie in (EQ 65).
 * Vertex (i, j) is number j * (nx + 1) + i in vertices(); it starts at origin + (i w / nx, j h / ny).
 */
export declare class GridDeformer implements Disposable {
  private constructor();
  readonly cells: readonly [number, number];
  readonly origin: readonly [number, number];
  readonly size: readonly [number, number];
  readonly outside: 'keep' | 'extrapolate';
  /** The current position of vertex (i, j), 0 <= i <= nx, 0 <= j <= ny. */
  vertex(i: number, j: number): [number, number];
  /** The rest (undeformed) position of vertex (i, j). */
  restVertex(i: number, j: number): [number, number];
  /** All current vertex positions, interleaved x, y, row by row (j outer). */
  vertices(): Float64Array;
  setVertex(i: number, j: number, p: readonly [number, number] | Float64Array): void;
  /** Sets every vertex: 2 (nx + 1) (ny + 1) numbers in vertices() order. */
  setVertices(vertices: PointsInput): void;
  /** Moves every vertex back to its rest position. */
  reset(): void;
  /** Maps rest-space points through the current grid (one shot). */
  deform(points: BatchPoints): Float64Array;
  /** Into `out` (any BatchOut, >= 2 numbers per point); returns `out`. */
  deform<O extends BatchOut>(points: BatchPoints, out: O): O;
  /** Stores rest-space points (replacing any stored before); returns how many. */
  embed(points: PointsInput): number;
  /** The stored points mapped through the current grid. */
  deformed(): Float64Array;
  /** Whether `dispose()` has been called. */
  readonly disposed: boolean;
  /** Frees the C++ object now (harmless twice); every method throws an Error after it. */
  dispose(): void;
  [Symbol.dispose](): void;
}

// ---- polyline deformation (Figs. 87-89) ------------------------------------------------------

/** Where points sit relative to a polyline: one entry per point. */
export interface PolylineRegions {
  /** The segment whose region holds the point (0 .. vertexCount - 2). */
  segment: Int32Array;
  /** Fraction along the segment's region, measured between its two boundary lines at the point's offset (0 at the first, 1 at the second; < 0 or > 1 beyond the end perpendiculars). */
  along: Float64Array;
  /** Signed distance from the segment's line (positive on the left, walking from vertex i to i + 1). */
  offset: Float64Array;
}

/**
 * A polyline drawn through a 2D figure (Fig. 87). The plane is cut into one region per
 * segment by the angle bisectors at interior vertices and the perpendiculars at the ends
 * (Fig. 88); a point is recorded by its segment, its offset from the segment's line and its
 * fraction between the region's boundaries, and is rebuilt from the same numbers against a
 * deformed polyline with the same vertex count (Fig. 89).
 */
export declare class PolylineDeformer implements Disposable {
  private constructor();
  readonly vertexCount: number;
  /** The rest polyline, interleaved x, y. */
  polyline(): Float64Array;
  /** The unit direction of each vertex's region boundary (end perpendiculars, interior bisectors), interleaved x, y. */
  boundaries(): Float64Array;
  regions(points: PointsInput): PolylineRegions;
  /** Maps points (given against the rest polyline) to their places against `newPolyline` (same vertex count). */
  deform(points: BatchPoints, newPolyline: PointsInput): Float64Array;
  /** Into `out` (any BatchOut, >= 2 numbers per point); returns `out`. */
  deform<O extends BatchOut>(points: BatchPoints, newPolyline: PointsInput, out: O): O;
  /** Stores points (recording their regions once); returns how many. */
  embed(points: PointsInput): number;
  /** The stored points rebuilt against `newPolyline`. */
  deformed(newPolyline: PointsInput): Float64Array;
  /** Whether `dispose()` has been called. */
  readonly disposed: boolean;
  /** Frees the C++ object now (harmless twice); every method throws an Error after it. */
  dispose(): void;
  [Symbol.dispose](): void;
}

/** The deform part of the API object. */
export interface DeformApi {
  /**
   * Warps a mesh (Fig. 82): the seed vertex moves by `displacement`, its neighbourhood (by
   * hops or radius) by the attenuated displacement S * displacement (EQ 64). Returns the new
   * positions (3 per vertex). With `radius` and metric 'euclidean' the triangles are not used
   * (a points array is accepted in place of the mesh).
   */
  warp(mesh: DeformMeshInput | PointsInput, seed: number, displacement: Vec3Input, options?: WarpOptions): Float64Array;
  /** Into `out` (any BatchOut, 3 numbers per vertex); returns `out`. */
  warp<O extends BatchOut>(mesh: DeformMeshInput | PointsInput, seed: number, displacement: Vec3Input, options: WarpOptions | undefined, out: O): O;
  /** The attenuation S of every vertex for warp() with the same arguments (1 at the seed, 0 outside the neighbourhood). */
  warpWeights(mesh: DeformMeshInput | PointsInput, seed: number, options?: WarpOptions): Float64Array;
  /** EQ 64's S(x) for x = i / (n + 1) or d / r in [0, 1] (clamped), shape k. */
  warpAttenuation(x: number, k: number): number;

  /** Barr's taper (Fig. 90): coordinates across the axis scaled by the profile at the axial coordinate. */
  taper(vertices: BatchPoints, options?: TaperOptions): Float64Array;
  /** Into `out` (any BatchOut, as long as the input); returns `out`. The same for twist, bend, deformChain. */
  taper<O extends BatchOut>(vertices: BatchPoints, options: TaperOptions | undefined, out: O): O;
  /** Barr's twist (Fig. 91): rotation about the axis by rate * axial coordinate. */
  twist(vertices: BatchPoints, options?: TwistOptions): Float64Array;
  twist<O extends BatchOut>(vertices: BatchPoints, options: TwistOptions | undefined, out: O): O;
  /** Barr's bend (EQ 66, corrected): the axis bent on a circle of radius 1/rate over the region, straight tangent continuation outside. */
  bend(vertices: BatchPoints, options?: BendOptions): Float64Array;
  bend<O extends BatchOut>(vertices: BatchPoints, options: BendOptions | undefined, out: O): O;
  /** The steps applied in order (each to the previous step's output), in one call. */
  deformChain(vertices: BatchPoints, steps: readonly DeformStep[]): Float64Array;
  deformChain<O extends BatchOut>(vertices: BatchPoints, steps: readonly DeformStep[], out: O): O;

  /** A 2D grid deformer (EQ 65). Dispose it when done. */
  gridDeformer(options?: GridDeformerOptions): GridDeformer;
  /** A polyline deformer for a rest polyline of at least 2 distinct consecutive vertices. Dispose it when done. */
  polylineDeformer(polyline: PointsInput): PolylineDeformer;
}

