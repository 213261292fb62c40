// SPDX-License-Identifier: MIT
// Deformations (inbetween/deform.hpp): warp (Fig. 82, EQ 64), the 2D grid deformer (EQ 65),
// the polyline deformer (Figs. 87-89) and Barr's taper, twist and bend (EQ 66) about any
// axis, alone or chained. Shapes, types and option names are checked here (an unknown or
// misplaced option is a TypeError); the value rules (seed in range, profile order, bend
// region, degenerate polylines and grids) are the core's, arriving as RangeErrors.
import { Owned, handleOf } from './owned.js';
import { meshArrays } from './meshdata.js';
import { choice, describe, finite, integer, isTypedArray, options, output, pointsOfDim, vector } from './args.js';
import { batchWithBuffers } from './heap.js';


const AXES = { x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1] };
const METRICS = ['hops', 'euclidean', 'edges'];  // index = WarpMetric
const OUTSIDE = ['keep', 'extrapolate'];
const INTERPOLATION = ['linear', 'smooth'];
const STEP_TYPES = ['taper', 'twist', 'bend'];

/** 'x' | 'y' | 'z' or a non-zero [x, y, z] direction. */
function axisOf(fn, name, v) {
  if (typeof v === 'string') {
    if (!(v in AXES)) throw new RangeError(`${fn}: ${name} must be 'x', 'y', 'z' or an [x, y, z] direction (got '${v}')`);
    return new Float64Array(AXES[v]);
  }
  if (!Array.isArray(v) && !isTypedArray(v))
    throw new TypeError(`${fn}: ${name} must be 'x', 'y', 'z' or an [x, y, z] direction (got ${describe(v)})`);
  const a = vector(fn, name, v, 3);
  if (a[0] === 0 && a[1] === 0 && a[2] === 0) throw new RangeError(`${fn}: ${name} must be a non-zero direction (got [0, 0, 0])`);
  return new Float64Array(a);
}

const vec = (fn, name, v, n) => new Float64Array(vector(fn, name, v, n));

function profileOf(fn, name, keys) {
  if (!Array.isArray(keys)) throw new TypeError(`${fn}: ${name} must be an array of [axisCoordinate, scale] keys (got ${describe(keys)})`);
  const out = new Float64Array(2 * keys.length);
  keys.forEach((k, i) => {
    if (!Array.isArray(k) && !isTypedArray(k)) throw new TypeError(`${fn}: ${name}[${i}] must be an [axisCoordinate, scale] pair (got ${describe(k)})`);
    const [a, s] = vector(fn, `${name}[${i}]`, k, 2, '[axisCoordinate, scale]');
    out[2 * i] = a;
    out[2 * i + 1] = s;
  });
  return out;
}

const DEFAULTS = {
  taper: { axis: 'z', origin: [0, 0, 0], profile: [[0, 1], [1, 0]], interpolation: 'linear' },
  twist: { axis: 'z', origin: [0, 0, 0], rate: 0 },
  bend: { axis: 'y', origin: [0, 0, 0], direction: 'z', rate: 0, center: 0, region: undefined },
};

// One global deformation step as the plain object the binding reads (every field filled).
function stepOf(fn, prefix, type, opts) {
  const o = options(fn, opts, DEFAULTS[type]);
  const s = {
    type: STEP_TYPES.indexOf(type),
    axis: axisOf(fn, `${prefix}axis`, o.axis),
    origin: vec(fn, `${prefix}origin`, o.origin, 3),
    profile: new Float64Array(0), smooth: false, rate: 0,
    direction: new Float64Array(3), center: 0, regionMin: -Infinity, regionMax: Infinity,
  };
  if (type === 'taper') {
    s.profile = profileOf(fn, `${prefix}profile`, o.profile);
    s.smooth = choice(fn, `${prefix}interpolation`, o.interpolation, INTERPOLATION) === 1;
  } else {
    s.rate = finite(fn, `${prefix}rate`, o.rate);
  }
  if (type === 'bend') {
    s.direction = axisOf(fn, `${prefix}direction`, o.direction);
    s.center = finite(fn, `${prefix}center`, o.center);
    if (o.region !== undefined) [s.regionMin, s.regionMax] = vector(fn, `${prefix}region`, o.region, 2, '[min, max]');
  }
  return s;
}

// ---- owned deformers -------------------------------------------------------------------------

export class GridDeformer extends Owned {
  /** @internal Made by ib.gridDeformer(options). */
  constructor(handle) {
    super(handle);
    this.cells = Object.freeze([handle.cellsX(), handle.cellsY()]);
    this.origin = Object.freeze(handle.origin());
    this.size = Object.freeze(handle.size());
    this.outside = handle.extrapolates() ? 'extrapolate' : 'keep';
    Object.freeze(this);
  }

  vertex(i, j) {
    const fn = 'GridDeformer.vertex';
    return handleOf(this, fn).vertex(integer(fn, 'i', i), integer(fn, 'j', j));
  }

  restVertex(i, j) {
    const fn = 'GridDeformer.restVertex';
    return handleOf(this, fn).restVertex(integer(fn, 'i', i), integer(fn, 'j', j));
  }

  vertices() {
    return handleOf(this, 'GridDeformer.vertices').vertices();
  }

  setVertex(i, j, p) {
    const fn = 'GridDeformer.setVertex';
    const h = handleOf(this, fn);
    const [x, y] = vector(fn, 'p', p, 2, '[x, y]');
    h.setVertex(integer(fn, 'i', i), integer(fn, 'j', j), x, y);
  }

  setVertices(vertices) {
    const fn = 'GridDeformer.setVertices';
    handleOf(this, fn).setVertices(pointsOfDim(fn, 'vertices', vertices, 2));
  }

  reset() {
    handleOf(this, 'GridDeformer.reset').reset();
  }

  deform(points, out) {
    const fn = 'GridDeformer.deform';
    const h = handleOf(this, fn);
    return batchWithBuffers(h, fn, [['points', points]], out, null, null, ([p0], o) => {
      const p = pointsOfDim(fn, 'points', p0, 2);
      return h.deform(p, output(fn, o, p.length));
    });
  }

  embed(points) {
    const fn = 'GridDeformer.embed';
    return handleOf(this, fn).embed(pointsOfDim(fn, 'points', points, 2));
  }

  deformed() {
    return handleOf(this, 'GridDeformer.deformed').deformed();
  }
}

export class PolylineDeformer extends Owned {
  /** @internal Made by ib.polylineDeformer(polyline). */
  constructor(handle) {
    super(handle);
    this.vertexCount = handle.vertexCount();
    Object.freeze(this);
  }

  polyline() {
    return handleOf(this, 'PolylineDeformer.polyline').polyline();
  }

  boundaries() {
    return handleOf(this, 'PolylineDeformer.boundaries').boundaries();
  }

  regions(points) {
    const fn = 'PolylineDeformer.regions';
    return Object.freeze(handleOf(this, fn).regions(pointsOfDim(fn, 'points', points, 2)));
  }

  deform(points, newPolyline, out) {
    const fn = 'PolylineDeformer.deform';
    const h = handleOf(this, fn);
    return batchWithBuffers(h, fn, [['points', points]], out, null, null, ([p0], o) => {
      const p = pointsOfDim(fn, 'points', p0, 2);
      return h.deform(p, pointsOfDim(fn, 'newPolyline', newPolyline, 2), output(fn, o, p.length));
    });
  }

  embed(points) {
    const fn = 'PolylineDeformer.embed';
    return handleOf(this, fn).embed(pointsOfDim(fn, 'points', points, 2));
  }

  deformed(newPolyline) {
    const fn = 'PolylineDeformer.deformed';
    return handleOf(this, fn).deformed(pointsOfDim(fn, 'newPolyline', newPolyline, 2));
  }
}

// ---- the API -------------------------------------------------------------------------------

// kMaxDeformSteps of inbetween/deform.hpp.
const MAX_DEFORM_STEPS = 1000;

export function deformApi(m) {
  // The mesh or points argument and the options of warp / warpWeights, ready for the binding.
  function warpArgs(fn, mesh, seed, opts) {
    const o = options(fn, opts, { hops: undefined, radius: undefined, metric: undefined, k: 0 });
    if (o.hops !== undefined && o.radius !== undefined)
      throw new TypeError(`${fn}: give options.hops or options.radius, not both`);
    if (o.metric !== undefined && o.radius === undefined)
      throw new TypeError(`${fn}: options.metric applies with options.radius only`);
    const metric = o.radius === undefined ? 0 : o.metric === undefined ? 1 : 1 + choice(fn, 'options.metric', o.metric, METRICS.slice(1));
    const hops = o.hops === undefined ? 1 : integer(fn, 'options.hops', o.hops, 0);
    const radius = o.radius === undefined ? 1 : finite(fn, 'options.radius', o.radius);
    const k = finite(fn, 'options.k', o.k);
    let positions, triangles = null;
    const isMesh = mesh !== null && typeof mesh === 'object' && !Array.isArray(mesh) && !isTypedArray(mesh);
    if (isMesh) {
      ({ positions, triangles } = meshArrays(fn, 'mesh', mesh));
    } else {
      if (!Array.isArray(mesh) && !isTypedArray(mesh))
        throw new TypeError(`${fn}: mesh must be a mesh ({ positions, triangles }) or, with options.radius, points (got ${describe(mesh)})`);
      if (metric !== 1)
        throw new TypeError(`${fn}: bare points need options.radius with metric 'euclidean'; pass a mesh ({ positions, triangles }) for ${metric === 0 ? 'hops' : "metric 'edges'"}`);
      positions = pointsOfDim(fn, 'mesh', mesh, 3);
    }
    return [positions, triangles, integer(fn, 'seed', seed, 0), METRICS[metric], hops, radius, k];
  }

  // A copy of the input's coordinates for Barr's deformations, into `out` when given; fn is
  // the JS name the core's messages are given (one binding serves four functions).
  function chain(fn, vertices, steps, single, out) {
    return batchWithBuffers(m, fn, [['vertices', vertices]], out, null, null, ([v0], o) => {
      const v = pointsOfDim(fn, 'vertices', v0, 3);
      return m.deformChain(v, steps, single, output(fn, o, v.length), fn);
    });
  }

  return {
    warp(mesh, seed, displacement, opts, out) {
      const fn = 'warp';
      return batchWithBuffers(m, fn, [], out, null, null, (_, o) => {
        const [positions, triangles, s, metric, hops, radius, k] = warpArgs(fn, mesh, seed, opts);
        const d = vec(fn, 'displacement', displacement, 3);
        return m.deformWarp(positions, triangles, s, d, metric, hops, radius, k, output(fn, o, positions.length));
      });
    },

    warpWeights(mesh, seed, opts) {
      return m.deformWarpWeights(...warpArgs('warpWeights', mesh, seed, opts));
    },

    warpAttenuation(x, k) {
      const fn = 'warpAttenuation';
      return m.deformWarpAttenuation(finite(fn, 'x', x), finite(fn, 'k', k));
    },

    taper(vertices, opts, out) {
      return chain('taper', vertices, [stepOf('taper', 'options.', 'taper', opts)], true, out);
    },

    twist(vertices, opts, out) {
      return chain('twist', vertices, [stepOf('twist', 'options.', 'twist', opts)], true, out);
    },

    bend(vertices, opts, out) {
      return chain('bend', vertices, [stepOf('bend', 'options.', 'bend', opts)], true, out);
    },

    deformChain(vertices, steps, out) {
      const fn = 'deformChain';
      if (!Array.isArray(steps)) throw new TypeError(`${fn}: steps must be an array of { type, ...options } (got ${describe(steps)})`);
      if (steps.length > MAX_DEFORM_STEPS)  // before reading them
        throw new RangeError(`${fn}: steps must number <= ${MAX_DEFORM_STEPS} (got ${steps.length})`);
      const list = steps.map((step, i) => {
        if (step === null || typeof step !== 'object' || Array.isArray(step))
          throw new TypeError(`${fn}: steps[${i}] must be an object { type, ...options } (got ${describe(step)})`);
        const { type, ...rest } = step;
        const t = STEP_TYPES[choice(fn, `steps[${i}].type`, type, STEP_TYPES)];
        return stepOf(fn, `steps[${i}].`, t, rest);
      });
      return chain(fn, vertices, list, false, out);
    },

    gridDeformer(opts) {
      const fn = 'gridDeformer';
      const o = options(fn, opts, { origin: [0, 0], size: [1, 1], cells: [4, 4], outside: 'keep' });
      const [ox, oy] = vector(fn, 'options.origin', o.origin, 2, '[x, y]');
      const [w, h] = vector(fn, 'options.size', o.size, 2, '[width, height]');
      const [nx, ny] = vector(fn, 'options.cells', o.cells, 2, '[nx, ny]');
      const outside = choice(fn, 'options.outside', o.outside, OUTSIDE);
      return new GridDeformer(m.makeGridDeformer(ox, oy, w, h, integer(fn, 'options.cells[0]', nx),
        integer(fn, 'options.cells[1]', ny), outside === 1));
    },

    polylineDeformer(polyline) {
      const fn = 'polylineDeformer';
      return new PolylineDeformer(m.makePolylineDeformer(pointsOfDim(fn, 'polyline', polyline, 2)));
    },
  };
}
