// SPDX-License-Identifier: MIT
/// <reference lib="esnext.disposable" />
// 3D shape interpolation (C++ inbetween/shape3d.hpp, Figs. 114-124): objects of different
// topology morphed by star-shaped ray sampling, axial slices, or sphere mapping with merged
// topology.
import type { MeshInput, Vec3Like } from './mesh.js';
import type { BatchOut } from './args.js';

/** A mesh as plain data: 3 numbers per vertex, 3 indices per triangle (counter-clockwise from outside). */
export interface MeshData {
  positions: Float64Array;
  triangles: Uint32Array;
}

/** `starKernel()`: the point farthest inside every face plane (a linear program). */
export interface KernelResult {
  /** `clearance > 1e-7 *` the bounding-box diagonal. */
  readonly starShaped: boolean;
  readonly point: readonly [number, number, number];
  /** The smallest signed distance from `point` to the face planes, inside positive. */
  readonly clearance: number;
}

/** An object's axis frame (axialInterpolator): z is the axis, x and y span the slices. */
export interface AxisFrame {
  readonly origin: readonly [number, number, number];
  readonly x: readonly [number, number, number];
  readonly y: readonly [number, number, number];
  readonly z: readonly [number, number, number];
  /** The object's extent along z, measured from origin. */
  readonly hMin: number;
  readonly hMax: number;
}

declare abstract class MeshInterpolator implements Disposable {
  /** Vertices and triangles of every in-between mesh. */
  readonly vertexCount: number;
  readonly triangleCount: number;
  /** The in-between mesh at t in [0, 1] (fresh arrays). t outside [0, 1] throws a RangeError. */
  at(t: number): MeshData;
  /** Only the positions at t (the triangles never change), written into `out` when given. */
  positionsAt(t: number): Float64Array;
  /** Into `out` (any BatchOut: a three.js position attribute's Float32Array); returns `out`. */
  positionsAt<O extends BatchOut>(t: number, out: O): O;
  /** A copy of the triangles (the same for every t). */
  triangles(): Uint32Array;
  /** Frees the C++ object; twice is harmless; afterwards every method throws. */
  dispose(): void;
  readonly disposed: boolean;
  [Symbol.dispose](): void;
}

/** Figs. 114-115: both objects sampled along the same rays from their kernel points. */
export declare class StarInterpolator extends MeshInterpolator {
  private constructor();
  readonly kernelA: KernelResult;
  readonly kernelB: KernelResult;
  /** The ray directions (unit, 3 per vertex): a geodesic icosphere whose triangles the meshes use. */
  readonly directions: Float64Array;
  /** Distances along each ray from each kernel point to each object. */
  readonly radiiA: Float64Array;
  readonly radiiB: Float64Array;
}

/** Figs. 116-119: slices perpendicular to each object's axis, interpolated in the axis frame. */
export declare class AxialInterpolator extends MeshInterpolator {
  private constructor();
  readonly slices: number;
  readonly rays: number;
  readonly frameA: AxisFrame;
  readonly frameB: AxisFrame;
}

/** Figs. 120-124: both objects on the unit sphere, edges overlaid into one merged mesh. */
export declare class SphereMapInterpolator extends MeshInterpolator {
  private constructor();
  /** Edge crossings of the overlay (Fig. 121). */
  readonly intersections: number;
  /** Face centres added where no corner fan avoids degenerate triangles (Fig. 122). */
  readonly steinerPoints: number;
  /** How many small rotations of B's sphere map were needed to leave a degenerate overlay (0 usually). */
  readonly perturbation: number;
  /** The projection centres (kernel points) of A and B. */
  readonly centerA: readonly [number, number, number];
  readonly centerB: readonly [number, number, number];
  /** Which sphere map each object got (see SphereMapping). */
  readonly mappingA: Exclude<SphereMapping, 'auto'>;
  readonly mappingB: Exclude<SphereMapping, 'auto'>;
  /** The merged mesh on the unit sphere (its topology). */
  merged(): MeshData;
  /** Each merged vertex's position on A (the mesh at t = 0) and on B (t = 1). */
  positions(): { a: Float64Array; b: Float64Array };
  /** The sphere maps of A's and B's own vertices (in their order; vertices no triangle uses are dropped first). */
  sphereMaps(): { a: Float64Array; b: Float64Array };
}

/**
 * The sphere map: `'central'` projection from a kernel point (star-shaped meshes),
 * spherical `'relaxation'`, or the front/back `'split'` of Fig. 123 (two disks, Tutte
 * embeddings, lifted to a cap and the rest of the sphere). `'auto'` (default) tries them in
 * that order (relaxation with a smaller work budget).
 */
export type SphereMapping = 'auto' | 'central' | 'relaxation' | 'split';

export interface SphereMapOptions {
  /** Default `'auto'`; a forced method throws when it fails. */
  mapping?: SphereMapping;
}

/** Fig. 123's cut of a genus-0 mesh into a front and a back disk (ib.sphereSplit). */
export interface SphereSplit {
  /** The cut loop's vertices in order, the front disk on the left. */
  loop: Uint32Array;
  /** Normalized arc length of each loop vertex (Fig. 124): its angle on the circle / 2 pi. */
  loopFractions: Float64Array;
  /** Per triangle: 0 in the front disk, 1 in the back disk. */
  back: Uint8Array;
  /** Per vertex [x, y]: its Tutte position in the unit disk of its own disk (loop vertices on the unit circle). */
  plane: Float64Array;
  /** The loop's latitude on the sphere, radians. */
  latitude: number;
  /** Which seed / growth rule gave the split (0 = the first). */
  attempt: number;
  /** Conjugate-gradient iterations of the Tutte solves. */
  solverIterations: number;
}

export interface StarOptions {
  /** Approximate ray count: a geodesic icosphere of 10 n^2 + 2 vertices nearest it (12..2000002). Default 2562. */
  directions?: number;
}

export interface AxialOptions {
  /** Slices along the axis, 2..4096. Default 32. */
  slices?: number;
  /** Points per slice, 3..4096. Default 48. */
  rays?: number;
  /** `'rays'` (default): each slice a star-shaped polygon sampled along rays from the axis (Fig. 117); `'contours'`: the plane-mesh contour at equal arc length (Fig. 119). */
  sampling?: 'rays' | 'contours';
  /** The axis directions (through each object's area centroid); default the principal axis. */
  axisA?: Vec3Like;
  axisB?: Vec3Like;
}

/** The Shape 3D part of the API object. */
export interface Shape3dApi {
  /** Whether a closed, outward mesh is star-shaped, and its best kernel point. */
  starKernel(mesh: MeshInput): KernelResult;
  /** The unit vertices and triangles of a geodesic icosphere of about `directions` vertices. */
  sphereDirections(directions: number): MeshData;
  /** A spiky ball, star-shaped about the origin. Defaults radius 1, spikes 6 (1..64), spike 0.6 ((-1, 10]), directions 642. */
  starShape(options?: { radius?: number; spikes?: number; spike?: number; directions?: number }): MeshData;
  /** A closed vase along y (not star-shaped). Defaults height 2, segments 48, stacks 48. */
  vase(options?: { height?: number; segments?: number; stacks?: number }): MeshData;
  /** A simple character (head, body, arms, legs), star-shaped, y up. Defaults height 2, directions 2562. */
  character(options?: { height?: number; directions?: number }): MeshData;
  /** A fold-over-free map of a closed genus-0 mesh onto the unit sphere: central projection (star-shaped meshes), spherical relaxation, or the front/back split (Fig. 123); `mapping` says which. */
  sphereMap(
    mesh: MeshInput,
    options?: SphereMapOptions,
  ): { positions: Float64Array; center: readonly [number, number, number]; method: string; mapping: Exclude<SphereMapping, 'auto'> };
  /** Fig. 123's split into two disks and their Tutte embeddings (what the 'split' mapping uses). */
  sphereSplit(mesh: MeshInput): SphereSplit;
  /** Fig. 124: two polylines given a vertex at every normalized distance either has. */
  associateByDistance(
    a: ReadonlyArray<readonly number[]>,
    b: ReadonlyArray<readonly number[]>,
    options?: { closed?: boolean },
  ): { a: Float64Array; b: Float64Array; fractions: Float64Array };
  /** Star-shaped objects (both closed, outward, star-shaped). */
  starInterpolator(meshA: MeshInput, meshB: MeshInput, options?: StarOptions): StarInterpolator;
  /** Axial slices (any closed meshes with an extent along their axes). */
  axialInterpolator(meshA: MeshInput, meshB: MeshInput, options?: AxialOptions): AxialInterpolator;
  /** Sphere mapping with merged topology (both closed, manifold, genus 0; see sphereMap for which map). */
  sphereMapInterpolator(meshA: MeshInput, meshB: MeshInput, options?: SphereMapOptions): SphereMapInterpolator;
}
