// SPDX-License-Identifier: MIT
// Paths on surfaces (C++ inbetween/surface.hpp): the plane-cut path (Fig. 74) and the downhill
// path (Fig. 75) on a triangle mesh.
import type { MeshInput, Point3, Vec3Like } from './mesh.js';

/**
 * Why a walk ended: `'reached'` (at `to`), `'boundary'` (off the mesh's edge or a non-manifold
 * edge), `'loop'` (the plane's cut came back to the start without meeting `to`: `to` is on
 * another piece of the cut), `'maxSteps'`, `'minimum'` (downhill: no way down), `'flat'`
 * (downhill: on a face with no slope).
 */
export type PathEndReason = 'reached' | 'boundary' | 'loop' | 'maxSteps' | 'minimum' | 'flat';

export interface DownhillPathResult {
  /** The path, 3 numbers per point, all on the mesh; the first is the start projected onto the mesh. */
  readonly points: Float64Array;
  /** `faces[i]` is the triangle holding points i and i + 1 (the last: the one holding the end). */
  readonly faces: Uint32Array;
  readonly reason: PathEndReason;
  /** Faces entered (plane path) or moves made (downhill). */
  readonly steps: number;
  /** Polyline length. */
  readonly length: number;
}

export interface SurfacePathResult extends DownhillPathResult {
  /** The cutting plane: a point (the start) and its unit normal. */
  readonly plane: { readonly point: Point3; readonly normal: Point3 };
}

export interface SurfacePathOptions {
  /** The cutting plane's normal (its part along to - from is removed). Default: (to - from) x (the sum of the two faces' normals). */
  normal?: Vec3Like;
  /** Points within tolerance x (bounding-box diagonal) of the mesh count as on it, in (0, 0.1]. Default 1e-5. */
  tolerance?: number;
  /** Faces to cross, >= 1. Default: the triangle count + 2 (always enough). */
  maxSteps?: number;
}

export interface DownhillPathOptions {
  /** Gravity, any non-zero vector. Default [0, -1, 0]. */
  gravity?: Vec3Like;
  /** As for surfacePath. Default 1e-5. */
  tolerance?: number;
  /** Moves, >= 1. Default 100000. */
  maxSteps?: number;
}

export interface SurfaceApi {
  /**
   * The curve where the plane through `from` and `to` (both on the mesh) cuts it, walked face
   * to face from `from` towards `to`. A `Mesh` keeps its spatial index between calls; plain
   * data is indexed per call. Throws a RangeError when a point is off the mesh, the mesh is
   * degenerate, or the plane only touches the mesh at `from`.
   */
  surfacePath(mesh: MeshInput, from: Vec3Like, to: Vec3Like, options?: SurfacePathOptions): SurfacePathResult;
  /** The path down from `from` following gravity projected onto each face, until a minimum, a flat face, the boundary or maxSteps. */
  downhillPath(mesh: MeshInput, from: Vec3Like, options?: DownhillPathOptions): DownhillPathResult;
}
