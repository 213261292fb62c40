// SPDX-License-Identifier: MIT
// tests/browser/curves.test.mjs: the Curves page in headless Chromium (playwright-core).
//
// Starts scripts/serve.mjs on a free port, opens the landing page and the Curves page, and
// checks: no console errors or page errors; dragging a control point with the mouse
// changes the canvas and the URL; reloading that URL gives the same state and pixels;
// keyboard nudge and Delete work; switching family works; a garbage URL falls back to the
// defaults; an invalid configuration shows a friendly message; C++ objects do not leak.
//
// Needs dist/inbetween.mjs (scripts/build-wasm.sh) and /usr/bin/chromium. Set
// INBETWEEN_SERVE_ROOT to serve another folder (holding web/, wasm/js/, dist/).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { useBrowser, waitForReady, settle, statusText, canvasPixels, assertSamePixels, assertSwipeScrolls, touchScreen } from './harness.mjs';

const { url, openPage } = useBrowser();

async function gotoCurves(page, search = '') {
  await page.goto(url(`web/curves.html${search}`));
  await waitForReady(page, '__curvesReady');
  await settle(page);
}

const pixels = (page) => canvasPixels(page, 'stage');
const pageState = (page) => page.evaluate(() => window.__curves.state);

// Page position (CSS pixels) of world point p, from the page's own mapping.
async function screenOf(page, p) {
  const box = await page.locator('#stage').boundingBox();
  const [x, y] = await page.evaluate((q) => window.__curves.toScreen(q), p);
  return [box.x + x, box.y + y];
}

test('landing page lists the Curves demo and its link works', async () => {
  const { page, problems } = await openPage();
  await page.goto(url());
  assert.match(page.url(), /\/web\/index\.html$/);
  const link = page.locator('a[href="curves.html"]');
  assert.equal(await link.count(), 1);
  assert.match(await link.innerText(), /Curves/);
  await link.click();
  await waitForReady(page, '__curvesReady');
  assert.match(page.url(), /\/web\/curves\.html/);
  assert.deepEqual(problems, []);
  await page.close();
});

// long function: one page session walked in order, each step starting from the state the last
// one left (splitting it would reload the page per step).
test('drag, URL state, reload, keyboard, family switch, no leaks', async () => {
  const { page, problems } = await openPage();
  await gotoCurves(page);
  assert.equal(await statusText(page), '');
  const initial = await pageState(page);
  assert.equal(initial.f, 'catmullRom');
  assert.ok(initial.p.length >= 4);
  const model = await page.evaluate(() => ({
    length: window.__curves.model.length,
    joints: window.__curves.model.joints.length,
    entries: window.__curves.model.entries.u.length,
  }));
  assert.ok(model.length > 0);
  assert.equal(model.joints, initial.p.length - 2);
  assert.ok(model.entries >= 2);
  const totalText = await page.locator('#total-length').innerText();
  assert.ok(Math.abs(Number(totalText) - model.length) < 1e-3, `total length shown: ${totalText}`);
  const before = await pixels(page);
  const live0 = await page.evaluate(() => window.__curves.liveInstances());

  // Drag control point 2 with the mouse.
  const [x, y] = await screenOf(page, initial.p[2]);
  await page.mouse.move(x, y);
  await page.mouse.down();
  for (let k = 1; k <= 10; k++) await page.mouse.move(x + 4 * k, y + 3 * k);
  await page.mouse.up();
  await page.mouse.move(2, 2); // leave the canvas: no hover highlight
  await page.keyboard.press('Escape'); // no selection highlight
  await settle(page);
  const dragged = await pageState(page);
  const scale = await page.evaluate(() => window.__curves.scale);
  assert.ok(Math.abs(dragged.p[2][0] - (initial.p[2][0] + 40 / scale)) < 0.2, `x after drag: ${dragged.p[2]}`);
  assert.ok(Math.abs(dragged.p[2][1] - (initial.p[2][1] + 30 / scale)) < 0.2, `y after drag: ${dragged.p[2]}`);
  const after = await pixels(page);
  assert.ok(after !== before, 'canvas pixels changed after the drag');
  await page.waitForFunction(() => location.search.includes('p='), null, { timeout: 3000 });
  const sharedUrl = page.url();
  const query = new URL(sharedUrl).searchParams.get('p');
  assert.ok(query.split(';').length === initial.p.length, `URL holds the points: ${query}`);

  // Leaks: many edits keep the live C++ object count bounded.
  const live1 = await page.evaluate(() => window.__curves.liveInstances());
  assert.ok(live1 <= live0 && live1 <= 2, `live instances ${live0} -> ${live1}`);

  // Reload the shared URL: same state, same pixels.
  await page.goto(sharedUrl);
  await waitForReady(page, '__curvesReady');
  await settle(page);
  assert.deepEqual(await pageState(page), dragged);
  assertSamePixels(await pixels(page), after, 'same canvas after reload');

  // Keyboard: select the first point with "]", nudge it right, delete it.
  await page.locator('#stage').focus();
  await page.keyboard.press(']');
  await page.keyboard.press('Shift+ArrowRight');
  await settle(page);
  const nudged = await pageState(page);
  assert.ok(nudged.p[0][0] > dragged.p[0][0] + 1, `nudged: ${nudged.p[0]} vs ${dragged.p[0]}`);
  await page.keyboard.press('Delete');
  await settle(page);
  assert.equal((await pageState(page)).p.length, dragged.p.length - 1);

  // Click on empty canvas adds a point.
  const [ex, ey] = await screenOf(page, [150, 8]);
  await page.mouse.click(ex, ey);
  await settle(page);
  assert.equal((await pageState(page)).p.length, dragged.p.length);

  // Switch family: every family builds from the current points without an error.
  const families = ['cardinal', 'kochanekBartels', 'hermite', 'naturalCubic', 'bezier', 'bspline', 'catmullRom'];
  let previous = await pixels(page);
  for (const f of families) {
    // KB with T = C = B = 0 and Hermite with derived tangents draw the cardinal curve
    // again; the approximating families must change the picture.
    await page.selectOption('select[data-key="f"]', f);
    await settle(page);
    const s = await pageState(page);
    assert.equal(s.f, f);
    const st = await statusText(page);
    assert.ok(!st.startsWith('error'), `${f}: ${st}`);
    const hasCurve = await page.evaluate(() => window.__curves.model !== null);
    assert.ok(hasCurve, `${f} draws a curve (${st})`);
    const px = await pixels(page);
    if (f === 'bezier' || f === 'bspline') assert.ok(px !== previous, `${f} changes the picture`);
    previous = px;
  }
  await page.waitForFunction(() => !location.search.includes('f='), null, { timeout: 3000 });

  // Bezier with a count that does not fit shows a friendly note and still draws a prefix.
  await page.selectOption('select[data-key="f"]', 'bezier');
  await page.locator('#stage').focus();
  await page.keyboard.press(']');
  await page.keyboard.press('Delete');
  await settle(page);
  const note = await statusText(page);
  assert.match(note, /^warn: .*3n \+ 1/);

  // Forward-difference table with its sample count.
  await page.selectOption('select[data-key="method"]', 'forward');
  await settle(page);
  const rows = await page.locator('#table tbody tr').count();
  const samples = (await pageState(page)).samples;
  assert.equal(rows, samples + 1);

  // A B-spline of too high a degree: friendly note, no crash.
  await page.selectOption('select[data-key="f"]', 'bspline');
  await page.evaluate(() => {
    const r = document.querySelector('input[data-key="degree"]');
    r.value = '7';
    r.dispatchEvent(new Event('input', { bubbles: true }));
  });
  await settle(page);
  assert.match(await statusText(page), /^warn: A degree-7 B-spline needs at least 8/);

  // Reset restores the defaults and a clean URL.
  await page.click('#reset');
  await settle(page);
  assert.deepEqual(await pageState(page), initial);
  assert.equal(new URL(page.url()).search, '');

  const live2 = await page.evaluate(() => window.__curves.liveInstances());
  assert.ok(live2 <= 2, `live instances after all edits: ${live2}`);
  assert.deepEqual(problems, []);
  await page.close();
});

test('Hermite tangent handles: drag sets T = 3 (H - P), Delete resets it; a new point gets a tangent; the dashed before-move', async () => {
  const { page, problems } = await openPage();
  await gotoCurves(page, '?f=hermite');
  const s0 = await pageState(page);
  assert.equal(s0.t.length, s0.p.length, 'every point has a tangent');
  const scale = await page.evaluate(() => window.__curves.scale);
  // The square handle of point 1 sits at P + T/3; drag it 30 px right.
  const p1 = s0.p[1];
  const t1 = s0.t[1];
  const [hx, hy] = await screenOf(page, [p1[0] + t1[0] / 3, p1[1] + t1[1] / 3]);
  await page.mouse.move(hx, hy);
  await page.mouse.down();
  for (let k = 1; k <= 6; k++) await page.mouse.move(hx + 5 * k, hy);
  await page.mouse.up();
  await settle(page);
  const s1 = await pageState(page);
  assert.deepEqual(s1.p, s0.p, 'the points stay');
  assert.ok(Math.abs(s1.t[1][0] - (t1[0] + (3 * 30) / scale)) < 0.2, `T1 x: ${t1[0]} -> ${s1.t[1][0]} (scale ${scale})`);
  assert.ok(Math.abs(s1.t[1][1] - t1[1]) < 0.2, `T1 y: ${t1[1]} -> ${s1.t[1][1]}`);
  // The dragged handle is selected: an arrow press turns T by 3 x one pixel (at least 0.1).
  await page.keyboard.press('ArrowRight');
  await settle(page);
  const s2 = await pageState(page);
  assert.ok(Math.abs(s2.t[1][0] - s1.t[1][0] - Math.max(0.1, 3 / scale)) < 0.11, `nudge: ${s1.t[1][0]} -> ${s2.t[1][0]}`);
  // Delete on a tangent handle gives back the derived (Catmull-Rom) tangent, not a removal.
  await page.keyboard.press('Delete');
  await settle(page);
  const s3 = await pageState(page);
  assert.equal(s3.p.length, s0.p.length);
  assert.deepEqual(s3.t[1], t1, 'Delete resets T1');
  // A click on empty canvas adds a point and a tangent with it.
  const [ex, ey] = await screenOf(page, [150, 8]);
  await page.mouse.click(ex, ey);
  await settle(page);
  const s4 = await pageState(page);
  assert.equal(s4.p.length, s0.p.length + 1);
  assert.equal(s4.t.length, s4.p.length, 'the new point has a tangent');
  // Undo takes the point and its tangent away again.
  await page.keyboard.press('Control+z');
  await settle(page);
  assert.deepEqual((await pageState(page)).t, s3.t);

  // "Dashed: before the last move": a drag of point 2 records where it was.
  await page.check('input[data-key="on"]');
  const [px, py] = await screenOf(page, s0.p[2]);
  await page.mouse.move(px, py);
  await page.mouse.down();
  for (let k = 1; k <= 5; k++) await page.mouse.move(px, py + 4 * k);
  await page.mouse.up();
  await settle(page);
  const s5 = await pageState(page);
  assert.deepEqual(s5.was, [[2, ...s0.p[2]]], `was: ${JSON.stringify(s5.was)}`);
  assert.ok(s5.p[2][1] > s0.p[2][1] + 10 / scale, 'point 2 moved down');
  assert.deepEqual(problems, []);
  await page.close();
});

// An empty spot of the stage: viewport position at least `margin` px from every point.
async function emptySpot(page, margin = 60) {
  return page.evaluate((m) => {
    const c = window.__curves;
    const r = document.getElementById('stage').getBoundingClientRect();
    const pts = c.state.p.map((p) => c.toScreen(p));
    for (let y = r.height - 20; y > 20; y -= 10) {
      for (let x = 20; x < r.width - 20; x += 10) {
        if (pts.every(([px, py]) => Math.hypot(px - x, py - y) > m)) return [r.left + x, r.top + y];
      }
    }
    return null;
  }, margin);
}

test('phone: a swipe over the canvas scrolls, a touch on a point drags it, a tap adds one, Undo', async () => {
  const { page, problems } = await openPage();
  await page.setViewportSize({ width: 390, height: 844 });
  await gotoCurves(page);
  const touch = await touchScreen(page);
  const s0 = await pageState(page);
  const spot = await emptySpot(page);
  assert.ok(spot, 'the stage has an empty spot');
  await assertSwipeScrolls(page, touch, spot, () => pageState(page));

  // A touch that starts on point 1 drags it, even straight up, without scrolling.
  await page.evaluate(() => window.scrollTo(0, 0));
  await settle(page);
  const [hx, hy] = await screenOf(page, s0.p[1]);
  await touch(Array.from({ length: 8 }, (_, k) => [hx, hy - 4 * k]));
  await settle(page);
  const s1 = await pageState(page);
  const scale = await page.evaluate(() => window.__curves.scale);
  assert.ok(Math.abs(s1.p[1][1] - (s0.p[1][1] - 28 / scale)) < 0.3, `point 1 dragged up: ${s0.p[1]} -> ${s1.p[1]}`);
  assert.equal(await page.evaluate(() => window.scrollY), 0, 'the drag did not scroll');

  // A tap on empty canvas adds a point; the Undo button takes it away, Redo brings it back.
  const tap = await emptySpot(page);
  await touch([tap]);
  await settle(page);
  assert.equal((await pageState(page)).p.length, s0.p.length + 1, 'the tap added a point');
  await page.click('button.undo');
  await settle(page);
  assert.deepEqual((await pageState(page)).p, s1.p, 'Undo removes the tapped point');
  await page.click('button.undo');
  await settle(page);
  assert.deepEqual((await pageState(page)).p, s0.p, 'Undo puts point 1 back');
  await page.click('button.redo');
  await settle(page);
  assert.deepEqual((await pageState(page)).p, s1.p, 'Redo moves it again');
  assert.deepEqual(problems, []);
  await page.close();
});

test('garbage in the URL falls back to the defaults without errors', async () => {
  const { page, problems } = await openPage();
  await gotoCurves(page);
  const defaults = await pageState(page);
  const reference = await pixels(page);
  const garbage = '?f=spirograph&p=1,2;3&t=x&tension=NaN&alpha=1e999&T=--1&C=%ZZ&degree=2.5' +
    '&clamped=maybe&closed=2&n=-4.5&du=&method=psychic&samples=1e9999&extra=1';
  await page.goto(url(`web/curves.html${garbage}`));
  await waitForReady(page, '__curvesReady');
  await settle(page);
  assert.deepEqual(await pageState(page), defaults);
  assertSamePixels(await pixels(page), reference, 'garbage URL draws the defaults');
  assert.equal(await statusText(page), '');
  // Numbers outside their sliders are clamped to them.
  await gotoCurves(page, '?n=-4&samples=100000');
  assert.deepEqual(await pageState(page), { ...defaults, n: 2, samples: 256 });
  // Out-of-range points are garbage.
  await gotoCurves(page, '?p=10,10;5000,20;30,40');
  assert.deepEqual((await pageState(page)).p, defaults.p);
  assert.deepEqual(problems, []);
  await page.close();
});

test('server: MIME types, whitelist, no traversal', async () => {
  const get = (p) => fetch(url().replace(/\/$/, '') + p, { redirect: 'manual' });
  const js = await get('/wasm/js/index.js');
  assert.equal(js.status, 200);
  assert.match(js.headers.get('content-type'), /^text\/javascript/);
  assert.equal(js.headers.get('cache-control'), 'no-store');
  const html = await get('/web/curves.html');
  assert.match(html.headers.get('content-type'), /^text\/html/);
  assert.equal((await get('/')).status, 302);
  for (const bad of ['/package.json', '/core/include/inbetween/curves.hpp', '/web/../package.json',
    '/web/%2e%2e/package.json', '/wasm/bindings/', '/dist/../scripts/serve.mjs', '/web/..%2fpackage.json']) {
    const r = await get(bad);
    assert.equal(r.status, 404, bad);
  }
});
