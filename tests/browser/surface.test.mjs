// SPDX-License-Identifier: MIT
// tests/browser/surface.test.mjs: the Paths on surfaces page in headless Chromium.
//
// Checks: no console or page errors; WebGL2; the terrain and both paths are drawn (pixels);
// clicking the terrain places the chosen point (the plane path then starts there: the page
// state and the library's path agree) and the picture changes; the plane path ends at the
// end point and the downhill path never climbs; URL state round trip (seed, tilt, points);
// a point outside the terrain in the URL shows the library's "off the mesh" message; Reset;
// no leaked C++ objects; undo / redo of the placed points (button, Ctrl+Z, Ctrl+Shift+Z).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { useBrowser, waitForReadyOrError, settle, canvasPixels, inkedShare, statusText, assertIdle } from './harness.mjs';

const { url, openPage } = useBrowser();

async function goto(page, search = '') {
  await page.goto(url(`web/surface.html${search}`));
  await waitForReadyOrError(page, '__surfaceReady');
  await settle(page);
}
const model = (page) => page.evaluate(() => window.__surface.model);
const st = (page) => page.evaluate(() => window.__surface.state);

test('draws the terrain and both paths; a click places the start; reasons shown', async () => {
  const { page, problems } = await openPage();
  await goto(page);
  const s0 = await st(page);
  assert.equal(await page.evaluate(() => window.__surface.webgl2()), true);
  assert.ok((await inkedShare(page, 'view')) > 0.3, 'terrain drawn');
  const m = await model(page);
  assert.equal(m.plane.reason, 'reached');
  assert.ok(m.plane.count > 10);
  const last = m.plane.points.slice(-3);
  assert.ok(Math.hypot(last[0] - m.to[0], last[1] - m.to[1], last[2] - m.to[2]) < 1e-9, 'ends at the end point');
  for (let i = 1; i < m.down.count; i++) assert.ok(m.down.points[3 * i + 1] <= m.down.points[3 * i - 2] + 1e-12, 'downhill never climbs');
  assert.ok(['minimum', 'boundary', 'flat'].includes(m.down.reason));
  assert.equal(await page.locator('#plane-stats [data-reason]').getAttribute('data-reason'), 'reached');

  // orange path pixels exist: hide the plane to compare
  const withPlane = await canvasPixels(page, 'view');
  await page.locator('#plane-controls input[type="checkbox"]').uncheck();
  await settle(page);
  assert.equal((await st(page)).plane, false);
  assert.notEqual(await canvasPixels(page, 'view'), withPlane, 'the cutting plane is drawn');

  // click the terrain at (1, z = -1): the start moves there
  assert.equal((await st(page)).pick, 'a');
  const target = await page.evaluate(() => window.__surface.terrainPoint(1, -1));
  const [x, y] = await page.evaluate((p) => window.__surface.screenOf(p), target);
  const before = await canvasPixels(page, 'view');
  await page.mouse.click(x, y);
  await settle(page);
  const s = await st(page);
  assert.ok(Math.abs(s.a[0][0] - 1) < 0.06 && Math.abs(s.a[0][1] + 1) < 0.06, `start placed at ${JSON.stringify(s.a)}`);
  assert.equal(s.pick, 'b', 'the next click places the end');
  const m2 = await model(page);
  assert.ok(Math.hypot(m2.plane.points[0] - m2.from[0], m2.plane.points[2] - m2.from[2]) < 1e-9);
  assert.notEqual(await canvasPixels(page, 'view'), before);
  // touch: a tap on the drop chip, then a tap on the terrain
  await page.locator('#pick-chips button[data-key="d"]').click();
  const t2 = await page.evaluate(() => window.__surface.terrainPoint(-2, 1));
  const [tx, ty] = await page.evaluate((p) => window.__surface.screenOf(p), t2);
  await page.dispatchEvent('#view', 'pointerdown', { pointerId: 7, pointerType: 'touch', clientX: tx, clientY: ty, isPrimary: true, button: 0 });
  await page.dispatchEvent('#view', 'pointerup', { pointerId: 7, pointerType: 'touch', clientX: tx, clientY: ty, isPrimary: true, button: 0 });
  await settle(page);
  const d = (await st(page)).d[0];
  assert.ok(Math.abs(d[0] + 2) < 0.06 && Math.abs(d[1] - 1) < 0.06, `drop placed at ${JSON.stringify(d)}`);
  // Undo / redo the placements: the button, then Ctrl+Z and Ctrl+Shift+Z.
  assert.equal(await page.evaluate(() => window.__surface.undoSize), 2, 'a step per placed point');
  await page.click('#point-tools button.undo');
  await settle(page);
  assert.deepEqual((await st(page)).d, s.d, 'the drop is back where it was');
  await page.keyboard.press('Control+z');
  await settle(page);
  assert.deepEqual((await st(page)).a, s0.a, 'and the start');
  const from = (await model(page)).from;
  assert.ok(Math.abs(from[0] - s0.a[0][0]) < 1e-9 && Math.abs(from[2] - s0.a[0][1]) < 1e-9, `the paths start there again: ${from}`);
  await page.keyboard.press('Control+Shift+z');
  await settle(page);
  assert.deepEqual((await st(page)).a, s.a, 'redo');
  assert.equal(await statusText(page), '');
  assert.deepEqual(problems, []);
  await page.close();
});

test('an idle page draws nothing; the wheel redraws the view', async () => {
  const { page, problems } = await openPage();
  await goto(page);
  await assertIdle(page, 'Surface', {
    poke: async () => {
      const box = await page.locator('#view').boundingBox();
      await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
      await page.mouse.wheel(0, 120);
    },
  });
  assert.deepEqual(problems, []);
  await page.close();
});

test('URL state round trip, off-terrain message, Reset, no leaks', async () => {
  const { page, problems } = await openPage();
  await goto(page, '?seed=12&res=64&tilt=30&a=-2,-3&b=2.5,3&d=0.5,0.5');
  let s = await st(page);
  assert.equal(s.seed, 12);
  assert.equal(s.res, 64);
  assert.equal(s.tilt, 30);
  const m = await model(page);
  assert.ok(Math.abs(m.from[0] + 2) < 1e-12 && Math.abs(m.from[2] + 3) < 1e-12);
  // the tilted plane still holds both points, its normal is not the default one
  const n = m.plane.plane.normal;
  const dt = [m.to[0] - m.from[0], m.to[1] - m.from[1], m.to[2] - m.from[2]];
  assert.ok(Math.abs(n[0] * dt[0] + n[1] * dt[1] + n[2] * dt[2]) < 1e-9);
  await page.locator('input[data-key="seed"]').fill('20');
  await settle(page);
  await page.evaluate(() => window.__surface.flushUrl());
  assert.match(page.url(), /seed=20/);
  assert.match(page.url(), /tilt=30/);
  const live = await page.evaluate(() => window.__surface.liveInstances());
  for (const v of ['21', '22', '23']) {
    await page.locator('input[data-key="seed"]').fill(v);
    await settle(page);
  }
  assert.equal(await page.evaluate(() => window.__surface.liveInstances()), live, 'old terrains are disposed');

  // a start outside the terrain: the library's message
  await goto(page, '?a=5.8,1');
  assert.match(await statusText(page), /^error: surfacePath: from is off the mesh: [0-9.e-]+ from the closest triangle/);
  assert.equal((await model(page)).plane, null);
  assert.ok((await inkedShare(page, 'view')) > 0.3, 'the terrain is still drawn');
  await page.locator('#reset').click();
  await settle(page);
  s = await st(page);
  assert.deepEqual(s.a, [[-3.6, -2.4]]);
  assert.equal(await statusText(page), '');
  await page.waitForFunction(() => location.search === '');

  // garbage falls back to the defaults; numbers outside their sliders are clamped to them
  await goto(page, '?seed=abc&res=3&tilt=999&a=1;2');
  s = await st(page);
  assert.equal(s.seed, 7);
  assert.equal(s.res, 8);
  assert.equal(s.tilt, await page.evaluate(() => window.__urlSchema.tilt.max));
  assert.deepEqual(problems, []);
  await page.close();
});
