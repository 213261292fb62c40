// SPDX-License-Identifier: MIT
// loadWorker({ threads }) without shared memory (a page that is not cross-origin isolated):
// the bands of split frames come back in buffers that later calls move to the workers again
// as the bands' `out` (split.js). Checks: the plan of a second call carries the buffers the
// first call's bands came back in; repeated split frames (feature and mesh morphs) keep the
// bytes of load()'s frame; the frames returned earlier and the caller's `out` stay intact
// (never moved to a worker) and `out` holds the joined frame.
import assert from 'node:assert/strict';
import { after, test } from 'node:test';
import { loadWorker } from 'inbetween';
import { SPLITS } from '../../wasm/js/split.js';
import { ib, checkNoLeaks } from './helpers.mjs';

checkNoLeaks();

globalThis.crossOriginIsolated = false;  // canShare() is read when the pool is made
const pool = await loadWorker({ threads: 2 });
delete globalThis.crossOriginIsolated;
after(() => pool.close());

const W = 120, H = 90;  // 10800 pixels: 2 parts of at least split.js's MIN_ITEMS_PER_PART
const image = (k) => ({ width: W, height: H, data: Uint8ClampedArray.from({ length: 4 * W * H }, (_, i) => ((i * k) ^ (i >> 6)) & 255) });
const A = image(3), B = image(7);
const lines = [[[[10, 10], [100, 30]], [[20, 15], [110, 60]]], [[[60, 80], [90, 20]], [[50, 70], [100, 30]]]];

test('split.js: a band that came back is the next plan\'s out for a band of its size, moved to the worker', () => {
  const target = { width: W, height: H };
  for (const [name, bandOf] of [
    ['FeatureMorph.frame', (part) => ({ width: W, height: part.args[2] - part.args[1], data: new Uint8ClampedArray(4 * W * (part.args[2] - part.args[1])) })],
    ['MeshMorph.frame', (part) => ({ x0: part.args[1], width: part.args[2] - part.args[1], height: H, data: new Uint8ClampedArray(4 * (part.args[2] - part.args[1]) * H) })],
  ]) {
    const first = SPLITS[name]([0.5], target, 2, false);
    assert.equal(first.parts.length, 2, name);
    const bands = first.parts.map(bandOf);
    const buffers = bands.map((b) => b.data.buffer);
    const out = new Uint8ClampedArray(4 * W * H);
    assert.equal(first.join(bands).data.length, 4 * W * H);
    const second = SPLITS[name]([0.5, out], target, 2, false);
    for (const [k, part] of second.parts.entries()) {
      const given = part.args[3];
      assert.ok(given instanceof Uint8ClampedArray && buffers.includes(given.buffer), `${name}: part ${k} writes into a returned band's buffer`);
      assert.deepEqual(part.transfer, [given.buffer], `${name}: part ${k} moves its out to the worker`);
      assert.notEqual(given.buffer, out.buffer, `${name}: the caller's out is never moved`);
    }
    assert.notEqual(second.parts[0].args[3].buffer, second.parts[1].args[3].buffer, `${name}: each part has a buffer of its own`);
    assert.equal(second.join(second.parts.map(bandOf)).data, out, `${name}: the joined frame is the caller's out`);
  }
});

test('split frames without shared memory: the same bytes on every call; earlier frames and the caller\'s out stay intact', async () => {
  const local = [ib.featureMorph(A, B, lines), ib.meshMorph(A, B, ib.morphGrid(W, H, 4, 4), ib.morphGrid(W, H, 4, 4))];
  const grid = ib.morphGrid(W, H, 4, 4);
  const bent = { cols: 4, rows: 4, points: grid.points.map(([x, y], i) => (i === 5 || i === 10 ? [x + 7, y - 5] : [x, y])) };
  local[1].setGrids(grid, bent);
  const remote = [await pool.featureMorph(A, B, lines), await pool.meshMorph(A, B, grid, bent)];
  for (const [k, r] of remote.entries()) {
    const name = k === 0 ? 'feature morph' : 'mesh morph';
    const ts = [0.2, 0.7, 0.45, 0.9];
    const expected = ts.map((t) => local[k].frame(t).data);
    assert.notDeepEqual(expected[0], expected[1]);
    const got = [];
    for (const t of ts.slice(0, 2)) got.push((await r.frame(t)).data);  // the second call runs on recycled bands
    const out = new Uint8ClampedArray(4 * W * H);
    const f = await r.frame(ts[2], out);
    assert.equal(f.data, out, `${name}: frame(t, out) returns out`);
    const again = await r.frame(ts[3]);
    assert.equal(out.byteLength, 4 * W * H, `${name}: out is not detached`);
    assert.deepEqual(out, expected[2], `${name}: out holds the frame, after a later call too`);
    assert.deepEqual(again.data, expected[3], `${name}, t = ${ts[3]}`);
    for (const [i, g] of got.entries()) {
      assert.equal(g.byteLength, 4 * W * H, `${name}: the frame at t = ${ts[i]} is not detached`);
      assert.deepEqual(g, expected[i], `${name}, t = ${ts[i]}, after later calls`);
    }
    await r.dispose();
  }
  local.forEach((m) => m.dispose());
});
