// SPDX-License-Identifier: MIT
// loadWorker({ threads }): the split methods (wasm/js/split.js) give the same bytes for every
// pool size as load()'s API on this thread; objects copied to the other workers follow the
// changes made to them (before and after the copy); an error in a split call is the error
// load()'s API throws for the whole call.
import assert from 'node:assert/strict';
import { after, test } from 'node:test';
import { loadWorker } from 'inbetween';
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

test('threads is checked: an integer 1..64', async () => {
  await assert.rejects(loadWorker({ threads: 0 }), { name: 'RangeError', message: 'loadWorker: options.threads must be >= 1 (got 0)' });
  await assert.rejects(loadWorker({ threads: 1.5 }), { name: 'RangeError', message: 'loadWorker: options.threads must be an integer (got 1.5)' });
  await assert.rejects(loadWorker({ threads: '2' }), { name: 'TypeError' });
  await assert.rejects(loadWorker({ threads: 65 }), { name: 'RangeError', message: 'loadWorker: options.threads must be <= 64 (got 65)' });
});
