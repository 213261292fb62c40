// SPDX-License-Identifier: MIT
// bench/node/topics/threads.mjs: the two ways to use both cores, each with 1 and 2 threads,
// timed in alternation (the same machine state for all four): load({ threads }) (the split
// kernels of the threaded module, synchronous calls on this thread; threads: 1 is the
// single-thread module, the reference) and loadWorker({ threads }) (wasm/js/split.js, a pool of
// workers). speedup = 1-thread best / 2-thread best; the serial fraction s follows from it by Amdahl's law (speedup(2) = 1 / (s + (1 - s) / 2),
// so s = 2 / speedup - 1), and with it the projection for 8 threads, 1 / (s + (1 - s) / 8).
// The kernels: a 512 x 512 feature morph frame (10 line pairs), a 512 x 512 mesh morph frame
// (16 x 16 grid; two phases: rows, then columns), FFD of 1M vertices (degree 3,
// 4x4x4), Ease.sample and Curve.points of 1M parameters, slerpBatch of 1M quaternion pairs.
//
//   node bench/node/topics/threads.mjs [--json OUT.json] [--quick]
import os from 'node:os';
import { load, loadWorker } from 'inbetween';
import { option, quick, createTable, intro, finish, fmt, mulberry32 } from '../common.mjs';

const startLoad = os.loadavg()[0];
const jsonOut = option('--json');
const RUNS = quick ? 6 : 20;
const rng = mulberry32(5969);
const N = 512, M = 1000000;

const image = (k) => {
  const data = new Uint8ClampedArray(4 * N * N);
  for (let y = 0; y < N; y++)
    for (let x = 0; x < N; x++) {
      const i = 4 * (y * N + x);
      data[i] = k ? 255 - (y >> 1) : x >> 1;
      data[i + 1] = k ? (x * y) >> 10 : y >> 1;
      data[i + 2] = k ? ((Math.floor(x / 24)) & 1) * 180 + 40 : (((x >> 4) + (y >> 4)) & 1) * 200;
      data[i + 3] = 255;
    }
  return { width: N, height: N, data };
};
const lines = [];
for (let k = 0; k < 10; k++) {
  const x = 40 + rng() * 432, y = 40 + rng() * 432, len = 40 + rng() * 120, th = rng() * 2 * Math.PI;
  const a1 = [x, y], a2 = [x + len * Math.cos(th), y + len * Math.sin(th)];
  lines.push([[a1, a2], [[a1[0] + rng() * 60 - 30, a1[1] + rng() * 60 - 30], [a2[0] + rng() * 60 - 30, a2[1] + rng() * 60 - 30]]]);
}
// A 16 x 16 mesh grid over the image and the same grid with its inner points moved by up to
// 10 pixels (the morph bench's scene).
const gridA = { cols: 16, rows: 16, points: [] };
for (let r = 0; r < 16; r++) for (let c = 0; c < 16; c++) gridA.points.push([((N - 1) * c) / 15, ((N - 1) * r) / 15]);
const gridB = { cols: 16, rows: 16, points: gridA.points.map(([x, y], i) => (i % 16 > 0 && i % 16 < 15 && i > 15 && i < 240 ? [x + rng() * 20 - 10, y + rng() * 20 - 10] : [x, y])) };
const vertices = Float64Array.from({ length: 3 * M }, () => rng());
const params = Float64Array.from({ length: M }, (_, i) => i / (M - 1));
const curveParams = Float64Array.from({ length: M }, (_, i) => (3 * i) / (M - 1));
const P = [[0, 0], [1, 2], [3, 3], [4, 1]];
const q1s = new Float64Array(4 * M), q2s = new Float64Array(4 * M);
for (let i = 0; i < M; i++) {
  const a = rng() * Math.PI, b = rng() * Math.PI;
  q1s.set([Math.cos(a) * Math.cos(b), Math.sin(a) * Math.cos(b), Math.cos(a) * Math.sin(b), Math.sin(a) * Math.sin(b)], 4 * i);
  q2s.set([Math.cos(b) * Math.cos(a), Math.cos(b) * Math.sin(a), Math.sin(b) * Math.sin(a), Math.sin(b) * Math.cos(a)], 4 * i);
}

// Per kernel: how to make its object with an API (local or a pool) and the call to time.
const KERNELS = [
  ['feature morph 512^2 frame', (api) => api.featureMorph(image(0), image(1), lines), (o) => o.frame(0.5)],
  ['mesh morph 512^2 frame', (api) => api.meshMorph(image(0), image(1), gridA, gridB), (o) => o.frame(0.5)],
  ['FFD 1M vertices (degree 3)', async (api) => {
    const L = await api.lattice();
    const cp = (await L.controlPoints()).map((v, i) => v + (((i * 37) % 11) - 5) * 0.02);
    await L.setControlPoints(cp);
    return L;
  }, (o) => o.deform(vertices)],
  ['Ease.sample 1M', (api) => api.cubicBezierEase(0.42, 0, 0.58, 1), (o) => o.sample(params)],
  ['Curve.points 1M', (api) => api.catmullRom(P), (o) => o.points(curveParams)],
  ['slerpBatch 1M', (api) => ({ api, dispose: () => {} }), ({ api }) => api.slerpBatch(q1s, q2s, params)],
];

const summary = (times) => {
  const s = times.slice(1).sort((a, b) => a - b);
  return { cold: times[0], settled: s[s.length >> 1], best: s[0], runs: times.length, isSettled: true };
};
const same = (a, b) => {
  const x = a.data ?? a, y = b.data ?? b;
  if (x.length !== y.length) return false;
  for (let i = 0; i < x.length; i++) if (!Object.is(x[i], y[i])) return false;
  return true;
};

const [ib, ib2] = await Promise.all([load({ threads: 1 }), load({ threads: 2 })]);
await ib2.threadsStarted();  // the first runs then split (before, they would run on one thread)
const [one, two] = await Promise.all([loadWorker({ threads: 1 }), loadWorker({ threads: 2 })]);
const results = {};
for (const [name, make, call] of KERNELS) {
  const local = await make(ib), local2 = await make(ib2), a = await make(one), b = await make(two);
  const tl = [], tl2 = [], t1 = [], t2 = [];
  for (let r = 0; r < RUNS; r++) {
    let t0 = performance.now();
    const rl = call(local);
    tl.push(performance.now() - t0);
    t0 = performance.now();
    const rl2 = call(local2);
    tl2.push(performance.now() - t0);
    t0 = performance.now();
    const ra = await call(a);
    t1.push(performance.now() - t0);
    t0 = performance.now();
    const rb = await call(b);
    t2.push(performance.now() - t0);
    if (r === 0) results[name] = { identical: same(rl, rl2) && same(rl, ra) && same(rl, rb) };
  }
  Object.assign(results[name], { local: summary(tl), local2: summary(tl2), one: summary(t1), two: summary(t2) });
  local.dispose();
  local2.dispose();
  await Promise.all([a.dispose(), b.dispose()]);
}
await Promise.all([one.close(), two.close()]);

// Small calls, not split: what the threaded glue's growable-heap views (each of its heap
// accesses checks whether another thread grew the memory) and the shared memory cost a call.
const SMALL = 100000;
const smallCalls = (api) => {
  const e = api.cubicBezierEase(0.42, 0, 0.58, 1), c = api.catmullRom(P);
  return { run: () => { let sum = 0; for (let i = 0; i < SMALL; i++) sum += e.at(i / SMALL) + c.point((3 * i) / SMALL)[1]; return sum; },
    dispose: () => { e.dispose(); c.dispose(); } };
};
const s1 = smallCalls(ib), s2 = smallCalls(ib2), ts1 = [], ts2 = [];
for (let r = 0; r < RUNS; r++) {
  let t0 = performance.now();
  const v1 = s1.run();
  ts1.push(performance.now() - t0);
  t0 = performance.now();
  const v2 = s2.run();
  ts2.push(performance.now() - t0);
  if (r === 0) results.smallCalls = { identical: Object.is(v1, v2) };
}
Object.assign(results.smallCalls, { one: summary(ts1), two: summary(ts2) });
s1.dispose();
s2.dispose();

const { lines: out, say, row, head, target, printTargets } = createTable();
intro(say, 'threads: load({ threads: 1 | 2 }) and loadWorker({ threads: 1 | 2 })', startLoad, `${RUNS} runs each, in alternation`);
head('ms per call');
const amdahl = (speedup) => {
  const s = Math.min(1, Math.max(0, 2 / speedup - 1));
  return { s, eight: 1 / (s + (1 - s) / 8) };
};
const GOALS = { 'feature morph 512^2 frame': 1.7, 'mesh morph 512^2 frame': 1.7, 'FFD 1M vertices (degree 3)': 1.7, 'Ease.sample 1M': 1.6, 'Curve.points 1M': 1.6, 'slerpBatch 1M': 1.6 };
for (const [name, r] of Object.entries(results)) {
  if (name === 'smallCalls') continue;
  say(`  ${name}`);
  row('  load({ threads: 1 }), this thread', r.local);
  row('  load({ threads: 2 }), this thread', r.local2, r.local, 'threads 1');
  row('  loadWorker, 1 thread', r.one, r.local, 'threads 1');
  row('  loadWorker, 2 threads', r.two, r.one, 'worker 1');
  for (const [key, label, base, two2] of [['shared', 'load({ threads: 2 })', r.local, r.local2], ['pool', 'loadWorker, 2 threads', r.one, r.two]]) {
    const speedup = base.best / two2.best;
    const { s, eight } = amdahl(speedup);
    r[key] = { speedup, serialFraction: s, projected8: eight };
    say(`    ${label}: speedup ${fmt(speedup)}x (median ${fmt(base.settled / two2.settled)}x); serial fraction ${fmt(s)}; ` +
      `Amdahl projection for 8 threads ${fmt(eight)}x`);
    target(`${name}: ${label} vs 1`, `>= ${GOALS[name]}x`, `${fmt(speedup)}x`, speedup >= GOALS[name]);
  }
  say(`    same bytes for load({ threads: 1 }), load({ threads: 2 }) and loadWorker 1 and 2: ${r.identical}`);
  target(`${name}: identical results`, 'equal', String(r.identical), r.identical);
}
say(`  ${SMALL / 1000}k small calls (Ease.at + Curve.point each), not split`);
row('  load({ threads: 1 })', results.smallCalls.one);
row('  load({ threads: 2 })', results.smallCalls.two, results.smallCalls.one, 'threads 1');
say(`    the threaded module's cost per small call: ${fmt((1000 * (results.smallCalls.two.best - results.smallCalls.one.best)) / SMALL)} us; same values: ${results.smallCalls.identical}`);
say(`load average at the end: ${os.loadavg().map((v) => v.toFixed(2)).join(', ')} (1, 5, 15 min; 2 cores)`);
say();
finish({ lines: out, say, printTargets }, { jsonOut, results, notes: [] });
