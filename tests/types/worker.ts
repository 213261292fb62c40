// SPDX-License-Identifier: MIT
// Type test: loadWorker()'s API is load()'s with every function async, C++-owning results as
// proxies with async methods, and proxies accepted where load()'s API takes the objects.
import { loadWorker, transfer } from 'inbetween';

const w = await loadWorker({ wasm: '/assets/inbetween.wasm', threads: 4 });
const curve = await w.catmullRom([[0, 0], [1, 2], [3, 1]]);
const dim: number = curve.dim;
const xy: Float64Array = await curve.points(new Float64Array([0, 0.5]));
const one: number[] = await curve.point(0.5);
const table = await curve.arcLength();
const length: number = table.length;
await table.dispose();
const disposed: boolean = curve.disposed;
const buffer = await w.float64Buffer(8);
const copy: Float64Array = await buffer.array;
const us = new Float64Array(4);
await curve.points(transfer(us, [us.buffer]));
const si = await w.shapeInterpolator([[[0, 0], [1, 0], [0, 1]], [[0, 0], [2, 0], [0, 2]]]);
const pins = await si.pins;  // a getter: read in the worker, a promise here
// @ts-expect-error a getter of a proxy is a promise, not the value
const pinsNow: readonly unknown[] = si.pins;
const img = { width: 4, height: 4, data: new Uint8ClampedArray(64) };
const morph = await w.featureMorph(img, img, [{ a: [[0, 0], [1, 1]], b: [[0, 0], [1, 1]] }]);
const lines: readonly unknown[] = await morph.lines;
void [one, dim, xy, length, disposed, copy, pins, pinsNow, lines];
// @ts-expect-error a call returns a promise, not the value
const n: number = w.liveInstances();
// @ts-expect-error unknown option
await loadWorker({ wasmUrl: '/x.wasm' });
await w.close();
// @ts-expect-error threads is a number
await loadWorker({ threads: '2' });
