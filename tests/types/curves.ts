// SPDX-License-Identifier: MIT
// Exercises wasm/js/curves.d.ts (and load(), the lifetime members) as a user would; the lines
// marked ts-expect-error pin what the types reject.
import { load, Curve } from 'inbetween';
import type { Inbetween, KnotContinuity, LengthResult, Segment, ContinuityClass, PointsInput } from 'inbetween';

const ib: Inbetween = await load();
const printed: string[] = [];
await load({ print: (s: string) => { printed.push(s); } });

// Every factory, with each point form.
const pts2: number[][] = [[0, 0], [1, 2], [3, 1], [4, 4]];
const pts3: [number, number, number][] = [[0, 0, 0], [1, 2, 1], [3, 1, 2]];
const flat = new Float64Array([0, 0, 1, 1, 2, 0]);
const curves: Curve[] = [
  ib.hermite(pts2, [[1, 0], [1, 0], [1, 0], [1, 0]], { closed: false }),
  ib.cardinal(pts3, { tension: 0.5 }),
  ib.catmullRom(flat, { dim: 2, alpha: 0 }),
  ib.catmullRom([0, 0, 1, 1, 2, 0], { dim: 2 }),
  ib.kochanekBartels(pts2, { tension: 0, continuity: 0.5, bias: -0.5, closed: true }),
  ib.naturalCubic(pts2),
  ib.bezier([[0, 0], [1, 1], [2, 1], [3, 0]]),
  ib.bspline(pts2, { degree: 2, clamped: false }),
  ib.bspline(pts2, { degree: 3, knots: [0, 0, 0, 0, 1, 1, 1, 1] }),
  ib.bspline(pts2, { knots: new Float64Array([0, 0, 0, 0, 1, 1, 1, 1]) }),
];

const c = curves[0]!;
const dim: 2 | 3 = c.dim;
const [u0, u1]: readonly [number, number] = c.domain;
const n: number = c.degree + c.segments + c.sizeScale + (c.closed ? 1 : 0) + dim;
const p: number[] = c.point(0.5);
const many: Float64Array = c.points(new Float64Array([0, 0.5, 1]));
const many2: Float64Array = c.points([0, 1]);
const reused: Float64Array = c.points([0, 1], new Float64Array(2 * c.dim));
const dsOut: Float64Array = c.derivatives([0, 1], 1, reused);
const d: number[] = c.derivative(1, 2);
const ds: Float64Array = c.derivatives([0, 1]);
const k: number = c.curvature(0.25);
const seg: Segment = c.segment(0);
const b0: number[] | undefined = seg.bezier[0];
const bps: Float64Array = c.breakpoints();
const at: number = c.segmentAt(1.5) + c.localParameter(1.5, 1);
const joints: KnotContinuity[] = c.continuity({ relTolerance: 1e-6 });
const cls: ContinuityClass | undefined = joints[0]?.continuity;
const len: number = c.length() + c.length(0, 1) + c.length(0, 1, { tolerance: 1e-8 }) + c.length({ tolerance: 1e-6 });
const m: LengthResult = c.measure(u0, u1);
const panels: number = m.panels + m.errorEstimate + m.length;

// Free functions and lifetime.
const basis: number = ib.bsplineBasis([0, 0, 0, 1, 1, 1], 2, 0, 0.5);
const knots: Float64Array = ib.uniformKnots(5, 3, true);
const live: number = ib.liveInstances();
{
  using scoped = ib.catmullRom(pts2);
  scoped.point(0);
}
c[Symbol.dispose]();
for (const curve of curves) curve.dispose();
const gone: boolean = c.disposed;

const input: PointsInput = pts3;

// What the types reject.
// @ts-expect-error a string is not points
ib.catmullRom('0,0,1,1');
// @ts-expect-error dim is 2 or 3
ib.catmullRom(flat, { dim: 4 });
// @ts-expect-error unknown option
ib.cardinal(pts2, { tenson: 0.5 });
// @ts-expect-error u is a number
c.point('0.5');
// @ts-expect-error curves come from the factories
new Curve();
// @ts-expect-error read-only
c.dim = 3;
// @ts-expect-error out is a Float64Array
c.points([0], [0, 0]);

export { reused, dsOut, n, p, many, many2, d, ds, k, b0, bps, at, cls, len, panels, basis, knots, live, gone, input, printed };
