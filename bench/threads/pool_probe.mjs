// SPDX-License-Identifier: MIT
// bench/threads/pool_probe.mjs: the pool side of the threads measurement (measure.sh): the
// kernels of pthreads_probe.cpp, split over worker_threads that each hold their own package
// instance. Inputs and outputs live in SharedArrayBuffers, so a frame costs one message each
// way per worker plus the copies into and out of each worker's WASM heap (the binding's
// usual copy-in / copy-out; the one-thread case, on the calling thread, does the same copies).
import { Worker } from 'node:worker_threads';
import { load } from 'inbetween';

const N = 512, V = 1000000, REPS = 15;
let state = 5969;
const rnd = () => {  // Mulberry32
  let t = (state = (state + 0x6D2B79F5) >>> 0);
  t = Math.imul(t ^ (t >>> 15), t | 1);
  t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
  return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
};

const WORKER = `
const { parentPort, workerData: w } = require('node:worker_threads');
(async () => {
  const { load } = await import(w.pkg);
  const ib = await load();
  const morph = ib.featureMorph({ width: w.N, height: w.N, data: w.a }, { width: w.N, height: w.N, data: w.b }, w.lines);
  const L = ib.lattice({});
  L.setControlPoints(w.cp);
  const frame = new Uint8ClampedArray(w.frame, 4 * w.N * w.y0, 4 * w.N * (w.y1 - w.y0));
  const vin = new Float64Array(w.vin, 24 * w.v0, 3 * (w.v1 - w.v0));
  const vout = new Float64Array(w.vout, 24 * w.v0, 3 * (w.v1 - w.v0));
  parentPort.on('message', (job) => {
    if (job === 'morph') morph.frameRows(0.5, w.y0, w.y1, frame);
    else L.deform(vin, undefined, vout);
    parentPort.postMessage(job);
  });
  parentPort.postMessage('ready');
})();`;

const a = new Uint8ClampedArray(4 * N * N), b = new Uint8ClampedArray(4 * N * N);
for (let y = 0; y < N; y++)
  for (let x = 0; x < N; x++) {
    const i = 4 * (y * N + x);
    a[i] = x >> 1; a[i + 1] = y >> 1; a[i + 2] = (((x >> 4) + (y >> 4)) & 1) * 200; a[i + 3] = 255;
    b[i] = 255 - (y >> 1); b[i + 1] = (x * y) >> 10; b[i + 2] = (Math.floor(x / 24) & 1) * 180 + 40; b[i + 3] = 255;
  }
const lines = [];
for (let k = 0; k < 10; k++) {
  const x = 40 + rnd() * 432, y = 40 + rnd() * 432, len = 40 + rnd() * 120, th = rnd() * 2 * Math.PI;
  const a1 = [x, y], a2 = [x + len * Math.cos(th), y + len * Math.sin(th)];
  const d1 = [rnd() * 60 - 30, rnd() * 60 - 30], d2 = [rnd() * 60 - 30, rnd() * 60 - 30];
  lines.push([[a1, a2], [[a1[0] + d1[0], a1[1] + d1[1]], [a2[0] + d2[0], a2[1] + d2[1]]]]);
}
const vin = new SharedArrayBuffer(24 * V), vout = new SharedArrayBuffer(24 * V), frameBuf = new SharedArrayBuffer(4 * N * N);
const vertices = new Float64Array(vin);
for (let i = 0; i < vertices.length; i++) vertices[i] = rnd();
const ib = await load();
const L = ib.lattice({});
const cp = L.controlPoints();
for (let i = 0; i < cp.length; i++) cp[i] += rnd() * 0.2 - 0.1;
L.setControlPoints(cp);
const morph = ib.featureMorph({ width: N, height: N, data: a }, { width: N, height: N, data: b }, lines);

const best = async (f) => {
  let ms = Infinity;
  for (let r = 0; r < REPS; r++) {
    const t0 = performance.now();
    await f();
    ms = Math.min(ms, performance.now() - t0);
  }
  return ms;
};
const sum = (arr) => { let s = 0; for (let i = 0; i < arr.length; i++) s += arr[i]; return s; };
const report = (kernel, threads, ms, checksum) => console.log(JSON.stringify({ kernel, threads, ms: +ms.toFixed(3), checksum }));

const frame1 = new Uint8ClampedArray(4 * N * N), out1 = new Float64Array(3 * V);
report('morph512', 1, await best(() => morph.frame(0.5, frame1)), sum(frame1));
report('ffd1M', 1, await best(() => L.deform(vertices, undefined, out1)), sum(out1));

const pkg = import.meta.resolve('inbetween');
const workers = [0, 1].map((k) => new Worker(WORKER, {
  eval: true,
  workerData: { pkg, N, a, b, lines, cp, frame: frameBuf, vin, vout, y0: k * N / 2, y1: (k + 1) * N / 2, v0: k * V / 2, v1: (k + 1) * V / 2 },
}));
await Promise.all(workers.map((w) => new Promise((r) => w.once('message', r))));
const run = (job) => Promise.all(workers.map((w) => new Promise((r) => { w.once('message', r); w.postMessage(job); })));
report('morph512', 2, await best(() => run('morph')), sum(new Uint8ClampedArray(frameBuf)));
report('ffd1M', 2, await best(() => run('ffd')), sum(new Float64Array(vout)));
await Promise.all(workers.map((w) => w.terminate()));
