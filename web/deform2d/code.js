// SPDX-License-Identifier: MIT
// deform2d/code.js: the Deform 2D page's state as package calls (kit/code.js). The snippet
// defines `figure` (the strokes resampled every `step` units, x, y interleaved) and `deformed`
// (its image); tests/browser/code.test.mjs runs it against the page's model.
import { lit, num, program } from '../kit/code.js';

// The page's resampling (deform2d.js resample), written out for the reader.
const RESAMPLE = [
  '// the strokes as one flat x, y array, a point every `step` units along each stroke',
  'function resample(strokes, step) {',
  '  const flat = [];',
  '  for (const st of strokes) {',
  '    st.forEach(([x, y], i) => {',
  '      if (i > 0) {',
  '        const [px, py] = st[i - 1];',
  '        const n = Math.max(1, Math.ceil(Math.hypot(x - px, y - py) / step));',
  '        for (let k = 1; k < n; k++) flat.push(px + ((x - px) * k) / n, py + ((y - py) * k) / n);',
  '      }',
  '      flat.push(x, y);',
  '    });',
  '  }',
  '  return flat;',
  '}',
];

export function code(s, { step, origin, size }) {
  const lines = [...RESAMPLE, `const strokes = ${lit(s.fig)};`, `const figure = resample(strokes, ${num(step)});`, ''];
  if (s.m === 'grid') {
    lines.push(`const grid = ib.gridDeformer(${lit({ origin, size, cells: [s.nx, s.ny], outside: s.out })});`);
    const moves = s.gv.filter(([i, j]) => i <= s.nx && j <= s.ny);
    if (moves.length) {
      lines.push('// the dragged vertices: column i, row j, new position',
        `for (const [i, j, x, y] of ${lit(moves)}) grid.setVertex(i, j, [x, y]);`);
    }
    lines.push('grid.embed(figure); // each point\'s cell and bilinear weights (EQ 65)',
      'const deformed = grid.deformed();');
  } else {
    const pd = s.edit ? s.pl : s.pd;
    lines.push(`const rest = ${lit(s.pl)};`, `const moved = ${lit(pd)};`,
      'const poly = ib.polylineDeformer(rest);',
      'poly.embed(figure); // each point\'s segment and its (along, across) coordinates',
      'const deformed = poly.deformed(moved);');
  }
  lines.push("console.log(deformed.length / 2, 'points, the first', deformed[0], deformed[1]);");
  return program(lines);
}
