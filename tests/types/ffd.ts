// SPDX-License-Identifier: MIT
// Exercises wasm/js/ffd.d.ts as a user would; the @ts-expect-error lines pin what the types
// reject.
import { load } from 'inbetween';
import type { Inbetween, Lattice, LatticeKeys, LatticeOptions, LatticeContinuityReport, LatticeDeformOptions } from 'inbetween';

const ib: Inbetween = await load();

const opts: LatticeOptions = { origin: [0, 0, 0], s: [2, 0, 0], t: [0, 1, 0], u: [0, 0, 1], divisions: [4, 3, 3], degree: 3, outside: 'extrapolate' };
const box: Lattice = ib.lattice(opts);
const cyl: Lattice = ib.lattice({ kind: 'cylinder', divisions: [2, 8, 2], degree: [2, 3, 2] });
const plain: Lattice = ib.lattice();
const counts: readonly [number, number, number] = box.counts;
const n: number = box.controlPointCount + counts[0];
const cp: Float64Array = box.controlPoints();
const rest: Float64Array = box.restPoints();
box.setControlPoint(1, 1, 1, [0.5, 0.5, 0.8]);
box.setControlPoints(cp);
const p: number[] = box.controlPoint(0, 0, 0);
const idx: number = box.index(1, 2, 3);
const stu: number[] = box.localCoordinates([0.5, 0.5, 0.5]);
const inside: boolean = box.contains([0.5, 0.5, 0.5]);
const d1: Float64Array = box.deform(new Float64Array([0.1, 0.2, 0.3]));
const d2: Float64Array = box.deform([[0.1, 0.2, 0.3], [0.4, 0.5, 0.6]]);
const dOpts: LatticeDeformOptions = { transform: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.1, 0, 0, 1] };
const d3: Float64Array = box.deform([0.1, 0.2, 0.3], dOpts, new Float64Array(3));
const f32: Float32Array = box.deform(new Float32Array([0.1, 0.2, 0.3]), undefined, new Float32Array(3));
// @ts-expect-error: out is the last argument, not an option
box.deform([0.1, 0.2, 0.3], { out: new Float64Array(3) });
const J: number[][] = box.jacobian([0.5, 0.5, 0.5]);
const moved: Lattice = box.translated([1, 0, 0]);
const carried: Lattice = moved.deformedBy(box);
const t2: Lattice = box.transformed(new Float64Array(16));
const next: Lattice = ib.lattice({ origin: [2, 0, 0], divisions: [3, 3, 3] });
const rep: LatticeContinuityReport = ib.joinLattices(box, next, { face: 's', keepA: true, samples: 5 });
const c: 'C1' | 'C0' | 'none' = ib.latticeContinuity(box, next, { face: 's' }).continuity;
const seq: Float64Array = ib.deformSequential([box, next], d1);
const hier: Float64Array = ib.deformHierarchical(box, [next], d1);
const keys: LatticeKeys = ib.latticeKeys([0, 1], [box, plain]);
const times: readonly number[] = keys.times;
const atT: Lattice = keys.at(0.5);
const dk: Float64Array = keys.deform(0.5, d1);
{
  using scoped = ib.lattice();
  scoped.reset();
}

// @ts-expect-error: not a lattice kind
ib.lattice({ kind: 'sphere' });
// @ts-expect-error: outside is 'keep' | 'extrapolate'
ib.lattice({ outside: 'clamp' });
// @ts-expect-error: deform takes points, not a string
box.deform('0 0 0');
// @ts-expect-error: face is 's' | 't' | 'u'
ib.joinLattices(box, next, { face: 'x' });
// @ts-expect-error: keepA does not apply to a measurement
ib.latticeContinuity(box, next, { keepA: true });
// @ts-expect-error: counts is read-only
box.counts = [1, 1, 1];

for (const l of [box, cyl, plain, moved, carried, t2, next, atT]) l.dispose();
keys.dispose();
void [n, rest, p, idx, stu, inside, d2, d3, f32, J, rep, c, seq, hier, times, dk];
