// SPDX-License-Identifier: MIT
// The deform part of the .d.ts as a user would write it; `npx tsc -p tests/types` must pass.
import { load } from 'inbetween';
import type { DeformStep, GridDeformer, PolylineDeformer, PolylineRegions, TaperOptions, BendOptions, WarpOptions } from 'inbetween';

const ib = await load();

const verts: [number, number, number][] = [[0, 0, 0], [1, 2, 3]];
const flat = new Float64Array([0, 0, 0, 1, 2, 3]);
const mesh = { positions: verts, triangles: [[0, 1, 1]] };

const w1: Float64Array = ib.warp(mesh, 0, [0, 0, 1], { hops: 2, k: -1 });
const w2: Float64Array = ib.warp(flat, 0, [0, 0, 1], { radius: 1.5 });
const wopts: WarpOptions = { radius: 2, metric: 'edges', k: 1 };
const weights: Float64Array = ib.warpWeights({ positions: flat, triangles: new Uint32Array([0, 1, 2]) }, 1, wopts);
const s: number = ib.warpAttenuation(0.5, 2);

const t: TaperOptions = { axis: 'x', origin: [0, 1, 0], profile: [[0, 1], [2, 0.5]], interpolation: 'smooth' };
const tapered: Float64Array = ib.taper(verts, t);
const twisted: Float64Array = ib.twist(flat, { axis: [0, 1, 0], rate: 0.5 });
const b: BendOptions = { axis: 'y', direction: 'z', rate: 1, center: 0, region: [-1, 1] };
const bent: Float64Array = ib.bend(tapered, b);
const steps: DeformStep[] = [{ type: 'taper', profile: [[0, 1], [1, 0.2]] }, { type: 'twist', rate: 1 }, { type: 'bend', rate: 0.5 }];
const chained: Float64Array = ib.deformChain(verts, steps);

const g: GridDeformer = ib.gridDeformer({ origin: [0, 0], size: [10, 5], cells: [4, 2], outside: 'extrapolate' });
const cells: readonly [number, number] = g.cells;
g.setVertex(1, 1, [2.5, 3]);
const v: [number, number] = g.vertex(1, 1);
const n: number = g.embed([[1, 1], [2, 2]]);
const moved: Float64Array = g.deformed();
const once: Float64Array = g.deform(new Float64Array([1, 1]));
g.dispose();
const gone: boolean = g.disposed;

const p: PolylineDeformer = ib.polylineDeformer([[0, 0], [1, 0], [2, 1]]);
const r: PolylineRegions = p.regions([[0.5, 0.5]]);
const seg: Int32Array = r.segment;
const out: Float64Array = p.deform([[0.5, 0.5]], [[0, 0], [1, 1], [2, 1]]);
const count: number = p.vertexCount;
{
  using q = ib.polylineDeformer([[0, 0], [1, 0]]);
  q.embed([[0.2, 0.1]]);
  q.deformed([[0, 0], [2, 0]]);
}
p.dispose();

// @ts-expect-error: the axis is 'x' | 'y' | 'z' or a 3-vector
ib.taper(verts, { axis: 'w' });
// @ts-expect-error: profile keys are [axisCoordinate, scale] pairs
ib.taper(verts, { profile: [1, 0.5] });
// @ts-expect-error: a chain step needs a known type
ib.deformChain(verts, [{ type: 'squash' }]);
// @ts-expect-error: twist has no bend region
ib.twist(verts, { region: [0, 1] });
// @ts-expect-error: the grid's cells are a pair
ib.gridDeformer({ cells: 4 });
// @ts-expect-error: warp needs a displacement
ib.warp(mesh, 0);

export { w1, w2, weights, s, bent, twisted, chained, cells, v, n, moved, once, gone, seg, out, count };
