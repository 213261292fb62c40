// SPDX-License-Identifier: MIT
// tests/browser/shapes.test.mjs: the Shapes page in headless Chromium (playwright-core).
//
// Checks: no console errors; the canvas is drawn (ink, and the in-between changes with t);
// dragging a key vertex with the mouse changes the state, the URL and the correspondence;
// the shared URL reloads to the same state and pixels; every preset builds; pin mode pins
// the in-between at the clicked place; a shape with too few vertices shows a friendly
// message; garbage in the URL falls back to the defaults; C++ objects do not leak; on a
// phone, with keys resampled to 20 000 vertices, a swipe over the canvas scrolls and a touch
// on a vertex drags it.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { useBrowser, waitForReady, settle, statusText, canvasPixels, inkedShare, assertSamePixels, assertSwipeScrolls, touchScreen, scrollHome, scrollOffset } from './harness.mjs';

const { url, openPage } = useBrowser();

async function gotoShapes(page, search = '') {
  await page.goto(url(`web/shapes.html${search}`));
  await waitForReady(page, '__shapesReady');
  await settle(page);
}
const pixels = (page) => canvasPixels(page, 'stage');
const pageState = (page) => page.evaluate(() => window.__shapes.state);
async function pageXY(page, local) {
  const box = await page.locator('#stage').boundingBox();
  return [box.x + local[0], box.y + local[1]];
}

test('draws, scrubs, drags a vertex, keeps the URL state, presets, no leaks', async () => {
  const { page, problems } = await openPage();
  await gotoShapes(page);
  assert.equal(await statusText(page), '');
  const model = await page.evaluate(() => window.__shapes.model);
  assert.deepEqual(model.counts, [4, 24]);
  assert.ok(model.vertexCount >= 24 && model.vertexCount <= 28, `common vertices ${model.vertexCount}`);
  const ink = await inkedShare(page, 'stage');
  assert.ok(ink > 0.01 && ink < 0.6, `inked share ${ink}`);

  // The in-between moves with t: at t = 0 it is key 1 (the square), at 1 the circle.
  await page.evaluate(() => window.__shapes.setTime(0));
  await settle(page);
  const c = await page.evaluate(() => window.__shapes.correspondence());
  const at0 = await page.evaluate(() => window.__shapes.inBetween());
  at0.forEach((v, i) => assert.ok(Math.abs(v - c.keys[0][i]) < 1e-9, `t = 0 is key 1 (${i})`));
  const px0 = await pixels(page);
  await page.evaluate(() => window.__shapes.setTime(1));
  await settle(page);
  const at1 = await page.evaluate(() => window.__shapes.inBetween());
  at1.forEach((v, i) => assert.ok(Math.abs(v - c.keys[1][i]) < 1e-9, `t = 1 is key 2 (${i})`));
  assert.notEqual(await pixels(page), px0, 't changes the picture');

  // Play advances t.
  await page.evaluate(() => window.__shapes.play());
  await page.waitForTimeout(250);
  assert.equal(await page.evaluate(() => window.__shapes.playing), true);
  await page.evaluate(() => window.__shapes.pause());
  await page.evaluate(() => window.__shapes.setTime(0.4));
  await settle(page);

  // Drag vertex 2 of key 1 with the mouse.
  const live0 = await page.evaluate(() => window.__shapes.liveInstances());
  const before = await pageState(page);
  const [x, y] = await pageXY(page, await page.evaluate(() => window.__shapes.vertexScreen(0, 2)));
  await page.mouse.move(x, y);
  await page.mouse.down();
  for (let k = 1; k <= 8; k++) await page.mouse.move(x + 5 * k, y + 3 * k);
  await page.mouse.up();
  await page.mouse.move(2, 2);
  await page.keyboard.press('Escape');
  await settle(page);
  const dragged = await pageState(page);
  assert.ok(dragged.k0[2][0] > before.k0[2][0] + 5, `dragged x: ${dragged.k0[2]} vs ${before.k0[2]}`);
  const c2 = await page.evaluate(() => window.__shapes.correspondence());
  assert.notDeepEqual(c2.keys[0], c.keys[0], 'correspondence rebuilt');
  await page.waitForFunction(() => location.search.includes('k0='), null, { timeout: 3000 });
  const shared = page.url();
  const after = await pixels(page);
  const live1 = await page.evaluate(() => window.__shapes.liveInstances());
  assert.ok(live1 <= live0 && live1 <= 1, `live instances ${live0} -> ${live1}`);

  await page.goto(shared);
  await waitForReady(page, '__shapesReady');
  await settle(page);
  assert.deepEqual(await pageState(page), dragged);
  assertSamePixels(await pixels(page), after, 'same canvas after reload');

  // Every preset builds without an error and changes the picture.
  let previous = after;
  for (const pre of ['starBlob', 'egg', 'threeKeys', 'open', 'squareCircle']) {
    await page.selectOption('select[data-key="pre"]', pre);
    await settle(page);
    const st = await statusText(page);
    assert.ok(!st.startsWith('error') && !st.startsWith('warn'), `${pre}: ${st}`);
    const m = await page.evaluate(() => window.__shapes.model);
    assert.ok(m.vertexCount >= Math.max(...m.counts), `${pre}: ${m.vertexCount} common vertices`);
    assert.equal(m.counts.length, pre === 'egg' || pre === 'threeKeys' ? 3 : 2, `${pre}: key count`);
    const px = await pixels(page);
    assert.notEqual(px, previous, `${pre} changes the picture`);
    previous = px;
  }
  assert.ok(await page.evaluate(() => window.__shapes.liveInstances()) <= 1);

  // Add / remove / clear keys: a third key joins the interpolation; an empty key asks for vertices.
  await page.selectOption('select[data-key="pre"]', 'starBlob');
  await page.click('#add-key');
  await settle(page);
  assert.equal((await pageState(page)).nk, 3);
  assert.equal((await page.evaluate(() => window.__shapes.model)).counts.length, 3);
  await page.click('#remove-key');
  await page.click('#clear-key');
  await settle(page);
  assert.match(await statusText(page), /^warn: Key 2 has 0 vertices: a closed shape needs at least 3/);  // removing key 3 left key 2 selected
  // Draw the cleared key anew by clicking three times.
  for (const p of [[5, 88], [70, 96], [40, 97]]) {  // clear of key 1's handles
    const [x, y] = await pageXY(page, await page.evaluate((q) => window.__shapes.toScreen(q), p));
    await page.mouse.click(x, y);
  }
  await settle(page);
  assert.equal(await statusText(page), '');
  assert.equal((await pageState(page)).k1.length, 3);
  assert.deepEqual(problems, []);
  await page.close();
});

test('pin mode pins the in-between where clicked (Fig. 80); bad input and garbage URLs', async () => {
  const { page, problems } = await openPage();
  await gotoShapes(page, '?pm=1&t=0.5');
  const target = await page.evaluate(() => window.__shapes.inBetweenScreen(3));
  const [x, y] = await pageXY(page, [target[0] + 6, target[1] + 4]);
  await page.mouse.click(x, y);
  await settle(page);
  const s = await pageState(page);
  assert.equal(s.pins.length, 1);
  assert.equal(s.pins[0][1], 0.5);
  const pinned = await page.evaluate((i) => window.__shapes.inBetweenScreen(i), s.pins[0][0]);
  assert.ok(Math.hypot(pinned[0] - target[0] - 6, pinned[1] - target[1] - 4) < 1.5, `pinned vertex at the click: ${pinned}`);
  await page.waitForFunction(() => location.search.includes('pins='), null, { timeout: 3000 });

  // A key with too few vertices: a friendly message, no exception, then recovery.
  await gotoShapes(page, '?k1=100,50;120,60');
  assert.match(await statusText(page), /^warn: Key 2 has 2 vertices: a closed shape needs at least 3/);
  await gotoShapes(page, '?cl=0&k1=100,50;120,60');
  assert.equal(await statusText(page), '');

  // Index association with different counts: the library's message is shown.
  await gotoShapes(page, '?as=index');
  assert.match(await statusText(page), /^error: shapeInterpolator: the Index association needs every key to have the same vertex count/);

  // Garbage falls back to the defaults; t=7 is clamped to the slider's end.
  await gotoShapes(page, '?pre=nope&t=7&k0=1,2,3&sp=spline&pins=a,b');
  const g = await pageState(page);
  assert.equal(g.pre, 'squareCircle');
  assert.equal(g.t, 1);
  assert.equal(g.k0.length, 4);
  assert.deepEqual(g.pins, []);
  assert.equal(await statusText(page), '');
  assert.deepEqual(problems, []);
  await page.close();
});

test('phone: keys of 20 000 vertices; a swipe over the canvas scrolls, a touch on a vertex drags it', async () => {
  const { page, problems } = await openPage();
  await page.setViewportSize({ width: 390, height: 844 });
  await gotoShapes(page, '?pre=starBlob&vk=20000&t=0.4');
  const m = await page.evaluate(() => window.__shapes.model);
  assert.equal(m.resampled, 20000);
  assert.equal(m.vertexCount, 20000);
  assert.equal((await page.evaluate(() => window.__shapes.inBetween())).length, 40000);
  const touch = await touchScreen(page);
  // From the canvas's empty bottom-left corner (world (4, 96), away from every key).
  const [cx, cy] = await pageXY(page, await page.evaluate(() => window.__shapes.toScreen([4, 96])));
  await assertSwipeScrolls(page, touch, [cx, cy], () => pageState(page));

  // A touch that starts on vertex 0 of key 1 drags it straight up, without scrolling; the
  // in-between is built anew in the worker for the moved key.
  await scrollHome(page);
  await settle(page);
  const s0 = await pageState(page);
  const before = await page.evaluate(() => window.__shapes.inBetween());
  const [hx, hy] = await pageXY(page, await page.evaluate(() => window.__shapes.vertexScreen(0, 0)));
  await touch(Array.from({ length: 8 }, (_, k) => [hx, hy - 4 * k]));
  await settle(page);
  const s1 = await pageState(page);
  assert.ok(s1.k0[0][1] < s0.k0[0][1] - 3, `vertex 0 of key 1 dragged up: ${s0.k0[0]} -> ${s1.k0[0]}`);
  assert.equal(s1.k0[0][0], s0.k0[0][0]);
  assert.equal(await scrollOffset(page), 0, 'the drag did not scroll');
  assert.notDeepEqual(await page.evaluate(() => window.__shapes.inBetween()), before, 'the in-between follows the moved key');
  assert.deepEqual(problems, []);
  await page.close();
});
