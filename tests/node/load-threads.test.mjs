// SPDX-License-Identifier: MIT
// load({ threads }): threads 1 is the single-thread module, 2 and 3 the threaded one
// (dist/inbetween-threads.wasm, pthreads in worker_threads). Every split kernel gives the same
// bytes on each, its errors are the single-thread module's, bad counts are refused, and a Node
// script that used the threads exits by itself.
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { availableParallelism } from 'node:os';
import { test } from 'node:test';
import { load } from 'inbetween';

const apis = await Promise.all([1, 2, 3].map((threads) => load({ threads })));
// Calls made before the pthreads run stay on the calling thread: wait for them, so that the
// calls below really split.
await Promise.all(apis.map((ib) => ib.threadsStarted()));
const [one] = apis;

const N = 60000;  // items: well over the core's split threshold for each kernel
const ramp = (n, f) => Float64Array.from({ length: n }, (_, i) => f(i));
const vertices = ramp(3 * N, (i) => ((i * 7919) % 10007) / 10007 - 0.3);
const points2d = ramp(2 * N, (i) => ((i * 104729) % 9973) / 997.3);
const us = ramp(N, (i) => (3 * i) / (N - 1));
const ts = ramp(N, (i) => i / (N - 1));
const image = (size, k) => ({ width: size, height: size, data: Uint8ClampedArray.from({ length: 4 * size * size }, (_, i) => (i * k + (i >> 9)) & 255) });
const bytes = (v) => Buffer.from(v.buffer, v.byteOffset, v.byteLength);

// run(ib) -> a typed array (or { data }); the same bytes from every module.
function sameBytes(what, run) {
  const results = apis.map(run).map((r) => bytes(r.data ?? r));
  for (const [k, r] of results.entries()) assert.ok(r.equals(results[0]), `${what}: threads ${k + 1} gives the bytes of threads 1`);
  return results[0];
}

// run(ib) must throw; the class and message of every module's error are those of threads 1.
function sameError(what, run) {
  const errors = apis.map((ib) => {
    try { run(ib); } catch (e) { return e; }
    return null;
  });
  assert.ok(errors[0] instanceof RangeError || errors[0] instanceof TypeError, `${what}: threads 1 throws (${errors[0]})`);
  for (const [k, e] of errors.entries()) {
    assert.equal(e?.constructor, errors[0].constructor, `${what}: threads ${k + 1} throws the same class`);
    assert.equal(e.message, errors[0].message, `${what}: threads ${k + 1} throws the same message`);
  }
}

const withNaN = (a, at) => { const b = a.slice(); b[at] = Number.NaN; return b; };

test('the instances: threads 1 is the single-thread module, 2 and 3 the threaded one; one per count', async () => {
  assert.deepEqual(apis.map((ib) => ib.threads), [1, 2, 3]);
  assert.equal(await load({ threads: 2 }), apis[1], 'the same API object for the same count');
  assert.equal((await load()).threads, Math.min(64, availableParallelism()), 'the default: the hardware threads');
  const ib1 = apis[0], ib2 = apis[1];
  const b1 = ib1.float64Buffer(4), b2 = ib2.float64Buffer(4);
  assert.ok(b1.array.buffer instanceof ArrayBuffer, 'threads 1: an ordinary memory');
  assert.ok(b2.array.buffer instanceof SharedArrayBuffer, 'threads 2: a shared memory');
  b1.dispose();
  b2.dispose();
});

test('bad threads values: TypeError or RangeError naming load and options.threads', async () => {
  for (const bad of [1.5, '2', Number.NaN, null, true, 2n, Infinity])
    await assert.rejects(load({ threads: bad }), (e) => e instanceof TypeError && /^load: options\.threads must be an integer in 1\.\.64/.test(e.message), String(bad));
  for (const bad of [0, -1, 65, 1000])
    await assert.rejects(load({ threads: bad }), (e) => e instanceof RangeError && e.message === `load: options.threads must be in 1..64 (got ${bad})`, String(bad));
  await assert.rejects(load({ thread: 2 }), { name: 'TypeError', message: /unknown option 'thread'/ });
});

test('options.wasm: the module decides the default count; a module of the other kind is refused', async () => {
  const { readFile } = await import('node:fs/promises');
  const single = await readFile(new URL('../../dist/inbetween.wasm', import.meta.url));
  const threaded = await readFile(new URL('../../dist/inbetween-threads.wasm', import.meta.url));
  assert.equal((await load({ wasm: single })).threads, 1);
  await assert.rejects(load({ wasm: single, threads: 2 }), { name: 'TypeError', message: /load: options\.wasm is the single-thread module .* cannot run threads: 2/ });
  await assert.rejects(load({ wasm: threaded, threads: 1 }), { name: 'TypeError', message: /load: options\.wasm is the threaded module .* cannot run with threads: 1/ });
  assert.equal((await load({ wasm: threaded, threads: 3 })).threads, 3);
});

test('Lattice.deform (FFD): the same bytes and errors', () => {
  sameBytes('deform', (ib) => {
    const L = ib.lattice({ divisions: [3, 4, 5], degree: [3, 3, 2] });
    L.setControlPoints(L.controlPoints().map((v, i) => v + (((i * 31) % 17) - 8) * 0.01));
    const r = L.deform(vertices);
    L.dispose();
    return r;
  });
  sameError('deform, a NaN in the last part', (ib) => {
    const L = ib.lattice();
    try { L.deform(withNaN(vertices, 3 * (N - 10) + 1)); } finally { L.dispose(); }
  });
});

test('FeatureMorph.frame, SequenceMorph.frame, crossDissolve: the same bytes and errors', () => {
  const lines = [[[[10, 10], [200, 30]], [[20, 15], [210, 60]]], [[[60, 200], [190, 20]], [[50, 190], [200, 30]]]];
  sameBytes('featureMorph.frame', (ib) => {
    const m = ib.featureMorph(image(256, 3), image(256, 5), lines);
    const f = m.frame(0.37);
    m.dispose();
    return f;
  });
  sameBytes('crossDissolve', (ib) => ib.crossDissolve(image(256, 3), image(256, 7), 0.3));
  sameError('crossDissolve, sizes differ', (ib) => ib.crossDissolve(image(256, 3), image(128, 7), 0.3));
  const keys = [{ frame: 0, lines: [lines[0]] }, { frame: 2, lines: [lines[1]] }];
  sameBytes('sequenceMorph.frame', (ib) => {
    const s = ib.sequenceMorph([image(192, 3), image(192, 5), image(192, 7)], [image(192, 11), image(192, 13), image(192, 17)], keys);
    const f = s.frame(1, 0.4);
    s.dispose();
    return f;
  });
});

test('Curve.points, Ease.sample, QuaternionCurve.sample, slerpBatch: the same bytes and errors', () => {
  sameBytes('curve.points', (ib) => {
    const c = ib.catmullRom([[0, 0], [1, 2], [3, 3], [4, 1]], { alpha: 0.5 });
    const r = c.points(us);
    c.dispose();
    return r;
  });
  sameError('curve.points, a NaN parameter', (ib) => {
    const c = ib.catmullRom([[0, 0], [1, 2], [3, 3], [4, 1]]);
    try { c.points(withNaN(us, N - 3)); } finally { c.dispose(); }
  });
  sameBytes('ease.sample', (ib) => {
    const e = ib.cubicBezierEase(0.3, 0.1, 0.2, 1);
    const r = e.sample(ts);
    e.dispose();
    return r;
  });
  sameError('ease.sample, a NaN', (ib) => {
    const e = ib.cubicBezierEase(0.3, 0.1, 0.2, 1);
    try { e.sample(withNaN(ts, N - 2)); } finally { e.dispose(); }
  });
  const keys = [[1, 0, 0, 0], [0.5, 0.5, 0.5, 0.5], [0, 0, 0, 1], [0.5, -0.5, 0.5, 0.5]];
  sameBytes('quaternionCurve.sample', (ib) => {
    const q = ib.quaternionCurve(keys);
    const r = q.sample(us);
    q.dispose();
    return r;
  });
  const quat = (a, b) => [Math.cos(a) * Math.cos(b), Math.sin(a) * Math.cos(b), Math.cos(a) * Math.sin(b), Math.sin(a) * Math.sin(b)];
  const q1s = new Float64Array(4 * N), q2s = new Float64Array(4 * N);
  for (let i = 0; i < N; i++) {
    q1s.set(quat(i * 0.001, i * 0.0007), 4 * i);
    q2s.set(quat(1 - i * 0.0003, 0.5 + i * 0.0002), 4 * i);
  }
  sameBytes('slerpBatch', (ib) => ib.slerpBatch(q1s, q2s, ts));
  sameError('slerpBatch, a NaN in the last part', (ib) => ib.slerpBatch(q1s, q2s, withNaN(ts, N - 5)));
  // More pairs than one round of the binding's heap scratch (2^18 pairs with threads), so a
  // round boundary falls inside the batch, and a bad pair in the second round.
  const M = (1 << 18) + 12345;
  const r1s = new Float64Array(4 * M), r2s = new Float64Array(4 * M), rus = new Float64Array(M);
  for (let i = 0; i < M; i++) {
    r1s.set(quat(i * 1e-5, 0.3), 4 * i);
    r2s.set(quat(2 - i * 3e-6, 0.9), 4 * i);
    rus[i] = (i % 977) / 976;
  }
  sameBytes('slerpBatch, two rounds', (ib) => ib.slerpBatch(r1s, r2s, rus));
  sameError('slerpBatch, a NaN in the second round', (ib) => ib.slerpBatch(r1s, r2s, withNaN(rus, M - 7)));
});

test('grid and polyline deformers, taper / twist / bend / deformChain: the same bytes and errors', () => {
  sameBytes('gridDeformer.deform', (ib) => {
    const g = ib.gridDeformer({ origin: [0, 0], size: [10, 10], cells: [8, 8], outside: 'extrapolate' });
    g.setVertex(3, 4, [4.2, 5.5]);
    const r = g.deform(points2d);
    g.dispose();
    return r;
  });
  sameBytes('polylineDeformer.deform', (ib) => {
    const p = ib.polylineDeformer([[0, 0], [4, 1], [8, 0], [10, 3]]);
    const r = p.deform(points2d, [[0, 0], [4, 2], [8, 1], [10, 5]]);
    p.dispose();
    return r;
  });
  sameBytes('taper', (ib) => ib.taper(vertices, { axis: 'y', profile: [[-1, 1], [0.2, 1.5], [1, 0.4]] }));
  sameBytes('twist', (ib) => ib.twist(vertices, { axis: 'x', rate: 1.3 }));
  sameBytes('bend', (ib) => ib.bend(vertices, { axis: 'y', direction: 'z', rate: 1.2, center: 0, region: [-0.5, 0.5] }));
  sameBytes('deformChain', (ib) => ib.deformChain(vertices, [
    { type: 'taper', axis: 'y', profile: [[-1, 1], [1, 0.4]] },
    { type: 'twist', axis: 'y', rate: Math.PI / 2 },
    { type: 'bend', rate: 0.7 },
  ]));
  sameError('taper, a NaN vertex', (ib) => ib.taper(withNaN(vertices, 3 * (N - 7)), { profile: [[0, 1], [1, 2]] }));
  sameError('bend, a NaN vertex', (ib) => ib.bend(withNaN(vertices, 3 * (N - 7) + 2), { rate: 1 }));
});

test('MeshMorph.frame: the same bytes', () => {
  sameBytes('meshMorph.frame', (ib) => {
    const g = ib.morphGrid(256, 256, 6, 6);
    const moved = g.points.map(([x, y], i) => (i === 15 ? [x + 9, y - 6] : [x, y]));
    const m = ib.meshMorph(image(256, 3), image(256, 5), g, { ...g, points: moved });
    const f = m.frame(0.45);
    m.dispose();
    return f;
  });
});

// The child's own work takes ~1 s; the timeout only tells a hang (a pthread keeping Node
// alive) from a machine under load.
test('a Node script that loads with threads: 2 and calls a split kernel exits by itself', () => {
  const script = `import { load } from 'inbetween';
const ib = await load({ threads: 2 });
await ib.threadsStarted();
const L = ib.lattice();
const out = L.deform(new Float64Array(3 * 60000).fill(0.25));
console.log(ib.threads, out.length);`;
  const started = performance.now();
  const r = spawnSync(process.execPath, ['--input-type=module', '-e', script], { cwd: new URL('.', import.meta.url), encoding: 'utf8', timeout: 60000 });
  const ms = performance.now() - started;
  assert.equal(r.error, undefined, `the child exited by itself (${ms.toFixed(0)} ms)`);
  assert.equal(r.status, 0, r.stderr);
  assert.equal(r.stdout.trim(), '2 180000');
  console.log(`# the child exited after ${ms.toFixed(0)} ms`);
});
