// SPDX-License-Identifier: MIT
// mesh (inbetween/mesh.hpp): the shared triangle mesh as an owned JS class, and the
// procedural generators. A Mesh holds the C++ mesh (with its topology and spatial index built
// on first use and kept, so repeated surface paths on a big terrain do not rebuild them) and
// read-only copies of its positions / triangles on the JS side, so any function that takes
// plain { positions, triangles } (meshArrays in meshdata.js) takes a Mesh too.
import { Owned, handleOf } from './owned.js';
import { boolean, describe, finite, integer, isTypedArray, options } from './args.js';
import { meshArrays } from './meshdata.js';


let moduleRef = null;  // the Emscripten module, for the free functions Mesh methods call

export class Mesh extends Owned {
  /** @internal Meshes come from ib.mesh() and the generators. */
  constructor(handle) {
    super(handle);
    this.positions = handle.positions();
    this.triangles = handle.triangles();
    this.vertexCount = this.positions.length / 3;
    this.triangleCount = this.triangles.length / 3;
    Object.freeze(this);
  }

  /** Unit vertex normals (area weighted), 3 numbers per vertex. */
  vertexNormals() {
    return handleOf(this, 'Mesh.vertexNormals').vertexNormals();
  }

  /** Unit face normals, 3 numbers per triangle ((0, 0, 0) for a zero-area face). */
  faceNormals() {
    return handleOf(this, 'Mesh.faceNormals').faceNormals();
  }

  /** { closed, manifold, eulerCharacteristic, components, edges, boundaryEdges, nonManifoldEdges } */
  topology() {
    return Object.freeze(handleOf(this, 'Mesh.topology').topology());
  }

  /** Float64Array of 3 per triangle: the triangle across each edge (edge e: corner e to e + 1), or -1. */
  neighbours() {
    return handleOf(this, 'Mesh.neighbours').neighbours();
  }

  /** { min: [x, y, z], max: [x, y, z] } */
  bounds() {
    return Object.freeze(handleOf(this, 'Mesh.bounds').bounds());
  }

  /** The closest point of the mesh to p: { point, triangle, barycentric, distance }. */
  closestPoint(p) {
    const fn = 'Mesh.closestPoint';
    const h = handleOf(this, fn);
    return Object.freeze(moduleRef.surfaceClosestPoint(h, point3(fn, 'p', p)));
  }

  /**
   * Builds the spatial index surfacePath / downhillPath / closestPoint need now rather than
   * on their first call (e.g. while a page loads). Returns this.
   */
  prepare() {
    moduleRef.surfacePrepare(handleOf(this, 'Mesh.prepare'));
    return this;
  }
}

/** A finite [x, y, z] (array or typed array of 3) as a Float64Array. */
export function point3(fn, name, p) {
  if ((!Array.isArray(p) && !isTypedArray(p)) || p.length !== 3)
    throw new TypeError(`${fn}: ${name} must be an [x, y, z] point (got ${describe(p)}${Array.isArray(p) ? ` of length ${p.length}` : ''})`);
  const out = new Float64Array(3);
  for (let k = 0; k < 3; k++) out[k] = finite(fn, `${name}[${k}]`, p[k]);
  return out;
}

/**
 * The Embind handle for a mesh argument: a Mesh's own (fast), or a temporary one built from
 * plain { positions, triangles } (the caller deletes it: `temporary` is true).
 */
export function meshHandle(m, fn, name, mesh) {
  if (mesh instanceof Mesh) return { handle: handleOf(mesh, fn), temporary: false };
  const a = meshArrays(fn, name, mesh);
  return { handle: m.meshMake(a.positions, a.triangles), temporary: true };
}

const TERRAIN = { size: 10, resolution: 64, seed: 1, height: 1.5, octaves: 4 };

function terrainArgs(fn, opts) {
  const o = options(fn, opts, TERRAIN);
  // Not integer(): that one stops at 2^31 - 1, and seeds run to 2^32 - 1.
  const seed = finite(fn, 'options.seed', o.seed);
  if (!Number.isInteger(seed) || seed < 0 || seed > 0xffffffff)
    throw new RangeError(`${fn}: options.seed must be an integer in [0, 2^32) (got ${seed})`);
  return [finite(fn, 'options.size', o.size), integer(fn, 'options.resolution', o.resolution),
    seed, finite(fn, 'options.height', o.height), integer(fn, 'options.octaves', o.octaves)];
}

export function meshApi(m) {
  moduleRef = m;
  const make = (h) => new Mesh(h);
  return {
    mesh(positions, triangles) {
      const a = meshArrays('mesh', 'mesh', { positions, triangles });
      return make(m.meshMake(a.positions, a.triangles));
    },

    terrain(opts) {
      return make(m.meshTerrain(...terrainArgs('terrain', opts)));
    },

    terrainHeight(opts, x, z) {
      const fn = 'terrainHeight';
      const args = terrainArgs(fn, opts);
      return m.meshTerrainHeight(...args, finite(fn, 'x', x), finite(fn, 'z', z));
    },

    planeGrid(opts) {
      const fn = 'planeGrid';
      const o = options(fn, opts, { width: 1, depth: 1, nx: 1, nz: 1 });
      return make(m.meshPlaneGrid(finite(fn, 'options.width', o.width), finite(fn, 'options.depth', o.depth),
        integer(fn, 'options.nx', o.nx), integer(fn, 'options.nz', o.nz)));
    },

    cube(opts) {
      const fn = 'cube';
      const o = options(fn, opts, { size: 1, subdivisions: 1 });
      return make(m.meshCube(finite(fn, 'options.size', o.size), integer(fn, 'options.subdivisions', o.subdivisions)));
    },

    uvSphere(opts) {
      const fn = 'uvSphere';
      const o = options(fn, opts, { radius: 1, segments: 32, rings: 16 });
      return make(m.meshUvSphere(finite(fn, 'options.radius', o.radius), integer(fn, 'options.segments', o.segments),
        integer(fn, 'options.rings', o.rings)));
    },

    torus(opts) {
      const fn = 'torus';
      const o = options(fn, opts, { majorRadius: 1, minorRadius: 0.3, radial: 32, tubular: 16 });
      return make(m.meshTorus(finite(fn, 'options.majorRadius', o.majorRadius), finite(fn, 'options.minorRadius', o.minorRadius),
        integer(fn, 'options.radial', o.radial), integer(fn, 'options.tubular', o.tubular)));
    },

    cylinder(opts) {
      const fn = 'cylinder';
      const o = options(fn, opts, { radius: 0.5, height: 1, segments: 32, stacks: 1, capped: true });
      return make(m.meshCylinder(finite(fn, 'options.radius', o.radius), finite(fn, 'options.height', o.height),
        integer(fn, 'options.segments', o.segments), integer(fn, 'options.stacks', o.stacks),
        boolean(fn, 'options.capped', o.capped)));
    },
  };
}
