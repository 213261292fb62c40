// SPDX-License-Identifier: MIT
// morph/code.js: the Morphing page's state as package calls (kit/code.js). The two images are
// the one input the snippet does not spell out: it imports them (A, B: RGBA images of size x
// size pixels, e.g. a canvas's getImageData) from a module of the reader's own. The snippet
// defines `morph` (or none: a plain cross-dissolve), `t` and `frame` (the in-between image);
// tests/browser/code.test.mjs gives it the page's images and compares the frame's bytes.
// lines: the complete line pairs in pixels; grids: { A, B } of the mesh morph, in pixels.
import { lit, num, program } from '../kit/code.js';

export function code(s, { lines, grids }) {
  const out = [];
  if (s.m === 'lines' && !lines.length) {
    out.push('// no complete line pair yet: a plain cross-dissolve',
      `const t = ${num(s.t)};`, 'const frame = ib.crossDissolve(A, B, t);');
  } else if (s.m === 'lines') {
    out.push('// feature line pairs: [line in A, the same line in B], a line [[x1, y1], [x2, y2]] in pixels',
      `const lines = ${lit(lines)};`,
      `const morph = ib.featureMorph(A, B, lines, ${lit({ a: s.a, b: s.b, p: s.p, mode: s.mode, interpolation: s.interp })});`);
  } else {
    out.push(`// the two grids: ${s.gc} x ${s.gr} points (pixels), row by row`,
      `const gridA = ${lit({ cols: s.gc, rows: s.gr, points: grids.A })};`,
      `const gridB = ${lit({ cols: s.gc, rows: s.gr, points: grids.B })};`,
      'const morph = ib.meshMorph(A, B, gridA, gridB);');
  }
  if (!(s.m === 'lines' && !lines.length)) {
    out.push(`const t = ${num(s.t)};`, 'const frame = morph.frame(t); // { width, height, data: RGBA bytes }');
  }
  out.push("console.log(frame.width, 'x', frame.height);");
  const text = program(out);
  return text.replace("import { load } from 'inbetween';\n",
    "import { load } from 'inbetween';\n" +
    `// A, B: your two images, ${s.size} x ${s.size} RGBA ({ width, height, data } or ImageData)\n` +
    "import { A, B } from './images.js';\n");
}
