// SPDX-License-Identifier: MIT
// Exercises wasm/js/motion.d.ts as a user would; the lines marked ts-expect-error pin what the
// types reject.
import { load, Motion } from 'inbetween';
import type { Inbetween, Ease } from 'inbetween';

const ib: Inbetween = await load();
const c = ib.catmullRom([[0, 0], [1, 2], [3, 1], [4, 4]]);
const e0 = ib.easeSine();
const fit = ib.fitPositionTime([[0, [0, 0]], [0.5, [1, 1]], [1, [2, 0]]], { degree: 2 });

const mo: Motion = ib.motion(c, e0, { tolerance: 1e-9 });
const mo2: Motion = ib.motion(fit.curve);
const mv: number = mo.length + mo.speed(0.5) + mo.distance(0.5) + mo.parameter(0.5) + mo.dim + mo.degree;
const name: string = mo.easeName;
const mp: number[] = mo.position(0.5).concat(mo.velocity(0.5), mo.acceleration(0.5));
const ms: Float64Array = mo.sample([0, 1], new Float64Array(2 * mo.dim));
const implied: Ease = ib.impliedDistanceTime(fit.curve);
{
  using scopedMotion = ib.motion(c);
  scopedMotion.position(0);
}
implied.dispose();
mo.dispose();
mo2[Symbol.dispose]();
for (const x of [fit.curve, c, e0]) x.dispose();
const gone: boolean = mo.disposed;

// @ts-expect-error motion needs a curve
ib.motion(e0);
// @ts-expect-error motions come from ib.motion()
new Motion();
// @ts-expect-error t is a number
mo.position('0.5');

export { mv, name, mp, ms, gone };
