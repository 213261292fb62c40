// SPDX-License-Identifier: MIT
// Key shapes of several rings (inbetween/shape_rings.hpp): rings paired across keys by
// least-cost assignment (centre and size), holes kept holes, a ring with no partner grown
// from a point inside it. shapeInterpolator (shapes.js) comes here when any key has more than
// one ring; the value rules (counts, NaN, limits) are the core's, whose errors arrive as
// RangeErrors naming shapeInterpolator.
import { Owned, handleOf } from './owned.js';
import { finite, integer, options, output } from './args.js';
import { batchWithBuffers } from './heap.js';
import { polygonPath } from './svgpath.js';

export const FILL_RULES = ['nonzero', 'evenodd'];
export const ROLES = ['outer', 'hole', 'open'];

/**
 * @internal t of a shape in-between, checked as the core checks it (core/src/check.hpp
 * clampIntoDomain: 1e-12 of the domain's width outside is round-off), so that the messages name
 * the method the caller used (svgPath, rings) rather than at().
 */
export function timeIn(fn, t, domain) {
  const time = finite(fn, 't', t);
  const [lo, hi] = domain, slack = 1e-12 * (hi - lo);
  if (!(time >= lo - slack && time <= hi + slack)) throw new RangeError(`${fn}: t must lie in [${lo}, ${hi}] (got ${time})`);
  return time;
}

/** @internal options.digits of the d output (1..17, default 8). */
export function digitsOf(fn, opts) {
  const o = options(fn, opts, { digits: 8 });
  const digits = integer(fn, 'options.digits', o.digits, 1);
  if (digits > 17) throw new RangeError(`${fn}: options.digits must be in 1..17 (got ${digits})`);
  return digits;
}

// Frozen copies of the tracks: which ring of each key, where the track is a point, its keys
// on the common vertices.
function freezeTracks(raw, K) {
  return Object.freeze(Array.from(raw, (t) => {
    const points = [];
    for (let k = 0; k < K; k++) points.push(t.ring[k] < 0 ? Object.freeze([t.point[2 * k], t.point[2 * k + 1]]) : null);
    return Object.freeze({
      role: ROLES[t.role],
      closed: t.closed,
      parent: t.parent,
      rings: t.ring,
      points: Object.freeze(points),
      count: t.parameter.length,
      parameter: t.parameter,
      keys: Object.freeze(t.keys),
      original: Object.freeze(t.original),
    });
  }));
}

export class MultiShapeInterpolator extends Owned {
  // Copied out on first use (they hold every key on the common vertices): #own for svgPath and
  // align, #given for the tracks getter, so a caller writing into a given track's typed
  // arrays (typed arrays cannot be frozen) changes nothing this object draws.
  #own = null;
  #given = null;

  /** @internal Interpolators come from ib.shapeInterpolator(...). */
  constructor(handle, fillRule) {  // fillRule: its name
    super(handle);
    this.keyCount = handle.keyCount();
    this.vertexCount = handle.vertexCount();
    this.fillRule = fillRule;
    this.times = Object.freeze(Array.from(handle.times()));
    this.domain = Object.freeze([this.times[0], this.times[this.times.length - 1]]);
    this.offsets = Object.freeze(Array.from(handle.offsets()));
    this.ringCount = this.offsets.length - 1;
    Object.freeze(this);
  }

  /** Every ring of the in-between at time t, one after another (see `offsets`), interleaved x, y. */
  at(t, out) {
    return this.#points('MultiShapeInterpolator.at', t, out);
  }

  #points(fn, t, out) {
    const h = handleOf(this, fn);
    const time = timeIn(fn, t, this.domain);
    return batchWithBuffers(h, fn, [], out, null, null, (_, o) => h.at(time, output(fn, o, 2 * this.vertexCount)));
  }

  #split(all) {
    return Array.from({ length: this.ringCount }, (_, j) => all.subarray(2 * this.offsets[j], 2 * this.offsets[j + 1]));
  }

  #tracksOf(fn) {
    const h = handleOf(this, fn);
    this.#own ??= freezeTracks(h.tracks(), this.keyCount);
    return this.#own;
  }

  /** The in-between's rings at time t: one Float64Array (x, y interleaved) per ring. */
  rings(t) {
    return this.#split(this.#points('MultiShapeInterpolator.rings', t));
  }

  /** The in-between at time t as SVG path data: one subpath per ring ("M ... Z" when closed). */
  svgPath(t, opts) {
    const fn = 'MultiShapeInterpolator.svgPath';
    const all = this.#points(fn, t);
    const digits = digitsOf(fn, opts);
    const tracks = this.#tracksOf(fn);
    return this.#split(all).map((ring, j) => polygonPath(ring, tracks[j].closed, digits)).join(' ');
  }

  /** One `d` string per key: every ring on its common vertices, the same commands in every key. */
  align(opts) {
    const fn = 'MultiShapeInterpolator.align';
    const tracks = this.#tracksOf(fn);
    const digits = digitsOf(fn, opts);
    const out = [];
    for (let k = 0; k < this.keyCount; k++)
      out.push(tracks.map((tr) => polygonPath(tr.keys[k], tr.closed, digits)).join(' '));
    return Object.freeze(out);
  }

  /** The tracks: one ring each, moving through every key. */
  get tracks() {
    const h = handleOf(this, 'MultiShapeInterpolator.tracks');
    this.#given ??= freezeTracks(h.tracks(), this.keyCount);
    return this.#given;
  }
}

/** @internal keys: per key { flats, closed }; spline and fillRule: names (args.choiceName). */
export function multiShapeInterpolator(m, keys, times, spline, fillRule, association) {
  const flats = keys.map((key) => key.flats), closed = keys.map((key) => key.closed);
  const handle = m.multiShapeInterpolator(flats, closed, times, spline, fillRule, ...association);
  try {
    return new MultiShapeInterpolator(handle, fillRule);
  } catch (e) {
    handle.delete();
    throw e;
  }
}

