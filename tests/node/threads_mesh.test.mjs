// SPDX-License-Identifier: MIT
// MeshMorph.frame on loadWorker({ threads }): split into bands of columns (frameColumns, both
// passes of the warp for just those columns), the same bytes as load()'s frame for every pool
// size, with shared memory and without (as on a page that is not cross-origin isolated); and
// frameColumns itself: any bands make up frame(t), arguments checked.
import assert from 'node:assert/strict';
import { after, test } from 'node:test';
import { loadWorker } from 'inbetween';
import { ib, checkNoLeaks } from './helpers.mjs';

checkNoLeaks();

const W = 131, H = 97;  // 12707 pixels: 3 parts of at least split.js's MIN_ITEMS_PER_PART
const image = (k) => ({ width: W, height: H, data: Uint8ClampedArray.from({ length: 4 * W * H }, (_, i) => ((i * k) ^ (i >> 7)) & 255) });
const A = image(3), B = image(7);
const gridA = ib.morphGrid(W, H, 5, 4);
// Inner points moved: shrinking here, magnifying there.
const gridB = { cols: 5, rows: 4, points: gridA.points.map(([x, y], i) => (i % 5 > 0 && i % 5 < 4 && i > 4 && i < 15 ? [x + ((i * 7) % 11) - 5, y + ((i * 5) % 9) - 4] : [x, y])) };
const moved = { cols: 5, rows: 4, points: gridB.points.map(([x, y], i) => (i === 7 ? [x + 6, y - 3] : [x, y])) };

// Pools made with shared memory (Node's default) and without: canShare() reads
// crossOriginIsolated when the pool is made, as a browser page that is not isolated has it.
const sharedPools = await Promise.all([1, 2, 3].map((threads) => loadWorker({ threads })));
globalThis.crossOriginIsolated = false;
const copyPools = await Promise.all([2, 3].map((threads) => loadWorker({ threads })));
delete globalThis.crossOriginIsolated;
after(() => Promise.all([...sharedPools, ...copyPools].map((w) => w.close())));

// frame(t) put together from bands of columns [cuts[k], cuts[k + 1]), as the pool does.
function frameInBands(m, t, cuts) {
  const frame = new Uint8ClampedArray(4 * W * H);
  for (let k = 0; k + 1 < cuts.length; k++) {
    const c = m.frameColumns(t, cuts[k], cuts[k + 1]);
    assert.deepEqual([c.width, c.height, c.x0, c.data.length], [cuts[k + 1] - cuts[k], H, cuts[k], 4 * c.width * H]);
    for (let y = 0; y < H; y++) frame.set(c.data.subarray(4 * c.width * y, 4 * c.width * (y + 1)), 4 * (W * y + c.x0));
  }
  return frame;
}

test('MeshMorph.frameColumns: any bands make up frame(t); out is filled', () => {
  const m = ib.meshMorph(A, B, gridA, gridB);
  for (const t of [0, 0.4, 1, 1.3]) {
    const expected = m.frame(t).data;
    assert.deepEqual(frameInBands(m, t, [0, W]), expected, `t = ${t}, whole`);
    assert.deepEqual(frameInBands(m, t, [0, 1, 64, 65, W - 1, W]), expected, `t = ${t}, bands`);
  }
  const out = new Uint8ClampedArray(4 * 10 * H);
  const c = m.frameColumns(0.4, 20, 30, out);
  assert.equal(c.data, out);
  const whole = m.frame(0.4).data;
  for (let y = 0; y < H; y++) assert.deepEqual(out.subarray(40 * y, 40 * (y + 1)), whole.subarray(4 * (W * y + 20), 4 * (W * y + 30)));
  m.dispose();
});

test('MeshMorph.frameColumns: arguments are checked, naming the method and argument', () => {
  const m = ib.meshMorph(A, B, gridA, gridB);
  const throws = (f, message, name = 'RangeError') => assert.throws(f, { name, message });
  throws(() => m.frameColumns(0.5, 3, 2), `MeshMorph.frameColumns: columns must satisfy 0 <= x0 < x1 <= width = ${W} (got 3, 2)`);
  throws(() => m.frameColumns(0.5, 4, 4), `MeshMorph.frameColumns: columns must satisfy 0 <= x0 < x1 <= width = ${W} (got 4, 4)`);
  throws(() => m.frameColumns(0.5, -1, 2), `MeshMorph.frameColumns: columns must satisfy 0 <= x0 < x1 <= width = ${W} (got -1, 2)`);
  throws(() => m.frameColumns(0.5, 0, W + 1), `MeshMorph.frameColumns: columns must satisfy 0 <= x0 < x1 <= width = ${W} (got 0, ${W + 1})`);
  throws(() => m.frameColumns(0.5, 0.5, 2), 'MeshMorph.frameColumns: x0 must be an integer (got 0.5)');
  throws(() => m.frameColumns(0.5, 0, '2'), /^MeshMorph\.frameColumns: x1 must be a number/, 'TypeError');
  throws(() => m.frameColumns(Number.NaN, 0, 2), /^MeshMorph\.frameColumns: t must be finite/);
  throws(() => m.frameColumns(1e200, 0, 2), /^MeshMorph\.frameColumns: t must be finite and within \+-1e150/);
  throws(() => m.frameColumns(0.5, 0, 2, new Uint8ClampedArray(7)), `MeshMorph.frameColumns: out holds 7 bytes, needs 4 * (x1 - x0) * height = ${8 * H}`);
  throws(() => m.frameColumns(0.5, 0, 2, new Uint8Array(8 * H)), /^MeshMorph\.frameColumns: out must be a Uint8ClampedArray \(got /, 'TypeError');
  m.dispose();
  throws(() => m.frameColumns(0.5, 0, 1), 'MeshMorph.frameColumns: this MeshMorph has been disposed', 'Error');
});

test('MeshMorph.frame: the same bytes for 1, 2 and 3 workers, with shared memory and without, before and after setGrids', async () => {
  const m = ib.meshMorph(A, B, gridA, gridB);
  const expected = [m.frame(0.37).data, m.frame(1.2).data];
  m.setGrids(gridA, moved);
  const changed = m.frame(0.37).data;
  assert.notDeepEqual(changed, expected[0]);
  const pools = [...sharedPools.map((w, k) => [w, `${k + 1} workers, shared`]), ...copyPools.map((w, k) => [w, `${k + 2} workers, copies`])];
  for (const [w, name] of pools) {
    const r = await w.meshMorph(A, B, gridA, gridB);
    const f = await r.frame(0.37);
    assert.deepEqual([f.width, f.height], [W, H]);
    assert.deepEqual(f.data, expected[0], name);
    // out: filled in place and returned.
    const out = new Uint8ClampedArray(4 * W * H);
    const g = await r.frame(1.2, out);
    assert.deepEqual(g.data, expected[1], `${name}, t = 1.2`);
    await r.setGrids(gridA, moved);  // every copy follows
    assert.deepEqual((await r.frame(0.37)).data, changed, `${name}, after setGrids`);
    await r.setGrids(gridA, gridB);
    // A bad t: load()'s error for the whole call.
    await assert.rejects(r.frame(Number.NaN), (e) => e.constructor === RangeError && /^MeshMorph\.frame: t must be finite/.test(e.message));
    await r.dispose();
  }
  m.dispose();
});
