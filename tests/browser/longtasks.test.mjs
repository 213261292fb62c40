// SPDX-License-Identifier: MIT
// tests/browser/longtasks.test.mjs: no main-thread task over 50 ms on any playground page
// while its heaviest build or interaction runs (tests/browser/scenarios.mjs: Shape 3D's
// sphere maps and Surface's 256 x 256 terrain built in the worker, the 3D pages playing and
// orbiting, the 2D pages' sliders swept).
//
// Two measures of the same tasks (tests/browser/longtasks.mjs):
// - a PerformanceObserver for 'longtask' and 'long-animation-frame' entries: wall-clock
//   durations, and the script entry points of each long frame (printed);
// - Chromium's trace of the page's main thread: each task's wall time and its thread (CPU)
//   time, and what ran in it (asserted: no task of the page computes for over 50 ms).
// Why CPU time is asserted: on this machine the wall time of a task is mostly other
// processes' (2 cores, load averages of 5-15 while other builds run: a 20 ms frame takes
// 140 ms), and the page's thread waits, at each frame's commit, for Chromium's software
// compositor to read back the WebGL canvases, which waits until SwiftShader has drawn them
// in the GPU process (docs/workers.md: what a GPU changes). Neither is a computation of the
// page. Both are printed.
// The control: Surface's terrain build done on the page's thread is caught. A page with a task
// over the limit is measured once more and the second run decides (see below).
//
// Needs dist/inbetween.wasm (scripts/build-wasm.sh) and /usr/bin/chromium.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { loadavg } from 'node:os';
import { useBrowser, waitForReadyOrError, settle } from './harness.mjs';
import { WATCH, mark, entries, describe, startTrace, tasksOf, describeCpu } from './longtasks.mjs';
import { SCENARIOS } from './scenarios.mjs';

const LIMIT = 50;  // ms: the Long Tasks API's bound, past which input waits noticeably
const { url, openPage } = useBrowser();

// Opens the page, runs work(page) while watching: { got (observer entries), tasks (trace),
// load (1-minute load average at the start), problems }.
async function watched(path, ready, work) {
  const { page, problems } = await openPage();
  await page.addInitScript(WATCH);
  await page.goto(url(path));
  await waitForReadyOrError(page, ready);
  await settle(page);
  await page.waitForTimeout(200);
  const stop = await startTrace(page);
  const t0 = await mark(page);
  const load = loadavg()[0];
  const value = await work(page);
  const got = await entries(page, t0);
  const tasks = tasksOf(await stop(), url(''));
  await page.close();
  assert.equal(got.error, undefined, 'the observers started');
  assert.ok(tasks.length > 0, 'the trace has the page\'s tasks');
  return { got, tasks, load, problems, value };
}

const over = (tasks) => tasks.filter((t) => t.cpu > LIMIT).map((t) => `${Math.round(t.cpu)} ms CPU: ${t.what.join(', ')}`);

for (const s of SCENARIOS.filter((x) => x.test !== false)) {
  test(`${s.name} [${s.what}]: no task computes over ${LIMIT} ms`, async () => {
    let r = await watched(s.path, s.ready, s.run);
    console.log(`${describe(s.name, r.got)}; load ${r.load.toFixed(1)}`);
    console.log(`  ${s.name} (trace): ${describeCpu(r.tasks, LIMIT)}`);
    if (over(r.tasks).length) {
      // Once in a few runs a page's frame computes for ~100 ms where it takes 10-25 (seen on
      // Speed and Deform 3D, in the frame callback, without a GC); work moved back to the
      // page's thread is over the limit every time, so the second run decides.
      console.log(`  ${s.name}: ${JSON.stringify(over(r.tasks))}; once more`);
      r = await watched(s.path, s.ready, s.run);
      console.log(`  ${s.name} (trace, second run): ${describeCpu(r.tasks, LIMIT)}`);
    }
    assert.deepEqual(over(r.tasks), [], `${s.name}: tasks of over ${LIMIT} ms CPU`);
    assert.deepEqual(r.problems, []);
  });
}

// Surface's heaviest build, done on its page's thread in one task instead of the worker.
test('control: a 256 x 256 terrain built on the page\'s thread is caught', async () => {
  const r = await watched('web/surface.html', '__surfaceReady', (page) => page.evaluate(async () => {
    const { load } = await import('/wasm/js/index.js');
    const ib = await load();
    const ms = await new Promise((resolve) => setTimeout(() => {
      const t = performance.now();
      const m = ib.terrain({ size: 10, resolution: 256, seed: 7, height: 2.2, octaves: 4 });
      m.prepare();
      m.vertexNormals();
      m.faceNormals();
      m.dispose();
      resolve(performance.now() - t);
    }, 0));
    await new Promise((resolve) => setTimeout(resolve, 200));
    return ms;
  }));
  console.log(`control: the terrain on the page's thread, ${r.value.toFixed(0)} ms; ${describeCpu(r.tasks, LIMIT)}`);
  const caught = r.tasks.filter((t) => t.cpu > LIMIT && t.what.some((w) => w.startsWith('timer')));
  assert.equal(caught.length, 1, `the build's task is caught: ${JSON.stringify(over(r.tasks))}`);
  assert.ok(r.got.tasks.some(([, d]) => d > LIMIT), 'the PerformanceObserver saw it as a long task too');
});
