// SPDX-License-Identifier: MIT
// smoothing/code.js: the Smoothing page's state as package calls (kit/code.js). The snippet
// defines `data` (the points, or the signal's values) and `smoothed`; tests/browser/
// code.test.mjs runs it against the page's model.
import { lit, program } from '../kit/code.js';

// The page's chord-length abscissae (smoothing.js chordTimes), written out for the reader.
const CHORD_TIMES = [
  '// chord-length abscissae scaled to a mean spacing of 1 (the width keeps its meaning)',
  'function chordTimes(pts, closed) {',
  '  const n = pts.length;',
  '  const seg = [];',
  '  for (let i = 1; i < n; i++) seg.push(Math.hypot(pts[i][0] - pts[i - 1][0], pts[i][1] - pts[i - 1][1]));',
  '  const closing = closed ? Math.hypot(pts[0][0] - pts[n - 1][0], pts[0][1] - pts[n - 1][1]) : 0;',
  '  const mean = (seg.reduce((a, b) => a + b, 0) + closing) / (closed ? n : n - 1) || 1;',
  '  const times = [0];',
  '  for (const s of seg) times.push(times[times.length - 1] + s / mean);',
  '  return closed ? { times, period: times[n - 1] + closing / mean } : { times };',
  '}',
];

export function code(s) {
  const path = s.d === 'path';
  const closed = path && s.closed;
  const lines = [];
  const chord = path && s.ab === 'chord' && s.m !== 'linear' && s.p.length >= 2;
  if (chord) lines.push(...CHORD_TIMES, '');
  lines.push(path ? `const data = ${lit(s.p)};` : `const data = ${lit(s.s.map((r) => r[0]))};`);
  const opts = { ...(path ? {} : { dim: 1 }) };
  if (s.m === 'linear') Object.assign(opts, { iterations: s.it, closed });
  else if (s.m === 'cubic') Object.assign(opts, { iterations: s.it, closed, ...(closed ? {} : { ends: s.ends }) });
  else Object.assign(opts, { kernel: s.k, width: s.w, closed, ...(closed ? {} : { edges: s.e }) });
  const fn = { linear: 'smoothLinear', cubic: 'smoothCubic', convolve: 'smoothConvolve' }[s.m];
  const options = chord ? `{ ...${lit(opts)}, ...chordTimes(data, ${closed}) }` : lit(opts);
  lines.push(`const smoothed = ib.${fn}(data, ${options});`,
    `console.log(smoothed); // ${path ? 'x, y interleaved' : 'one value per sample'}`);
  if (s.m === 'convolve') {
    lines.push('', `// the kernel's shape, as plotted under the step function`,
      `const kernel = ib.smoothingKernel(${lit(s.k)}, ${lit(s.w)}, { samples: 161 });`);
  }
  return program(lines);
}
