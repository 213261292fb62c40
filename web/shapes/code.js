// SPDX-License-Identifier: MIT
// shapes/code.js: the Shapes page's state as package calls (kit/code.js). The snippet defines
// `si` (the shape interpolator), `t` and `frame` (the in-between at t, x, y interleaved);
// tests/browser/code.test.mjs runs it against the page.
import { lit, num, program } from '../kit/code.js';

// pins: the page's pin paths ({ index, path: [[t, x, y], ...] }) for the current vertex count.
export function code(s, { pins }) {
  const keys = Array.from({ length: s.nk }, (_, k) => s[`k${k}`]);
  const n = Number(s.vk);
  const opts = { closed: s.cl, spline: s.sp, association: s.as, rotate: s.rot, reverse: s.rev, pinRadius: s.pr };
  const lines = [`// ${s.nk} key shapes (vertex lists; their counts may differ)`, `const drawn = ${lit(keys)};`];
  if (n) {
    lines.push(`// each key resampled to ${n} vertices at equal arc length along its outline`,
      'function resample(points) {',
      `  const outline = ib.bspline(points, { degree: 1, closed: ${s.cl} });`,
      '  const table = outline.arcLength();',
      s.cl ? `  const even = table.spacedPoints(${n + 1}).slice(0, ${2 * n}); // the last point is the first again`
        : `  const even = table.spacedPoints(${n});`,
      '  table.dispose();', '  outline.dispose();', '  return even;', '}',
      'const keys = drawn.map(resample);');
  } else {
    lines.push('const keys = drawn;');
  }
  lines.push(`const si = ib.shapeInterpolator(keys, ${lit(opts, '')});`);
  if (pins.length) lines.push('// pinned vertices: each follows its path of (t, x, y) keys', `si.setPins(${lit(pins)});`);
  lines.push("console.log(si.vertexCount, 'common vertices', si.correspondence().cost);", '',
    `const t = ${num(s.t)};`, 'const frame = si.at(t); // x0, y0, x1, y1, ...');
  return program(lines);
}
