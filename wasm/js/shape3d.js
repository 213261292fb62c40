// SPDX-License-Identifier: MIT
// shape3d (inbetween/shape3d.hpp): 3D shape interpolation between objects of different
// topology (Figs. 114-124): star-shaped ray sampling, axial slices, sphere mapping with
// merged topology, and the demo shapes. Arguments are checked and converted here (meshes by
// meshArrays: a Mesh or plain { positions, triangles }); the core checks the values (closed,
// star-shaped, genus 0) and its errors arrive as RangeErrors.
import { Owned, handleOf } from './owned.js';
import { boolean, choice, choiceName, describe, finite, integer, isTypedArray, options, output, toPoints } from './args.js';
import { meshArrays } from './meshdata.js';
import { batchWithBuffers } from './heap.js';


const deepFreeze = (o) => {
  for (const v of Object.values(o)) if (v && typeof v === 'object' && !ArrayBuffer.isView(v)) deepFreeze(v);
  return Object.freeze(o);
};

// t in [0, 1], checked here as both methods share one binding: the core's domain rule (within
// 1e-12 outside, round-off the core clamps; farther out refused), with this method's name.
function unitTime(fn, t) {
  finite(fn, 't', t);
  if (!(t >= -1e-12 && t <= 1 + 1e-12)) throw new RangeError(`${fn}: t must lie in [0, 1] (got ${t})`);
  return t;
}

// What the three interpolators share: at(t), positionsAt(t, out?), triangles().
class MeshInterpolator extends Owned {
  #name;
  #triangles;

  constructor(handle, name) {
    super(handle);
    this.#name = name;
    this.#triangles = handle.triangles();
    this.triangleCount = this.#triangles.length / 3;
  }

  /** The in-between mesh at t in [0, 1]: fresh { positions, triangles }. */
  at(t) {
    const fn = `${this.#name}.at`;
    const h = handleOf(this, fn);
    return { positions: h.positionsAt(unitTime(fn, t), undefined), triangles: this.#triangles.slice() };
  }

  /** Only the positions at t (the triangles never change): into `out` when given. */
  positionsAt(t, out) {
    const fn = `${this.#name}.positionsAt`;
    const h = handleOf(this, fn);
    const time = unitTime(fn, t);
    return batchWithBuffers(h, fn, [], out, null, null, (_, o) => h.positionsAt(time, output(fn, o, this.vertexCount * 3)));
  }

  /** A copy of the in-between mesh's triangles (the same for every t). */
  triangles() {
    handleOf(this, `${this.#name}.triangles`);
    return this.#triangles.slice();
  }
}

export class StarInterpolator extends MeshInterpolator {
  /** @internal From ib.starInterpolator(). */
  constructor(handle) {
    super(handle, 'StarInterpolator');
    const info = handle.info();
    this.vertexCount = info.vertexCount;
    this.kernelA = deepFreeze(info.kernelA);
    this.kernelB = deepFreeze(info.kernelB);
    this.directions = info.directions;
    this.radiiA = info.radiiA;
    this.radiiB = info.radiiB;
    Object.freeze(this);
  }
}

export class AxialInterpolator extends MeshInterpolator {
  /** @internal From ib.axialInterpolator(). */
  constructor(handle) {
    super(handle, 'AxialInterpolator');
    const info = handle.info();
    this.slices = info.slices;
    this.rays = info.rays;
    this.vertexCount = info.slices * info.rays + 2;
    this.frameA = deepFreeze(info.frameA);
    this.frameB = deepFreeze(info.frameB);
    Object.freeze(this);
  }
}

export class SphereMapInterpolator extends MeshInterpolator {
  #info;

  /** @internal From ib.sphereMapInterpolator(). */
  constructor(handle) {
    super(handle, 'SphereMapInterpolator');
    const info = handle.info();
    this.#info = info;
    this.vertexCount = info.vertexCount;
    this.intersections = info.intersections;
    this.steinerPoints = info.steiner;
    this.perturbation = info.perturbation;
    this.centerA = Object.freeze(info.centerA);
    this.centerB = Object.freeze(info.centerB);
    this.mappingA = info.mappingA;
    this.mappingB = info.mappingB;
    Object.freeze(this);
  }

  /** The merged mesh on the unit sphere: { positions (sphere points), triangles }. */
  merged() {
    handleOf(this, 'SphereMapInterpolator.merged');
    return { positions: this.#info.merged.slice(), triangles: this.triangles() };
  }

  /** Each merged vertex's position on A (t = 0) and on B (t = 1). */
  positions() {
    handleOf(this, 'SphereMapInterpolator.positions');
    return { a: this.#info.positionsA.slice(), b: this.#info.positionsB.slice() };
  }

  /** The sphere maps of A's and B's own vertices (B's turned if `perturbation` > 0). */
  sphereMaps() {
    handleOf(this, 'SphereMapInterpolator.sphereMaps');
    return { a: this.#info.mapA.slice(), b: this.#info.mapB.slice() };
  }
}

const mesh = (fn, name, m) => meshArrays(fn, name, m);

const MAPPINGS = ['auto', 'central', 'relaxation', 'split'];
const SAMPLINGS = ['rays', 'contours'];

function vector3(fn, name, v) {
  if ((!Array.isArray(v) && !isTypedArray(v)) || v.length !== 3)
    throw new TypeError(`${fn}: ${name} must be an [x, y, z] vector (got ${describe(v)})`);
  const out = new Float64Array(3);
  for (let k = 0; k < 3; k++) out[k] = finite(fn, `${name}[${k}]`, v[k]);
  return out;
}

export function shape3dApi(m) {
  return {
    starKernel(meshIn) {
      const a = mesh('starKernel', 'mesh', meshIn);
      return deepFreeze(m.shape3dStarKernel(a.positions, a.triangles));
    },

    sphereDirections(directions) {
      return m.shape3dSphereDirections(integer('sphereDirections', 'directions', directions));
    },

    starShape(opts) {
      const fn = 'starShape';
      const o = options(fn, opts, { radius: 1, spikes: 6, spike: 0.6, directions: 642 });
      return m.shape3dStarShape(finite(fn, 'options.radius', o.radius), integer(fn, 'options.spikes', o.spikes),
        finite(fn, 'options.spike', o.spike), integer(fn, 'options.directions', o.directions));
    },

    vase(opts) {
      const fn = 'vase';
      const o = options(fn, opts, { height: 2, segments: 48, stacks: 48 });
      return m.shape3dVase(finite(fn, 'options.height', o.height), integer(fn, 'options.segments', o.segments),
        integer(fn, 'options.stacks', o.stacks));
    },

    character(opts) {
      const fn = 'character';
      const o = options(fn, opts, { height: 2, directions: 2562 });
      return m.shape3dCharacter(finite(fn, 'options.height', o.height), integer(fn, 'options.directions', o.directions));
    },

    sphereMap(meshIn, opts) {
      const fn = 'sphereMap';
      const o = options(fn, opts, { mapping: 'auto' });
      const a = mesh(fn, 'mesh', meshIn);
      const r = m.shape3dSphereMap(a.positions, a.triangles, choiceName(fn, 'options.mapping', o.mapping, MAPPINGS));
      return { positions: r.positions, center: Object.freeze(r.center), method: r.method, mapping: r.mapping };
    },

    sphereSplit(meshIn) {
      const a = mesh('sphereSplit', 'mesh', meshIn);
      return m.shape3dSphereSplit(a.positions, a.triangles);
    },

    associateByDistance(a, b, opts) {
      const fn = 'associateByDistance';
      const o = options(fn, opts, { closed: false });
      const pa = toPoints(fn, 'a', a, 3), pb = toPoints(fn, 'b', b, 3);
      return m.shape3dAssociate(pa.flat, pb.flat, boolean(fn, 'options.closed', o.closed));
    },

    starInterpolator(meshA, meshB, opts) {
      const fn = 'starInterpolator';
      const o = options(fn, opts, { directions: 2562 });
      const a = mesh(fn, 'meshA', meshA), b = mesh(fn, 'meshB', meshB);
      return new StarInterpolator(m.shape3dMakeStar(a.positions, a.triangles, b.positions, b.triangles,
        integer(fn, 'options.directions', o.directions)));
    },

    axialInterpolator(meshA, meshB, opts) {
      const fn = 'axialInterpolator';
      const o = options(fn, opts, { slices: 32, rays: 48, sampling: 'rays', axisA: undefined, axisB: undefined });
      const contours = choice(fn, 'options.sampling', o.sampling, SAMPLINGS) === 1;
      const a = mesh(fn, 'meshA', meshA), b = mesh(fn, 'meshB', meshB);
      const axisA = o.axisA === undefined ? undefined : vector3(fn, 'options.axisA', o.axisA);
      const axisB = o.axisB === undefined ? undefined : vector3(fn, 'options.axisB', o.axisB);
      return new AxialInterpolator(m.shape3dMakeAxial(a.positions, a.triangles, b.positions, b.triangles,
        integer(fn, 'options.slices', o.slices), integer(fn, 'options.rays', o.rays), contours,
        axisA, axisB));
    },

    sphereMapInterpolator(meshA, meshB, opts) {
      const fn = 'sphereMapInterpolator';
      const o = options(fn, opts, { mapping: 'auto' });
      const mp = choiceName(fn, 'options.mapping', o.mapping, MAPPINGS);
      const a = mesh(fn, 'meshA', meshA), b = mesh(fn, 'meshB', meshB);
      return new SphereMapInterpolator(m.shape3dMakeSphere(a.positions, a.triangles, b.positions, b.triangles, mp));
    },
  };
}
