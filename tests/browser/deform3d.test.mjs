// SPDX-License-Identifier: MIT
// tests/browser/deform3d.test.mjs: the Deform 3D page in headless Chromium (playwright-core).
//
// Checks: no console or page errors; WebGL2; the view draws more than the background; the
// opening edit deforms the mesh; dragging a control point edits the lattice (state, URL,
// pixels) and Reset lattice brings the mesh back to rest (identity); the URL state builds a
// cylindrical lattice; the three animations move the picture (and the key-framed one is at
// rest at t = 0 and at the edit at t = 0.5); a degree above the divisions shows the
// library's message; garbage in the URL falls back; live C++ objects stay bounded; undo /
// redo (Ctrl+Z, Ctrl+Shift+Z, the buttons) of drags, Reset lattice and lattice changes; on a
// phone (CDP touch) a finger on a lattice point drags it and a swipe elsewhere scrolls.
//
// Needs dist/inbetween.mjs with the FFD and mesh APIs and /usr/bin/chromium.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { useBrowser, waitForReady, waitForReadyOrError, settle, canvasPixels, inkedShare, assertIdle, touchScreen, scrollAtRest, scrollOffset, scrollHome } from './harness.mjs';

const { url, openPage } = useBrowser();

async function goto(page, search = '') {
  await page.goto(url(`web/deform3d.html${search}`));
  await waitForReadyOrError(page, '__deform3dReady');
  await settle(page);
}

const model = (page) => page.evaluate(() => window.__deform3d.model);
const st = (page) => page.evaluate(() => window.__deform3d.state);
const statusOf = (page) => page.evaluate(() => ({ kind: document.getElementById('status').dataset.kind, text: document.getElementById('status').dataset.message ?? document.getElementById('status').textContent }));

test('renders; drag a control point; Reset lattice is the identity; no leaks', async () => {
  const { page, problems } = await openPage();
  await goto(page);
  assert.equal(await page.evaluate(() => window.__deform3d.webgl2()), true);
  assert.ok((await inkedShare(page, 'view')) > 0.05, 'the view is drawn');
  const m0 = await model(page);
  assert.equal(m0.kind, 'box');
  assert.deepEqual(m0.counts, [4, 4, 4]);
  assert.deepEqual(m0.degree, [3, 3, 3]);
  assert.equal(m0.inside, m0.vertices);
  assert.ok(m0.maxDisplacement > 0.1, `the opening edit deforms the mesh (${m0.maxDisplacement})`);
  const live0 = await page.evaluate(() => window.__deform3d.liveInstances());
  const before = await canvasPixels(page, 'view');

  // Drag control point (2, 3, 2) (top, inner) up by 70 px.
  const p0 = await page.evaluate(() => window.__deform3d.controlPoint(2, 3, 2));
  const [x, y] = await page.evaluate(() => window.__deform3d.handleScreen(2, 3, 2));
  await page.mouse.move(x, y);
  await page.mouse.down();
  for (let k = 1; k <= 6; k++) await page.mouse.move(x + 4 * k, y - 12 * k);
  await page.mouse.up();
  await settle(page);
  const p1 = await page.evaluate(() => window.__deform3d.controlPoint(2, 3, 2));
  assert.ok(p1[1] - p0[1] > 0.2, `the point moved up: ${p0} -> ${p1}`);
  const edit = (await st(page)).cp.find((r) => r[0] === 2 && r[1] === 3 && r[2] === 2);
  assert.ok(edit && edit[4] > 0.45, `the edit is in the state: ${JSON.stringify(edit)}`);
  await page.evaluate(() => window.__deform3d.flushUrl());
  assert.match(decodeURIComponent(page.url()), /cp=[^&]*2,3,2,/);
  assert.notEqual(await canvasPixels(page, 'view'), before, 'the picture changed');
  const m1 = await model(page);
  assert.ok(m1.bounds.hi[1] > m0.bounds.hi[1] + 0.02, 'the top of the mesh rose');

  // Orbit (drag empty space) changes the picture but not the lattice.
  const box = await page.locator('#view').boundingBox();
  await page.mouse.move(box.x + 40, box.y + box.height - 40);
  await page.mouse.down();
  await page.mouse.move(box.x + 140, box.y + box.height - 60, { steps: 4 });
  await page.mouse.up();
  await settle(page);
  assert.deepEqual(await page.evaluate(() => window.__deform3d.controlPoint(2, 3, 2)), p1);

  await page.click('#reset-lattice');
  await settle(page);
  assert.deepEqual((await st(page)).cp, []);
  assert.ok((await model(page)).maxDisplacement < 1e-9, 'the lattice at rest reproduces the mesh');

  // Many rebuilds keep the number of live C++ objects where it was.
  for (const v of ['2', '4', '3']) {
    await page.selectOption('select[data-key="div"]', v);
    await settle(page);
  }
  assert.equal(await page.evaluate(() => window.__deform3d.liveInstances()), live0);
  assert.deepEqual(problems, []);
  await page.close();
});

test('undo / redo: a drag, Reset lattice and a change of divisions step back and forth (keys and buttons)', async () => {
  const { page, problems } = await openPage();
  await goto(page);
  const cp0 = (await st(page)).cp;
  const p0 = await page.evaluate(() => window.__deform3d.controlPoint(2, 3, 2));
  const [x, y] = await page.evaluate(() => window.__deform3d.handleScreen(2, 3, 2));
  await page.mouse.move(x, y);
  await page.mouse.down();
  for (let k = 1; k <= 6; k++) await page.mouse.move(x, y - 12 * k);
  await page.mouse.up();
  await settle(page);
  const cp1 = (await st(page)).cp;
  assert.notDeepEqual(cp1, cp0, 'the drag edited the lattice');
  assert.equal(await page.evaluate(() => window.__deform3d.undoSize), 1, 'one drag is one step');
  // Ctrl+Z on the page (the view focused by the drag): the point is back where it was.
  await page.keyboard.press('Control+z');
  await settle(page);
  assert.deepEqual((await st(page)).cp, cp0);
  assert.deepEqual(await page.evaluate(() => window.__deform3d.controlPoint(2, 3, 2)), p0, 'the drawn lattice follows');
  await page.keyboard.press('Control+Shift+z');
  await settle(page);
  assert.deepEqual((await st(page)).cp, cp1, 'redo');
  // Reset lattice and a change of divisions (which clears the edits) are steps too.
  await page.click('#reset-lattice');
  await settle(page);
  assert.deepEqual((await st(page)).cp, []);
  await page.selectOption('select[data-key="div"]', '2');
  await settle(page);
  assert.deepEqual((await model(page)).counts, [3, 3, 3]);
  await page.click('#lattice-tools button.undo');
  await settle(page);
  assert.deepEqual((await model(page)).counts, [4, 4, 4], 'undo brings the divisions back');
  await page.click('#lattice-tools button.undo');
  await settle(page);
  assert.deepEqual((await st(page)).cp, cp1, 'and then the edit Reset lattice cleared');
  assert.equal(await page.locator('#lattice-tools button.redo').isDisabled(), false);
  assert.deepEqual(problems, []);
  await page.close();
});

test('phone: a touch on a lattice point drags it without scrolling; a swipe elsewhere scrolls and edits nothing', async () => {
  const { page, problems } = await openPage();
  await page.setViewportSize({ width: 390, height: 844 });
  await goto(page);
  const touch = await touchScreen(page);
  const p0 = await page.evaluate(() => window.__deform3d.controlPoint(2, 3, 2));
  const [hx, hy] = await page.evaluate(() => window.__deform3d.handleScreen(2, 3, 2));
  await touch(Array.from({ length: 8 }, (_, k) => [hx, hy - 5 * k]));
  await settle(page);
  const p1 = await page.evaluate(() => window.__deform3d.controlPoint(2, 3, 2));
  assert.ok(p1[1] - p0[1] > 0.1, `the finger dragged the point up: ${p0} -> ${p1}`);
  assert.equal(await scrollOffset(page), 0, 'the drag did not scroll');
  assert.equal(await page.evaluate(() => window.__deform3d.undoSize), 1, 'the drag is one undo step');
  const s1 = await page.evaluate(() => window.__deform3d.state);
  // A swipe up from the view's empty bottom corner scrolls the page.
  await scrollHome(page);
  const box = await page.locator('#view').boundingBox();
  const [sx, sy] = [box.x + 12, box.y + box.height - 12];
  await touch(Array.from({ length: 10 }, (_, k) => [sx, sy - 14 * k]));
  const y1 = await scrollAtRest(page, 0);
  assert.ok(y1 > 20, `the page scrolled (0 -> ${y1})`);
  await settle(page);
  assert.deepEqual(await page.evaluate(() => window.__deform3d.state), s1, 'the swipe edited nothing');
  assert.deepEqual(problems, []);
  await page.close();
});

test('the animations; URL state: a cylindrical lattice after taper and twist', async () => {
  const { page, problems } = await openPage();
  await goto(page);
  const edited = await model(page);
  const set = async (v) => {
    await page.evaluate((x) => window.__deform3d.set(x), v);
    await settle(page);
  };
  // The tool moving through the object: different pictures at different times.
  await set({ anim: true, am: 'tool', t: 0.2 });
  const a = await canvasPixels(page, 'view');
  await page.evaluate(() => window.__deform3d.setTime(0.5));
  await settle(page);
  assert.notEqual(await canvasPixels(page, 'view'), a);
  // The object passing through the space: at t = 0.5 the object sits in the lattice.
  await set({ am: 'object', t: 0.5 });
  assert.ok(Math.abs((await model(page)).maxDisplacement - edited.maxDisplacement) < 1e-9, 'object mode at t = 0.5 is the plain edit');
  await set({ t: 0.1 });
  assert.ok((await model(page)).bounds.lo[0] > edited.bounds.lo[0] + 0.5, 'the object moved (towards +x at t < 0.5)');
  // Key-framed: rest at t = 0, the edit at t = 0.5.
  await set({ am: 'keys', t: 0 });
  assert.ok((await model(page)).maxDisplacement < 1e-9);
  await page.evaluate(() => window.__deform3d.setTime(0.5));
  await settle(page);
  assert.ok(Math.abs((await model(page)).maxDisplacement - edited.maxDisplacement) < 1e-9);
  // Play advances the time.
  await page.evaluate(() => window.__deform3d.play());
  // Frames may be slow to come on a loaded machine: wait for one past the start, not a fixed time.
  await page.waitForFunction(() => window.__deform3d.state.t > 0.5, null, { timeout: 10000 }).catch(() => {});
  const t1 = (await st(page)).t;
  await page.evaluate(() => window.__deform3d.pause());
  assert.ok(t1 > 0.5, `playing moved t (${t1})`);

  await goto(page, '?kind=cylinder&div=2&around=6&taper=0.4&twist=1&mesh=sphere');
  const m = await model(page);
  assert.equal(m.kind, 'cylinder');
  assert.deepEqual(m.counts, [3, 6, 3]);
  assert.deepEqual(m.degree, [2, 3, 2]);
  assert.equal(await page.locator('select[data-key="kind"]').inputValue(), 'cylinder');
  assert.ok((await inkedShare(page, 'view')) > 0.05);
  assert.deepEqual(problems, []);
  await page.close();
});

test('one control for animation: the Animation select and Play; idle page draws nothing', async () => {
  const { page, problems } = await openPage();
  await goto(page);
  assert.equal(await page.getByLabel('Animate', { exact: true }).count(), 0, 'no separate Animate switch');
  const mode = page.locator('select[data-key="animation"]');
  assert.equal(await mode.inputValue(), 'off');
  // Play starts the chosen animation (the first one when none is chosen) and the select says so.
  await page.click('#play');
  await page.waitForFunction(() => window.__deform3d.playing, null, { timeout: 5000 });
  assert.equal(await mode.inputValue(), 'tool');
  await page.click('#play');
  assert.equal((await st(page)).anim, true, 'pausing keeps the animation frame');
  // None: back to editing, and it stops a playing animation.
  await page.click('#play');
  await mode.selectOption('off');
  await settle(page);
  assert.equal(await page.evaluate(() => window.__deform3d.playing), false);
  assert.equal((await st(page)).anim, false);
  await mode.selectOption('keys');
  await settle(page);
  assert.deepEqual([(await st(page)).anim, (await st(page)).am], [true, 'keys']);
  await assertIdle(page, 'Deform 3D', { poke: () => page.evaluate(() => window.__deform3d.setTime(0.4)) });
  assert.deepEqual(problems, []);
  await page.close();
});

test('bad input: degree above the divisions shows the message; garbage URL falls back', async () => {
  const { page, problems } = await openPage();
  await goto(page, '?div=1&deg=3');
  const s = await statusOf(page);
  assert.equal(s.kind, 'error');
  assert.match(s.text, /lattice: degree\[0\] must be <= divisions \(1\) \(got 3\)/);
  await page.selectOption('select[data-key="deg"]', '1');
  await settle(page);
  assert.notEqual((await statusOf(page)).kind, 'error');
  assert.deepEqual((await model(page)).degree, [1, 1, 1]);

  await goto(page, '?kind=blob&div=99&cp=1,2&taper=abc');
  const g = await st(page);
  assert.equal(g.kind, 'box');
  assert.equal(g.div, 6, 'div=99 clamped to the slider maximum');
  assert.equal(g.taper, 0);
  assert.ok(g.cp.length > 0, 'the default edit');
  assert.deepEqual(problems, []);
  await page.close();
});
