// SPDX-License-Identifier: MIT
// tests/browser/smoothing.test.mjs: the Smoothing page in headless Chromium (playwright-core).
//
// Checks: no console or page errors; the stage, step view and kernel plot draw; each method
// and kernel changes the picture; drawing a path with the mouse replaces the data and is
// smoothed; painting a 1D signal; the step view picks a sample (mouse and touch); Fig. 72's
// weights through the URL state; URL round trip; a garbage URL falls back to the defaults;
// too few points shows the library's message; Reset; no leaks.
//
// Needs dist/inbetween.mjs with the smoothing API and /usr/bin/chromium.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { useBrowser, waitForReadyOrError, settle, canvasPixels, inkedShare, statusText, assertSwipeScrolls, touchScreen } from './harness.mjs';

const { url, openPage } = useBrowser();

async function goto(page, search = '') {
  await page.goto(url(`web/smoothing.html${search}`));
  await waitForReadyOrError(page, '__smoothingReady');
  await settle(page);
}
const st = (page) => page.evaluate(() => window.__smoothing.state);
const model = (page) => page.evaluate(() => window.__smoothing.model);

// Page coordinates of a point given in CSS pixels inside a canvas.
async function pagePoint(page, id, [x, y]) {
  const box = await page.locator(`#${id}`).boundingBox();
  return [box.x + x, box.y + y];
}

test('draws; methods and kernels change the picture; weights sum to 1', async () => {
  const { page, problems } = await openPage();
  await goto(page);
  for (const id of ['stage', 'steps', 'kernel']) assert.ok((await inkedShare(page, id)) > 0.01, `${id} drawn`);
  const m0 = await model(page);
  assert.equal(m0.method, 'convolve');
  assert.equal(m0.smoothed.length, 2 * m0.n);
  close(m0.weights.weights.reduce((a, b) => a + b, 0), 1, 1e-12, 'weights sum');
  const seen = new Set();
  for (const m of ['linear', 'cubic', 'convolve']) {
    await page.selectOption('select[data-key="m"]', m);
    await settle(page);
    assert.equal((await st(page)).m, m);
    assert.equal(await statusText(page), '');
    seen.add(await canvasPixels(page, 'stage'));
  }
  assert.equal(seen.size, 3, 'each method smooths differently');
  const kernels = new Set();
  for (const k of ['box', 'tent', 'gaussian']) {
    await page.selectOption('select[data-key="k"]', k);
    await settle(page);
    kernels.add(await canvasPixels(page, 'kernel'));
  }
  assert.equal(kernels.size, 3, 'each kernel has its own shape');
  assert.deepEqual(problems, []);
  await page.close();
});

test("Fig. 72 through the URL: the tent of width 1 gives 1/8, 3/4, 1/8; bad input shows the library's message", async () => {
  const { page, problems } = await openPage();
  await goto(page, '?d=signal&s=0;0;0;0;0;0;80;0;0;0;0;0;0&k=tent&w=1&i=6');
  const m = await model(page);
  assert.equal(m.dim, 1);
  assert.deepEqual(m.weights.indices, [5, 6, 7]);
  close(m.weights.weights, [1 / 8, 3 / 4, 1 / 8], 1e-15, 'Fig. 72');
  close(m.smoothed.slice(5, 8), [10, 60, 10], 1e-12, 'smoothed spike');
  // too few points for the cubic method: the core's message, in the status line
  await goto(page, '?m=cubic&p=10,10;50,10;50,50;10,50');
  assert.match(await statusText(page), /^error: smoothCubic: points needs at least 5 points \(got 4\)$/);
  assert.equal((await model(page)).smoothed, null);
  // garbage falls back to the defaults; w=-3 is clamped to the slider's start
  await goto(page, '?m=nope&w=-3&k=1&p=abc&it=2.5');
  const s = await st(page);
  assert.equal(s.m, 'convolve');
  assert.equal(s.w, 0.1);
  assert.equal(s.k, 'gaussian');
  assert.equal(s.it, 1);
  assert.ok(s.p.length > 10);
  assert.equal(await statusText(page), '');
  assert.deepEqual(problems, []);
  await page.close();
});

test('draw a path with the mouse; URL round trip; paint a signal; pick a sample by mouse and touch; Reset', async () => {
  const { page, problems } = await openPage();
  await goto(page);
  const live0 = await page.evaluate(() => window.__smoothing.liveInstances());
  // a zigzag stroke across the stage
  const pts = [];
  for (let i = 0; i <= 40; i++) pts.push([20 + 3 * i, 50 + (i % 2 ? 6 : -6)]);
  const box = await page.locator('#stage').boundingBox();
  const screen = (await page.evaluate((ps) => ps.map((q) => window.__smoothing.toScreen(q)), pts))
    .map(([x, y]) => [box.x + x, box.y + y]);
  await page.mouse.move(...screen[0]);
  await page.mouse.down();
  for (const p of screen.slice(1)) await page.mouse.move(...p);
  await page.mouse.up();
  await settle(page);
  const s = await st(page);
  assert.ok(s.p.length >= 30, `the stroke made the path (${s.p.length} points)`);
  assert.ok(Math.abs(s.p[0][0] - 20) < 1 && Math.abs(s.p[0][1] - 44) < 1, `starts where the stroke did: ${s.p[0]}`);
  const m = await model(page);
  assert.equal(m.n, s.p.length);
  // smoothing flattens the zigzag: the smoothed y stays nearer 50 than the data
  const spread = (ys) => Math.max(...ys.map((y) => Math.abs(y - 50)));
  const ys = s.p.slice(5, -5).map((p) => p[1]);
  const sys = m.smoothed.filter((_, q) => q % 2 === 1).slice(5, -5);
  assert.ok(spread(sys) < 0.5 * spread(ys), `smoothed ${spread(sys)} vs data ${spread(ys)}`);
  // URL round trip
  await page.evaluate(() => window.__smoothing.flushUrl());
  const search = await page.evaluate(() => location.search);
  assert.match(search, /[?&]p=/);
  await goto(page, search);
  assert.deepEqual((await st(page)).p, s.p);

  // pick a sample in the step view with the mouse
  const [x5, y5] = await pagePoint(page, 'steps', await page.evaluate(() => window.__smoothing.stepScreen(5)));
  await page.mouse.click(x5, y5);
  await settle(page);
  assert.equal((await model(page)).sel, 5);
  // and with a finger (touch pointer events)
  const [x9, y9] = await page.evaluate(() => window.__smoothing.stepScreen(9));
  await page.evaluate(([x, y]) => {
    const c = document.getElementById('steps');
    const r = c.getBoundingClientRect();
    const ev = (type, cx) => c.dispatchEvent(new PointerEvent(type, {
      bubbles: true, pointerId: 11, pointerType: 'touch', isPrimary: true, button: 0,
      clientX: r.left + cx, clientY: r.top + y,
    }));
    ev('pointerdown', x - 30);
    ev('pointermove', x - 10);
    ev('pointermove', x);
    ev('pointerup', x);
  }, [x9, y9]);
  await settle(page);
  assert.equal((await model(page)).sel, 9);

  // paint a 1D signal
  await goto(page, '?d=signal');
  const before = (await st(page)).s.map((r) => r[0]);
  const [a0, b0] = await pagePoint(page, 'stage', await page.evaluate(() => window.__smoothing.toScreen([10, 90])));
  const [a1, b1] = await pagePoint(page, 'stage', await page.evaluate(() => window.__smoothing.toScreen([20, 90])));
  await page.mouse.move(a0, b0);
  await page.mouse.down();
  await page.mouse.move(a1, b1, { steps: 5 });
  await page.mouse.up();
  await settle(page);
  const after = (await st(page)).s.map((r) => r[0]);
  for (let j = 10; j <= 20; j++) assert.ok(Math.abs(after[j] - 90) < 1.5, `painted sample ${j}: ${after[j]}`);
  assert.equal(after[30], before[30]);

  // Reset
  await page.click('#reset');
  await settle(page);
  const r = await st(page);
  assert.equal(r.d, 'path');
  assert.equal(r.m, 'convolve');
  assert.equal(await page.evaluate(() => location.search), '');
  assert.equal(await page.evaluate(() => window.__smoothing.liveInstances()), live0);
  assert.deepEqual(problems, []);
  await page.close();
});

function close(actual, expected, tol, what) {
  const a = typeof actual === 'number' ? [actual] : actual;
  const e = typeof expected === 'number' ? [expected] : expected;
  assert.equal(a.length, e.length, what);
  for (let i = 0; i < a.length; i++) assert.ok(Math.abs(a[i] - e[i]) <= tol, `${what}[${i}]: ${a[i]} vs ${e[i]}`);
}

test('phone: a swipe over the canvas scrolls and keeps the data; Draw lets a finger draw; Undo takes the stroke back', async () => {
  const { page, problems } = await openPage();
  await page.setViewportSize({ width: 390, height: 844 });
  await goto(page);
  const touch = await touchScreen(page);
  const s0 = await st(page);
  const box = await page.locator('#stage').boundingBox();
  // The phone's sticky stage scrolls inside its 62vh first (then the page): both count.
  await assertSwipeScrolls(page, touch, [box.x + box.width / 2, box.y + box.height * 0.8], () => st(page));
  // With Draw on, the same finger draws a new path.
  await page.evaluate(() => window.scrollTo(0, 0));
  await settle(page);
  await page.click('#draw-lock');
  assert.equal(await page.getAttribute('#draw-lock', 'aria-pressed'), 'true');
  const b2 = await page.locator('#stage').boundingBox();
  await touch(Array.from({ length: 12 }, (_, k) => [b2.x + 30 + 20 * k, b2.y + 40 + 6 * k]));
  await settle(page);
  const s1 = await st(page);
  assert.ok(s1.p.length >= 5 && s1.p.length < s0.p.length, `a new path of ${s1.p.length} points`);
  // One Undo takes the whole stroke back; Redo brings it again.
  await page.click('button.undo');
  await settle(page);
  assert.deepEqual((await st(page)).p, s0.p);
  await page.click('button.redo');
  await settle(page);
  assert.deepEqual((await st(page)).p, s1.p);
  assert.deepEqual(problems, []);
  await page.close();
});

test('the step view is drawn the canvas way up: a point lower on the canvas is lower in the plot', async () => {
  const { page, problems } = await openPage();
  // Two points: the second 40 units further down the canvas (larger y).
  await goto(page, '?p=20,20;60,20;100,60;140,60&m=linear&it=0&c=y&i=0');
  const y = await page.evaluate(() => {
    const a = window.__smoothing.stepPoint(0);
    const b = window.__smoothing.stepPoint(3);
    return [a[1], b[1]];
  });
  assert.ok(y[1] > y[0] + 20, `sample 3 (y = 60) drawn below sample 0 (y = 20): ${y}`);
  assert.deepEqual(problems, []);
  await page.close();
});
