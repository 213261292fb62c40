// SPDX-License-Identifier: MIT
// Fitting (inbetween/fit.hpp): a B-spline through (or near) position-time constraints,
// returned as a Curve whose parameter is time, with the fit's control points, knots and
// residuals beside it. Types and shapes are checked here; the value rules (enough distinct
// times, a solvable system) are the core's.
import { Curve } from './curves.js';
import { describe, finite, integer, isTypedArray, options } from './args.js';

// One position: a number (1D) or an [x, y] / [x, y, z] array. Returns its dim.
function positionDim(fn, i, p) {
  if (typeof p === 'number') return 1;
  if (Array.isArray(p) || isTypedArray(p)) {
    if (p.length !== 2 && p.length !== 3)
      throw new RangeError(`${fn}: constraints[${i}].position has ${p.length} coordinates, expected 2 or 3 (or a number for 1D)`);
    return p.length;
  }
  throw new TypeError(`${fn}: constraints[${i}].position must be a number or an [x, y] / [x, y, z] array (got ${describe(p)})`);
}

/** @internal Constraints [{ t, position }] or [[t, position]] as { times, flat, dim }. */
export function toConstraints(fn, constraints) {
  if (!Array.isArray(constraints))
    throw new TypeError(`${fn}: constraints must be an array of { t, position } objects (got ${describe(constraints)})`);
  const n = constraints.length;
  const times = new Float64Array(n);
  let dim = 0;
  let flat = new Float64Array(0);
  for (let i = 0; i < n; i++) {
    const c = constraints[i];
    let t, p;
    if (Array.isArray(c)) {
      if (c.length !== 2) throw new RangeError(`${fn}: constraints[${i}] has ${c.length} entries, expected [t, position]`);
      [t, p] = c;
    } else if (c !== null && typeof c === 'object') {
      for (const key of Object.keys(c))
        if (key !== 't' && key !== 'position')
          throw new TypeError(`${fn}: constraints[${i}] has an unknown property '${key}' (known: t, position)`);
      ({ t, position: p } = c);
    } else {
      throw new TypeError(`${fn}: constraints[${i}] must be a { t, position } object (got ${describe(c)})`);
    }
    times[i] = finite(fn, `constraints[${i}].t`, t);
    const d = positionDim(fn, i, p);
    if (i === 0) {
      dim = d;
      flat = new Float64Array(n * dim);
    } else if (d !== dim) {
      throw new RangeError(`${fn}: constraints[${i}].position has ${d} coordinate${d === 1 ? '' : 's'}, constraints[0].position ${dim}`);
    }
    if (d === 1) flat[i] = finite(fn, `constraints[${i}].position`, p);
    else for (let k = 0; k < d; k++) flat[i * d + k] = finite(fn, `constraints[${i}].position[${k}]`, p[k]);
  }
  return { times, flat, dim: dim || 1 };
}

export function fitApi(m) {
  return {
    fitPositionTime(constraints, opts) {
      const fn = 'fitPositionTime';
      const o = options(fn, opts, { degree: 3, controlPoints: undefined });
      const degree = integer(fn, 'options.degree', o.degree);
      const count = o.controlPoints === undefined ? 0 : integer(fn, 'options.controlPoints', o.controlPoints, 1);
      const { times, flat, dim } = toConstraints(fn, constraints);
      const info = {};
      const curve = new Curve(m, m.fitPositionTime(times, flat, dim, degree, count, info));
      return Object.freeze({
        curve,
        controlPoints: info.controlPoints,
        knots: info.knots,
        residuals: info.residuals,
        rms: info.rms,
        exact: info.exact,
      });
    },
  };
}
