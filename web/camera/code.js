// SPDX-License-Identifier: MIT
// camera/code.js: the Camera path page's state as package calls (kit/code.js). The snippet
// defines `curve`, `us` (the sampled parameters), `frames` (the chosen method's frames there),
// `frenet` (the Frenet frames, whose `filled` spans are drawn orange) and `u` (the time shown);
// tests/browser/code.test.mjs runs it against the page.
import { codePanel, lit, num, program } from '../kit/code.js';

// The page's code card: codeCard(state, { samples }).
export const codeCard = (state, opts) => codePanel(() => code(state, opts));

export function code(s, { samples }) {
  const closed = s.closed ? { closed: true } : {};
  const make = s.f === 'bspline' ? `ib.bspline(points, ${lit({ degree: 3, ...closed })})` : `ib.catmullRom(points, ${lit({ alpha: 0.5, ...closed })})`;
  let opts = { method: s.m };
  if (s.m === 'centerOfInterest') opts = { method: s.m, center: s.c[0], up: [0, 1, 0] };
  else if (s.m === 'rotationMinimizing') opts = { method: s.m, bank: s.bank, closeTwist: s.closed && s.twist };
  const lines = [
    '// control points x, y, z (y up)',
    `const points = ${lit(s.p)};`,
    `const curve = ${make};`,
    'const [u0, u1] = curve.domain;',
    `const us = Array.from({ length: ${samples + 1} }, (_, j) => u0 + ((u1 - u0) * j) / ${samples});`,
    '// position, tangent, normal, binormal: x, y, z per parameter',
    `const frames = ib.frames(curve, us, ${lit(opts)});`,
  ];
  if (s.m === 'frenet') lines.push('const frenet = frames;');
  else lines.push("const frenet = ib.frames(curve, us, { method: 'frenet' });");
  lines.push("console.log('length', curve.length(), 'Frenet frame undefined on', frenet.filled);", '',
    `// the ride-along camera at time ${num(s.u)}: forward = tangent, up = normal`,
    `const u = ${num(s.u)};`,
    `const j = Math.min(${samples - 1}, Math.floor(u * ${samples}));`,
    "console.log('camera at', Array.from(frames.position.slice(3 * j, 3 * j + 3)));");
  return program(lines);
}
