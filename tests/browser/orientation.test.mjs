// SPDX-License-Identifier: MIT
// tests/browser/orientation.test.mjs: the Orientation page in headless Chromium (playwright-core).
//
// Checks: no console or page errors; a WebGL2 context; the views render more than the
// background; the four methods are present and the angular-speed plot has data (finite,
// positive, piecewise constant for slerp); a trackball drag and a slider change the key and
// the picture; Play moves the objects; negating a key without closer() sends piecewise slerp
// the long way (negative dot shown); URL round trip; a garbage URL falls back; no leaks;
// undo / redo of key edits (slider, trackball, Add key) by Ctrl+Z, Ctrl+Y and the buttons.
//
// Needs dist/inbetween.mjs with the quaternion API and /usr/bin/chromium. Set
// INBETWEEN_SERVE_ROOT to serve another folder (holding web/, wasm/js/, dist/, node_modules/three).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { useBrowser, waitForReady, waitForReadyOrError, settle, canvasPixels, inkedShare, assertLabelsClear, assertIdle } from './harness.mjs';

const { url, openPage } = useBrowser();

async function goto(page, search = '') {
  await page.goto(url(`web/orientation.html${search}`));
  await waitForReadyOrError(page, '__orientationReady');
  await settle(page);
}

const pixels = (page) => canvasPixels(page, 'views');
const inked = (page) => inkedShare(page, 'views');
const st = (page) => page.evaluate(() => window.__orientation.state);

test('renders four methods with WebGL2; angular speed has data; no errors', async () => {
  const { page, problems } = await openPage();
  await goto(page);
  assert.equal(await page.evaluate(() => window.__orientation.webgl2()), true);
  const ink = await inked(page);
  assert.ok(ink > 0.03, `non-background pixels: ${ink}`);
  assert.equal(await page.locator('#view-labels [data-method]').count(), 4);
  const model = await page.evaluate(() => window.__orientation.model);
  assert.deepEqual(model.methods, ['euler', 'slerp', 'bezier', 'squad']);
  for (const m of model.methods) {
    const ys = model.speed[m];
    assert.ok(ys.length > 10 && ys.every(Number.isFinite), `${m}: speed samples`);
    assert.ok(Math.max(...ys) > 0.1, `${m}: speed > 0`);
  }
  // Piecewise slerp: constant angular speed within each segment.
  const s = model.speed.slerp;
  assert.ok(Math.abs(s[2] - s[40]) < 1e-6 * Math.max(1, s[2]), `slerp speed constant in a segment: ${s[2]} vs ${s[40]}`);
  assert.equal(model.dots.length, model.segs);
  assert.deepEqual(problems, []);
  await page.close();
});

test('trackball drag, sliders, play, q/-q flip, URL round trip, no leaks', async () => {
  const { page, problems } = await openPage();
  await goto(page);
  const live0 = await page.evaluate(() => window.__orientation.liveInstances());
  const s0 = await st(page);
  const before = await pixels(page);

  // Trackball drag in the top-left view turns the selected key.
  const [cx, cy] = await page.evaluate(() => window.__orientation.viewCenter(0));
  await page.mouse.move(cx - 30, cy);
  await page.mouse.down();
  for (let k = 1; k <= 10; k++) await page.mouse.move(cx - 30 + 8 * k, cy + 3 * k);
  await page.mouse.up();
  await settle(page);
  const s1 = await st(page);
  assert.notDeepEqual(s1.k[s1.sel], s0.k[s0.sel], 'the key turned');
  const afterDrag = await pixels(page);
  assert.notEqual(afterDrag, before, 'pixels change after the trackball drag');

  // A slider changes the picture too.
  await page.locator('input[data-key="roll"]').fill('-120');
  await settle(page);
  assert.equal((await st(page)).k[s1.sel][2], -120);
  const afterSlider = await pixels(page);
  assert.notEqual(afterSlider, afterDrag, 'pixels change after the roll slider');

  // Play moves the objects.
  const q0 = await page.evaluate(() => window.__orientation.orientation('bezier'));
  await page.click('#play');
  await page.waitForTimeout(600);
  await page.click('#play');
  await settle(page);
  const s2 = await st(page);
  assert.ok(s2.u > s1.u, `time advanced: ${s1.u} -> ${s2.u}`);
  const q1 = await page.evaluate(() => window.__orientation.orientation('bezier'));
  assert.notDeepEqual(q1, q0, 'the Bezier object turned');
  assert.notEqual(await pixels(page), afterSlider, 'pixels change while playing');

  // q versus -q: negate key 3 and turn the fix off: the dots at its pairs change sign, slerp
  // turns through a different total angle, the quaternion curves (closer() built in) do not.
  const m0 = await page.evaluate(() => window.__orientation.model);
  const total = (ys) => ys.reduce((a, b) => a + b, 0);
  await page.selectOption('select[data-key="neg"]', '2');
  await page.locator('label', { hasText: 'closer()' }).click();
  await settle(page);
  const flipped = await page.evaluate(() => window.__orientation.model);
  assert.ok(Math.abs(flipped.dots[1] + m0.dots[1]) < 1e-9 && Math.abs(flipped.dots[2] + m0.dots[2]) < 1e-9, `dots: ${m0.dots} -> ${flipped.dots}`);
  assert.ok(flipped.dots.some((d) => d < 0));
  assert.ok(Math.abs(total(flipped.speed.slerp) - total(m0.speed.slerp)) > 0.5, 'slerp turns a different way');
  assert.ok(Math.abs(total(flipped.speed.bezier) - total(m0.speed.bezier)) < 1e-6 * total(m0.speed.bezier), 'Bezier unchanged');
  assert.match(await page.locator('#dots').innerText(), /-0\.\d+/);

  // URL round trip.
  await page.evaluate(() => window.__orientation.flushUrl());
  const shared = page.url();
  assert.match(shared, /neg=2/);
  assert.match(shared, /fix=0/);
  const sShared = await st(page);
  const pxShared = await pixels(page);
  await goto(page, new URL(shared).search);
  assert.deepEqual(await st(page), sShared);
  assert.equal(await pixels(page), pxShared, 'same pixels after reload');

  const live1 = await page.evaluate(() => window.__orientation.liveInstances());
  assert.ok(live1 <= live0, `live instances ${live0} -> ${live1}`);

  // Reset restores the defaults.
  await page.click('#reset');
  await settle(page);
  assert.deepEqual(await st(page), s0);
  assert.deepEqual(problems, []);
  await page.close();
});

test('undo / redo of the keys: a slider, a trackball drag, Add key (keys and buttons)', async () => {
  const { page, problems } = await openPage();
  await goto(page);
  const k0 = (await st(page)).k;
  await page.locator('input[data-key="roll"]').fill('-120');
  await settle(page);
  const k1 = (await st(page)).k;
  assert.equal(k1[(await st(page)).sel][2], -120);
  // A trackball drag across the first view turns the selected key.
  const [cx, cy] = await page.evaluate(() => window.__orientation.viewCenter(0));
  await page.mouse.move(cx - 30, cy);
  await page.mouse.down();
  for (let k = 1; k <= 6; k++) await page.mouse.move(cx - 30 + 10 * k, cy + 4 * k);
  await page.mouse.up();
  await settle(page);
  const k2 = (await st(page)).k;
  assert.notDeepEqual(k2, k1, 'the drag turned the key');
  await page.click('#add-key');
  await settle(page);
  assert.equal((await st(page)).k.length, k0.length + 1);
  assert.equal(await page.evaluate(() => window.__orientation.undoSize), 3, 'one step each');

  await page.click('#key-tools button.undo');
  await settle(page);
  assert.deepEqual((await st(page)).k, k2, 'undo Add key');
  await page.locator('#views').focus();
  await page.keyboard.press('Control+z');
  await settle(page);
  assert.deepEqual((await st(page)).k, k1, 'undo the drag');
  await page.keyboard.press('Control+z');
  await settle(page);
  assert.deepEqual((await st(page)).k, k0, 'undo the slider: the keys as opened');
  assert.equal(await page.locator('input[data-key="roll"]').inputValue(), String(k0[(await st(page)).sel][2]), 'the slider shows the restored key');
  await page.keyboard.press('Control+y');
  await settle(page);
  assert.deepEqual((await st(page)).k, k1, 'redo');
  assert.deepEqual(problems, []);
  await page.close();
});

test('labels never cover the views (desktop and phone); idle page draws nothing', async () => {
  const { page, problems } = await openPage();
  for (const size of [{ width: 1280, height: 900 }, { width: 390, height: 844 }]) {
    await page.setViewportSize(size);
    await goto(page);
    await assertLabelsClear(page, 'views', ['euler', 'slerp', 'bezier', 'squad'].map((m) => `#view-labels [data-method="${m}"]`), `${size.width}px`);
  }
  await assertIdle(page, 'Orientation', { poke: () => page.evaluate(() => window.__orientation.setTime(0.3)) });
  assert.deepEqual(problems, []);
  await page.close();
});

test('garbage URL falls back to the defaults', async () => {
  const { page, problems } = await openPage();
  await goto(page);
  const defaults = await st(page);
  await goto(page, '?k=1,2;x&sel=99&u=7&bk=nan&ax=w&neg=-5&fix=maybe&dur=0&tr=2');
  // Malformed values fall back; numbers outside their sliders are clamped to them.
  assert.deepEqual(await st(page), { ...defaults, sel: 4, u: 1, dur: 1 });
  assert.ok((await inked(page)) > 0.03);
  assert.deepEqual(problems, []);
  await page.close();
});

test('landing page links the Orientation demo', async () => {
  const { page, problems } = await openPage();
  await page.goto(url('web/index.html'));
  const link = page.locator('a[href="orientation.html"]');
  assert.equal(await link.count(), 1);
  await link.click();
  await waitForReady(page, '__orientationReady');
  assert.deepEqual(problems, []);
  await page.close();
});
