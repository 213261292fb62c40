// SPDX-License-Identifier: MIT
// tests/browser/camera.test.mjs: the Camera path page in headless Chromium (playwright-core).
//
// Checks: no console or page errors; two WebGL2 contexts; both views render more than the
// background; switching the frame method changes the tripods (pixels) and the view through
// the camera; dragging a control point on the ground and the height slider move it and change
// the picture; Play moves the camera; the Frenet undefined spans are reported; URL round
// trip; a garbage URL falls back; Reset; no leaks; undo / redo of drags (ground and Shift
// vertical) and Add point by Ctrl+Z, Ctrl+Shift+Z and the buttons.
//
// Needs dist/inbetween.mjs with the frames API and /usr/bin/chromium. Set
// INBETWEEN_SERVE_ROOT to serve another folder (holding web/, wasm/js/, dist/, node_modules/three).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { useBrowser, waitForReady, waitForReadyOrError, settle, canvasPixels, inkedShare, assertIdle } from './harness.mjs';

const { url, openPage } = useBrowser();

async function goto(page, search = '') {
  await page.goto(url(`web/camera.html${search}`));
  await waitForReadyOrError(page, '__cameraReady');
  await settle(page);
}

const pixels = (page, id = 'editor') => canvasPixels(page, id);
const inked = (page, id) => inkedShare(page, id);
const st = (page) => page.evaluate(() => window.__camera.state);

test('renders with WebGL2; frame methods change the tripods; Frenet gaps reported', async () => {
  const { page, problems } = await openPage();
  await goto(page);
  assert.equal(await page.evaluate(() => window.__camera.webgl2()), true);
  assert.ok((await inked(page, 'editor')) > 0.05, 'editor view drawn');
  assert.ok((await inked(page, 'through')) > 0.02, 'camera view drawn');
  const model = await page.evaluate(() => window.__camera.model);
  assert.ok(model.length > 1);
  assert.ok(model.filled.length >= 1, `the straight run leaves the Frenet frame undefined: ${JSON.stringify(model.filled)}`);
  assert.notEqual(await page.locator('#filled-spans').innerText(), 'nowhere');
  const seen = new Set();
  for (const m of ['frenet', 'rotationMinimizing', 'centerOfInterest']) {
    await page.selectOption('select[data-key="m"]', m);
    await settle(page);
    assert.equal((await st(page)).m, m);
    assert.equal(await page.evaluate(() => document.getElementById('status').dataset.kind === 'error'), false);
    seen.add(`${await pixels(page)}|${await pixels(page, 'through')}`);
  }
  assert.equal(seen.size, 3, 'each frame method draws different tripods');
  assert.deepEqual(problems, []);
  await page.close();
});

test('drag a point, height slider, play, URL round trip, Reset, no leaks', async () => {
  const { page, problems } = await openPage();
  await goto(page);
  const live0 = await page.evaluate(() => window.__camera.liveInstances());
  const s0 = await st(page);
  const before = await pixels(page);

  // Drag control point 5 across the ground.
  const [x, y] = await page.evaluate(() => window.__camera.handleScreen(5));
  await page.mouse.move(x, y);
  await page.mouse.down();
  for (let k = 1; k <= 10; k++) await page.mouse.move(x - 5 * k, y + 3 * k);
  await page.mouse.up();
  await settle(page);
  const s1 = await st(page);
  assert.equal(s1.sel, 5);
  assert.ok(Math.hypot(s1.p[5][0] - s0.p[5][0], s1.p[5][2] - s0.p[5][2]) > 0.5, `moved: ${s0.p[5]} -> ${s1.p[5]}`);
  assert.equal(s1.p[5][1], s0.p[5][1], 'height kept by a ground drag');
  const afterDrag = await pixels(page);
  assert.notEqual(afterDrag, before, 'pixels change after the drag');

  // Height slider.
  await page.locator('input[data-key="height"]').fill('4.5');
  await settle(page);
  assert.equal((await st(page)).p[5][1], 4.5);
  assert.notEqual(await pixels(page), afterDrag, 'pixels change after the height slider');

  // Play moves the camera.
  const c0 = await page.evaluate(() => window.__camera.cameraPosition());
  const through0 = await pixels(page, 'through');
  await page.click('#play');
  await page.waitForTimeout(600);
  await page.click('#play');
  await settle(page);
  const c1 = await page.evaluate(() => window.__camera.cameraPosition());
  assert.ok(Math.hypot(c1[0] - c0[0], c1[1] - c0[1], c1[2] - c0[2]) > 0.05, `camera moved: ${c0} -> ${c1}`);
  assert.notEqual(await pixels(page, 'through'), through0, 'the view through the camera changes');

  // URL round trip.
  await page.selectOption('select[data-key="m"]', 'rotationMinimizing');
  await settle(page);
  await page.evaluate(() => window.__camera.flushUrl());
  const shared = page.url();
  assert.match(shared, /m=rotationMinimizing/);
  assert.match(shared, /p=/);
  const sShared = await st(page);
  const pxShared = await pixels(page);
  await goto(page, new URL(shared).search);
  assert.deepEqual(await st(page), sShared);
  assert.equal(await pixels(page), pxShared, 'same pixels after reload');

  const live1 = await page.evaluate(() => window.__camera.liveInstances());
  assert.ok(live1 <= live0, `live instances ${live0} -> ${live1}`);

  await page.click('#reset');
  await settle(page);
  assert.deepEqual(await st(page), s0);
  assert.deepEqual(problems, []);
  await page.close();
});

test('undo / redo of the path: a drag, a Shift-drag up, Add point (keys and buttons)', async () => {
  const { page, problems } = await openPage();
  await goto(page);
  const s0 = await st(page);
  const drag = async (id, dx, dy, shift = false) => {
    const [x, y] = await page.evaluate((i) => window.__camera.handleScreen(i), id);
    if (shift) await page.keyboard.down('Shift');
    await page.mouse.move(x, y);
    await page.mouse.down();
    for (let k = 1; k <= 8; k++) await page.mouse.move(x + dx * k, y + dy * k);
    await page.mouse.up();
    if (shift) await page.keyboard.up('Shift');
    await settle(page);
  };
  await drag(5, -5, 3);
  const s1 = await st(page);
  assert.notDeepEqual(s1.p[5], s0.p[5], 'the ground drag moved point 5');
  assert.equal(s1.p[5][1], s0.p[5][1], 'at its height');
  // Shift-drag upwards: the vertical plane, the height grows, x and z stay.
  await drag(5, 0, -8, true);
  const s2 = await st(page);
  assert.ok(s2.p[5][1] > s1.p[5][1] + 0.5, `Shift-drag raised the point: ${s1.p[5]} -> ${s2.p[5]}`);
  assert.deepEqual([s2.p[5][0], s2.p[5][2]], [s1.p[5][0], s1.p[5][2]]);
  await page.click('#add-point');
  await settle(page);
  assert.equal((await st(page)).p.length, s0.p.length + 1);
  assert.equal(await page.evaluate(() => window.__camera.undoSize), 3, 'a step per drag and one for Add point');

  await page.click('#point-tools button.undo');
  await settle(page);
  assert.deepEqual((await st(page)).p, s2.p, 'undo Add point');
  await page.locator('#editor').focus();
  await page.keyboard.press('Control+z');
  await settle(page);
  assert.deepEqual((await st(page)).p, s1.p, 'undo the Shift-drag');
  await page.keyboard.press('Control+z');
  await settle(page);
  assert.deepEqual((await st(page)).p, s0.p, 'undo the drag: the path as opened');
  await page.keyboard.press('Control+Shift+z');
  await settle(page);
  assert.deepEqual((await st(page)).p, s1.p, 'redo');
  assert.deepEqual(problems, []);
  await page.close();
});

test('the ride-along subtitle says what the camera axes are; centre of interest looks at it; idle', async () => {
  const { page, problems } = await openPage();
  await goto(page);
  const sub = () => page.locator('#through-sub').innerText();
  assert.match(await sub(), /forward = tangent, up = normal/);
  await page.selectOption('select[data-key="m"]', 'rotationMinimizing');
  await settle(page);
  assert.match(await sub(), /forward = tangent, up = the carried normal/);
  await page.selectOption('select[data-key="m"]', 'centerOfInterest');
  await settle(page);
  assert.match(await sub(), /forward = towards the centre of interest/);
  assert.doesNotMatch(await sub(), /tangent/);
  assert.match(await page.locator('#legend').innerText(), /view direction/);
  // What the subtitle says holds: the ride camera looks straight at the centre (EQ 57).
  for (const u of [0.1, 0.45, 0.8]) {
    await page.evaluate((x) => window.__camera.setTime(x), u);
    await settle(page);
    const { forward, position, center } = await page.evaluate(() => ({
      forward: window.__camera.cameraForward(), position: window.__camera.cameraPosition(), center: window.__camera.state.c[0],
    }));
    const to = center.map((v, i) => v - position[i]);
    const len = Math.hypot(...to);
    const cos = forward.reduce((s, v, i) => s + v * to[i], 0) / len;
    assert.ok(cos > 1 - 1e-4, `u ${u}: the camera looks at the centre (cos ${cos})`);
  }
  await assertIdle(page, 'Camera', { poke: () => page.evaluate(() => window.__camera.setTime(0.2)) });
  assert.deepEqual(problems, []);
  await page.close();
});

test('garbage URL falls back to the defaults', async () => {
  const { page, problems } = await openPage();
  await goto(page);
  const defaults = await st(page);
  await goto(page, '?p=1,2,3;4&f=nurbs&closed=7&m=up&c=99,0,0&n=-1&bank=x&u=2&sel=40&len=0');
  // Malformed values fall back; numbers outside their sliders are clamped to them.
  assert.deepEqual(await st(page), { ...defaults, n: 4, u: 1, len: 0.2 });
  assert.ok((await inked(page, 'editor')) > 0.05);
  assert.deepEqual(problems, []);
  await page.close();
});

test('landing page links the Camera demo', async () => {
  const { page, problems } = await openPage();
  await page.goto(url('web/index.html'));
  const link = page.locator('a[href="camera.html"]');
  assert.equal(await link.count(), 1);
  await link.click();
  await waitForReady(page, '__cameraReady');
  assert.deepEqual(problems, []);
  await page.close();
});
