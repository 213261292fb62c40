// SPDX-License-Identifier: MIT
// orientation/code.js: the Orientation page's state as package calls (kit/code.js). The
// snippet defines `qs` (the keys as quaternions), `bezier` and `squad` (the quaternion curves),
// `u` (the curve parameter shown) and the four orientations there: `atBezier`, `atSquad`,
// `atSlerp`, `atEuler`; tests/browser/code.test.mjs runs it against the page.
import { lit, num, program } from '../kit/code.js';

export function code(s) {
  const segs = s.k.length - 1;
  const lines = [
    'const DEG = Math.PI / 180;',
    "// the keys as yaw, pitch, roll in degrees, composed in three.js's 'YXZ' order",
    `const keys = ${lit(s.k)};`,
    "const euler = (e) => ib.quaternion.fromEuler([e[0] * DEG, e[1] * DEG, e[2] * DEG], 'YXZ');",
    'const qs = keys.map(euler);',
  ];
  if (s.neg >= 0 && s.neg <= segs) lines.push(`qs[${s.neg}] = qs[${s.neg}].map((c) => -c); // the same orientation, as -q`);
  lines.push(
    `const bezier = ib.quaternionCurve(qs, { method: 'bezier', k: ${num(s.bk)} });`,
    "const squad = ib.quaternionCurve(qs, { method: 'squad' });", '',
    `// the time slider at ${num(s.u)}: u runs over the ${segs} segments`,
    `const u = ${num(s.u)} * ${segs};`,
    `const i = Math.min(${segs - 1}, Math.floor(u)); // the segment holding u, and t within it`,
    'const t = u - i;',
    'const atBezier = bezier.at(u);',
    'const atSquad = squad.at(u);',
    `const atSlerp = ib.slerp(qs[i], qs[i + 1], t, { shortest: ${s.fix} });`,
    '// Euler-angle lerp: the stored angles interpolated, then composed',
    'const atEuler = euler([0, 1, 2].map((j) => keys[i][j] + t * (keys[i + 1][j] - keys[i][j])));',
    "console.log({ atBezier, atSquad, atSlerp, atEuler, angularVelocity: bezier.angularVelocity(u) });",
  );
  return program(lines);
}
