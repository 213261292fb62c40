// SPDX-License-Identifier: MIT
// tests/browser/deform2d.test.mjs: the Deform 2D page in headless Chromium (playwright-core).
//
// Checks: no console or page errors; the default page draws (inked pixels); dragging a grid
// vertex with the mouse moves the vertex, the figure near it and the URL, and reloading that
// URL gives the same state and pixels; a touch drag (pointer events of type touch) moves a
// polyline vertex and the figure follows; drawing a stroke adds it to the figure; a polyline
// that doubles back shows the library's message; C++ objects do not leak.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { useBrowser, waitForReady, settle, statusText, statusLineText, canvasPixels, assertSamePixels, inkedShare, assertSwipeScrolls, touchScreen } from './harness.mjs';

const { url, openPage } = useBrowser();

async function gotoPage(page, search = '') {
  await page.goto(url(`web/deform2d.html${search}`));
  await waitForReady(page, '__deform2dReady');
  await settle(page);
}

const pixels = (page) => canvasPixels(page, 'stage');
const pageState = (page) => page.evaluate(() => window.__deform2d.state);
const pageModel = (page) => page.evaluate(() => window.__deform2d.model);

// Page position of a handle ('g:i:j', 'p:k') or of a world point.
async function handleAt(page, id) {
  const box = await page.locator('#stage').boundingBox();
  const p = await page.evaluate((h) => window.__deform2d.handleScreen(h), id);
  assert.ok(p, `handle ${id} exists`);
  return [box.x + p[0], box.y + p[1]];
}
async function worldAt(page, w) {
  const box = await page.locator('#stage').boundingBox();
  const p = await page.evaluate((q) => window.__deform2d.toScreen(q), w);
  return [box.x + p[0], box.y + p[1]];
}

test('grid: mouse drag, URL state, reload, keyboard, no leaks', async () => {
  const { page, problems } = await openPage();
  await gotoPage(page);
  assert.equal(await statusText(page), '');
  const s0 = await pageState(page);
  assert.equal(s0.m, 'grid');
  assert.ok((await inkedShare(page, 'stage')) > 0.01, 'the page draws');
  const m0 = await pageModel(page);
  assert.ok(m0.count > 100, `figure points: ${m0.count}`);
  const live0 = await page.evaluate(() => window.__deform2d.liveInstances());
  const before = await pixels(page);

  // Drag grid vertex (3, 1) to the right with the mouse.
  const [x, y] = await handleAt(page, 'g:3:1');
  await page.mouse.move(x, y);
  await page.mouse.down();
  for (let k = 1; k <= 8; k++) await page.mouse.move(x + 5 * k, y + 2 * k);
  await page.mouse.up();
  await page.mouse.move(2, 2);
  await page.keyboard.press('Escape');
  await settle(page);
  const s1 = await pageState(page);
  const moved = s1.gv.find((r) => r[0] === 3 && r[1] === 1);
  assert.ok(moved, `vertex (3, 1) recorded as moved: ${JSON.stringify(s1.gv)}`);
  assert.ok(moved[2] > 98 + 5, `moved right: ${moved}`);  // rest x = 44 + 72 * 3 / 4 = 98
  const m1 = await pageModel(page);
  let changedPts = 0;
  for (let k = 0; k < m1.deformed.length; k++) if (Math.abs(m1.deformed[k] - m0.deformed[k]) > 1e-9) changedPts++;
  assert.ok(changedPts > 10, `figure followed the grid (${changedPts} coordinates changed)`);
  const after = await pixels(page);
  assert.notEqual(after, before, 'canvas changed');
  await page.waitForFunction(() => location.search.includes('gv='), null, { timeout: 3000 });
  const shared = page.url();

  // Reload: same state, same pixels.
  await gotoPage(page, new URL(shared).search);
  assert.deepEqual(await pageState(page), s1);
  assertSamePixels(await pixels(page), after, 'same canvas after reload');

  // Keyboard: "]" selects the first vertex, Shift+ArrowDown nudges it, Delete puts it back.
  await page.locator('#stage').focus();
  await page.keyboard.press(']');
  await page.keyboard.press('Shift+ArrowDown');
  await settle(page);
  const s2 = await pageState(page);
  assert.ok(s2.gv.some((r) => r[0] === 0 && r[1] === 0 && r[3] > 8), `nudged: ${JSON.stringify(s2.gv)}`);
  await page.keyboard.press('Delete');
  await settle(page);
  assert.ok(!(await pageState(page)).gv.some((r) => r[0] === 0 && r[1] === 0), 'Delete puts the vertex back');

  // Cells slider rebuilds the grid; objects stay bounded.
  await page.locator('input[data-key="nx"]').fill('7');
  await settle(page);
  assert.equal((await pageState(page)).nx, 7);
  const live1 = await page.evaluate(() => window.__deform2d.liveInstances());
  assert.ok(live1 <= Math.max(live0, 1), `live instances ${live0} -> ${live1}`);
  assert.deepEqual(problems, []);
  await page.close();
});

test('polyline: touch drag, regions, drawing a stroke, bad input message', async () => {
  const { page, problems } = await openPage();
  await gotoPage(page, '?m=polyline');
  assert.equal(await statusText(page), '');
  const s0 = await pageState(page);
  const m0 = await pageModel(page);
  assert.equal(m0.segment.length, m0.count);
  assert.equal(new Set(m0.segment).size, s0.pl.length - 1, 'every segment holds points');

  // Touch drag of deformed vertex 3 (pointer events with pointerType 'touch').
  const [x, y] = await handleAt(page, 'p:3');
  const box = await page.locator('#stage').boundingBox();
  await page.evaluate(([px, py, dx]) => {
    const c = document.getElementById('stage');
    const ev = (type, X, Y) => new PointerEvent(type, { pointerId: 7, pointerType: 'touch', isPrimary: true, clientX: X, clientY: Y, bubbles: true, cancelable: true, button: 0, buttons: 1 });
    c.dispatchEvent(ev('pointerdown', px, py));
    for (let k = 1; k <= 6; k++) c.dispatchEvent(ev('pointermove', px + dx * k, py));
    c.dispatchEvent(ev('pointerup', px + dx * 6, py));
  }, [x, y, 6]);
  await settle(page);
  const s1 = await pageState(page);
  assert.ok(s1.pd[3][0] > s0.pd[3][0] + 2, `touch moved the vertex: ${s1.pd[3]} vs ${s0.pd[3]}`);
  const m1 = await pageModel(page);
  // Points of the last segment's region (the legs) follow; the head (segment 0) does not.
  let legs = 0, head = 0;
  for (let k = 0; k < m1.count; k++) {
    const d = Math.abs(m1.deformed[2 * k] - m0.deformed[2 * k]);
    if (m1.segment[k] === 2 && d > 1e-6) legs++;
    if (m1.segment[k] === 0 && d > 1e-9) head++;
  }
  assert.ok(legs > 10, `legs followed (${legs})`);
  assert.equal(head, 0, 'the first segment\'s points stay');
  await page.waitForFunction(() => location.search.includes('pd='), null, { timeout: 3000 });

  // Draw a stroke with the mouse.
  await page.click('#draw');
  assert.equal(await page.evaluate(() => window.__deform2d.drawing), true);
  const [ax, ay] = await worldAt(page, [20, 20]);
  await page.mouse.move(ax, ay);
  await page.mouse.down();
  for (let k = 1; k <= 12; k++) await page.mouse.move(ax + 6 * k, ay + 3 * k);
  await page.mouse.up();
  await page.click('#draw');
  await settle(page);
  const s2 = await pageState(page);
  assert.equal(s2.fig.length, s0.fig.length + 1, 'a stroke was added');
  const last = s2.fig[s2.fig.length - 1];
  assert.ok(last.length >= 6 && Math.abs(last[0][0] - 20) < 1 && Math.abs(last[0][1] - 20) < 1, `stroke: ${JSON.stringify(last.slice(0, 2))}`);
  assert.ok((await pageModel(page)).count > m1.count);
  assert.ok(box.width > 0);

  // A deformed polyline that doubles back: the library's message, no crash.
  await gotoPage(page, '?m=polyline&pl=10,50;50,50;90,50&pd=10,50;50,50;20,50');
  assert.match(await statusText(page), /^error: PolylineDeformer\.deformed: newPolyline\[1\] turns back by 180 degrees/);
  // The line the user reads is in the page's words: no function name, no code index; the
  // library's message is in its Details line.
  const line = await statusLineText(page);
  assert.match(line, /^New polyline 2 turns back by 180 degrees/);
  assert.doesNotMatch(line, /PolylineDeformer|\[\d+\]|\d\.\d{6}/);
  assert.match(await page.textContent('#status details code'), /^PolylineDeformer\.deformed: /);
  // Garbage in the URL falls back to the defaults; a number out of its slider's range is
  // clamped to it; the address is rewritten and a notice names the parts.
  await gotoPage(page, '?m=sideways&nx=-3&ny=99&pl=1,2&fig=oops');
  const g = await pageState(page);
  assert.equal(g.m, 'grid');
  assert.equal(g.nx, 1, 'nx=-3 clamped to the slider minimum');
  assert.equal(g.ny, 12, 'ny=99 clamped to the slider maximum');
  assert.ok(g.fig.length >= 5);
  assert.equal(await statusText(page), '');
  assert.equal(new URL(page.url()).search, '?nx=1&ny=12', 'the address shows the state in use');
  const notice = await page.locator('#url-notice').textContent();
  assert.match(notice, /nx=-3 is now 1/);
  assert.match(notice, /ny=99 is now 12/);
  assert.match(notice, /m=sideways is not valid/);
  assert.match(notice, /fig=oops is not valid/);
  assert.deepEqual(problems, []);
  await page.close();
});

test('mode chips switch Grid / Polyline; Undo and Redo, buttons and keys', async () => {
  const { page, problems } = await openPage();
  await gotoPage(page);
  assert.deepEqual(await page.locator('#mode-chips button').allTextContents(), ['Grid (EQ 65)', 'Polyline (Figs. 87-89)']);
  await page.click('#mode-chips button[data-mode="polyline"]');
  await settle(page);
  assert.equal((await pageState(page)).m, 'polyline');
  assert.equal(await page.getAttribute('#mode-chips button[data-mode="polyline"]', 'aria-pressed'), 'true');
  assert.ok((await page.evaluate(() => window.__deform2d.handleScreen('p:1'))), 'polyline handles shown');
  await page.click('#mode-chips button[data-mode="grid"]');
  await settle(page);
  const s0 = await pageState(page);
  assert.equal(s0.m, 'grid');

  // Clear the figure, then take it back with the Undo button; Redo clears it again.
  await page.click('button.clear');
  await settle(page);
  assert.equal((await pageState(page)).fig.length, 0);
  await page.click('button.undo');
  await settle(page);
  assert.deepEqual((await pageState(page)).fig, s0.fig, 'Undo restores the figure');
  await page.click('button.redo');
  await settle(page);
  assert.equal((await pageState(page)).fig.length, 0, 'Redo clears it again');
  // A drag is one step: Ctrl+Z puts the vertex back where it was.
  await page.keyboard.press('Control+z');
  await settle(page);
  const [x, y] = await handleAt(page, 'g:1:1');
  await page.mouse.move(x, y);
  await page.mouse.down();
  for (let k = 1; k <= 6; k++) await page.mouse.move(x + 4 * k, y);
  await page.mouse.up();
  await settle(page);
  assert.ok((await pageState(page)).gv.some((r) => r[0] === 1 && r[1] === 1));
  await page.keyboard.press('Control+z');
  await settle(page);
  assert.deepEqual(await pageState(page), s0, 'Ctrl+Z after the drag gives the state before it');
  await page.keyboard.press('Control+Shift+z');
  await settle(page);
  assert.ok((await pageState(page)).gv.some((r) => r[0] === 1 && r[1] === 1), 'Ctrl+Shift+Z redoes the drag');
  assert.deepEqual(problems, []);
  await page.close();
});

test('phone: a vertical swipe over the canvas scrolls, a touch on a vertex drags it', async () => {
  const { page, problems } = await openPage();
  await page.setViewportSize({ width: 390, height: 844 });
  await gotoPage(page);
  const touch = await touchScreen(page);
  // Swipe up from empty canvas (the left margin, away from the grid).
  const box = await page.locator('#stage').boundingBox();
  await assertSwipeScrolls(page, touch, [box.x + 20, box.y + box.height * 0.8], () => pageState(page));

  // A touch that starts on grid vertex (4, 4) drags it, even straight up.
  await page.evaluate(() => window.scrollTo(0, 0));
  await settle(page);
  const [hx, hy] = await handleAt(page, 'g:4:4');
  const vp = await page.evaluate(() => [window.scrollX, window.scrollY]);
  await touch(Array.from({ length: 8 }, (_, k) => [hx - vp[0], hy - vp[1] - 4 * k]));
  await settle(page);
  const moved = (await pageState(page)).gv.find((r) => r[0] === 4 && r[1] === 4);
  assert.ok(moved && moved[3] < 92 - 5, `vertex (4, 4) dragged up: ${JSON.stringify(moved)}`);  // rest y = 8 + 84
  assert.equal(await page.evaluate(() => window.scrollY), 0, 'the drag did not scroll');
  assert.deepEqual(problems, []);
  await page.close();
});
