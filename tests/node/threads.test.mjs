// SPDX-License-Identifier: MIT
// loadWorker({ threads }): the split methods (wasm/js/split.js) give the same bytes for every
// pool size as load()'s API on this thread; objects copied to the other workers follow the
// changes made to them (before and after the copy); an error in a split call is the error
// load()'s API throws for the whole call.
import assert from 'node:assert/strict';
import { after, test } from 'node:test';
import { loadWorker, transfer } from 'inbetween';
import { MAX_REPLAYED_CHANGES } from '../../wasm/js/remote.js';
import { ib, checkNoLeaks } from './helpers.mjs';

checkNoLeaks();

const pools = await Promise.all([1, 2, 3].map((threads) => loadWorker({ threads })));
after(() => Promise.all(pools.map((w) => w.close())));

const N = 20000;  // items: enough for 3 parts (split.js's MIN_ITEMS_PER_PART each)
const ramp = (n, f) => Float64Array.from({ length: n }, (_, i) => f(i));
const vertices = ramp(3 * N, (i) => ((i * 7919) % 10007) / 10007);
const us = ramp(N, (i) => (3 * i) / (N - 1));
const ts = ramp(N, (i) => i / (N - 1));

test('Lattice.deform: the same bytes for 1, 2 and 3 threads, before and after changes', async () => {
  const L = ib.lattice({ divisions: [3, 4, 5], degree: [3, 3, 2] });
  const cp = L.controlPoints().map((v, i) => v + (((i * 31) % 17) - 8) * 0.01);
  const remotes = await Promise.all(pools.map((w) => w.lattice({ divisions: [3, 4, 5], degree: [3, 3, 2] })));
  // A change before the first split call (replayed in the copies) ...
  L.setControlPoints(cp);
  await Promise.all(remotes.map((r) => r.setControlPoints(cp)));
  const expected = L.deform(vertices);
  for (const [k, r] of remotes.entries()) assert.deepEqual(await r.deform(vertices), expected, `${k + 1} threads`);
  // ... and one after it (sent to the copies too).
  L.setControlPoint(1, 2, 3, [0.3, 0.4, 0.5]);
  await Promise.all(remotes.map((r) => r.setControlPoint(1, 2, 3, [0.3, 0.4, 0.5])));
  const moved = L.deform(vertices, { transform: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.1, 0, 0, 1] });
  assert.notDeepEqual(moved, expected);
  for (const [k, r] of remotes.entries())
    assert.deepEqual(await r.deform(vertices, { transform: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.1, 0, 0, 1] }), moved, `${k + 1} threads, changed`);
  // A bad vertex in the last part: load()'s error for the whole call (the index in the caller's array).
  const bad = vertices.slice();
  bad[3 * (N - 10) + 1] = Number.NaN;
  let expectedError;
  try { L.deform(bad); } catch (e) { expectedError = e; }
  assert.ok(expectedError instanceof RangeError);
  for (const r of remotes) await assert.rejects(r.deform(bad), (e) => e.constructor === RangeError && e.message === expectedError.message);
  L.dispose();
  await Promise.all(remotes.map((r) => r.dispose()));
  // A split call on a disposed object: the Error of a disposed local one.
  for (const r of remotes) await assert.rejects(r.deform(vertices), { message: 'Lattice.deform: this Lattice has been disposed' });
});

test('an object changed more often than MAX_REPLAYED_CHANGES before its first split call: still load()\'s bytes', async () => {
  const L = ib.lattice({ divisions: [2, 2, 2] });
  const remote = await pools[1].lattice({ divisions: [2, 2, 2] });
  // Past the limit no worker gets a new copy (the log is dropped); the call runs whole.
  for (let i = 0; i <= MAX_REPLAYED_CHANGES + 1; ++i) {
    const p = [0.5 + 1e-4 * (i % 7), 0.5, 0.5 + 1e-4 * (i % 5)];
    L.setControlPoint(1, 1, 1, p);
    await remote.setControlPoint(1, 1, 1, p);
  }
  assert.deepEqual(await remote.deform(vertices), L.deform(vertices));
  L.dispose();
  await remote.dispose();
});

test('FeatureMorph.frame, Curve.points, Ease.sample, QuaternionCurve.sample: the same bytes for every pool size', async () => {
  const size = 128;
  const img = (k) => ({ width: size, height: size, data: Uint8ClampedArray.from({ length: 4 * size * size }, (_, i) => (i * k + (i >> 9)) & 255) });
  const lines = [[[[10, 10], [100, 30]], [[20, 15], [110, 60]]], [[[60, 100], [90, 20]], [[50, 90], [100, 30]]]];
  const m = ib.featureMorph(img(3), img(5), lines);
  const P = [[0, 0], [1, 2], [3, 3], [4, 1]];
  const c = ib.catmullRom(P);
  const e = ib.cubicBezierEase(0.3, 0.1, 0.2, 1);
  const keys = [[1, 0, 0, 0], [0.5, 0.5, 0.5, 0.5], [0, 0, 0, 1], [0.5, -0.5, 0.5, 0.5]];
  const q = ib.quaternionCurve(keys);
  const qus = ramp(N, (i) => (3 * i) / (N - 1));
  const expected = { frame: m.frame(0.37), points: c.points(us), sample: e.sample(ts), q: q.sample(qus) };
  for (const [k, w] of pools.entries()) {
    const [rm, rc, re, rq] = await Promise.all([w.featureMorph(img(3), img(5), lines), w.catmullRom(P), w.cubicBezierEase(0.3, 0.1, 0.2, 1), w.quaternionCurve(keys)]);
    assert.deepEqual(await rm.frame(0.37), expected.frame, `frame, ${k + 1} threads`);
    assert.deepEqual(await rc.points(us), expected.points, `points, ${k + 1} threads`);
    assert.deepEqual(await re.sample(ts), expected.sample, `sample, ${k + 1} threads`);
    assert.deepEqual(await rq.sample(qus), expected.q, `quaternion sample, ${k + 1} threads`);
    // setLines changes every copy.
    const moved = [[[[12, 10], [100, 34]], [[20, 15], [110, 60]]]];
    m.setLines(moved);
    await rm.setLines(moved);
    assert.deepEqual(await rm.frame(0.6), m.frame(0.6), `frame after setLines, ${k + 1} threads`);
    m.setLines(lines);
    await Promise.all([rm, rc, re, rq].map((o) => o.dispose()));
  }
  for (const o of [m, c, e, q]) o.dispose();
});

test('slerpBatch (an API function): the same bytes for every pool size', async () => {
  const quat = (a, b) => [Math.cos(a) * Math.cos(b), Math.sin(a) * Math.cos(b), Math.cos(a) * Math.sin(b), Math.sin(a) * Math.sin(b)];
  const q1s = new Float64Array(4 * N), q2s = new Float64Array(4 * N);
  for (let i = 0; i < N; i++) {
    q1s.set(quat(i * 0.001, i * 0.0007), 4 * i);
    q2s.set(quat(1 - i * 0.0003, 0.5 + i * 0.0002), 4 * i);
  }
  const expected = ib.slerpBatch(q1s, q2s, ts);
  for (const [k, w] of pools.entries()) assert.deepEqual(await w.slerpBatch(q1s, q2s, ts), expected, `${k + 1} threads`);
  // Mismatched lengths do not split: load()'s error.
  let error;
  try { ib.slerpBatch(q1s, q2s.subarray(4), ts); } catch (e) { error = e; }
  assert.ok(error instanceof RangeError, String(error));
  for (const w of pools) await assert.rejects(w.slerpBatch(q1s, q2s.subarray(4), ts), (e) => e.constructor === error.constructor && e.message === error.message);
});

test('SequenceMorph.frameRows: bands of rows joined are frame()\'s bytes; rows are checked', () => {
  const size = 64;
  const img = (k) => ({ width: size, height: size, data: Uint8ClampedArray.from({ length: 4 * size * size }, (_, i) => (i * k + (i >> 7)) & 255) });
  const seg = (x0, y0, x1, y1) => [[x0, y0], [x1, y1]];
  const keys = [{ frame: 0, lines: [[seg(5, 5, 50, 10), seg(8, 6, 52, 20)]] }, { frame: 2, lines: [[seg(10, 40, 40, 50), seg(12, 30, 45, 55)]] }];
  const s = ib.sequenceMorph([img(3), img(5), img(7)], [img(11), img(13), img(17)], keys);
  for (const [i, t] of [[1, undefined], [2, 0.3]]) {
    const whole = s.frame(i, t).data;
    const top = s.frameRows(i, t, 0, 23), bottom = s.frameRows(i, t, 23, size);
    assert.deepEqual([top.y0, top.height, bottom.y0, bottom.height, top.width], [0, 23, 23, size - 23, size]);
    const joined = new Uint8ClampedArray(whole.length);
    joined.set(top.data);
    joined.set(bottom.data, top.data.length);
    assert.deepEqual(joined, whole, `frame ${i}`);
  }
  assert.throws(() => s.frameRows(1, undefined, 5, 5), { name: 'RangeError', message: 'SequenceMorph.frameRows: rows must satisfy 0 <= y0 < y1 <= height = 64 (got 5, 5)' });
  assert.throws(() => s.frameRows(3, undefined, 0, 5), { name: 'RangeError', message: /^SequenceMorph\.frameRows: i must be in \[0, 2\] \(got 3\)/ });
  assert.throws(() => s.frameRows(1, Number.NaN, 0, 5), { name: 'RangeError', message: /^SequenceMorph\.frameRows: t/ });
  s.dispose();
});

test('SequenceMorph.frame, crossDissolve, GridDeformer / PolylineDeformer.deform, taper / twist / bend / deformChain: the same bytes for every pool size', async () => {
  const size = 128;
  const img = (k) => ({ width: size, height: size, data: Uint8ClampedArray.from({ length: 4 * size * size }, (_, i) => (i * k + (i >> 8)) & 255) });
  const seg = (x0, y0, x1, y1) => [[x0, y0], [x1, y1]];
  const keys = [{ frame: 0, lines: [[seg(5, 5, 80, 10), seg(8, 6, 82, 30)]] }, { frame: 1, lines: [[seg(10, 60, 70, 80), seg(12, 50, 75, 85)]] }];
  const seq = ib.sequenceMorph([img(3), img(5)], [img(7), img(11)], keys);
  const points = ramp(2 * N, (i) => ((i * 7919) % 10007) / 10007 * 4 - 0.5);
  const grid = ib.gridDeformer({ cells: [3, 2], outside: 'extrapolate' });
  grid.setVertex(1, 1, [0.45, 0.6]);
  const line = [[0, 0], [2, 0.5], [3, 2], [5, 2.5]];
  const bent = [[0, 1], [2, 1.2], [3.5, 3], [5, 2]];
  const poly = ib.polylineDeformer(line);
  const steps = [{ type: 'twist', rate: 1.3 }, { type: 'bend', rate: 0.7, center: 0.2, region: [-0.3, 0.6] }, { type: 'taper', profile: [[0, 1], [1, 0.4]] }];
  const expected = {
    seq: seq.frame(1), seqT: seq.frame(0, 0.4), dissolve: ib.crossDissolve(img(3), img(5), 0.35),
    grid: grid.deform(points), poly: poly.deform(points, bent),
    taper: ib.taper(vertices, { profile: [[0, 1], [1, 0.3]] }), twist: ib.twist(vertices, { rate: 2.1 }),
    bend: ib.bend(vertices, { rate: 0.8, region: [0.1, 0.7] }), chain: ib.deformChain(vertices, steps),
  };
  for (const [k, w] of pools.entries()) {
    const [rs, rg, rp] = await Promise.all([w.sequenceMorph([img(3), img(5)], [img(7), img(11)], keys),
      w.gridDeformer({ cells: [3, 2], outside: 'extrapolate' }), w.polylineDeformer(line)]);
    await rg.setVertex(1, 1, [0.45, 0.6]);
    const got = {
      seq: await rs.frame(1), seqT: await rs.frame(0, 0.4), dissolve: await w.crossDissolve(img(3), img(5), 0.35),
      grid: await rg.deform(points), poly: await rp.deform(points, bent),
      taper: await w.taper(vertices, { profile: [[0, 1], [1, 0.3]] }), twist: await w.twist(vertices, { rate: 2.1 }),
      bend: await w.bend(vertices, { rate: 0.8, region: [0.1, 0.7] }), chain: await w.deformChain(vertices, steps),
    };
    for (const name of Object.keys(expected)) assert.deepEqual(got[name], expected[name], `${name}, ${k + 1} threads`);
    await Promise.all([rs, rg, rp].map((o) => o.dispose()));
  }
  // A bad point in the last part: load()'s error for the whole call.
  const bad = points.slice();
  bad[2 * N - 3] = Number.NaN;
  let error;
  try { grid.deform(bad); } catch (e) { error = e; }
  assert.ok(error instanceof RangeError, String(error));
  const rg = await pools[2].gridDeformer({ cells: [3, 2], outside: 'extrapolate' });
  await assert.rejects(rg.deform(bad), (e) => e.constructor === RangeError && e.message === error.message);
  await rg.dispose();
  for (const o of [seq, grid, poly]) o.dispose();
});

test('shared memory (Node): split results are written in place into shared memory; concurrent calls reusing staged inputs keep their own items', async () => {
  const pool = pools[1];
  const e = ib.cubicBezierEase(0.3, 0.1, 0.2, 1);
  const re = await pool.cubicBezierEase(0.3, 0.1, 0.2, 1);
  const got = await re.sample(ts);
  assert.ok(got.buffer instanceof SharedArrayBuffer, 'a split result lives in shared memory');
  assert.deepEqual(got, e.sample(ts));
  // A shared `out` is filled where it is (the call returns it); a shared input is read where it is.
  const sharedTs = new Float64Array(new SharedArrayBuffer(8 * N));
  sharedTs.set(ts.map((t) => 1 - t));
  const out = new Float64Array(new SharedArrayBuffer(8 * N));
  const filled = await re.sample(sharedTs, out);
  assert.equal(filled.buffer, out.buffer);
  assert.deepEqual(out, e.sample(sharedTs));
  // Many calls in flight at once, each with other items: each gets its own results (a staged
  // buffer is reused only after the call holding it is done).
  const inputs = Array.from({ length: 6 }, (_, k) => ts.map((t) => (t * (k + 1)) % 1));
  const results = await Promise.all(inputs.map((x) => re.sample(x)));
  results.forEach((r, k) => assert.deepEqual(r, e.sample(inputs[k]), `call ${k}`));
  // The caller's array is copied, never moved or changed.
  assert.equal(ts.length, N);
  assert.ok(transfer(new Float64Array(2), [new SharedArrayBuffer(16)]), 'transfer() accepts shared memory (kept, not moved)');
  e.dispose();
  await re.dispose();
});

test('threads is checked: an integer 1..64', async () => {
  await assert.rejects(loadWorker({ threads: 0 }), { name: 'RangeError', message: 'loadWorker: options.threads must be >= 1 (got 0)' });
  await assert.rejects(loadWorker({ threads: 1.5 }), { name: 'RangeError', message: 'loadWorker: options.threads must be an integer (got 1.5)' });
  await assert.rejects(loadWorker({ threads: '2' }), { name: 'TypeError' });
  await assert.rejects(loadWorker({ threads: 65 }), { name: 'RangeError', message: 'loadWorker: options.threads must be <= 64 (got 65)' });
});
