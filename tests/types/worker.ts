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
void [one, dim, xy, length, disposed, copy];
// @ts-expect-error a call returns a promise, not the value
const n: number = w.liveInstances();
// @ts-expect-error unknown option
await loadWorker({ wasmUrl: '/x.wasm' });
await w.close();
// @ts-expect-error threads is a number
await loadWorker({ threads: '2' });
