// SPDX-License-Identifier: MIT
// Free-form deformation (inbetween/ffd.hpp; EQ 67-72, Figs. 93-103): box and cylindrical
// lattices of any degree per axis, C1 joins, sequential / hierarchical / animated FFDs.
// Types, shapes and option names are checked here; the value rules (volume, degree limits,
// index ranges, matching lattices) are the core's, arriving as RangeErrors.
import { Owned, handleOf } from './owned.js';
import { boolean, choice, choiceName, describe, finite, instanceHandle, integer, isArrayOf, isTypedArray, numbers, options, output, pointsOfDim, vector } from './args.js';
import { Float32Buffer, batchWithBuffers, isHeapBuffer } from './heap.js';


const KINDS = ['box', 'cylinder'];         // the bindings take these names
const OUTSIDE = ['keep', 'extrapolate'];
const FACES = ['s', 't', 'u'];

const vec3 = (fn, name, v) => vector(fn, name, v, 3, '[x, y, z]');

// Vertices as a flat array of 3n numbers: a Float64Array or Float32Array passes through (the
// binding copies it in as doubles and the core checks finiteness), arrays of numbers or of
// [x, y, z] are converted and checked.
function vertices(fn, v) {
  if (isArrayOf(v, Float64Array) || isArrayOf(v, Float32Array)) {
    if (v.length % 3 !== 0) throw new RangeError(`${fn}: vertices has ${v.length} numbers, not a multiple of 3`);
    return v;
  }
  return pointsOfDim(fn, 'vertices', v, 3);
}

// A number (every axis) or three integers.
function triple(fn, name, v) {
  if (typeof v === 'number') return [0, 1, 2].map(() => integer(fn, name, v));
  const a = vector(fn, name, v, 3, '[s, t, u]');
  return a.map((x, i) => integer(fn, `${name}[${i}]`, x));
}

// 16 numbers, column-major (three.js Matrix4.elements order), must be affine.
function matrix(fn, name, v) {
  if (!Array.isArray(v) && !isTypedArray(v))
    throw new TypeError(`${fn}: ${name} must be 16 numbers, column-major (got ${describe(v)})`);
  return new Float64Array(vector(fn, name, v, 16, '(a 4 x 4 matrix, column-major)'));
}

// An affine matrix (last row 0 0 0 1, as for transformed() in the core): a projective one
// would need the division by w that apply() does not do.
function affine(fn, name, v) {
  const M = matrix(fn, name, v);
  if (M[3] !== 0 || M[7] !== 0 || M[11] !== 0 || M[15] !== 1)
    throw new RangeError(`${fn}: ${name} must be affine (last row 0 0 0 1, got ${M[3]} ${M[7]} ${M[11]} ${M[15]})`);
  return M;
}

function apply(m, flat) {  // the affine matrix m (column-major) applied to points, new array
  const out = new Float64Array(flat.length);
  for (let i = 0; i < flat.length; i += 3) {
    const x = flat[i], y = flat[i + 1], z = flat[i + 2];
    out[i] = m[0] * x + m[4] * y + m[8] * z + m[12];
    out[i + 1] = m[1] * x + m[5] * y + m[9] * z + m[13];
    out[i + 2] = m[2] * x + m[6] * y + m[10] * z + m[14];
  }
  return out;
}

// The frame fields of a lattice, for a new Lattice wrapper that shares them.
function frameOf(lattice) {
  const { kind, origin, s, t, u, divisions, degree, outside } = lattice;
  return { kind, origin, s, t, u, divisions, degree, outside };
}

const latticeHandle = (fn, name, v) => instanceHandle(fn, name, v, Lattice);

function latticeList(fn, name, list) {
  if (!Array.isArray(list)) throw new TypeError(`${fn}: ${name} must be an array of Lattices (got ${describe(list)})`);
  return list.map((l, i) => latticeHandle(fn, `${name}[${i}]`, l));
}

// Float32Buffer to Float32Buffer: lengths and overlap checked like the Float64 heap path.
function deformFloat32(fn, h, input, out) {
  const n = input.length;
  if (n % 3 !== 0) throw new RangeError(`${fn}: vertices has ${n} numbers, not a multiple of 3`);
  if (out.length < n) throw new RangeError(`${fn}: out holds ${out.length} numbers, needs ${n}`);
  const a = Float32Buffer.addressOf(input, fn, 'vertices', h), b = Float32Buffer.addressOf(out, fn, 'out', h);
  if (a < b + 4 * out.length && b < a + 4 * n)
    throw new RangeError(`${fn}: out must not overlap vertices (the results would overwrite the input)`);
  h.deformHeapF32(a, n / 3, b);
  return out;
}

function report(r) {
  return Object.freeze({ ...r });
}

export class Lattice extends Owned {
  /** @internal Lattices come from ib.lattice(), transformed(), deformedBy(), LatticeKeys.at(). */
  constructor(handle, frame) {
    super(handle);
    this.kind = frame.kind;
    this.origin = Object.freeze([...frame.origin]);
    this.s = Object.freeze([...frame.s]);
    this.t = Object.freeze([...frame.t]);
    this.u = Object.freeze([...frame.u]);
    this.divisions = Object.freeze([...frame.divisions]);
    this.degree = Object.freeze([...frame.degree]);
    this.outside = frame.outside;
    this.counts = Object.freeze(handle.counts());
    this.controlPointCount = this.counts[0] * this.counts[1] * this.counts[2];
    Object.freeze(this);
  }


  index(i, j, k) {
    return this.#index('Lattice.index', i, j, k);
  }

  #index(fn, i, j, k) {
    handleOf(this, fn);
    const c = [integer(fn, 'i', i), integer(fn, 'j', j), integer(fn, 'k', k)];
    for (let a = 0; a < 3; a++)
      if (c[a] < 0 || c[a] >= this.counts[a])
        throw new RangeError(`${fn}: ${'ijk'[a]} must be in [0, ${this.counts[a] - 1}] (got ${c[a]})`);
    return (c[0] * this.counts[1] + c[1]) * this.counts[2] + c[2];
  }

  controlPoints() {
    return handleOf(this, 'Lattice.controlPoints').controlPoints();
  }

  restPoints() {
    return handleOf(this, 'Lattice.restPoints').restPoints();
  }

  controlPoint(i, j, k) {
    const n = this.#index('Lattice.controlPoint', i, j, k);
    return Array.from(this.controlPoints().subarray(3 * n, 3 * n + 3));
  }

  setControlPoint(i, j, k, p) {
    const fn = 'Lattice.setControlPoint';
    const h = handleOf(this, fn);
    const q = vec3(fn, 'p', p);
    h.setControlPoint(integer(fn, 'i', i), integer(fn, 'j', j), integer(fn, 'k', k), q[0], q[1], q[2]);
  }

  setControlPoints(points) {
    const fn = 'Lattice.setControlPoints';
    const h = handleOf(this, fn);
    h.setControlPoints(pointsOfDim(fn, 'points', points, 3));
  }

  reset() {
    handleOf(this, 'Lattice.reset').reset();
  }

  localCoordinates(p) {
    const fn = 'Lattice.localCoordinates';
    const h = handleOf(this, fn);
    const q = vec3(fn, 'p', p);
    return h.localCoordinates(q[0], q[1], q[2]);
  }

  contains(p) {
    const fn = 'Lattice.contains';
    const h = handleOf(this, fn);
    const q = vec3(fn, 'p', p);
    return h.contains(q[0], q[1], q[2]);
  }

  deform(verts, opts, out) {
    const fn = 'Lattice.deform';
    const h = handleOf(this, fn);
    const o = options(fn, opts, { transform: undefined });
    // Heap buffers for the vertices and out: zero copy (not with a transform, which makes new
    // coordinates anyway); two Float32Buffers go through the float kernel of the binding.
    const input = o.transform !== undefined && isHeapBuffer(verts) ? verts.slice() : verts;
    if (input instanceof Float32Buffer && out instanceof Float32Buffer)
      return deformFloat32(fn, h, input, out);
    return batchWithBuffers(h, fn, [['vertices', input]], out, ([n]) => n,
      ([a], [n], b) => {
        if (n % 3 !== 0) throw new RangeError(`${fn}: vertices has ${n} numbers, not a multiple of 3`);
        h.deformHeap(a, n / 3, b);
      },
      ([v0], out) => {
        let v = vertices(fn, v0);
        if (o.transform !== undefined) v = apply(affine(fn, 'options.transform', o.transform), v);
        return h.deform(v, output(fn, out, v.length));
      });
  }

  jacobian(p) {
    const fn = 'Lattice.jacobian';
    const h = handleOf(this, fn);
    const q = vec3(fn, 'p', p);
    return h.jacobian(q[0], q[1], q[2]);
  }

  transformed(m) {
    const fn = 'Lattice.transformed';
    return this.#transformed(fn, matrix(fn, 'matrix', m));
  }

  #transformed(fn, M) {
    const h = handleOf(this, fn);
    const handle = h.transformed(M);
    const lin = (v) => [0, 1, 2].map((r) => M[r] * v[0] + M[4 + r] * v[1] + M[8 + r] * v[2]);
    const o = lin(this.origin).map((x, r) => x + M[12 + r]);
    return new Lattice(handle, { ...frameOf(this), origin: o, s: lin(this.s), t: lin(this.t), u: lin(this.u) });
  }

  translated(offset) {
    const fn = 'Lattice.translated';
    handleOf(this, fn);
    const d = vec3(fn, 'offset', offset);
    return this.#transformed(fn, [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, d[0], d[1], d[2], 1]);
  }

  deformedBy(parent) {
    const fn = 'Lattice.deformedBy';
    const h = handleOf(this, fn);
    return new Lattice(h.deformedBy(latticeHandle(fn, 'parent', parent)), frameOf(this));
  }
}

export class LatticeKeys extends Owned {
  #frame;

  /** @internal LatticeKeys come from ib.latticeKeys(). */
  constructor(handle, frame) {
    super(handle);
    this.#frame = frame;
    this.times = Object.freeze(Array.from(handle.times()));
    Object.freeze(this);
  }

  at(t) {
    const fn = 'LatticeKeys.at';
    return new Lattice(handleOf(this, fn).at(finite(fn, 't', t)), this.#frame);
  }

  deform(t, verts, opts) {
    const fn = 'LatticeKeys.deform';
    handleOf(this, fn);
    const l = this.at(finite(fn, 't', t));
    try {
      return l.deform(verts, opts);
    } finally {
      l.dispose();
    }
  }
}

export function ffdApi(m) {
  return {
    lattice(opts) {
      const fn = 'lattice';
      const o = options(fn, opts, {
        kind: 'box', origin: [0, 0, 0], s: [1, 0, 0], t: [0, 1, 0], u: [0, 0, 1],
        divisions: undefined, degree: undefined, outside: 'keep',
      });
      const kind = choice(fn, 'options.kind', o.kind, KINDS);
      const outside = choice(fn, 'options.outside', o.outside, OUTSIDE);
      const divisions = o.divisions === undefined ? (kind === 0 ? [3, 3, 3] : [2, 8, 2])
        : triple(fn, 'options.divisions', o.divisions);
      const degree = o.degree === undefined
        ? (kind === 0 ? divisions : [divisions[0], Math.max(1, Math.min(3, divisions[1] - 1)), divisions[2]])
        : triple(fn, 'options.degree', o.degree);
      const frame = {
        kind: KINDS[kind], origin: vec3(fn, 'options.origin', o.origin), s: vec3(fn, 'options.s', o.s),
        t: vec3(fn, 'options.t', o.t), u: vec3(fn, 'options.u', o.u), divisions, degree, outside: OUTSIDE[outside],
      };
      const f64 = (v) => new Float64Array(v);
      const handle = m.lattice(frame.kind, f64(frame.origin), f64(frame.s), f64(frame.t), f64(frame.u),
        divisions[0], divisions[1], divisions[2], degree[0], degree[1], degree[2], frame.outside);
      return new Lattice(handle, frame);
    },

    joinLattices(a, b, opts) {
      const fn = 'joinLattices';
      const o = options(fn, opts, { face: 's', keepA: false, samples: 9 });
      return report(m.joinLattices(latticeHandle(fn, 'a', a), latticeHandle(fn, 'b', b),
        choiceName(fn, 'options.face', o.face, FACES), boolean(fn, 'options.keepA', o.keepA),
        integer(fn, 'options.samples', o.samples)));
    },

    latticeContinuity(a, b, opts) {
      const fn = 'latticeContinuity';
      const o = options(fn, opts, { face: 's', samples: 9 });
      return report(m.latticeContinuity(latticeHandle(fn, 'a', a), latticeHandle(fn, 'b', b),
        choiceName(fn, 'options.face', o.face, FACES), integer(fn, 'options.samples', o.samples)));
    },

    deformSequential(lattices, verts) {
      const fn = 'deformSequential';
      latticeList(fn, 'lattices', lattices);
      let v = vertices(fn, verts);
      if (lattices.length === 0) return Float64Array.from(v);
      for (const l of lattices) v = l.deform(v);
      return v;
    },

    deformHierarchical(parent, children, verts) {
      const fn = 'deformHierarchical';
      return m.deformHierarchical(latticeHandle(fn, 'parent', parent), latticeList(fn, 'children', children),
        vertices(fn, verts));
    },

    latticeKeys(times, lattices) {
      const fn = 'latticeKeys';
      const t = numbers(fn, 'times', times);
      const hs = latticeList(fn, 'lattices', lattices);
      return new LatticeKeys(m.latticeKeys(t, hs), lattices.length > 0 ? frameOf(lattices[0]) : null);
    },
  };
}
