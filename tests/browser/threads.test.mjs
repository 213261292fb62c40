// SPDX-License-Identifier: MIT
// tests/browser/threads.test.mjs: load({ threads }) in Chromium. On a cross-origin isolated
// page (scripts/serve.mjs with isolated: true sends COOP / COEP) load({ threads: 2 }) runs the
// threaded module, its pthreads in Web Workers, and gives the bytes of load({ threads: 1 });
// on an ordinary page (no isolation: no SharedArrayBuffer) it falls back to the single-thread
// module and says so, threads === 1.
//
// Needs dist/inbetween-threads.wasm (scripts/build-wasm.sh) and /usr/bin/chromium.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startServer } from '../../scripts/serve.mjs';
import { useBrowser } from './harness.mjs';

const { url, openPage } = useBrowser();
let isolatedServer;
before(async () => { isolatedServer = await startServer({ port: 0, isolated: true }); });
after(async () => { await isolatedServer?.close(); });

// Runs in the page: a morph frame, an FFD deform and a Curve.points big enough to be split,
// with 1 and 2 threads (once the pthreads are up), as bytes.
async function compareThreads() {
  const { load } = await import('/wasm/js/index.js');
  const [one, two] = await Promise.all([load({ threads: 1 }), load({ threads: 2 })]);
  const dflt = await load();
  const bytes = (a) => Array.from(new Uint8Array(a.buffer, a.byteOffset, a.byteLength)).join();
  const run = (ib) => {
    const curve = ib.catmullRom([[0, 0], [1, 2], [3, 3], [4, 1]]);
    const us = new Float64Array(200000).map((_, i) => (3 * i) / 199999);
    const points = curve.points(us);
    curve.dispose();
    const lattice = ib.lattice();
    lattice.setControlPoint(1, 1, 1, [0.5, 0.6, 0.4]);
    const vertices = new Float64Array(3 * 50000).map((_, i) => (i % 997) / 997);
    const moved = lattice.deform(vertices);
    lattice.dispose();
    // 3 x 16384 pixels: the core splits a morph frame only from 2 x 16384 on.
    const w = 256, h = 192;
    const image = (seed) => {
      const d = new Uint8ClampedArray(w * h * 4);
      for (let i = 0; i < d.length; i++) d[i] = (i * seed + (i >> 7)) % 251;
      return { width: w, height: h, data: d };
    };
    const morph = ib.featureMorph(image(7), image(13), [[[[10, 10], [80, 20]], [[12, 14], [78, 25]]], [[[20, 60], [70, 70]], [[25, 55], [66, 72]]]]);
    const frame = morph.frame(0.4);
    morph.dispose();
    let error;
    try { ib.catmullRom([[0, 0]]); } catch (e) { error = `${e.constructor.name}: ${e.message}`; }
    return { points: bytes(points), moved: bytes(moved), frame: bytes(frame.data), error };
  };
  // The pthreads start when this thread yields: wait for them, so that the calls split.
  await Promise.all([one.threadsStarted(), two.threadsStarted()]);
  const a = run(one), b = run(two);
  return {
    isolated: globalThis.crossOriginIsolated === true,
    threads: [one.threads, two.threads, dflt.threads],
    hardware: navigator.hardwareConcurrency,
    same: Object.keys(a).filter((k) => a[k] === b[k]),
    error: b.error,
  };
}

test('a cross-origin isolated page: load({ threads: 2 }) runs the threaded module, same bytes as threads: 1', async () => {
  const { page, problems } = await openPage();
  await page.goto(`${isolatedServer.url}web/index.html`);
  const r = await page.evaluate(compareThreads);
  assert.equal(r.isolated, true, 'the page is cross-origin isolated');
  assert.deepEqual(r.threads.slice(0, 2), [1, 2], 'threads: 1 and 2 as asked');
  assert.equal(r.threads[2], Math.min(64, r.hardware), 'the default is the hardware concurrency');
  assert.deepEqual(r.same, ['points', 'moved', 'frame', 'error'], 'the same bytes and errors for 1 and 2 threads');
  assert.match(r.error, /^RangeError: catmullRom/);
  assert.deepEqual(problems, []);
  await page.close();
});

test('an ordinary page (not isolated): load({ threads: 2 }) falls back to the single-thread module, threads === 1', async () => {
  const { page, problems } = await openPage();
  const wasmFetched = [];
  page.on('request', (req) => { if (req.url().endsWith('.wasm')) wasmFetched.push(new URL(req.url()).pathname); });
  await page.goto(url('web/index.html'));
  const r = await page.evaluate(compareThreads);
  assert.equal(r.isolated, false);
  assert.deepEqual(r.threads, [1, 1, 1], 'every load() reports 1 thread');
  assert.deepEqual(r.same, ['points', 'moved', 'frame', 'error']);
  assert.deepEqual([...new Set(wasmFetched)], ['/dist/inbetween.wasm'], 'only the single-thread module is fetched');
  assert.deepEqual(problems, []);
  await page.close();
});
