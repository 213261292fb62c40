// SPDX-License-Identifier: MIT
// shape3d/code.js: the 3D shapes page's state as package calls (kit/code.js). The snippet
// defines `a`, `b` (the two objects), `interp` and `t`; tests/browser/code.test.mjs runs it
// against the page. The object parameters repeat the page's makeObject (the test catches drift).
import { lit, num, program } from '../kit/code.js';

const OBJECTS = {
  cube: 'ib.cube({ size: 1.4, subdivisions: 4 })',
  sphere: 'ib.uvSphere({ radius: 0.9, segments: 32, rings: 16 })',
  star: 'ib.starShape({ radius: 0.6, spikes: 6, spike: 0.8, directions: 642 })',
  spiky: 'ib.starShape({ radius: 0.55, spikes: 14, spike: 1.0, directions: 2562 })',
  character: 'ib.character({ height: 2, directions: 2562 })',
  vase: 'ib.vase({ height: 2, segments: 48, stacks: 48 })',
  cylinder: 'ib.cylinder({ radius: 0.5, height: 1.8, segments: 32, stacks: 6 })',
  torus: 'ib.torus({ majorRadius: 0.7, minorRadius: 0.25, radial: 32, tubular: 16 })',
  bent: 'bentTube()',
};

const BENT = [
  '// a thick C: a capped cylinder bent through 270 degrees',
  'function bentTube() {',
  '  const m = ib.cylinder({ radius: 0.22, height: 4, segments: 24, stacks: 40 });',
  '  const positions = Float64Array.from(m.positions);',
  '  for (let i = 0; i < positions.length; i += 3) {',
  '    const a = (positions[i + 1] / 4) * 1.5 * Math.PI, r = 0.75 + positions[i];',
  '    positions[i] = r * Math.cos(a);',
  '    positions[i + 1] = r * Math.sin(a);',
  '  }',
  '  return { positions, triangles: Uint32Array.from(m.triangles) };',
  '}',
];

export function code(s) {
  const lines = [];
  if (s.a === 'bent' || s.b === 'bent') lines.push(...BENT, '');
  lines.push(`const a = ${OBJECTS[s.a]};`, `const b = ${OBJECTS[s.b]};`);
  if (s.m === 'star') lines.push(`const interp = ib.starInterpolator(a, b, ${lit({ directions: s.dir })});`);
  else if (s.m === 'axial') lines.push(`const interp = ib.axialInterpolator(a, b, ${lit({ slices: s.sl, rays: s.ry, sampling: s.smp })});`);
  else lines.push(`const interp = ib.sphereMapInterpolator(a, b, ${lit({ mapping: s.smap })});`);
  lines.push("console.log(interp.vertexCount, 'vertices,', interp.triangleCount, 'triangles');", '',
    `const t = ${num(s.t)};`, 'const positions = interp.positionsAt(t); // x, y, z per vertex; interp.triangles() the faces');
  return program(lines);
}
