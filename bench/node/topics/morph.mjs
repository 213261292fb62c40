// SPDX-License-Identifier: MIT
// bench/node/topics/morph.mjs: image morphing at 512 x 512 (and the feature frame at 1024 x 1024): native (from
// bench/native/topics/morph.cpp's JSON lines), the WASM package (SIMD and scalar kernels), and
// plain JS implementations of the same algorithms written here: Beier-Neely with 10 line
// pairs (two warps sharing one weight per pixel and line, bilinear taps, dissolve) and the
// two-pass mesh warp (monotone cubic grid lines and scanline maps, Fig. 107 box averaging)
// with a 16 x 16 grid. The scene is the native bench's (same formulas, same Mulberry32 seed
// and draw order). One frame = two warps and a dissolve, t = 0.5.
//
//   node bench/node/topics/morph.mjs [--native FILE.jsonl] [--json OUT.json] [--quick]
import { writeFileSync, mkdirSync } from 'node:fs';
import { dirname } from 'node:path';
import os from 'node:os';
import { Worker } from 'node:worker_threads';

import { load } from 'inbetween';
import { option, quick, settle, per, readNative, createTable, mulberry32 } from '../common.mjs';

const N = 512;
const native = readNative(option('--native'));
const jsonOut = option('--json');
const ib = await load();
let sink = 0;

function sceneImage(k) {
  const data = new Uint8ClampedArray(4 * N * N);
  for (let y = 0; y < N; y++)
    for (let x = 0; x < N; x++) {
      const i = 4 * (y * N + x);
      if (k === 0) {
        data[i] = x >> 1; data[i + 1] = y >> 1; data[i + 2] = (((x >> 4) + (y >> 4)) & 1) * 200;
      } else {
        data[i] = 255 - (y >> 1); data[i + 1] = (x * y) >> 10; data[i + 2] = ((Math.floor(x / 24)) & 1) * 180 + 40;
      }
      data[i + 3] = 255;
    }
  return { width: N, height: N, data };
}
const rng = mulberry32(5969);
const A = sceneImage(0), B = sceneImage(1);
const lines = [];
for (let k = 0; k < 10; k++) {
  const x = 40 + rng() * 432, y = 40 + rng() * 432, len = 40 + rng() * 120, th = rng() * 2 * 3.141592653589793;
  const a1 = [x, y], a2 = [x + len * Math.cos(th), y + len * Math.sin(th)];
  const d1 = [rng() * 60 - 30, rng() * 60 - 30], d2 = [rng() * 60 - 30, rng() * 60 - 30];
  lines.push([[a1, a2], [[a1[0] + d1[0], a1[1] + d1[1]], [a2[0] + d2[0], a2[1] + d2[1]]]]);
}
const gridA = ib.morphGrid(N, N, 16, 16);
const gridB = { cols: 16, rows: 16, points: gridA.points.map((p) => [...p]) };
for (let r = 1; r < 15; r++)
  for (let c = 1; c < 15; c++) {
    const p = gridB.points[r * 16 + c];
    p[0] += rng() * 20 - 10;
    p[1] += rng() * 20 - 10;
  }
// The scene at BIG x BIG: each pixel the 512 scene's pixel at (x * 512 / BIG, y * 512 / BIG),
// the lines scaled (bench/native/topics/morph.cpp builds the same).
const BIG = 1024;
function scaledScene(n) {
  const image = (im) => {
    const data = new Uint8ClampedArray(4 * n * n);
    for (let y = 0; y < n; y++)
      for (let x = 0; x < n; x++) {
        const from = 4 * (Math.floor((y * N) / n) * N + Math.floor((x * N) / n));
        data.set(im.data.subarray(from, from + 4), 4 * (y * n + x));
      }
    return { width: n, height: n, data };
  };
  const k = n / N, scale = (p) => [p[0] * k, p[1] * k];
  return { A: image(A), B: image(B), lines: lines.map(([[a1, a2], [b1, b2]]) => [[scale(a1), scale(a2)], [scale(b1), scale(b2)]]) };
}
const sum = (a) => { let s = 0; for (let i = 0; i < a.length; i++) s += a[i]; return s; };
const toFloat = (im) => Float32Array.from(im.data);

// ---- plain JS Beier-Neely (a = 1, b = 2, p = 0.5, absolute) ----------------------------------
function plainFeatureFrame(fa, fb, pairs, t, out, n = N) {
  const L = pairs.map(([[a1, a2], [b1, b2]]) => {
    const p1 = [a1[0] + (b1[0] - a1[0]) * t, a1[1] + (b1[1] - a1[1]) * t];
    const p2 = [a2[0] + (b2[0] - a2[0]) * t, a2[1] + (b2[1] - a2[1]) * t];
    const vx = p2[0] - p1[0], vy = p2[1] - p1[1], l2 = vx * vx + vy * vy, l = Math.sqrt(l2);
    const src = [[a1, a2], [b1, b2]].map(([q1, q2]) => {
      const tx = q2[0] - q1[0], ty = q2[1] - q1[1], f = 1 / (l * Math.hypot(tx, ty));
      return [q1[0], q1[1], tx, ty, ty * f, -tx * f];
    });
    return { p1, p2, vx, vy, il2: 1 / l2, lenp: Math.sqrt(l), src };
  });
  const sample = (img, x, y, c) => {
    x = Math.min(Math.max(x, 0), n - 1); y = Math.min(Math.max(y, 0), n - 1);
    const x0 = Math.min(x | 0, n - 2), y0 = Math.min(y | 0, n - 2), fx = x - x0, fy = y - y0;
    const i = 4 * (y0 * n + x0) + c, top = img[i] + fx * (img[i + 4] - img[i]), bot = img[i + 4 * n] + fx * (img[i + 4 * n + 4] - img[i + 4 * n]);
    return top + fy * (bot - top);
  };
  for (let y = 0; y < n; y++)
    for (let x = 0; x < n; x++) {
      let ws = 0, ax = 0, ay = 0, bx = 0, by = 0;
      for (const l of L) {
        const wx = x - l.p1[0], wy = y - l.p1[1];
        const v = (wx * l.vx + wy * l.vy) * l.il2, cr = wx * l.vy - wy * l.vx;
        const d2 = v < 0 ? wx * wx + wy * wy : v > 1 ? (x - l.p2[0]) ** 2 + (y - l.p2[1]) ** 2 : cr * cr * l.il2;
        const base = l.lenp / (1 + Math.sqrt(d2)), w = base * base;
        const [qa, qb] = l.src;
        ws += w;
        ax += w * (qa[0] + v * qa[2] + cr * qa[4]); ay += w * (qa[1] + v * qa[3] + cr * qa[5]);
        bx += w * (qb[0] + v * qb[2] + cr * qb[4]); by += w * (qb[1] + v * qb[3] + cr * qb[5]);
      }
      const o = 4 * (y * n + x);
      for (let c = 0; c < 4; c++)
        out[o + c] = Math.floor((1 - t) * sample(fa, ax / ws, ay / ws, c) + t * sample(fb, bx / ws, by / ws, c) + 0.5);  // half up; the array clamps
    }
}

// ---- plain JS two-pass mesh warp -------------------------------------------------------------
function pchip(xs, ys) {
  const n = xs.length, m = new Float64Array(n);
  for (let i = 1; i < n - 1; i++) {
    const h0 = xs[i] - xs[i - 1], h1 = xs[i + 1] - xs[i], d0 = (ys[i] - ys[i - 1]) / h0, d1 = (ys[i + 1] - ys[i]) / h1;
    m[i] = d0 * d1 <= 0 ? 0 : (3 * h0 + 3 * h1) / ((2 * h1 + h0) / d0 + (h1 + 2 * h0) / d1);
  }
  m[0] = (ys[1] - ys[0]) / (xs[1] - xs[0]);
  m[n - 1] = (ys[n - 1] - ys[n - 2]) / (xs[n - 1] - xs[n - 2]);
  return (q, outside) => {
    if (q <= xs[0]) return ys[0] + outside * (q - xs[0]);
    if (q >= xs[n - 1]) return ys[n - 1] + outside * (q - xs[n - 1]);
    let k = 0;
    while (k + 2 < n && q > xs[k + 1]) k++;
    const h = xs[k + 1] - xs[k], s = (q - xs[k]) / h, s2 = s * s, s3 = s2 * s;
    return (2 * s3 - 3 * s2 + 1) * ys[k] + (s3 - 2 * s2 + s) * h * m[k] + (-2 * s3 + 3 * s2) * ys[k + 1] + (s3 - s2) * h * m[k + 1];
  };
}
function box(src, base, stride, n, lo, hi, out, o) {
  if (hi < lo) [lo, hi] = [hi, lo];
  let u = lo + 0.5, w = hi + 0.5;
  if (w - u < 1) { const mid = 0.5 * (u + w); u = mid - 0.5; w = mid + 0.5; }
  const inv = 1 / (w - u);
  for (let c = 0; c < 4; c++) {
    let acc = 0, uu = u, ww = w;
    if (uu < 0) { acc += (Math.min(ww, 0) - uu) * src[base + c]; uu = 0; }
    if (ww > n) { acc += (ww - Math.max(uu, n)) * src[base + stride * (n - 1) + c]; ww = n; }
    for (let k = Math.floor(uu); k < ww && k < n; k++) {
      const cover = Math.min(ww, k + 1) - Math.max(uu, k);
      if (cover > 0) acc += cover * src[base + stride * k + c];
    }
    out[o + c] = acc * inv;
  }
}
function plainMeshWarp(src, from, to, aux, dst) {
  const C = from.cols, R = from.rows, P = (g, r, c) => g.points[r * C + c];
  const colS = [], colA = [];
  for (let c = 0; c < C; c++) {
    const ys = [], xs = [], xa = [];
    for (let r = 0; r < R; r++) { ys.push(P(from, r, c)[1]); xs.push(P(from, r, c)[0]); xa.push(P(to, r, c)[0]); }
    const fs = pchip(ys, xs), fa = pchip(ys, xa);
    colS.push(Float64Array.from({ length: N }, (_, y) => fs(y, 0)));
    colA.push(Float64Array.from({ length: N }, (_, y) => fa(y, 0)));
  }
  for (let y = 0; y < N; y++) {
    const f = pchip(colA.map((a) => a[y]), colS.map((a) => a[y]));
    for (let x = 0; x < N; x++) box(src, 4 * y * N, 4, N, f(x - 0.5, 1), f(x + 0.5, 1), aux, 4 * (y * N + x));
  }
  const rowA = [], rowD = [];
  for (let r = 0; r < R; r++) {
    const xs = [], ya = [], yd = [];
    for (let c = 0; c < C; c++) { xs.push(P(to, r, c)[0]); ya.push(P(from, r, c)[1]); yd.push(P(to, r, c)[1]); }
    const fa = pchip(xs, ya), fd = pchip(xs, yd);
    rowA.push(Float64Array.from({ length: N }, (_, x) => fa(x, 0)));
    rowD.push(Float64Array.from({ length: N }, (_, x) => fd(x, 0)));
  }
  for (let x = 0; x < N; x++) {
    const f = pchip(rowD.map((a) => a[x]), rowA.map((a) => a[x]));
    for (let y = 0; y < N; y++) box(aux, 4 * x, 4 * N, N, f(y - 0.5, 1), f(y + 0.5, 1), dst, 4 * (y * N + x));
  }
}
function plainMeshFrame(fa, fb, ga, gb, t, bufs, out) {
  const mid = { cols: ga.cols, rows: ga.rows, points: ga.points.map((p, i) => [p[0] + (gb.points[i][0] - p[0]) * t, p[1] + (gb.points[i][1] - p[1]) * t]) };
  plainMeshWarp(fa, ga, mid, bufs.aux, bufs.wa);
  plainMeshWarp(fb, gb, mid, bufs.aux, bufs.wb);
  for (let i = 0; i < out.length; i++) out[i] = Math.floor((1 - t) * bufs.wa[i] + t * bufs.wb[i] + 0.5);
}

// The plain kernels compute in double, the library in float: bytes may differ by 1 here and there.
// CPU time per frame over a fixed count (on a shared machine wall time includes waiting).
function cpuMs(f) {
  const frames = quick ? 5 : 20;
  const c0 = process.cpuUsage();
  for (let i = 0; i < frames; i++) f();
  const c = process.cpuUsage(c0);
  return (c.user + c.system) / 1e3 / frames;
}
const meanDiff = (a, b) => { let s = 0; for (let i = 0; i < a.length; i++) s += Math.abs(a[i] - b[i]); return s / a.length; };

const results = {};
const out = new Uint8ClampedArray(4 * N * N);
const unit = 1e-3;  // seconds per ms
const budget = quick ? 1.0 : 4.0;
{
  const m = ib.featureMorph(A, B, lines);
  results.feature = per(settle(() => { m.frame(0.5, out); sink += out[1000]; }, { budget }), unit);
  results.feature.checksum = sum(out);
  results.feature.cpu = cpuMs(() => m.frame(0.5, out));
  const lib = Uint8ClampedArray.from(out);
  results.featureWarp = per(settle(() => { m.warpA(0.5, out); sink += out[1000]; }, { budget }), unit);
  m.setOptions({ simd: false });
  results.featureScalar = per(settle(() => { m.frame(0.5, out); sink += out[1000]; }, { budget }), unit);
  results.featureFresh = per(settle(() => { sink += m.frame(0.5).data[1000]; }, { budget }), unit);
  m.dispose();
  const fa = toFloat(A), fb = toFloat(B), js = new Uint8ClampedArray(4 * N * N);
  results.featureJs = per(settle(() => { plainFeatureFrame(fa, fb, lines, 0.5, js); sink += js[1000]; }, { budget, minRuns: 3 }), unit);
  results.featureJs.meanDiff = meanDiff(js, lib);
}
{
  const big = scaledScene(BIG), frame = new Uint8ClampedArray(4 * BIG * BIG);
  const m = ib.featureMorph(big.A, big.B, big.lines);
  results.feature1024 = per(settle(() => { m.frame(0.5, frame); sink += frame[1000]; }, { budget }), unit);
  results.feature1024.checksum = sum(frame);
  m.dispose();
  const fa = toFloat(big.A), fb = toFloat(big.B), js = new Uint8ClampedArray(4 * BIG * BIG);
  results.feature1024Js = per(settle(() => { plainFeatureFrame(fa, fb, big.lines, 0.5, js, BIG); sink += js[1000]; }, { budget, minRuns: 2 }), unit);
}
{
  const m = ib.meshMorph(A, B, gridA, gridB);
  results.mesh = per(settle(() => { m.frame(0.5, out); sink += out[1000]; }, { budget }), unit);
  results.mesh.checksum = sum(out);
  results.mesh.cpu = cpuMs(() => m.frame(0.5, out));
  const lib = Uint8ClampedArray.from(out);
  results.meshWarp = per(settle(() => { m.warpA(0.5, out); sink += out[1000]; }, { budget }), unit);
  m.dispose();
  const fa = toFloat(A), fb = toFloat(B), js = new Uint8ClampedArray(4 * N * N);
  const bufs = { aux: new Float32Array(4 * N * N), wa: new Float32Array(4 * N * N), wb: new Float32Array(4 * N * N) };
  results.meshJs = per(settle(() => { plainMeshFrame(fa, fb, gridA, gridB, 0.5, bufs, js); sink += js[1000]; }, { budget, minRuns: 3 }), unit);
  results.meshJs.meanDiff = meanDiff(js, lib);
}

// ---- two Workers, each rendering half the rows (frameRows) of the same feature morph ---------
// The road to 60 fps on big frames: each worker holds its own WASM instance and morph; a frame
// is one message each way per worker, the bands copied back (structured clone).
const WORKER = `
const { parentPort, workerData } = require('node:worker_threads');
(async () => {
  const { load } = await import(workerData.pkg);
  const ib = await load();
  const { size, a, b, lines, y0, y1 } = workerData;
  const m = ib.featureMorph({ width: size, height: size, data: a }, { width: size, height: size, data: b }, lines);
  const out = new Uint8ClampedArray(4 * size * (y1 - y0));
  parentPort.on('message', (t) => { m.frameRows(t, y0, y1, out); parentPort.postMessage(out); });
  parentPort.postMessage('ready');
})();`;
async function workerFrames(count) {
  const pkg = import.meta.resolve('inbetween');
  const bands = [[0, N / 2], [N / 2, N]];
  const workers = bands.map(([y0, y1]) => new Worker(WORKER, { eval: true, workerData: { pkg, size: N, a: A.data, b: B.data, lines, y0, y1 } }));
  await Promise.all(workers.map((w) => new Promise((r) => w.once('message', r))));
  const frame = new Uint8ClampedArray(4 * N * N);
  const one = (t) => Promise.all(workers.map((w, i) => new Promise((resolve) => {
    w.once('message', (band) => { frame.set(band, 4 * N * bands[i][0]); resolve(); });
    w.postMessage(t);
  })));
  const times = [];
  for (let k = 0; k < count; k++) {
    const t0 = performance.now();
    await one(0.5);
    times.push((performance.now() - t0) / 1e3);
  }
  await Promise.all(workers.map((w) => w.terminate()));
  const sorted = times.slice(3).sort((x, y) => x - y);
  return { r: per({ cold: times[0], settled: sorted[sorted.length >> 1], best: sorted[0], runs: times.length, isSettled: true }, unit), checksum: sum(frame) };
}
try {
  const w = await workerFrames(quick ? 10 : 40);
  results.featureWorkers = w.r;
  results.featureWorkers.checksum = w.checksum;
} catch (e) {
  results.featureWorkersError = String(e);
}

const n = (k) => native[k];
const { lines: table, say, head, row, target, printTargets } = createTable();
say(`Morph: ${N} x ${N} RGBA, t = 0.5; Node ${process.version}, load average ${os.loadavg()[0].toFixed(1)} on ${os.cpus().length} cores${quick ? ' (quick)' : ''}`);
head('ms/frame');
row('feature, 10 lines: native (C++)', n('feature'));
row('feature, 10 lines: WASM SIMD', results.feature, n('feature'), 'native');
row('feature, 10 lines: WASM scalar', results.featureScalar, results.feature, 'SIMD');
row('feature, 10 lines: WASM, new array', results.featureFresh, results.feature, 'out');
row('feature, 10 lines: plain JS', results.featureJs, results.feature, 'WASM');
row('feature, 10 lines: 2 Workers (rows)', results.featureWorkers, results.feature, 'WASM');
row(`feature ${BIG}^2, 10 lines: native`, n('feature1024'));
row(`feature ${BIG}^2, 10 lines: WASM SIMD`, results.feature1024, n('feature1024'), 'native');
row(`feature ${BIG}^2, 10 lines: plain JS`, results.feature1024Js, results.feature1024, 'WASM');
row('feature, one warp: native', n('featureWarp'));
row('feature, one warp: WASM SIMD', results.featureWarp, n('featureWarp'), 'native');
row('mesh 16x16: native (C++)', n('mesh'));
row('mesh 16x16: WASM', results.mesh, n('mesh'), 'native');
row('mesh 16x16: plain JS', results.meshJs, results.mesh, 'WASM');
row('mesh 16x16, one warp: WASM', results.meshWarp);
const nf = n('feature'), nm = n('mesh');
target('feature frame, WASM', '<= 40 ms', `${results.feature.best.toFixed(1)} ms`, results.feature.best <= 40);
target('feature frame, native', '<= 25 ms', nf ? `${nf.best.toFixed(1)} ms` : '', nf && nf.best <= 25);
target('mesh frame, WASM', '<= 20 ms', `${results.mesh.best.toFixed(1)} ms`, results.mesh.best <= 20);
target('feature: WASM bytes = native (checksum)', 'equal', nf ? `${results.feature.checksum} vs ${nf.checksum}` : '', nf && Math.abs(results.feature.checksum - nf.checksum) <= 1e-6 * nf.checksum);
target(`feature ${BIG}^2: WASM bytes = native (checksum)`, 'equal', n('feature1024') ? `${results.feature1024.checksum} vs ${n('feature1024').checksum}` : '', n('feature1024') && Math.abs(results.feature1024.checksum - n('feature1024').checksum) <= 1e-6 * n('feature1024').checksum);
target('mesh: WASM bytes = native (checksum)', 'equal', nm ? `${results.mesh.checksum} vs ${nm.checksum}` : '', nm && Math.abs(results.mesh.checksum - nm.checksum) <= 1e-6 * nm.checksum);
target('2 Workers frame = one WASM frame', 'equal', results.featureWorkers ? `${results.featureWorkers.checksum} vs ${results.feature.checksum}` : results.featureWorkersError ?? '', results.featureWorkers?.checksum === results.feature.checksum);
target('plain JS feature frame = WASM', 'mean |diff| <= 0.05', results.featureJs.meanDiff.toFixed(4), results.featureJs.meanDiff <= 0.05);
target('plain JS mesh frame = WASM', 'mean |diff| <= 0.05', results.meshJs.meanDiff.toFixed(4), results.meshJs.meanDiff <= 0.05);
const cpu = (r) => (r?.cpu === undefined ? '-' : `${r.cpu.toFixed(1)} ms`);
say(`CPU time per frame (immune to waiting for a shared core): feature native ${cpu(nf)}, WASM ${cpu(results.feature)}; mesh native ${cpu(nm)}, WASM ${cpu(results.mesh)}`);
printTargets();
if (sink === 42.4242) say('');
console.log(table.join('\n'));
if (jsonOut) {
  mkdirSync(dirname(jsonOut), { recursive: true });
  writeFileSync(jsonOut, JSON.stringify({ date: new Date().toISOString(), node: process.version,
    cores: os.cpus().length, loadavg: os.loadavg(), native, results, table }, null, 2));
}
