// SPDX-License-Identifier: MIT
// Key-frame shape interpolation (inbetween/shapes.hpp, Figs. 76-80 and 124): associate key
// shapes with different vertex counts (normalized arc length, the start and direction of
// closed rings chosen by FFT), then move every vertex along a spline through its key
// positions over time, with optional moving point constraints (pins).
// Types and option keys are checked here; the value rules (counts, NaN, mixing open and
// closed, times increasing) are the core's, whose errors arrive as RangeErrors.
import { Owned, handleOf } from './owned.js';
import { boolean, choiceName, describe, finite, integer, isTypedArray, numbers, options, output, toPoints } from './args.js';
import { batchWithBuffers } from './heap.js';
import { pathData, polygonPath } from './svgpath.js';
import { FILL_RULES, ROLES, digitsOf, multiShapeInterpolator, timeIn } from './shape_rings.js';


const SPLINES = ['linear', 'catmullRom', 'natural'];
const MODES = ['auto', 'arcLength', 'index'];

// One ring: an array of [x, y], a flat Float64Array / number[] (x0, y0, x1, ...), or
// { points, closed } (its own flag).
function ringOf(fn, name, s, closedDefault) {
  let pts = s, c = closedDefault;
  if (s !== null && typeof s === 'object' && !Array.isArray(s) && !isTypedArray(s)) {
    for (const key of Object.keys(s))
      if (key !== 'points' && key !== 'closed')
        throw new TypeError(`${fn}: ${name} has an unknown key '${key}' (known: points, closed)`);
    pts = s.points;
    if (s.closed !== undefined) c = boolean(fn, `${name}.closed`, s.closed);
  }
  return { flat: toPoints(fn, name, pts, 2).flat, closed: c };
}

// Whether an array key is a list of rings rather than a list of points: its first element is
// itself a ring (an array of points, a flat array too long to be a point, or { points }).
function isRingList(s) {
  if (!Array.isArray(s) || s.length === 0) return false;
  const e = s[0];
  if (isTypedArray(e)) return e.length !== 2;
  if (Array.isArray(e)) return e.length > 0 && (Array.isArray(e[0]) || isTypedArray(e[0]));
  return e !== null && typeof e === 'object';
}

// Key shapes -> per key { flats: Float64Array[], closed: boolean[] } (its rings).
function keyRings(fn, shapes, closedDefault, polygonsOf) {
  if (!Array.isArray(shapes))
    throw new TypeError(`${fn}: shapes must be an array of key shapes (got ${describe(shapes)})`);
  // holes of a sparse array visited (as undefined)
  return Array.from(shapes, (s, k) => keyRingsOf(fn, `shapes[${k}]`, s, closedDefault, polygonsOf));
}

// One key shape, the argument `name` -> { flats, closed }. A key is one ring (see ringOf), a
// list of rings, { rings: [...] }, or an SVG path data string (each subpath with segments a
// ring, flattened by polygonsOf; Z makes it closed).
function keyRingsOf(fn, name, s, closedDefault, polygonsOf) {
  if (typeof s === 'string') {
    const r = polygonsOf(fn, name, s);
    if (r.flats.length === 0) throw new RangeError(`${fn}: ${name} has no subpath with segments`);
    return { flats: r.flats, closed: r.closed };
  }
  let list = null;
  if (s !== null && typeof s === 'object' && !Array.isArray(s) && !isTypedArray(s) && 'rings' in s) {
    for (const key of Object.keys(s))
      if (key !== 'rings') throw new TypeError(`${fn}: ${name} has an unknown key '${key}' (known: rings)`);
    if (!Array.isArray(s.rings)) throw new TypeError(`${fn}: ${name}.rings must be an array of rings (got ${describe(s.rings)})`);
    list = { rings: s.rings, name: `${name}.rings` };
  } else if (isRingList(s)) {
    list = { rings: s, name };
  }
  if (list === null) {
    const r = ringOf(fn, name, s, closedDefault);
    return { flats: [r.flat], closed: [r.closed] };
  }
  const rings = list.rings.map((ring, i) => ringOf(fn, `${list.name}[${i}]`, ring, closedDefault));
  return { flats: rings.map((r) => r.flat), closed: rings.map((r) => r.closed) };
}

// Keys of one ring each -> { flats, closed } for the single-ring interpolator.
function singleRings(fn, keys) {
  keys.forEach((key, k) => {
    if (key.flats.length !== 1)
      throw new RangeError(`${fn}: shapes[${k}] has ${key.flats.length} rings; associateShapes takes one ring per key (shapeInterpolator takes several)`);
  });
  return { flats: keys.map((key) => key.flats[0]), closed: keys.map((key) => key.closed[0]) };
}

const ASSOCIATION_DEFAULTS = { closed: false, association: 'auto', rotate: true, reverse: true, samples: 0, flatness: 1e-3 };

// The flattening of `d` keys: chords within options.flatness of the path's size.
function polygonsOf(m, o) {
  return (fn, name, d) => {
    const flatness = finite(fn, 'options.flatness', o.flatness);
    if (!(flatness > 0 && flatness <= 1)) throw new RangeError(`${fn}: options.flatness must be in (0, 1] (got ${flatness})`);
    try {
      return m.svgPathPolygons(pathData(fn, name, d), flatness);
    } catch (e) {
      if (e instanceof RangeError) throw new RangeError(`${fn}: ${name}: ${e.message}`);
      throw e;
    }
  };
}

function associationArgs(fn, o) {
  return [
    choiceName(fn, 'options.association', o.association, MODES),
    boolean(fn, 'options.rotate', o.rotate),
    boolean(fn, 'options.reverse', o.reverse),
    integer(fn, 'options.samples', o.samples, 0),
  ];
}

function freezeAssociation(r) {
  r.alignment.forEach(Object.freeze);
  Object.freeze(r.keys);
  Object.freeze(r.original);
  Object.freeze(r.alignment);
  return Object.freeze(r);
}

// Pins [{ index | shape + vertex, path: [[t, x, y], ...] or [{ t, x, y }] }] -> arrays.
function pinArrays(fn, pins, resolve) {
  if (!Array.isArray(pins)) throw new TypeError(`${fn}: pins must be an array (got ${describe(pins)})`);
  const idx = new Float64Array(pins.length), counts = new Float64Array(pins.length), data = [];
  const copies = [];
  pins.forEach((p, i) => {
    const name = `pins[${i}]`;
    if (p === null || typeof p !== 'object' || Array.isArray(p))
      throw new TypeError(`${fn}: ${name} must be an object { index, path } (got ${describe(p)})`);
    for (const key of Object.keys(p))
      if (!['index', 'shape', 'vertex', 'path'].includes(key))
        throw new TypeError(`${fn}: ${name} has an unknown key '${key}' (known: index, shape, vertex, path)`);
    let index;
    if (p.index !== undefined) {
      if (p.vertex !== undefined || p.shape !== undefined)
        throw new TypeError(`${fn}: ${name} gives both index and shape / vertex: give one`);
      index = integer(fn, `${name}.index`, p.index, 0);
    } else if (p.vertex !== undefined) {
      index = resolve(integer(fn, `${name}.shape`, p.shape ?? 0, 0), integer(fn, `${name}.vertex`, p.vertex, 0));
    } else {
      throw new TypeError(`${fn}: ${name} needs an index (a common vertex) or a vertex (of shapes[shape])`);
    }
    if (!Array.isArray(p.path)) throw new TypeError(`${fn}: ${name}.path must be an array of [t, x, y] keys (got ${describe(p.path)})`);
    const path = p.path.map((key, j) => {
      const kn = `${name}.path[${j}]`;
      let t, x, y;
      if (Array.isArray(key) || isTypedArray(key)) {
        if (key.length !== 3) throw new RangeError(`${fn}: ${kn} must be [t, x, y] (got ${key.length} numbers)`);
        [t, x, y] = key;
      } else if (key !== null && typeof key === 'object') {
        ({ t, x, y } = key);
      } else {
        throw new TypeError(`${fn}: ${kn} must be [t, x, y] or { t, x, y } (got ${describe(key)})`);
      }
      return [finite(fn, `${kn} t`, t), pinCoordinate(fn, `${kn} x`, x), pinCoordinate(fn, `${kn} y`, y)];
    });
    idx[i] = index;
    counts[i] = path.length;
    for (const k of path) data.push(...k);
    copies.push(Object.freeze({ index, path: Object.freeze(path.map((k) => Object.freeze(k))) }));
  });
  return { idx, counts, data: Float64Array.from(data), copies: Object.freeze(copies) };
}

export class ShapeInterpolator extends Owned {
  #pins = Object.freeze([]);

  /** @internal Interpolators come from ib.shapeInterpolator(...). */
  constructor(handle) {
    super(handle);
    this.vertexCount = handle.vertexCount();
    this.keyCount = handle.keyCount();
    this.closed = handle.closed();
    this.pinRadius = handle.pinRadius();
    this.times = Object.freeze(Array.from(handle.times()));
    this.domain = Object.freeze([this.times[0], this.times[this.times.length - 1]]);
    Object.freeze(this);  // the #pins slot stays writable (private fields are not properties)
  }

  /** The in-between at time t: vertexCount points, interleaved x, y. */
  at(t, out) {
    const fn = 'ShapeInterpolator.at';
    const h = handleOf(this, fn);
    const time = finite(fn, 't', t);
    return batchWithBuffers(h, fn, [], out, null, null, (_, o) => h.at(time, output(fn, o, 2 * this.vertexCount)));
  }

  /** The in-between at time t as SVG path data: "M x y L ... Z" (Z when closed). */
  svgPath(t, opts) {
    const fn = 'ShapeInterpolator.svgPath';
    handleOf(this, fn);
    timeIn(fn, t, this.domain);
    const digits = digitsOf(fn, opts);
    return polygonPath(this.at(t), this.closed, digits);
  }

  /** One `d` string per key on the common vertices: same commands, same count (CSS d / SMIL). */
  align(opts) {
    const fn = 'ShapeInterpolator.align';
    const digits = digitsOf(fn, opts);
    const keys = handleOf(this, fn).correspondence().keys;
    return Object.freeze(Array.from(keys, (k) => polygonPath(k, this.closed, digits)));
  }

  /** The common vertex set: parameters, every key on it, original indices, alignment. */
  correspondence() {
    return freezeAssociation(handleOf(this, 'ShapeInterpolator.correspondence').correspondence());
  }

  /** The common vertex holding original vertex `vertex` of key `shape`. */
  indexOf(shape, vertex) {
    const fn = 'ShapeInterpolator.indexOf';
    const h = handleOf(this, fn);
    return h.commonIndex(integer(fn, 'shape', shape, 0), integer(fn, 'vertex', vertex, 0));
  }

  /** Replaces the moving point constraints; [] removes them. */
  setPins(pins) {
    const fn = 'ShapeInterpolator.setPins';
    const h = handleOf(this, fn);
    const p = pinArrays(fn, pins, (s, v) => h.commonIndex(s, v));
    h.setPins(p.idx, p.counts, p.data);
    this.#pins = p.copies;
  }

  /** The pins last set (frozen copies, with their common indices). */
  get pins() {
    return this.#pins;
  }
}

export function shapesApi(m) {
  return {
    associateShapes(shapes, opts) {
      const fn = 'associateShapes';
      const o = options(fn, opts, ASSOCIATION_DEFAULTS);
      const s = singleRings(fn, keyRings(fn, shapes, boolean(fn, 'options.closed', o.closed), polygonsOf(m, o)));
      return freezeAssociation(m.associateShapes(s.flats, s.closed, ...associationArgs(fn, o)));
    },

    ringRoles(shape, opts) {
      const fn = 'ringRoles';
      const o = options(fn, opts, { fillRule: 'nonzero', closed: true, flatness: 1e-3 });
      const rule = choiceName(fn, 'options.fillRule', o.fillRule, FILL_RULES);
      const key = keyRingsOf(fn, 'shape', shape, boolean(fn, 'options.closed', o.closed), polygonsOf(m, o));
      return Object.freeze(Array.from(m.ringRoles(key.flats, key.closed, rule), (r) => ROLES[r]));
    },

    shapeInterpolator(shapes, opts) {
      const fn = 'shapeInterpolator';
      const o = options(fn, opts, {
        ...ASSOCIATION_DEFAULTS, times: undefined, spline: 'catmullRom', pinRadius: 0.15, pins: undefined,
        fillRule: 'nonzero',
      });
      const keys = keyRings(fn, shapes, boolean(fn, 'options.closed', o.closed), polygonsOf(m, o));
      const fillRule = choiceName(fn, 'options.fillRule', o.fillRule, FILL_RULES);
      if (keys.some((key) => key.flats.length !== 1)) {
        if (o.pins !== undefined)
          throw new RangeError(`${fn}: options.pins needs keys of one ring each (pins name a vertex of the one ring)`);
        finite(fn, 'options.pinRadius', o.pinRadius);
        const times = o.times === undefined ? new Float64Array(0) : numbers(fn, 'options.times', o.times);
        if (o.times !== undefined && times.length === 0)
          throw new RangeError(`${fn}: options.times needs one time per key (${keys.length} keys, got 0)`);
        return multiShapeInterpolator(m, keys, times, choiceName(fn, 'options.spline', o.spline, SPLINES), fillRule,
          associationArgs(fn, o));
      }
      const s = singleRings(fn, keys);
      const times = o.times === undefined ? new Float64Array(0) : numbers(fn, 'options.times', o.times);
      if (o.times !== undefined && times.length === 0)
        throw new RangeError(`${fn}: options.times needs one time per key (${s.flats.length} keys, got 0)`);
      const spline = choiceName(fn, 'options.spline', o.spline, SPLINES);
      const assoc = associationArgs(fn, o);
      const pinRadius = finite(fn, 'options.pinRadius', o.pinRadius);
      const handle = m.shapeInterpolator(s.flats, s.closed, times, spline, ...assoc, pinRadius);
      const si = new ShapeInterpolator(handle);
      if (o.pins !== undefined) {
        try {
          si.setPins(o.pins);
        } catch (e) {
          si.dispose();
          throw e;
        }
      }
      return si;
    },
  };
}

// The core keeps pin positions within +-1e150 (docs/shapes.md); checked here so the message
// names the caller's path key, not the binding's field.
function pinCoordinate(fn, name, v) {
  const x = finite(fn, name, v);
  if (Math.abs(x) > 1e150) throw new RangeError(`${fn}: ${name} must lie within +-1e150 (got ${x})`);
  return x;
}
