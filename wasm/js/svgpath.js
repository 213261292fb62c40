// SPDX-License-Identifier: MIT
// SVG path data (inbetween/svgpath.hpp): parse `d` strings into exact Bezier segments, a
// subpath as a Curve, a path whose x is time as an Ease, and in-betweens back out as `d`.
// The string and option types are checked here; the grammar (errors name the character
// offset) and the values are the core's.
import { Curve } from './curves.js';
import { Ease } from './easing.js';
import { describe, finite, integer, options } from './args.js';

/** @internal A `d` string argument (TypeError otherwise). */
export function pathData(fn, name, d) {
  if (typeof d !== 'string') throw new TypeError(`${fn}: ${name} must be an SVG path data string (got ${describe(d)})`);
  return d;
}

/** @internal Shortest text for a coordinate: up to `digits` significant digits, no "-0". */
export function formatCoordinate(v, digits) {
  const r = Number(v.toPrecision(digits));
  return Object.is(r, -0) ? '0' : String(r);
}

/** @internal "M x y L ... Z" for a flat x, y array (a polygon or polyline). */
export function polygonPath(flat, closed, digits = 8) {
  const n = flat.length / 2;
  if (n === 0) return '';
  const parts = new Array(n);
  for (let i = 0; i < n; i++)
    parts[i] = `${i === 0 ? 'M' : 'L'}${formatCoordinate(flat[2 * i], digits)} ${formatCoordinate(flat[2 * i + 1], digits)}`;
  return parts.join(' ') + (closed ? ' Z' : '');
}

const PARSE_DEFAULTS = { arcTolerance: 1e-9 };

export function svgPathApi(m) {
  return {
    parseSvgPath(d, opts) {
      const fn = 'parseSvgPath';
      const o = options(fn, opts, PARSE_DEFAULTS);
      const r = m.parseSvgPath(pathData(fn, 'd', d), finite(fn, 'options.arcTolerance', o.arcTolerance));
      const out = new Array(r.closed.length);
      let p = 0;
      for (let i = 0; i < out.length; i++) {
        const degrees = r.degrees.subarray(r.firstSegment[i], r.firstSegment[i + 1]);
        let count = 1;
        for (let k = 0; k < degrees.length; k++) count += degrees[k];
        out[i] = { closed: r.closed[i] === 1, degrees, points: r.points.subarray(2 * p, 2 * (p + count)) };
        p += count;
      }
      return out;
    },

    fromSvgPath(d, opts) {
      const fn = 'fromSvgPath';
      const o = options(fn, opts, { ...PARSE_DEFAULTS, subpath: undefined });
      const index = o.subpath === undefined ? -1 : integer(fn, 'options.subpath', o.subpath, 0);
      return new Curve(m, m.fromSvgPath(pathData(fn, 'd', d), index, finite(fn, 'options.arcTolerance', o.arcTolerance)));
    },

    easeFromSvgPath(d, opts) {
      const fn = 'easeFromSvgPath';
      const o = options(fn, opts, PARSE_DEFAULTS);
      return new Ease(m.easeFromSvgPath(pathData(fn, 'd', d), finite(fn, 'options.arcTolerance', o.arcTolerance)));
    },
  };
}
