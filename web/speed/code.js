// SPDX-License-Identifier: MIT
// speed/code.js: the Speed page's state as package calls (kit/code.js). The snippet defines
// `path` (the curve), `ease`, `motion` and `t` (the time shown); tests/browser/code.test.mjs
// runs it and compares with the page's plots and ticks.
import { lit, num, program } from '../kit/code.js';
import { usableCount } from '../curves/code.js';

const PATHS = {
  catmullRom: (closed) => `ib.catmullRom(points, ${lit({ alpha: 0.5, ...closed })})`,
  naturalCubic: (closed) => `ib.naturalCubic(points${closed.closed ? ', { closed: true }' : ''})`,
  bspline: (closed) => `ib.bspline(points, ${lit({ degree: 3, clamped: true, ...closed })})`,
  bezier: (closed) => `ib.bezier(points${closed.closed ? ', { closed: true }' : ''})`,
  polyline: (closed) => `ib.bspline(points, ${lit({ degree: 1, clamped: true, ...closed })})`,
};

export function easeCall(s) {
  switch (s.e) {
    case 'sine': return 'ib.easeSine()';
    case 'sineConstant': return `ib.easeSineConstant(${lit({ k1: s.k1, k2: s.k2 })})`;
    case 'constAccel': return `ib.easeConstantAcceleration(${lit({ t1: s.t1, t2: s.t2 })})`;
    case 'cubicBezier': return `ib.cubicBezierEase(${[s.x1, s.y1, s.x2, s.y2].map(num).join(', ')})`;
    case 'steps': return `ib.steps(${num(s.n)}, ${lit(s.jump)})`;
    case 'penner': return `ib.penner(${lit(s.pn)})`;
    case 'keys': return `ib.distanceTimeFromKeys(${lit(s.dk.map(([t, v]) => ({ t, s: v })), '')}, ${lit({ monotone: s.mono })})`;
    case 'velocity': {
      const fixedUpTo = s.norm === 'adjustEnd' ? Math.min(s.vfix, s.vk.length) : 0;
      const keys = s.vk.map(([t, v], i) => ({ t, v, ...(i < fixedUpTo ? { fixed: true } : {}) }));
      return `ib.distanceTimeFromVelocity(${lit(keys, '')}, ${lit({ normalize: s.norm, interpolation: s.vi })})`;
    }
    case 'spring': return s.sm === 'physical'
      ? `ib.spring(${lit({ mass: s.smass, stiffness: s.sk, damping: s.sc, velocity: s.sv })})`
      : `ib.spring(${lit({ duration: s.sd, bounce: s.sb })})`;
    default: throw new RangeError(`unknown ease ${s.e}`);
  }
}

export function code(s, t = s.t) {
  const lines = [];
  if (s.src === 'pins') {
    const opts = { degree: s.deg, ...(s.cp > 0 ? { controlPoints: Math.max(s.cp, s.deg + 1) } : {}) };
    lines.push(`const pins = ${lit(s.pins.map(([pt, x, y]) => ({ t: pt, position: [x, y] })))};`,
      `const fit = ib.fitPositionTime(pins, ${lit(opts)});`,
      "console.log('rms of the residuals', fit.rms);",
      'const path = fit.curve;',
      '// the timing is the fit\'s own: distance against time along the fitted path',
      'const ease = ib.impliedDistanceTime(path);');
  } else {
    const use = usableCount(s.pf === 'polyline' ? 'catmullRom' : s.pf, s.p.length, s.closed, 3);
    if (!use) return program([`// a ${s.pf} path needs more points than the ${s.p.length} placed.`]);
    const closed = s.closed ? { closed: true } : {};
    lines.push(`const points = ${lit(s.p.slice(0, use))};`, `const path = ${PATHS[s.pf](closed)};`,
      `const ease = ${easeCall(s)};`);
  }
  lines.push('const motion = ib.motion(path, ease);', '',
    `const t = ${num(t)}; // time in [0, 1] (the animation lasts ${num(s.dur)} s)`,
    "console.log('distance', ease.at(t), 'velocity', ease.velocity(t), 'position', motion.position(t));",
    `console.log(ease.toCssLinear({ tolerance: ${s.tol} }).css);`);
  return program(lines);
}
