// SPDX-License-Identifier: MIT
// bench/node/topics/threads.mjs: the split methods of loadWorker({ threads }) (wasm/js/split.js)
// with a pool of 1 and of 2 workers side by side, timed in alternation (the same machine state
// for both), and load()'s API on this thread as the reference. speedup = 1-thread best / 2-thread
// best; the serial fraction s follows from it by Amdahl's law (speedup(2) = 1 / (s + (1 - s) / 2),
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

const ib = await load();
const [one, two] = await Promise.all([loadWorker({ threads: 1 }), loadWorker({ threads: 2 })]);
const results = {};
for (const [name, make, call] of KERNELS) {
  const local = await make(ib), a = await make(one), b = await make(two);
  const tl = [], t1 = [], t2 = [];
  let ra, rb;
  for (let r = 0; r < RUNS; r++) {
    let t0 = performance.now();
    const rl = call(local);
    tl.push(performance.now() - t0);
    t0 = performance.now();
    ra = await call(a);
    t1.push(performance.now() - t0);
    t0 = performance.now();
    rb = await call(b);
    t2.push(performance.now() - t0);
    if (r === 0) results[name] = { identical: same(rl, ra) && same(rl, rb) };
  }
  Object.assign(results[name], { local: summary(tl), one: summary(t1), two: summary(t2) });
  local.dispose();
  await Promise.all([a.dispose(), b.dispose()]);
}
await Promise.all([one.close(), two.close()]);

const { lines: out, say, row, head, target, printTargets } = createTable();
intro(say, 'threads: loadWorker({ threads: 1 }) vs ({ threads: 2 })', startLoad, `${RUNS} runs each, in alternation`);
head('ms per call');
const amdahl = (speedup) => {
  const s = Math.min(1, Math.max(0, 2 / speedup - 1));
  return { s, eight: 1 / (s + (1 - s) / 8) };
};
const GOALS = { 'feature morph 512^2 frame': 1.7, 'mesh morph 512^2 frame': 1.7, 'FFD 1M vertices (degree 3)': 1.7, 'Ease.sample 1M': 1.6, 'Curve.points 1M': 1.6, 'slerpBatch 1M': 1.6 };
for (const [name, r] of Object.entries(results)) {
  say(`  ${name}`);
  row('  load() on this thread', r.local);
  row('  loadWorker, 1 thread', r.one, r.local, 'local');
  row('  loadWorker, 2 threads', r.two, r.one, '1 thread');
  const speedup = r.one.best / r.two.best;
  const { s, eight } = amdahl(speedup);
  r.speedup = speedup;
  r.serialFraction = s;
  r.projected8 = eight;
  say(`    speedup 2 threads ${fmt(speedup)}x (median ${fmt(r.one.settled / r.two.settled)}x); serial fraction ${fmt(s)}; ` +
    `Amdahl projection for 8 threads ${fmt(eight)}x; same bytes for 1 and 2 threads and load(): ${r.identical}`);
  target(`${name}: 2 threads vs 1`, `>= ${GOALS[name]}x`, `${fmt(speedup)}x`, speedup >= GOALS[name]);
  target(`${name}: identical results`, 'equal', String(r.identical), r.identical);
}
say();
finish({ lines: out, say, printTargets }, { jsonOut, results, notes: [] });
