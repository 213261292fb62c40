// SPDX-License-Identifier: MIT
// curves/code.js: the Curves page's state as package calls (kit/code.js). The snippet defines
// `curve` and `table` (its arc-length table), `dotsU` / `dotsS` (the dots at equal steps of
// u and of s) and, with a comparison, `compare`; tests/browser/code.test.mjs runs it.
import { lit, num, program } from '../kit/code.js';

// How many of n points the family uses (an open Bezier curve takes the longest 3k + 1 prefix,
// a closed one 3k), or 0 when they are too few.
export function usableCount(f, n, closed, degree) {
  if (f === 'bezier') {
    const use = closed ? n - (n % 3) : n < 4 ? 0 : n - ((n - 1) % 3);
    return use >= (closed ? 3 : 4) ? use : 0;
  }
  if (f === 'bspline') return n >= degree + 1 ? n : 0;
  return n >= (closed ? 3 : 2) ? n : 0;
}

function constructor(f, s, points, tangents) {
  const closed = s.closed ? { closed: true } : {};
  switch (f) {
    case 'hermite': return `ib.hermite(${points}, ${tangents}${s.closed ? ', { closed: true }' : ''})`;
    case 'cardinal': return `ib.cardinal(${points}, ${lit({ tension: s.tension, ...closed })})`;
    case 'catmullRom': return `ib.catmullRom(${points}, ${lit({ alpha: s.alpha, ...closed })})`;
    case 'kochanekBartels':
      return `ib.kochanekBartels(${points}, ${lit({ tension: s.T, continuity: s.C, bias: s.B, ...closed })})`;
    case 'naturalCubic': return `ib.naturalCubic(${points}${s.closed ? ', { closed: true }' : ''})`;
    case 'bezier': return `ib.bezier(${points}${s.closed ? ', { closed: true }' : ''})`;
    default: return `ib.bspline(${points}, ${lit({ degree: s.degree, clamped: s.clamped, ...closed })})`;
  }
}

export function code(s) {
  const use = usableCount(s.f, s.p.length, s.closed, s.degree);
  if (!use) return program([`// ${s.f} needs more control points than the ${s.p.length} placed.`]);
  const pts = s.p.slice(0, use);
  const lines = [`const points = ${lit(pts)};`];
  if (s.f === 'hermite') lines.push(`const tangents = ${lit(s.t.slice(0, use))};`);
  lines.push(`const curve = ${constructor(s.f, s, 'points', 'tangents')};`);
  const tableOpts = s.method === 'forward' ? `{ method: 'forward', samples: ${num(s.samples)} }` : "{ method: 'adaptive' }";
  lines.push(`const table = curve.arcLength(${tableOpts});`, '');
  lines.push(`// ${s.n} dots at equal steps of u, and at equal steps of arc length s`,
    'const [u0, u1] = curve.domain;',
    `const us = Array.from({ length: ${s.n} }, (_, i) => u0 + ((u1 - u0) * i) / ${s.n - 1});`,
    'const dotsU = curve.points(us); // x0, y0, x1, y1, ...',
    `const dotsS = table.spacedPoints(${s.n});`,
    "console.log('length', table.length, 'joints', curve.continuity());");
  if (s.tv || s.comb || s.dc || s.basis) {
    lines.push('', `// at the point u (${num(s.at)} of the domain): the vectors, the curvature, de Casteljau's segment`,
      `const u = u0 + (u1 - u0) * ${num(s.at)};`,
      "console.log('P', curve.point(u), \"P'\", curve.derivative(u, 1), \"P''\", curve.derivative(u, 2), 'curvature', curve.curvature(u));",
      'const segment = curve.segmentAt(u); // its Bezier control points and the local t of u',
      'console.log(curve.segment(segment).bezier, curve.localParameter(u, segment));');
  }
  const moved = s.was.length === 1 && s.was[0][0] < use ? s.was[0] : null;
  if (s.vs !== 'none' || moved) {
    const f = s.vs === 'none' ? s.f : s.vs;
    const other = moved ? pts.map((p, i) => (i === moved[0] ? [moved[1], moved[2]] : p)) : pts;
    if (usableCount(f, other.length, s.closed, s.degree) === other.length) {
      lines.push('', moved ? `// dashed: the curve before point ${moved[0]} moved` : `// dashed: ${f} through the same points`);
      const ptsName = moved ? 'before' : 'points';
      if (moved) lines.push(`const before = ${lit(other)};`);
      lines.push(`const compare = ${constructor(f, s, ptsName, 'tangents')};`);
    }
  }
  return program(lines);
}
