// SPDX-License-Identifier: MIT
// Arc length (inbetween/arclength.hpp): the ArcLengthTable wrapper. Curve.length(),
// Curve.measure() and Curve.arcLength() (in curves.js) are the ways in.
import { Owned, handleOf } from './owned.js';
import { batchWithBuffers } from './heap.js';
import { finite, integer, numbers, options, output } from './args.js';

const METHODS = ['adaptive', 'forward'];  // index = the binding's TableMethod code

/** @internal Checks { method, samples, tolerance } for Curve.arcLength(). */
export function tableOptions(fn, opts) {
  const o = options(fn, opts, { method: 'adaptive', samples: 256, tolerance: 1e-10 });
  if (typeof o.method !== 'string')
    throw new TypeError(`${fn}: options.method must be 'adaptive' or 'forward' (got ${typeof o.method})`);
  const method = METHODS.indexOf(o.method);
  if (method < 0) throw new RangeError(`${fn}: options.method must be 'adaptive' or 'forward' (got '${o.method}')`);
  return {
    method: METHODS[method],
    samples: integer(fn, 'options.samples', o.samples),
    tolerance: finite(fn, 'options.tolerance', o.tolerance),
  };
}

export class ArcLengthTable extends Owned {
  /** @internal Tables come from curve.arcLength(). */
  constructor(handle) {
    super(handle);
    this.dim = handle.dim();
    this.length = handle.length();
    this.tolerance = handle.tolerance();
    this.errorEstimate = handle.errorEstimate();
    this.certifiedShare = handle.certifiedShare();
    this.method = METHODS[handle.method()];
    Object.freeze(this);
  }

  distance(u) {
    const fn = 'ArcLengthTable.distance';
    return handleOf(this, fn).distance(finite(fn, 'u', u));
  }

  interpolate(u) {
    const fn = 'ArcLengthTable.interpolate';
    return handleOf(this, fn).interpolate(finite(fn, 'u', u));
  }

  parameter(s) {
    const fn = 'ArcLengthTable.parameter';
    return handleOf(this, fn).parameter(finite(fn, 's', s));
  }

  parameters(ss, out) {
    const fn = 'ArcLengthTable.parameters';
    const h = handleOf(this, fn);
    return batchWithBuffers(h, fn, [['ss', ss]], out, ([n]) => n,
      ([a], [n], b) => h.parametersHeap(a, n, b),
      ([s0], o) => {
        const s = numbers(fn, 'ss', s0);
        return h.parameters(s, output(fn, o, s.length));
      });
  }

  parameterAtFraction(fraction) {
    const fn = 'ArcLengthTable.parameterAtFraction';
    return handleOf(this, fn).parameterAtFraction(finite(fn, 'fraction', fraction));
  }

  pointAt(s) {
    const fn = 'ArcLengthTable.pointAt';
    return handleOf(this, fn).pointAt(finite(fn, 's', s));
  }

  pointAtFraction(fraction) {
    const fn = 'ArcLengthTable.pointAtFraction';
    return handleOf(this, fn).pointAtFraction(finite(fn, 'fraction', fraction));
  }

  spacedParameters(n) {
    const fn = 'ArcLengthTable.spacedParameters';
    return handleOf(this, fn).spacedParameters(integer(fn, 'n', n));
  }

  spacedPoints(n) {
    const fn = 'ArcLengthTable.spacedPoints';
    return handleOf(this, fn).spacedPoints(integer(fn, 'n', n));
  }

  entries() {
    return handleOf(this, 'ArcLengthTable.entries').entries();
  }
}
