// SPDX-License-Identifier: MIT
// tests/browser/worker.test.mjs: loadWorker() in Chromium (a module Worker): results equal
// load()'s on the page, errors keep their class and message, and a heavy build in the worker
// leaves the page's thread free: no long task (> 50 ms, PerformanceObserver 'longtask') while
// it runs, where the same build on the page's thread is one (the observer's positive control).
//
// Needs dist/inbetween.wasm (scripts/build-wasm.sh) and /usr/bin/chromium.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { useBrowser } from './harness.mjs';

const { url, openPage } = useBrowser();

test('loadWorker in a browser: same results and errors as load(), no long task while it builds', async () => {
  const { page, problems } = await openPage();
  await page.goto(url('web/index.html'));
  const r = await page.evaluate(async () => {
    const { load, loadWorker } = await import('/wasm/js/index.js');
    const [ib, w] = await Promise.all([load(), loadWorker()]);
    const P = [[0, 0], [1, 2], [3, 3], [4, 1]];
    const us = new Float64Array([0, 0.7, 1.9, 3]);
    const remote = await w.catmullRom(P), local = ib.catmullRom(P);
    const same = Array.from(await remote.points(us)).join() === Array.from(local.points(us)).join();
    let error;
    try { await w.catmullRom([[0, 0]]); } catch (e) { error = [e.constructor.name, e.message]; }
    let localError;
    try { ib.catmullRom([[0, 0]]); } catch (e) { localError = [e.constructor.name, e.message]; }

    const longTasks = [];
    let t0 = performance.now();
    const observer = new PerformanceObserver((list) => { for (const e of list.getEntries()) if (e.startTime >= t0) longTasks.push([Math.round(e.startTime - t0), Math.round(e.duration)]); });
    observer.observe({ type: 'longtask' });
    const settle = () => new Promise((res) => setTimeout(res, 100));
    // The window opens in a task of its own: what ran before it (the set-up above) is not counted.
    await settle();
    longTasks.length = 0;
    t0 = performance.now();
    // In the worker: the page keeps running frames meanwhile.
    let frames = 0, running = true;
    const tick = () => { frames++; if (running) requestAnimationFrame(tick); };
    requestAnimationFrame(tick);
    const mesh = await w.terrain({ resolution: 512 });
    const workerMs = performance.now() - t0;
    running = false;
    await settle();
    const duringWorker = longTasks.splice(0);
    // The same build on the page's thread: one long task (the observer works).
    t0 = performance.now();
    await settle();  // the build runs in a task that starts inside the window
    const t1 = performance.now();
    const localMesh = ib.terrain({ resolution: 512 });
    const pageMs = performance.now() - t1;
    await settle();
    const duringPage = longTasks.splice(0);
    observer.disconnect();
    const sameMesh = mesh.vertexCount === localMesh.vertexCount
      && mesh.positions.every((v, i) => v === localMesh.positions[i]);
    localMesh.dispose();
    await mesh.dispose();
    local.dispose();
    await remote.dispose();
    const live = await w.liveInstances();
    w.close();
    return { same, error, localError, workerMs, pageMs, frames, duringWorker, duringPage, sameMesh, live };
  });
  assert.ok(r.same, 'curve points equal load()\'s');
  assert.deepEqual(r.error, r.localError);
  assert.equal(r.error[0], 'RangeError');
  assert.ok(r.sameMesh, 'the worker\'s terrain equals the page\'s');
  assert.equal(r.live, 0);
  // The comparison needs a build long enough to be a long task (> 50 ms) on the page's thread;
  // a machine fast enough to build it in less has nothing to show (the timings are printed).
  // Loaded machines stretch unrelated tasks too, so the worker's side is held to half the
  // page-thread build rather than to the bare 50 ms threshold.
  const longest = Math.max(0, ...r.duringWorker.map(([, d]) => d));
  console.log(`terrain 512: page thread ${r.pageMs.toFixed(0)} ms, worker ${r.workerMs.toFixed(0)} ms (longest page task ${longest.toFixed(0)} ms, ${r.frames} frames)`);
  if (r.pageMs > 60) {
    assert.ok(r.duringPage.some(([, d]) => d > 50), `the page-thread build (${r.pageMs.toFixed(0)} ms) shows as a long task: ${JSON.stringify(r.duringPage)}`);
    assert.ok(longest < r.pageMs / 2, `no task near the build's length while the worker builds (${JSON.stringify(r.duringWorker)})`);
  }
  if (r.workerMs > 100) assert.ok(r.frames >= 2, `the page kept drawing while the worker built (${r.frames} frames in ${r.workerMs.toFixed(0)} ms)`);
  assert.deepEqual(problems, []);
});
