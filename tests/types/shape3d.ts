// SPDX-License-Identifier: MIT
// Typed usage of the Shape 3D API (wasm/js/shape3d.d.ts); `npx tsc -p tests/types` must pass.
// Lines marked @ts-expect-error must stay errors.
import { load } from 'inbetween';
import type { Inbetween } from 'inbetween';
import type { MeshData, KernelResult, StarInterpolator, AxialInterpolator, SphereMapInterpolator } from '../../wasm/js/shape3d.js';

const ib: Inbetween = await load();

const a: MeshData = ib.starShape({ radius: 1, spikes: 5, spike: 0.5, directions: 162 });
const b: MeshData = ib.character({ height: 2, directions: 642 });
const v: MeshData = ib.vase({ segments: 24 });
const k: KernelResult = ib.starKernel(a);
const starry: boolean = k.starShaped && k.clearance > 0;

const star: StarInterpolator = ib.starInterpolator(a, b, { directions: 642 });
const m: MeshData = star.at(0.5);
const fast: Float64Array = star.positionsAt(0.25, new Float64Array(star.vertexCount * 3));
const kernelPoint: readonly [number, number, number] = star.kernelA.point;
star.dispose();

const axial: AxialInterpolator = ib.axialInterpolator(v, b, { slices: 16, rays: 24, sampling: 'contours', axisA: [0, 1, 0] });
const axis: readonly [number, number, number] = axial.frameA.z;
const slices: number = axial.slices + axial.rays;
axial.dispose();

const sphere: SphereMapInterpolator = ib.sphereMapInterpolator(a, ib.cube({ subdivisions: 2 }));
const merged: MeshData = sphere.merged();
const ends: { a: Float64Array; b: Float64Array } = sphere.positions();
const crossings: number = sphere.intersections + sphere.steinerPoints + sphere.perturbation;
sphere.dispose();

const assoc = ib.associateByDistance([[0, 0, 0], [1, 0, 0]], [[0, 1, 0], [2, 1, 0]], { closed: false });
const fr: Float64Array = assoc.fractions;
const dirs: MeshData = ib.sphereDirections(162);
const map = ib.sphereMap(a);
const method: string = map.method;
const how: 'central' | 'relaxation' | 'split' = ib.sphereMap(v, { mapping: 'split' }).mapping;
const cut = ib.sphereSplit(v);
const loop: Uint32Array = cut.loop;
const sides: Uint8Array = cut.back;
const forced: SphereMapInterpolator = ib.sphereMapInterpolator(v, b, { mapping: 'relaxation' });
const usedA: 'central' | 'relaxation' | 'split' = forced.mappingA;
forced.dispose();

// @ts-expect-error sampling is 'rays' or 'contours'
ib.axialInterpolator(v, b, { sampling: 'slices' });
// @ts-expect-error the star method has no rays option
ib.starInterpolator(a, b, { rays: 12 });
// @ts-expect-error a mesh needs positions and triangles
ib.sphereMapInterpolator({ positions: [] }, b);
// @ts-expect-error mapping is one of four names
ib.sphereMap(a, { mapping: 'tutte' });
// @ts-expect-error at() takes a number
star.at('0.5');
// @ts-expect-error the interpolators come from the factories
new ib.StarInterpolator();

export { how, loop, sides, usedA, m, fast, kernelPoint, axis, slices, merged, ends, crossings, fr, dirs, method, starry };
