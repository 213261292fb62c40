// SPDX-License-Identifier: MIT
// deform3d/code.js: the Deform 3D page's state as package calls (kit/code.js). The snippet
// defines `mesh` (the undeformed mesh), `points` (after taper / twist / bend), `lattice` and
// `deformed` (the shown positions); tests/browser/code.test.mjs runs it against the page.
// frame: the lattice options the page computed around the points (deform3d/geometry.js).
import { lit, num, program } from '../kit/code.js';

function meshCall(s) {
  const r = s.res;
  if (s.mesh === 'sphere') return `ib.uvSphere(${lit({ radius: 0.95, segments: 2 * r, rings: r })})`;
  if (s.mesh === 'cube') return `ib.cube(${lit({ size: 1.5, subdivisions: Math.max(1, Math.round(r / 2)) })})`;
  if (s.mesh === 'torus') return `ib.torus(${lit({ majorRadius: 0.75, minorRadius: 0.3, radial: 2 * r, tubular: r })})`;
  return `ib.cylinder(${lit({ radius: 0.55, height: 2.2, segments: 2 * r, stacks: r, capped: true })})`;
}

function barrLines(s) {
  if (s.taper === 0 && s.twist === 0 && s.bend === 0) return [];
  const out = ['// the mesh\'s height range (y)', 'let lo = Infinity, hi = -Infinity;',
    'for (let i = 1; i < points.length; i += 3) { lo = Math.min(lo, points[i]); hi = Math.max(hi, points[i]); }'];
  if (s.taper !== 0) out.push(`points = ib.taper(points, { axis: 'y', profile: [[lo, 1], [hi, ${num(1 - s.taper)}]] });`);
  if (s.twist !== 0) out.push(`points = ib.twist(points, { axis: 'y', rate: ${num(s.twist)} });`);
  if (s.bend !== 0) out.push(`points = ib.bend(points, { axis: 'y', direction: 'x', rate: ${num(s.bend)}, center: 0, region: [lo, hi] });`);
  return out;
}

export function code(s, { frame }) {
  if (!frame) return program(['// the lattice is not built yet']);
  const lines = [`const mesh = ${meshCall(s)};`, 'let points = mesh.positions; // x, y, z per vertex; mesh.triangles the faces',
    ...barrLines(s), '', '// the lattice around the points (padded by 6% of their largest extent)',
    `const lattice = ib.lattice(${lit(frame, '')});`];
  if (s.cp.length) {
    lines.push('// the dragged control points: i, j, k and the move from the rest position',
      'const rest = lattice.restPoints();',
      'const [ci, cj, ck] = lattice.counts;',
      `for (const [i, j, k, dx, dy, dz] of ${lit(s.cp, '')}) {`,
      '  if (i >= ci || j >= cj || k >= ck) continue; // an edit of a finer lattice',
      '  const n = lattice.index(i, j, k);',
      '  lattice.setControlPoint(i, j, k, [rest[3 * n] + dx, rest[3 * n + 1] + dy, rest[3 * n + 2] + dz]);',
      '}');
  }
  const w = frame.kind === 'box' ? frame.s[0] : 2 * frame.s[0];
  const sweep = (2 * s.t - 1) * 1.1 * w;
  if (!s.anim) lines.push('const deformed = lattice.deform(points);');
  else if (s.am === 'tool') {
    lines.push(`// the lattice moved along x at t = ${num(s.t)}`, `const deformed = lattice.translated([${num(sweep)}, 0, 0]).deform(points);`);
  } else if (s.am === 'object') {
    lines.push(`// the object moved through the lattice at t = ${num(s.t)}`,
      `const deformed = lattice.deform(points, { transform: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, ${num(-sweep)}, 0, 0, 1] });`);
  } else {
    lines.push('// lattice keys: rest, edited, rest at t = 0, 0.5, 1',
      `const keys = ib.latticeKeys([0, 0.5, 1], [ib.lattice(${lit(frame, '')}), lattice, ib.lattice(${lit(frame, '')})]);`,
      `const deformed = keys.at(${num(s.t)}).deform(points);`);
  }
  lines.push("console.log(deformed.length / 3, 'vertices deformed');");
  return program(lines);
}
