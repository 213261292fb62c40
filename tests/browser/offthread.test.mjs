// SPDX-License-Identifier: MIT
// tests/browser/offthread.test.mjs: the playground's heavy builds run in workers
// (web/kit/offthread.js): while Shape 3D builds a sphere-map morph, Surface a 256 x 256 terrain
// and its paths, and Morph plays 1024 x 1024 frames on the worker pool, the page
// keeps drawing frames; a newer request overtakes an older one (only the newest build is
// shown). The long tasks (> 50 ms, PerformanceObserver 'longtask') are printed beside the same
// work done on the page's thread.
//
// Needs dist/inbetween.wasm (scripts/build-wasm.sh) and /usr/bin/chromium.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { useBrowser, waitForReadyOrError, settle } from './harness.mjs';

const { url, openPage } = useBrowser();

// Starts counting long tasks and animation frames on the page (window.__watch).
const watch = (page) => page.evaluate(() => {
  const w = { long: [], frames: 0, t0: performance.now(), running: true, logFrom: window.__offThreadLog.length };
  w.observer = new PerformanceObserver((list) => {
    for (const e of list.getEntries()) if (e.startTime >= w.t0) w.long.push([e.startTime, e.duration]);
  });
  w.observer.observe({ type: 'longtask' });
  const tick = () => { w.frames++; if (w.running) requestAnimationFrame(tick); };
  requestAnimationFrame(tick);
  window.__watch = w;
});
// Stops it: { long: [[start, duration], ...] (ms from the start), inFlight: the long tasks
// that began while a worker request was running (kit/offthread.js's log), frames, ms }.
const stop = (page) => page.evaluate(() => {
  const w = window.__watch;
  w.running = false;
  w.observer.disconnect();
  const jobs = window.__offThreadLog.slice(w.logFrom);
  const inFlight = w.long.filter(([s]) => jobs.some((j) => s >= j.start && s < (j.end ?? Infinity)));
  const rel = (list) => list.map(([s, d]) => [Math.round(s - w.t0), Math.round(d)]);
  return { long: rel(w.long), inFlight: rel(inFlight), jobs: jobs.length, frames: w.frames, ms: performance.now() - w.t0 };
});
// The window opens in a task of its own: what ran before it is not counted.
const quiet = (page) => page.evaluate(() => new Promise((r) => setTimeout(r, 150)));

// The same work on the page's thread, in a task of its own: its duration (ms) and whether the
// observer saw it as a long task (the positive control).
const onPageThread = (page, work, arg) => page.evaluate(async ([src, a]) => {
  const { load } = await import('/wasm/js/index.js');
  const ib = await load();
  const seen = [];
  const o = new PerformanceObserver((l) => { for (const e of l.getEntries()) seen.push(e.duration); });
  o.observe({ type: 'longtask' });
  await new Promise((r) => setTimeout(r, 50));
  const ms = await new Promise((r) => setTimeout(() => {
    const t0 = performance.now();
    (0, eval)(src)(ib, a);
    r(performance.now() - t0);
  }, 0));
  await new Promise((r) => setTimeout(r, 100));
  o.disconnect();
  return { ms, long: Math.max(0, ...seen) };
}, [work.toString(), arg]);

// Printed, not asserted: every long task, which began while a worker request was in flight,
// and the same work done on the page's thread. The durations are not compared: the page's
// own tasks meanwhile (putting a result on screen, drawing in software WebGL) can outlast a
// build (a 240 ms draw against a 79 ms sphere-map build at load 17), and timing goals belong
// in the benchmarks. Asserted: the observer sees the page-thread control as a long task
// (when it takes over 60 ms), so the printed lists mean what they say, and the page kept
// running frames.
function check(name, r, page) {
  const longest = Math.max(0, ...r.inFlight.map(([, d]) => d));
  console.log(`${name}: ${r.ms.toFixed(0)} ms, ${r.jobs} worker requests, ${r.frames} frames; long tasks ${JSON.stringify(r.long)}, ` +
    `of them while the worker computed ${JSON.stringify(r.inFlight)} (longest ${longest} ms); the same work on the page's thread ${page.ms.toFixed(0)} ms (long task ${page.long.toFixed(0)} ms)`);
  if (page.ms > 60) assert.ok(page.long > 50, `${name}: the page-thread control shows as a long task`);
  if (r.ms > 300) assert.ok(r.frames >= 3, `${name}: the page kept drawing (${r.frames} frames in ${r.ms.toFixed(0)} ms)`);
}

test('Shape 3D: sphere-map builds in the worker; the newest of several requests is shown', async () => {
  const { page, problems } = await openPage();
  await page.goto(url('web/shape3d.html?a=cube&b=star&m=sphere'));
  await waitForReadyOrError(page, '__shape3dReady');
  await settle(page);
  await quiet(page);
  await watch(page);
  // Three requests in a row: spiky, then character, then the vase as object B.
  for (const b of ['spiky', 'character', 'vase']) await page.selectOption('select[data-key="b"]', b);
  await settle(page);
  const r = await stop(page);
  // On the page's thread each change would build in its own task: the heavier of the builds
  // that ran (cube -> spiky ball; cube -> vase) is the control.
  const build = (ib, b) => {
    const plain = (m) => ({ positions: Float64Array.from(m.positions), triangles: Uint32Array.from(m.triangles) });
    const a = ib.cube({ size: 1.4, subdivisions: 4 });
    const other = b === 'spiky' ? ib.starShape({ radius: 0.55, spikes: 14, spike: 1.0, directions: 2562 }) : ib.vase({ height: 2, segments: 48, stacks: 48 });
    ib.sphereMapInterpolator(plain(a), plain(other), { mapping: 'auto' }).dispose();
    a.dispose?.();
    other.dispose?.();
  };
  const controls = [await onPageThread(page, build, 'spiky'), await onPageThread(page, build, 'vase')];
  const control = controls[0].ms > controls[1].ms ? controls[0] : controls[1];
  check('Shape 3D (cube -> spiky / character / vase, sphere map)', r, control);
  const m = await page.evaluate(() => window.__shape3d.model);
  assert.deepEqual(m.pair, { a: 'cube', b: 'vase', m: 'sphere' }, 'the newest request is on screen');
  assert.equal(m.mappingB, 'relaxation');
  assert.ok(m.buildMs > 0);
  console.log(`Shape 3D: cube -> vase sphere map built in ${m.buildMs.toFixed(0)} ms in the worker; put on screen in ${m.showMs.toFixed(0)} ms`);
  assert.ok((await page.evaluate(() => window.__shape3d.liveInstances())) <= 1, 'overtaken interpolators are disposed');
  assert.deepEqual(problems, []);
  await page.close();
});

test('Surface: a 256 x 256 terrain and its paths computed in the worker', async () => {
  const { page, problems } = await openPage();
  await page.goto(url('web/surface.html'));
  await waitForReadyOrError(page, '__surfaceReady');
  await settle(page);
  await quiet(page);
  await watch(page);
  await page.locator('input[data-key="res"]').fill('256');
  await settle(page);
  const r = await stop(page);
  const control = await onPageThread(page, (ib) => {
    const m = ib.terrain({ size: 10, resolution: 256, seed: 7, height: 2.2, octaves: 4 });
    m.prepare();
    m.vertexNormals();
    m.faceNormals();
    m.dispose();
  });
  check('Surface (resolution 256)', r, control);
  assert.equal(await page.evaluate(() => window.__surface.state.res), 256);
  assert.match(await page.textContent('#view-sub'), /^131,072 triangles/);
  const m = await page.evaluate(() => window.__surface.model);
  assert.equal(m.plane.reason, 'reached');
  assert.deepEqual(problems, []);
  await page.close();
});

test('Morph at 1024 x 1024: frames on the worker pool, frame times shown, the page stays responsive', async () => {
  const { page, problems } = await openPage();
  await page.goto(url('web/morph.html?size=1024'));
  await waitForReadyOrError(page, '__morphReady');
  await settle(page);
  const threads = await page.evaluate(() => window.__morph.threads);
  assert.equal(await page.evaluate(() => document.getElementById('result').width), 1024);
  await page.evaluate(() => window.__morph.setTime(0.3));
  const sub = await page.textContent('#subR');
  assert.match(sub, new RegExp(`^t = 0\\.30 · [\\d.]+ ms · ${threads} threads?$`));
  // t = 0 is image A, t = 1 image B, as at the smaller sizes (the cat's green eye at (0.36, 0.5)).
  await page.evaluate(() => window.__morph.setTime(0));
  const eye = await page.evaluate(() => window.__morph.pixel('result', Math.round(0.36 * 1023), Math.round(0.5 * 1023)));
  assert.ok(eye[1] > eye[0] && eye[1] > 150, `cat eye is green at t = 0: ${eye}`);
  await quiet(page);
  await watch(page);
  await page.click('#play');
  const times = [];
  for (let i = 0; i < 12; i++) {
    await page.waitForTimeout(150);
    times.push(Number(/· ([\d.]+) ms/.exec(await page.textContent('#subR'))[1]));
  }
  await page.click('#play');
  await settle(page);
  const r = await stop(page);
  const control = await onPageThread(page, (ib) => {
    const n = 1024, img = (k) => ({ width: n, height: n, data: new Uint8ClampedArray(4 * n * n).fill(40 * k) });
    const m = ib.featureMorph(img(1), img(2), [[[[300, 500], [440, 500]], [[320, 460], [460, 450]]], [[[580, 500], [690, 500]], [[560, 450], [670, 470]]]]);
    m.frame(0.5);
    m.dispose();
  });
  check(`Morph 1024 x 1024, playing (${threads} threads)`, r, control);
  console.log(`Morph 1024 x 1024 frame times on ${threads} threads (ms): ${times.join(' ')}`);
  assert.ok(times.every((ms) => ms > 0));
  assert.equal(await page.evaluate(() => window.__morph.model.error), '');
  assert.deepEqual(problems, []);
  await page.close();
});
