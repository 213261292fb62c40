// SPDX-License-Identifier: MIT
// tests/browser/offthread.test.mjs: the playground's heavy builds run in workers
// (web/kit/offthread.js): while Shape 3D builds a sphere-map morph, Surface a 256 x 256 terrain
// and its paths, Shapes resamples three keys to 50 000 vertices each and associates them, and
// Morph plays 1024 x 1024 frames on the worker pool, the page keeps drawing frames; a newer
// request overtakes an older one (only the newest build is shown). The long tasks (> 50 ms,
// PerformanceObserver 'longtask') are printed beside the same work done on the page's thread;
// for Shapes (2D drawing only) no task of the page may compute over 50 ms while the build runs
// (CPU time, Chromium's trace), and the page-thread build gives the same numbers.
//
// Needs dist/inbetween.wasm (scripts/build-wasm.sh) and /usr/bin/chromium.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { availableParallelism, loadavg } from 'node:os';
import { useBrowser, waitForReadyOrError, settle } from './harness.mjs';
import { startTrace, tasksOf, describeCpu } from './longtasks.mjs';

const { url, openPage } = useBrowser();

// Long animation frames (PerformanceObserver 'long-animation-frame') as [start, duration,
// script, name]: script is the longest script the frame ran (one callback, event handler or
// promise continuation of the page's code, its own duration), name its invoker and function:
// what a long task was made of.
const frameEntry = (e) => {
  const top = (e.scripts ?? []).reduce((a, x) => (!a || x.duration > a.duration ? x : a), null);
  return [e.startTime, e.duration, top ? top.duration : 0, top ? `${top.invoker} ${top.sourceFunctionName}`.trim() : ''];
};

// Starts counting long tasks, long animation frames and animation frames on the page
// (window.__watch).
const watch = (page) => page.evaluate((entrySrc) => {
  const entry = (0, eval)(entrySrc);
  const w = { long: [], loaf: [], frames: 0, t0: performance.now(), running: true, logFrom: window.__offThreadLog.length };
  w.observer = new PerformanceObserver((list) => {
    for (const e of list.getEntries()) if (e.startTime >= w.t0) w.long.push([e.startTime, e.duration]);
  });
  w.observer.observe({ type: 'longtask' });
  w.frameObserver = new PerformanceObserver((list) => {
    for (const e of list.getEntries()) if (e.startTime >= w.t0) w.loaf.push(entry(e));
  });
  w.frameObserver.observe({ type: 'long-animation-frame' });
  const tick = () => { w.frames++; if (w.running) requestAnimationFrame(tick); };
  requestAnimationFrame(tick);
  window.__watch = w;
}, frameEntry.toString());
// Stops it: { long: [[start, duration], ...] (ms from the start), inFlight: the long tasks
// that began while a worker request was running (kit/offthread.js's log), loaf / loafInFlight:
// the long animation frames ([start, duration, longest script]), frames, ms }.
const stop = (page) => page.evaluate(() => {
  const w = window.__watch;
  w.running = false;
  w.observer.disconnect();
  w.frameObserver.disconnect();
  const jobs = window.__offThreadLog.slice(w.logFrom);
  const during = (list) => list.filter(([s]) => jobs.some((j) => s >= j.start && s < (j.end ?? Infinity)));
  const rel = (list) => list.map(([s, ...rest]) => [Math.round(s - w.t0), ...rest.map((x) => (typeof x === 'number' ? Math.round(x) : x))]);
  return {
    long: rel(w.long), inFlight: rel(during(w.long)), loaf: rel(w.loaf), loafInFlight: rel(during(w.loaf)),
    jobs: jobs.length, frames: w.frames, ms: performance.now() - w.t0,
  };
});
// The window opens in a task of its own: what ran before it is not counted.
const quiet = (page) => page.evaluate(() => new Promise((r) => setTimeout(r, 150)));

// The same work on the page's thread, in a task of its own: its duration (ms), the longest
// long task the observer saw and the longest script of a long animation frame (the positive
// controls), and what work returned (value).
const onPageThread = (page, work, arg) => page.evaluate(async ([src, a, entrySrc]) => {
  const { load } = await import('/wasm/js/index.js');
  const ib = await load();
  const entry = (0, eval)(entrySrc);
  const seen = [], frames = [];
  const o = new PerformanceObserver((l) => { for (const e of l.getEntries()) seen.push(e.duration); });
  o.observe({ type: 'longtask' });
  const f = new PerformanceObserver((l) => { for (const e of l.getEntries()) frames.push(entry(e)[2]); });
  f.observe({ type: 'long-animation-frame' });
  await new Promise((r) => setTimeout(r, 50));
  let value;
  const ms = await new Promise((r) => setTimeout(() => {
    const t0 = performance.now();
    value = (0, eval)(src)(ib, a);
    r(performance.now() - t0);
  }, 0));
  await new Promise((r) => setTimeout(r, 100));
  o.disconnect();
  f.disconnect();
  return { ms, long: Math.max(0, ...seen), script: Math.max(0, ...frames), value };
}, [work.toString(), arg, frameEntry.toString()]);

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
  // The worker's steps (web/shape3d.js buildInWorker): both meshes, the interpolator, its
  // triangles, merged mesh and sphere maps (the objects' traits were found at load).
  const build = (ib, b) => {
    const plain = (m) => ({ positions: Float64Array.from(m.positions), triangles: Uint32Array.from(m.triangles) });
    const a = ib.cube({ size: 1.4, subdivisions: 4 });
    const other = b === 'spiky' ? ib.starShape({ radius: 0.55, spikes: 14, spike: 1.0, directions: 2562 }) : ib.vase({ height: 2, segments: 48, stacks: 48 });
    const interp = ib.sphereMapInterpolator(plain(a), plain(other), { mapping: 'auto' });
    interp.triangles();
    interp.merged();
    interp.sphereMaps();
    interp.dispose();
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

test('Shapes with many points: three keys resampled to 50 000 vertices in the worker; progress, the newest request wins, dragging stays live', async () => {
  const loadAtStart = loadavg()[0];
  const { page, problems } = await openPage();
  await page.goto(url('web/shapes.html?pre=egg'));
  await waitForReadyOrError(page, '__shapesReady');
  await settle(page);
  const first = (await page.evaluate(() => window.__shapes.builds)).length;
  await quiet(page);
  const stopTrace = await startTrace(page);
  await watch(page);
  // Two requests in a row: 20 000 vertices per key, then 50 000 (the first is overtaken).
  await page.selectOption('select[data-key="vk"]', '20000');
  await page.selectOption('select[data-key="vk"]', '50000');
  // The status line counts the steps and seconds of the running build.
  const shownProgress = await page.waitForFunction(() => {
    const text = document.querySelector('#status .status-text')?.textContent ?? '';
    return /^Building the in-between in a worker … (\d+ of \d+ · )?\d+\.\d s$/.test(text) && text;
  }, null, { timeout: 10000, polling: 20 }).then((h) => h.jsonValue());
  // Drag vertex 2 of key 1 while the build runs: every move is a newer request, and the handle
  // follows the pointer at once (the last good in-between stays drawn).
  const box = await page.locator('#stage').boundingBox();
  const [vx, vy] = await page.evaluate(() => window.__shapes.vertexScreen(0, 2));
  const [x, y] = [box.x + vx, box.y + vy];
  const before = (await page.evaluate(() => window.__shapes.state)).k0[2];
  await page.mouse.move(x, y);
  await page.mouse.down();
  for (let k = 1; k <= 6; k++) await page.mouse.move(x + 4 * k, y + 2 * k);
  const during = await page.evaluate(() => ({ busy: window.__offThreadBusy, k0: window.__shapes.state.k0[2] }));
  await page.mouse.up();
  await page.mouse.move(2, 2);
  await page.keyboard.press('Escape');
  await settle(page);
  const r = await stop(page);
  const tasks = tasksOf(await stopTrace(), url(''));
  assert.ok(during.busy, 'the drag happened while a build ran');
  assert.ok(during.k0[0] > before[0] + 3, `the dragged vertex moved at once: ${during.k0} from ${before}`);

  // The builds since the first change: the 20 000 one, overtaken, was either replaced while
  // it waited (never started: no entry) or stopped between its steps, never shown; so was
  // every build a drag move overtook; the newest (50 000, with the vertex where the drag left
  // it) is on screen. (The first 50 000 build may finish before the drag.)
  const builds = (await page.evaluate(() => window.__shapes.builds)).slice(first);
  const overtaken = builds.filter((b) => b.vk === 20000);
  assert.ok(overtaken.length <= 1 && builds.findIndex((b) => b.vk === 20000) <= 0, JSON.stringify(builds));
  assert.ok(overtaken.every((b) => b.outcome === 'stopped'), `the overtaken build stopped: ${JSON.stringify(overtaken)}`);
  assert.ok(builds.every((b) => b.outcome !== 'stopped' || b.done < b.steps), JSON.stringify(builds));
  assert.ok(builds.filter((b) => b.vk !== 20000).every((b) => b.vk === 50000), JSON.stringify(builds));
  assert.equal(builds.at(-1).outcome, 'shown');
  assert.ok(builds.every((b) => b.outcome !== 'running' && b.outcome !== 'failed'), JSON.stringify(builds));
  const st = await page.evaluate(() => window.__shapes.state);
  const m = await page.evaluate(() => window.__shapes.model);
  assert.equal(m.resampled, 50000);
  assert.equal(m.vertexCount, 50000, 'equal counts: one to one');
  assert.deepEqual(m.counts, [20, 14, 30]);
  assert.ok(st.k0[2][0] > before[0] + 3);
  assert.ok(await page.evaluate(() => window.__shapes.liveInstances()) <= 1, 'overtaken interpolators are disposed');

  // The same build on the page's thread: a long task (the control), and the same numbers.
  const build = (ib, { keys, n, opts, t }) => {
    const resample = (p) => {
      const outline = ib.bspline(p, { degree: 1, closed: true });
      const table = outline.arcLength();
      const even = table.spacedPoints(n + 1).slice(0, 2 * n);
      table.dispose();
      outline.dispose();
      return even;
    };
    const si = ib.shapeInterpolator(keys.map(resample), opts);
    si.correspondence();
    si.setPins([]);
    const frame = Array.from(si.at(t));
    si.dispose();
    return frame;
  };
  const opts = { closed: st.cl, spline: st.sp, association: st.as, rotate: st.rot, reverse: st.rev, pinRadius: st.pr };
  const stopControlTrace = await startTrace(page);
  const control = await onPageThread(page, build, { keys: [st.k0, st.k1, st.k2], n: 50000, opts, t: st.t });
  const controlTasks = tasksOf(await stopControlTrace(), url(''));
  assert.deepEqual(control.value, await page.evaluate(() => window.__shapes.inBetween()), 'the worker build equals the page-thread build');
  const longest = Math.max(0, ...r.inFlight.map(([, d]) => d));
  const script = Math.max(0, ...r.loafInFlight.map(([, , sc]) => sc));
  console.log(`Shapes (3 keys x 50 000 vertices): progress "${shownProgress}"; builds ${JSON.stringify(builds.map((b) => [b.vk, b.outcome, b.done, b.steps, Math.round(b.ms ?? 0)]))}; ` +
    `${r.frames} frames in ${r.ms.toFixed(0)} ms (${(1000 * r.frames / r.ms).toFixed(1)} per s); long tasks ${JSON.stringify(r.long)}, while the worker computed ${JSON.stringify(r.inFlight)} (longest ${longest} ms); ` +
    `long animation frames [start, ms, longest script] while it computed ${JSON.stringify(r.loafInFlight)} (longest script ${script} ms); ` +
    `the same build on the page's thread ${control.ms.toFixed(0)} ms (long task ${control.long.toFixed(0)} ms, script ${control.script.toFixed(0)} ms); load average ${loadavg()[0].toFixed(1)}`);
  console.log(`Shapes (trace) while the worker built: ${describeCpu(tasks, 50)}; the page-thread build: ${describeCpu(controlTasks, 50)}`);
  // The bound, at any load: no task of the page's thread computes for over 50 ms (its CPU
  // time in Chromium's trace, tests/browser/longtasks.mjs) while the worker builds; the
  // page-thread build's task does. Wall-clock durations are printed, not asserted: they
  // stretch with the machine's load (at load 12 on 2 cores a 20 ms script takes ~90 ms), and
  // a frame can outlast 50 ms with no script in it (the tab waiting for a core), which no
  // build caused. The observers must see the page-thread build (the control).
  const overCpu = tasks.filter((t) => t.cpu > 50).map((t) => `${Math.round(t.cpu)} ms CPU: ${t.what.join(', ')}`);
  assert.deepEqual(overCpu, [], 'no task of the page computes over 50 ms while the worker builds');
  assert.ok(controlTasks.some((t) => t.cpu > 50 && t.what.some((w) => w.startsWith('timer'))), 'the page-thread build is a task of over 50 ms CPU');
  assert.ok(control.long > 50 && control.script > 50, `the page-thread build is seen as a long task (${control.ms.toFixed(0)} ms)`);
  console.log(`Shapes: the page's longest script while the worker built ${script} ms (the page-thread build's ${control.script.toFixed(0)} ms), ` +
    `load average ${Math.max(loadAtStart, loadavg()[0]).toFixed(1)} on ${availableParallelism()} cores`);
  assert.ok(r.frames >= 3, `the page kept drawing: ${r.frames} frames in ${r.ms.toFixed(0)} ms`);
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
