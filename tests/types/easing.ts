// SPDX-License-Identifier: MIT
// Exercises wasm/js/easing.d.ts as a user would; the lines marked ts-expect-error pin what the
// types reject.
import { load, Ease } from 'inbetween';
import type { Inbetween, NormalizationReport, VelocityEase, PennerName, StepJump } from 'inbetween';

const ib: Inbetween = await load();

const eases: Ease[] = [
  ib.easeSine(),
  ib.easeSineConstant({ k1: 0.2, k2: 0.8 }),
  ib.easeSineConstant(),
  ib.easeConstantAcceleration({ t1: 0.1, t2: 0.9 }),
  ib.cubicBezierEase(0.25, 0.1, 0.25, 1),
  ib.penner('easeInOutCubic'),
  ib.penner(ib.pennerNames()[0] ?? 'linear'),
  ib.steps(4, 'jump-both'),
  ib.steps(4),
  ib.distanceTimeFromKeys([{ t: 0, s: 0 }, { t: 1, s: 1 }], { monotone: false }),
  ib.distanceTimeFromKeys([[0, 0], [0.5, 0.7], [1, 1]]),
];
const ve: VelocityEase = ib.distanceTimeFromVelocity([{ t: 0, v: 0 }, { t: 0.5, v: 2, fixed: true }, [1, 0]],
  { normalize: 'adjustEnd', interpolation: 'spline' });
const report: NormalizationReport = ve.normalization;
const factor: number = report.factor + report.originalDistance + report.firstAdjusted + (report.velocities[0] ?? 0);
const maybeReport: NormalizationReport | undefined = eases[0]!.normalization;
const e0 = eases[0]!;
const easeName: string = e0.name;
const sv: number = e0.at(0.5) + e0.velocity(0.5) + e0.acceleration(0.5);
const sampled: Float64Array = e0.sample([0, 0.5, 1], new Float64Array(3));
const jumps: Float64Array = e0.discontinuities();
const pn: PennerName = 'easeOutBounce';
const jump: StepJump = 'none';
{
  using scopedEase = ib.easeSine();
  scopedEase.at(0.5);
}
for (const e of eases) e.dispose();
ve.dispose();
const easeGone: boolean = e0.disposed;

// @ts-expect-error unknown jump term
ib.steps(3, 'middle');
// @ts-expect-error unknown normalize mode
ib.distanceTimeFromVelocity([[0, 1], [1, 1]], { normalize: 'stretch' });
// @ts-expect-error k1 is a number
ib.easeSineConstant({ k1: '0.2' });
// @ts-expect-error eases come from the factories
new Ease();
// @ts-expect-error read-only
e0.name = 'x';
// @ts-expect-error keys need t
ib.distanceTimeFromKeys([{ s: 0 }]);

export { factor, maybeReport, easeName, sv, sampled, jumps, pn, jump, easeGone };
