// SPDX-License-Identifier: MIT
// Curves (inbetween/curves.hpp): the factories and the Curve wrapper around the Embind
// handle. Arguments are checked and converted here; the maths and the value rules (how many
// points, u inside the domain) are the core's, whose errors arrive as RangeErrors.
import { Owned, handleOf } from './owned.js';
import { boolean, finite, integer, numbers, options, output, toPointArrays, toPoints } from './args.js';
import { ArcLengthTable, tableOptions } from './arclength.js';
import { batchWithBuffers } from './heap.js';

export class Curve extends Owned {
  #m;  // the Emscripten module: the length and table functions are free functions there

  /** @internal Curves come from the factories (ib.catmullRom(...), ...). */
  constructor(module, handle) {
    super(handle);
    this.#m = module;
    this.dim = handle.dim();
    this.degree = handle.degree();
    this.segments = handle.segments();
    this.closed = handle.closed();
    this.domain = Object.freeze([handle.uMin(), handle.uMax()]);
    this.sizeScale = handle.sizeScale();
    Object.freeze(this);
  }

  breakpoints() {
    return handleOf(this, 'Curve.breakpoints').breakpoints();
  }

  point(u) {
    const fn = 'Curve.point';
    return handleOf(this, fn).point(finite(fn, 'u', u));
  }

  points(us, out) {
    const fn = 'Curve.points';
    const h = handleOf(this, fn);
    return batchWithBuffers(h, fn, [['us', us]], out, ([n]) => n * this.dim,
      ([a], [n], b) => h.pointsHeap(a, n, b),
      ([u], o) => {
        const v = numbers(fn, 'us', u);
        return h.points(v, output(fn, o, v.length * this.dim));
      });
  }

  derivative(u, order = 1) {
    const fn = 'Curve.derivative';
    return handleOf(this, fn).derivative(finite(fn, 'u', u), integer(fn, 'order', order, 0));
  }

  derivatives(us, order = 1, out = undefined) {
    const fn = 'Curve.derivatives';
    const h = handleOf(this, fn);
    const k = integer(fn, 'order', order, 0);
    return batchWithBuffers(h, fn, [['us', us]], out, ([n]) => n * this.dim,
      ([a], [n], b) => h.derivativesHeap(a, n, k, b),
      ([u], o) => {
        const v = numbers(fn, 'us', u);
        return h.derivatives(v, k, output(fn, o, v.length * this.dim));
      });
  }

  curvature(u) {
    const fn = 'Curve.curvature';
    return handleOf(this, fn).curvature(finite(fn, 'u', u));
  }

  segment(i) {
    const fn = 'Curve.segment';
    const h = handleOf(this, fn);
    integer(fn, 'i', i);
    return {
      bezier: toPointArrays(h.bezierControlPoints(i), this.dim),
      power: toPointArrays(h.powerCoefficients(i), this.dim),
    };
  }

  segmentAt(u) {
    const fn = 'Curve.segmentAt';
    return handleOf(this, fn).segmentAt(finite(fn, 'u', u));
  }

  localParameter(u, segment) {
    const fn = 'Curve.localParameter';
    return handleOf(this, fn).localParameter(finite(fn, 'u', u), integer(fn, 'segment', segment));
  }

  continuity(opts) {
    const fn = 'Curve.continuity';
    const h = handleOf(this, fn);
    const o = options(fn, opts, { relTolerance: 1e-9 });
    return h.continuity(finite(fn, 'options.relTolerance', o.relTolerance));
  }

  length(u1, u2, opts) {
    const fn = 'Curve.length';
    const h = handleOf(this, fn);
    // The common call, length(): no argument or option parsing on the way in.
    if (u1 === undefined && u2 === undefined && opts === undefined)
      return this.#m.curveLength(h, this.domain[0], this.domain[1], 1e-10);
    const [a, b, o] = this.#range(fn, u1, u2, opts);
    return this.#m.curveLength(h, a, b, o.tolerance);
  }

  measure(u1, u2, opts) {
    const fn = 'Curve.measure';
    const h = handleOf(this, fn);
    const [a, b, o] = this.#range(fn, u1, u2, opts);
    return this.#m.measure(h, a, b, o.tolerance);
  }

  arcLength(opts) {
    const fn = 'Curve.arcLength';
    const h = handleOf(this, fn);
    const o = tableOptions(fn, opts);
    return new ArcLengthTable(this.#m.arcLengthTable(h, o.method, o.samples, o.tolerance));
  }

  // (u1 = uMin, u2 = uMax, { tolerance }); the options may also come first: length({ ... }).
  #range(fn, u1, u2, opts) {
    if (typeof u1 === 'object' && u1 !== null && u2 === undefined && opts === undefined) {
      opts = u1;
      u1 = undefined;
    }
    const o = options(fn, opts, { tolerance: 1e-10 });
    finite(fn, 'options.tolerance', o.tolerance);
    const a = u1 === undefined ? this.domain[0] : finite(fn, 'u1', u1);
    const b = u2 === undefined ? this.domain[1] : finite(fn, 'u2', u2);
    return [a, b, o];
  }
}

export function curvesApi(m) {
  const make = (handle) => new Curve(m, handle);
  const closedOf = (fn, o) => boolean(fn, 'options.closed', o.closed);

  return {
    hermite(points, tangents, opts) {
      const fn = 'hermite';
      const o = options(fn, opts, { closed: false, dim: undefined });
      const p = toPoints(fn, 'points', points, o.dim);
      const t = toPoints(fn, 'tangents', tangents, o.dim ?? (p.count > 0 ? p.dim : undefined));
      if (t.count > 0 && p.count > 0 && t.dim !== p.dim)
        throw new RangeError(`${fn}: tangents have ${t.dim} coordinates, points ${p.dim}`);
      return make(m.hermite(p.flat, t.flat, p.dim, closedOf(fn, o)));
    },

    cardinal(points, opts) {
      const fn = 'cardinal';
      const o = options(fn, opts, { tension: 0, closed: false, dim: undefined });
      const p = toPoints(fn, 'points', points, o.dim);
      return make(m.cardinal(p.flat, p.dim, finite(fn, 'options.tension', o.tension), closedOf(fn, o)));
    },

    catmullRom(points, opts) {
      const fn = 'catmullRom';
      const o = options(fn, opts, { alpha: 0.5, closed: false, dim: undefined });
      const p = toPoints(fn, 'points', points, o.dim);
      return make(m.catmullRom(p.flat, p.dim, finite(fn, 'options.alpha', o.alpha), closedOf(fn, o)));
    },

    kochanekBartels(points, opts) {
      const fn = 'kochanekBartels';
      const o = options(fn, opts, { tension: 0, continuity: 0, bias: 0, closed: false, dim: undefined });
      const p = toPoints(fn, 'points', points, o.dim);
      return make(m.kochanekBartels(p.flat, p.dim, finite(fn, 'options.tension', o.tension),
        finite(fn, 'options.continuity', o.continuity), finite(fn, 'options.bias', o.bias),
        closedOf(fn, o)));
    },

    naturalCubic(points, opts) {
      const fn = 'naturalCubic';
      const o = options(fn, opts, { closed: false, dim: undefined });
      const p = toPoints(fn, 'points', points, o.dim);
      return make(m.naturalCubic(p.flat, p.dim, closedOf(fn, o)));
    },

    bezier(controlPoints, opts) {
      const fn = 'bezier';
      const o = options(fn, opts, { closed: false, dim: undefined });
      const p = toPoints(fn, 'controlPoints', controlPoints, o.dim);
      return make(m.bezier(p.flat, p.dim, closedOf(fn, o)));
    },

    bspline(controlPoints, opts) {
      const fn = 'bspline';
      const o = options(fn, opts, { degree: 3, knots: undefined, clamped: true, closed: false, dim: undefined });
      const p = toPoints(fn, 'controlPoints', controlPoints, o.dim);
      const knots = o.knots === undefined ? new Float64Array(0) : numbers(fn, 'options.knots', o.knots);
      return make(m.bspline(p.flat, p.dim, integer(fn, 'options.degree', o.degree), knots,
        boolean(fn, 'options.clamped', o.clamped), closedOf(fn, o)));
    },

    bsplineBasis(knots, degree, i, t) {
      const fn = 'bsplineBasis';
      return m.bsplineBasis(numbers(fn, 'knots', knots), integer(fn, 'degree', degree),
        integer(fn, 'i', i), finite(fn, 't', t));
    },

    uniformKnots(count, degree, clamped = true) {
      const fn = 'uniformKnots';
      return m.uniformKnots(integer(fn, 'count', count), integer(fn, 'degree', degree),
        boolean(fn, 'clamped', clamped));
    },
  };
}
