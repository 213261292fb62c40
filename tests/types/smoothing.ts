// SPDX-License-Identifier: MIT
// Exercises wasm/js/smoothing.d.ts as a user would; the @ts-expect-error lines pin what the
// types reject.
import { load } from 'inbetween';
import type { Inbetween, SmoothingStepWeights, SmoothingKernelSamples, SmoothConvolveOptions, SmoothingKernelName } from 'inbetween';

const ib: Inbetween = await load();

const path: number[][] = [[0, 0], [1, 2], [2, 1], [3, 3], [4, 0], [5, 2]];
const signal = new Float64Array([0, 1, 0, 2, 1, 3, 2]);

const a: Float64Array = ib.smoothLinear(path, { iterations: 3, closed: true });
const b: Float64Array = ib.smoothLinear(signal, { dim: 1 });
const c: Float64Array = ib.smoothCubic(path, { ends: 'fixed', iterations: 2 });
const d: Float64Array = ib.smoothCubic([0, 0, 0, 1, 1, 1, 2, 0, 0, 3, 1, 1, 4, 0, 0], { dim: 3, times: [0, 1, 2.5, 3, 4] });
const opts: SmoothConvolveOptions = { kernel: 'gaussian', width: 4, edges: 'reflect' };
const e: Float64Array = ib.smoothConvolve(path, opts);
const f: Float64Array = ib.smoothConvolve(signal, { dim: 1, kernel: 'tent', width: 1, times: [0, 1, 2, 4, 5, 6, 8] });
const g: Float64Array = ib.smoothConvolve(path, { closed: true, times: [0, 1, 2, 3, 4, 5], period: 7 });
const names: SmoothingKernelName[] = ['box', 'tent', 'gaussian'];
const k: SmoothingKernelSamples = ib.smoothingKernel(names[0] ?? 'box', 2, { samples: 51 });
const G: Float64Array = ib.smoothingKernel('tent', 1, { at: [-1, 0, 1], integral: true }).y;
const w: SmoothingStepWeights = ib.smoothingWeights(9, 4, { kernel: 'tent', width: 1 });
const idx: Int32Array = w.indices;
const steps: Float64Array = ib.smoothingSteps(4, { times: [0, 1, 3, 4] });
const reused: Float64Array = ib.smoothConvolve(signal, { dim: 1 }, new Float64Array(signal.length));
const reused32: Float32Array = ib.smoothLinear(new Float32Array([0, 1, 0, 1]), { dim: 1 }, new Float32Array(4));
export const all = [a, b, c, d, e, f, g, k.x, G, idx, w.weights, steps, reused, reused32];

// @ts-expect-error: unknown kernel name
ib.smoothConvolve(path, { kernel: 'triangle' });
// @ts-expect-error: edges are 'clamp' | 'reflect' | 'shrink'
ib.smoothConvolve(path, { edges: 'wrap' });
// @ts-expect-error: ends are 'parabolic' | 'fixed'
ib.smoothCubic(path, { ends: 'natural' });
// @ts-expect-error: dim is 1, 2 or 3
ib.smoothLinear(signal, { dim: 4 });
// @ts-expect-error: out is a Float64Array
ib.smoothLinear(signal, { dim: 1, out: [0, 0] });
// @ts-expect-error: the width is a number
ib.smoothConvolve(path, { width: '3' });
// @ts-expect-error: the result is a Float64Array, not points
const nested: number[][] = ib.smoothLinear(path);
void nested;
