// SPDX-License-Identifier: MIT
/// <reference lib="esnext.disposable" />
// Meshes (C++ inbetween/mesh.hpp): the indexed triangle mesh shared by the 3D topics, and its
// procedural generators.

/** A 3D point or vector: `[x, y, z]` or a typed array of 3. */
export type Vec3Like = readonly [number, number, number] | Float64Array | Float32Array;

/** A 3D point returned by the API. */
export type Point3 = [number, number, number];

/**
 * A mesh argument: a `Mesh`, or plain data with positions (3n numbers, or n `[x, y, z]`) and
 * triangles (3m indices, or m `[a, b, c]`), counter-clockwise seen from outside.
 */
export interface MeshInput {
  readonly positions: Float64Array | Float32Array | ArrayLike<number> | ReadonlyArray<readonly number[]>;
  readonly triangles: Uint32Array | ArrayLike<number> | ReadonlyArray<readonly number[]>;
}

/** `Mesh.topology()`. */
export interface MeshTopology {
  /** No boundary edge and no edge with more than two faces. */
  readonly closed: boolean;
  /** Every edge has one or two faces, used in opposite directions, and every vertex's faces form one fan. */
  readonly manifold: boolean;
  /** V - E + F over the vertices some triangle uses: 2 for a sphere-like closed mesh, 0 for a torus, 1 for a disc. */
  readonly eulerCharacteristic: number;
  /** Connected components (faces joined by shared edges). */
  readonly components: number;
  /** Undirected edges. */
  readonly edges: number;
  /** Edges with exactly one face. */
  readonly boundaryEdges: number;
  /** Edges with more than two faces. */
  readonly nonManifoldEdges: number;
}

/** `Mesh.closestPoint()`. */
export interface ClosestPoint {
  readonly point: Point3;
  /** Index of the triangle holding `point`. */
  readonly triangle: number;
  /** Barycentric coordinates of `point` in that triangle (sum 1). */
  readonly barycentric: Point3;
  /** Distance from the query point. */
  readonly distance: number;
}

/**
 * A checked triangle mesh owning C++ state (the mesh, plus its topology and spatial index once
 * something needed them): call `dispose()` or declare it with `using`. `positions` and
 * `triangles` are JS-side copies: treat them as read-only (changing them does not change the
 * C++ mesh). Any function taking a `MeshInput` takes a `Mesh`.
 */
export declare class Mesh implements Disposable, MeshInput {
  private constructor();
  /** x0, y0, z0, x1, ... */
  readonly positions: Float64Array;
  /** a0, b0, c0, a1, ... (counter-clockwise seen from outside). */
  readonly triangles: Uint32Array;
  readonly vertexCount: number;
  readonly triangleCount: number;
  /** Whether `dispose()` has been called. */
  readonly disposed: boolean;
  /** Unit vertex normals (area weighted), 3 numbers per vertex; (0, 0, 0) for an unused vertex. */
  vertexNormals(): Float64Array;
  /** Unit face normals `(b - a) x (c - a)` normalized, 3 numbers per triangle; (0, 0, 0) for a zero-area face. */
  faceNormals(): Float64Array;
  topology(): MeshTopology;
  /** 3 numbers per triangle: the triangle across edge e (corner e to corner e + 1), -1 on a boundary or non-manifold edge. */
  neighbours(): Float64Array;
  bounds(): { readonly min: Point3; readonly max: Point3 };
  /** The exact closest point of the mesh (builds the spatial index on first use). */
  closestPoint(p: Vec3Like): ClosestPoint;
  /** Builds the spatial index the surface paths use now instead of on their first call. */
  prepare(): this;
  dispose(): void;
  [Symbol.dispose](): void;
}

export interface TerrainOptions {
  /** Side of the square `[-size/2, size/2]^2` in x and z (y is up). Default 10. */
  size?: number;
  /** Quads per side, 1..2048 (`(resolution + 1)^2` vertices, `2 resolution^2` triangles). Default 64. */
  resolution?: number;
  /** Noise seed, an integer in [0, 2^32). Default 1. */
  seed?: number;
  /** Peak-to-peak height scale, >= 0 (heights stay within +-height/2). Default 1.5. */
  height?: number;
  /** Fractal noise octaves, 1..12. Default 4. */
  octaves?: number;
}

export interface PlaneGridOptions {
  /** Extent in x (> 0). Default 1. */
  width?: number;
  /** Extent in z (> 0). Default 1. */
  depth?: number;
  /** Quads along x, 1..4096. Default 1. */
  nx?: number;
  /** Quads along z, 1..4096. Default 1. */
  nz?: number;
}

export interface MeshApi {
  /** A checked mesh from positions and triangles (indices in range, three distinct per triangle, finite positions). */
  mesh(positions: MeshInput['positions'], triangles: MeshInput['triangles']): Mesh;
  /** A height field y = h(x, z) of smooth fractal value noise, deterministic per seed. */
  terrain(options?: TerrainOptions): Mesh;
  /** The height function `terrain()` samples, at any (x, z). */
  terrainHeight(options: TerrainOptions | undefined, x: number, z: number): number;
  /** A flat grid in the xz plane centred on the origin, normals +y. */
  planeGrid(options?: PlaneGridOptions): Mesh;
  /** An axis-aligned cube centred on the origin, each face `subdivisions` x `subdivisions` quads (1..512). Defaults size 1, subdivisions 1. */
  cube(options?: { size?: number; subdivisions?: number }): Mesh;
  /** A UV sphere: `segments` (3..4096) meridians, `rings` (2..4096) bands, shared poles. Defaults radius 1, 32, 16. */
  uvSphere(options?: { radius?: number; segments?: number; rings?: number }): Mesh;
  /** A torus around the y axis, `majorRadius > minorRadius > 0`. Defaults 1, 0.3, radial 32, tubular 16 (each 3..4096). */
  torus(options?: { majorRadius?: number; minorRadius?: number; radial?: number; tubular?: number }): Mesh;
  /** A cylinder along y from -height/2 to height/2; `capped` adds centre-vertex caps (closed). Defaults 0.5, 1, 32 segments, 1 stack, capped. */
  cylinder(options?: { radius?: number; height?: number; segments?: number; stacks?: number; capped?: boolean }): Mesh;
}
