// SPDX-License-Identifier: MIT
// surface/code.js: the Paths-on-surfaces page's state as package calls (kit/code.js). The
// snippet defines `terrain`, `plane` (the plane-cut path) and `down` (the downhill path);
// tests/browser/code.test.mjs runs it against the page. The picked points are written as the
// 3D points on the mesh the page computed (the mesh's own height under the clicked x, z).
import { lit, num, program } from '../kit/code.js';

export function code(s, { size, model }) {
  if (!model) return program(['// the terrain is not built yet']);
  const lines = [
    `const terrain = ib.terrain(${lit({ size, resolution: s.res, seed: s.seed, height: s.h, octaves: s.oct })});`,
    '// the picked points on the mesh: start, end, and where the drop starts',
    `const from = ${lit(model.from)};`,
    `const to = ${lit(model.to)};`,
    `const drop = ${lit(model.drop)};`,
  ];
  if (s.tilt !== 0 && model.plane?.plane) {
    lines.push(`// the default cutting plane turned by ${num(s.tilt)}° about the line from-to: its normal`,
      `const plane = ib.surfacePath(terrain, from, to, { normal: ${lit(model.plane.plane.normal)} });`);
  } else lines.push('const plane = ib.surfacePath(terrain, from, to); // the plane through from, to and the up direction');
  lines.push('const down = ib.downhillPath(terrain, drop);',
    "console.log('plane cut', plane.reason, plane.length, 'downhill', down.reason, down.length);");
  return program(lines);
}
