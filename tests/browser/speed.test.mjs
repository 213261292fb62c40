// SPDX-License-Identifier: MIT
// tests/browser/speed.test.mjs: the Speed page in headless Chromium (playwright-core).
//
// Starts scripts/serve.mjs on a free port and checks: the landing page links the demo; the
// page loads without console or page errors; it plays (the dot moves between frames, the
// canvas pixels change); dragging on a plot scrubs and the three plots' cursors sit at the
// same x; switching the ease family changes the plots (every family builds); the exported
// linear() string is non-empty, parses as CSS and is the easing of the preview element's
// animation; the CSS-driven and library-driven previews agree; copy reports; the velocity
// editor shows its normalization; pins mode fits and lists residuals; the URL updates and a
// reload restores state and pixels; a garbage URL falls back to the defaults; C++ objects
// do not leak; Reset restores the defaults.
//
// Needs dist/inbetween.mjs (scripts/build-wasm.sh) and /usr/bin/chromium. Set
// INBETWEEN_SERVE_ROOT to serve another folder (holding web/, wasm/js/, dist/).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { useBrowser, waitForReady, settle, statusText, canvasPixels, assertSamePixels, scrollAtRest, touchScreen } from './harness.mjs';

const { url, openPage } = useBrowser();

async function gotoSpeed(page, search = '') {
  await page.goto(url(`web/speed.html${search}`));
  await waitForReady(page, '__speedReady');
  await settle(page);
}

const pixels = (page, id = 'stage') => canvasPixels(page, id);
const pageState = (page) => page.evaluate(() => window.__speed.state);
const plotValues = (page) => page.evaluate(() => {
  const p = window.__speed.model?.plots;
  return p ? { s: Array.from(p.s), v: Array.from(p.v), a: Array.from(p.a) } : null;
});

test('landing page links the Speed demo', async () => {
  const { page, problems } = await openPage();
  await page.goto(url());
  const link = page.locator('a[href="speed.html"]');
  assert.equal(await link.count(), 1);
  assert.match(await link.innerText(), /Speed/);
  await link.click();
  await waitForReady(page, '__speedReady');
  assert.match(page.url(), /\/web\/speed\.html/);
  assert.deepEqual(problems, []);
  await page.close();
});

// long function: one page session walked in order, each step starting from the state the last
// one left (splitting it would reload the page per step).
test('plays, scrubs with one cursor, switches eases, exports linear(), URL round trip', async () => {
  const { page, problems } = await openPage();
  await gotoSpeed(page);
  assert.equal(await statusText(page), '');
  const initial = await pageState(page);
  const reference = await pixels(page);
  const live0 = await page.evaluate(() => window.__speed.liveInstances());

  // Play: the dot moves between two frames and the canvas changes.
  await page.click('#play');
  assert.equal(await page.evaluate(() => window.__speed.playing), true);
  await page.waitForTimeout(150);
  const [d1, d2] = await page.evaluate(() => new Promise((resolve) => {
    requestAnimationFrame(() => {
      const a = window.__speed.dot();
      requestAnimationFrame(() => requestAnimationFrame(() => resolve([a, window.__speed.dot()])));
    });
  }));
  assert.ok(d1 && d2, 'the dot is drawn');
  assert.ok(Math.hypot(d1[0] - d2[0], d1[1] - d2[1]) > 0.01, `dot moved between frames: ${d1} -> ${d2}`);
  await page.waitForTimeout(200);
  assert.notEqual(await pixels(page), reference, 'canvas pixels change while playing');
  await page.click('#play'); // pause
  assert.equal(await page.evaluate(() => window.__speed.playing), false);

  // Scrub: drag on the acceleration plot; all three cursors at the same x, under the mouse.
  await page.locator('#plot-a').scrollIntoViewIfNeeded();
  const box = await page.locator('#plot-a').boundingBox();
  const y = box.y + box.height * 0.4;
  await page.mouse.move(box.x + box.width * 0.3, y);
  await page.mouse.down();
  for (let k = 1; k <= 8; k++) await page.mouse.move(box.x + box.width * (0.3 + 0.04 * k), y);
  const mouseX = box.x + box.width * 0.62;
  await page.mouse.up();
  await settle(page);
  const t = await page.evaluate(() => window.__speed.t);
  assert.ok(t > 0.45 && t < 0.75, `scrubbed t = ${t}`);
  const xs = await page.evaluate(() => window.__speed.cursorXs());
  assert.equal(xs.length, 3);
  for (const x of xs) {
    assert.ok(Math.abs(x - xs[0]) < 0.5, `cursors at one x: ${xs}`);
    assert.ok(Math.abs(x - mouseX) < 1.5, `cursor under the mouse: ${x} vs ${mouseX}`);
  }
  // The dot on the path is the motion's position at that t.
  const [dot, expect] = await page.evaluate(() => {
    const s = window.__speed;
    const p = s.position(s.t);
    const c = document.getElementById('stage').getBoundingClientRect();
    const q = s.toScreen(p);
    return [s.dot(), [c.left + q[0], c.top + q[1]]];
  });
  assert.ok(Math.hypot(dot[0] - expect[0], dot[1] - expect[1]) < 0.01, `dot at motion.position(t): ${dot} vs ${expect}`);
  await page.waitForFunction(() => location.search.includes('t='), null, { timeout: 3000 });

  // Switching the ease family changes the plots; every family builds without an error.
  let previous = await plotValues(page);
  assert.ok(previous, 'plots drawn');
  for (const e of ['constAccel', 'sine', 'cubicBezier', 'steps', 'penner', 'keys', 'velocity', 'spring', 'sineConstant']) {
    await page.selectOption('select[data-key="e"]', e);
    await settle(page);
    assert.equal((await pageState(page)).e, e);
    const st = await statusText(page);
    assert.ok(!st.startsWith('error'), `${e}: ${st}`);
    const now = await plotValues(page);
    assert.ok(now, `${e} plots`);
    assert.notDeepEqual(now, previous, `${e} changes the plots`);
    previous = now;
  }
  // Presets set the parameters.
  await page.selectOption('select[data-key="e"]', 'cubicBezier');
  await page.click('#presets button[data-preset="ease-in-out"]');
  await settle(page);
  const bz = await pageState(page);
  assert.deepEqual([bz.x1, bz.y1, bz.x2, bz.y2], [0.42, 0, 0.58, 1]);
  assert.equal(await page.inputValue('#out-bezier'), 'cubic-bezier(0.42, 0, 0.58, 1)');

  // linear(): non-empty, valid CSS, and the easing of the CSS-driven preview.
  const lin = await page.inputValue('#out-linear');
  assert.match(lin, /^linear\(.+\)$/);
  const check = await page.evaluate((css) => {
    const probe = document.createElement('div');
    probe.style.animationTimingFunction = css;
    const anim = document.getElementById('puck-css').getAnimations()[0];
    return {
      supported: CSS.supports('animation-timing-function', css),
      normalized: probe.style.animationTimingFunction,
      used: anim ? anim.effect.getTiming().easing : null,
    };
  }, lin);
  assert.ok(check.supported, `CSS parses ${lin}`);
  assert.equal(check.used, check.normalized, 'the preview animation runs on the exported linear()');
  // The CSS-driven and library-driven previews show the same place (paused at t).
  for (const tt of [0.2, 0.55, 0.9]) {
    await page.evaluate((v) => window.__speed.setTime(v), tt);
    await settle(page);
    const gap = await page.evaluate(() => window.__speed.previewGap());
    assert.ok(gap.track < 1.5, `linear() track within 1.5 px of ease.at(t) at t=${tt}: ${gap.track}`);
    assert.ok(gap.path < 1.5, `keyframes within 1.5 px of motion.position(t) at t=${tt}: ${gap.path}`);
  }
  // Copy: the clipboard may be unavailable headless; the page still reports.
  await page.click('#copy-linear');
  await page.waitForFunction(() => document.getElementById('copied-linear').textContent !== '', null, { timeout: 3000 });
  assert.match(await page.textContent('#copied-linear'), /copied|selected/);
  const kf = await page.inputValue('#out-keyframes');
  assert.match(kf, /^element\.animate\(\[/);

  // Velocity keys: the normalization report (scale: factor x original distance = 1).
  await page.selectOption('select[data-key="e"]', 'velocity');
  await settle(page);
  const orig = Number(await page.textContent('#orig-distance'));
  const factor = Number((await page.textContent('#norm-factor')).replace('×', ''));
  assert.ok(orig > 0 && Math.abs(orig * factor - 1) < 1e-3, `normalization: ${orig} x ${factor}`);
  // Drag a velocity key up: the distance as drawn grows.
  await page.locator('#keys').scrollIntoViewIfNeeded();
  const kbox = await page.locator('#keys').boundingBox();
  const handle = await page.evaluate(() => window.__speed.keyScreen(1));
  await page.mouse.move(kbox.x + handle[0], kbox.y + handle[1]);
  await page.mouse.down();
  for (let k = 1; k <= 5; k++) await page.mouse.move(kbox.x + handle[0], kbox.y + handle[1] - 5 * k);
  await page.mouse.up();
  await settle(page);
  const orig2 = Number(await page.textContent('#orig-distance'));
  assert.ok(orig2 > orig, `dragging a key up adds distance: ${orig} -> ${orig2}`);

  // The URL holds the state; a reload restores it, pixels included.
  await page.evaluate(() => window.__speed.flushUrl());
  const shared = page.url();
  assert.match(shared, /e=velocity/);
  assert.match(shared, /vk=/);
  const before = await pageState(page);
  const beforePx = await pixels(page);
  await gotoSpeed(page, new URL(shared).search);
  assert.deepEqual(await pageState(page), before);
  assertSamePixels(await pixels(page), beforePx, 'same canvas after reload');

  // Pins: a fit with one residual per pin; a click places another pin.
  await page.selectOption('select[data-key="src"]', 'pins');
  await settle(page);
  const pins = (await pageState(page)).pins.length;
  assert.equal(await page.locator('#residuals tbody tr').count(), pins);
  await page.locator('#stage').scrollIntoViewIfNeeded();
  const stage = await page.locator('#stage').boundingBox();
  const [px, py] = await page.evaluate(() => window.__speed.toScreen([80, 92]));
  await page.mouse.click(stage.x + px, stage.y + py);
  await settle(page);
  assert.equal((await pageState(page)).pins.length, pins + 1);
  assert.equal(await page.locator('#residuals tbody tr').count(), pins + 1);
  assert.ok(!(await statusText(page)).startsWith('error'), await statusText(page));

  const live1 = await page.evaluate(() => window.__speed.liveInstances());
  assert.ok(live1 <= Math.max(live0, 3) + 1, `live instances bounded: ${live0} -> ${live1}`);

  // Reset: defaults and a clean URL.
  await page.click('#reset');
  await settle(page);
  assert.deepEqual(await pageState(page), initial);
  assert.equal(new URL(page.url()).search, '');
  assert.deepEqual(problems, []);
  await page.close();
});

// Viewport position of key i in the key editor.
async function keyAt(page, i) {
  const box = await page.locator('#keys').boundingBox();
  const [x, y] = await page.evaluate((k) => window.__speed.keyScreen(k), i);
  return [box.x + x, box.y + y];
}

test('key editor: velocity end keys stay at t = 0 and 1 and are never deleted; keys stay in t order; arrows nudge', async () => {
  const { page, problems } = await openPage();
  await gotoSpeed(page, '?e=velocity');
  await page.locator('#keys').scrollIntoViewIfNeeded();
  const s0 = await pageState(page);
  const n = s0.vk.length;
  // Drag the first key right and up: its t stays 0, its v follows.
  const [x0, y0] = await keyAt(page, 0);
  await page.mouse.move(x0, y0);
  await page.mouse.down();
  for (let k = 1; k <= 5; k++) await page.mouse.move(x0 + 10 * k, y0 - 6 * k);
  await page.mouse.up();
  await settle(page);
  const s1 = await pageState(page);
  assert.equal(s1.vk[0][0], 0, 'the first key stays at t = 0');
  assert.ok(s1.vk[0][1] > s0.vk[0][1], `its v rose: ${s0.vk[0][1]} -> ${s1.vk[0][1]}`);
  // Delete on it does nothing; the keyboard selection is that key.
  await page.keyboard.press('Delete');
  await settle(page);
  assert.equal((await pageState(page)).vk.length, n, 'an end key is never deleted');
  // Key 1 dragged far right stops 0.01 before key 2.
  const [x1, y1] = await keyAt(page, 1);
  await page.mouse.move(x1, y1);
  await page.mouse.down();
  for (let k = 1; k <= 10; k++) await page.mouse.move(x1 + 60 * k, y1);
  await page.mouse.up();
  await settle(page);
  const s2 = await pageState(page);
  assert.ok(Math.abs(s2.vk[1][0] - (s2.vk[2][0] - 0.01)) < 1e-9, `key 1 at ${s2.vk[1][0]}, key 2 at ${s2.vk[2][0]}`);
  // ArrowLeft moves it back by one pixel of t (at least 0.001).
  await page.keyboard.press('ArrowLeft');
  await settle(page);
  const s3 = await pageState(page);
  assert.ok(s3.vk[1][0] < s2.vk[1][0] && s3.vk[1][0] > s2.vk[1][0] - 0.02, `nudged: ${s2.vk[1][0]} -> ${s3.vk[1][0]}`);
  assert.equal(s3.vk[1][1], s2.vk[1][1]);
  // A click between keys 0 and 1 adds a key there, in t order.
  const [a] = await keyAt(page, 0);
  const [b] = await keyAt(page, 1);
  const box = await page.locator('#keys').boundingBox();
  await page.mouse.click((a + b) / 2, box.y + box.height / 2);
  await settle(page);
  const s4 = await pageState(page);
  assert.equal(s4.vk.length, n + 1);
  const ts = s4.vk.map((r) => r[0]);
  assert.deepEqual(ts, [...ts].sort((p, q) => p - q), `keys in t order: ${ts}`);
  assert.ok(ts[1] > 0 && ts[1] < s3.vk[1][0], `the new key is key 1: ${ts}`);
  // Deleting it (selected by the click) gives the keys back.
  await page.keyboard.press('Delete');
  await settle(page);
  assert.deepEqual((await pageState(page)).vk, s3.vk);
  assert.deepEqual(problems, []);
  await page.close();
});

test('phone: swipes over the path and the key editor scroll, a touch on a key drags it, a tap adds one', async () => {
  const { page, problems } = await openPage();
  await page.setViewportSize({ width: 390, height: 844 });
  await gotoSpeed(page, '?e=velocity');
  const touch = await touchScreen(page);
  const s0 = await pageState(page);
  // The path canvas: a swipe from its top-left corner (no point there) scrolls.
  const stage = await page.locator('#stage').boundingBox();
  const y0 = await page.evaluate(() => window.scrollY);
  await touch(Array.from({ length: 10 }, (_, k) => [stage.x + 12, stage.y + stage.height - 12 - 10 * k]));
  const y1 = await scrollAtRest(page, y0);
  assert.ok(y1 > y0 + 20, `a swipe over the path scrolled (${y0} -> ${y1})`);
  await settle(page);
  assert.deepEqual(await pageState(page), s0, 'the swipe edited nothing');

  // The key editor: a swipe from below the curve, away from the keys, scrolls.
  await page.locator('#keys').scrollIntoViewIfNeeded();
  await settle(page);
  const keys = await page.locator('#keys').boundingBox();
  const [k1x] = await keyAt(page, 1);
  const [k2x] = await keyAt(page, 2);
  const sx = (k1x + k2x) / 2;
  const y2 = await page.evaluate(() => window.scrollY);
  await touch(Array.from({ length: 8 }, (_, k) => [sx, keys.y + keys.height - 30 - 8 * k]));
  const y3 = await scrollAtRest(page, y2);
  assert.ok(y3 > y2 + 20, `a swipe over the keys scrolled (${y2} -> ${y3})`);
  await settle(page);
  assert.deepEqual(await pageState(page), s0, 'the swipe edited no key');

  // A touch on key 1 drags it up, without scrolling.
  const [hx, hy] = await keyAt(page, 1);
  const y4 = await page.evaluate(() => window.scrollY);
  await touch(Array.from({ length: 6 }, (_, k) => [hx, hy - 5 * k]));
  await settle(page);
  const s1 = await pageState(page);
  assert.ok(s1.vk[1][1] > s0.vk[1][1], `key 1 dragged up: ${s0.vk[1]} -> ${s1.vk[1]}`);
  assert.equal(await page.evaluate(() => window.scrollY), y4, 'the drag did not scroll');
  // A tap between keys 1 and 2 adds a key.
  const [a] = await keyAt(page, 1);
  const [b] = await keyAt(page, 2);
  const kb = await page.locator('#keys').boundingBox();
  await touch([[(a + b) / 2, kb.y + kb.height - 40]]);
  await settle(page);
  assert.equal((await pageState(page)).vk.length, s0.vk.length + 1, 'the tap added a key');
  await page.click('button.undo');
  await settle(page);
  assert.deepEqual((await pageState(page)).vk, s1.vk, 'Undo takes the key away');
  assert.deepEqual(problems, []);
  await page.close();
});

// Selects whose box is narrower than their longest option's text (the select's own font, as
// a canvas measures it) plus its padding and 16 px for the arrow: those cut an option off.
const clippedSelects = (page) => page.evaluate(() => {
  const c = document.createElement('canvas').getContext('2d');
  return [...document.querySelectorAll('select')].filter((s) => s.offsetParent).flatMap((s) => {
    const cs = getComputedStyle(s);
    c.font = `${cs.fontWeight} ${cs.fontSize} ${cs.fontFamily}`;
    const text = Math.max(...[...s.options].map((o) => c.measureText(o.textContent).width));
    const need = text + parseFloat(cs.paddingLeft) + parseFloat(cs.paddingRight) + 16;
    return s.clientWidth < need ? [`${s.dataset.key}: ${s.clientWidth} px < ${Math.ceil(need)} px`] : [];
  });
});

test('no select cuts its options off (Keyframes among them), desktop and phone', async () => {
  const { page, problems } = await openPage();
  for (const [width, height] of [[1280, 800], [961, 800], [390, 844]]) {
    await page.setViewportSize({ width, height });
    await gotoSpeed(page, '?e=velocity');
    assert.deepEqual(await clippedSelects(page), [], `at ${width} x ${height}`);
  }
  assert.deepEqual(problems, []);
  await page.close();
});

test('garbage in the URL falls back to the defaults without errors', async () => {
  const { page, problems } = await openPage();
  await gotoSpeed(page);
  const defaults = await pageState(page);
  const reference = await pixels(page);
  const garbage = '?src=teleport&pf=spiral&p=1,2;3&e=warp&k1=NaN&k2=1e999&t1=--3&x1=2e&y1=x&n=0.5&jump=sideways' +
    '&pn=easeInOutNothing&dk=0,0;0,1&vk=0.5,1;1,1&norm=maybe&vfix=-1.5&pins=2,3,4&deg=9.5&dur=&t=7t&tol=5&km=teleport&extra=1';
  await gotoSpeed(page, garbage);
  assert.deepEqual(await pageState(page), defaults);
  // A notice names the parts the page could not use; the address is clean again.
  assert.match(await page.locator('#url-notice').textContent(), /src=teleport is not valid/);
  assert.equal(new URL(page.url()).search, '');
  assertSamePixels(await pixels(page), reference, 'garbage URL draws the defaults');
  assert.equal(await statusText(page), '');
  // Numbers outside their sliders are clamped to them.
  await gotoSpeed(page, '?t1=-3&deg=9&dur=0&t=7&n=0');
  assert.deepEqual(await pageState(page), { ...defaults, t1: 0, deg: 5, dur: 0.5, t: 1, n: 1 });
  assert.deepEqual(problems, []);
  await page.close();
});

test('easing editing: cubic-bezier handles and typed text, gallery, compare, autoscale, readouts, linear() size, undo', async () => {
  const { page, problems } = await openPage();
  await gotoSpeed(page, '?e=cubicBezier');
  const s0 = await pageState(page);
  // Drag the first handle (x1, y1) on the s plot: up and to the right.
  const box = await page.locator('#plot-s').boundingBox();
  const h = await page.evaluate(() => window.__speed.bezierScreen(0));
  assert.ok(h, 'the handles are drawn for cubic-bezier');
  await page.mouse.move(box.x + h[0], box.y + h[1]);
  await page.mouse.down();
  for (let k = 1; k <= 8; k++) await page.mouse.move(box.x + h[0] + 8 * k, box.y + h[1] - 3 * k);
  await page.mouse.up();
  await settle(page);
  const s1 = await pageState(page);
  assert.ok(s1.x1 > s0.x1 + 0.05 && s1.y1 > s0.y1 + 0.05, `handle moved x1, y1: ${s1.x1}, ${s1.y1}`);
  assert.equal(s1.t, s0.t, 'dragging a handle does not scrub time');
  assert.equal(await page.inputValue('#bezier-text'), `cubic-bezier(${s1.x1}, ${s1.y1}, ${s1.x2}, ${s1.y2})`);
  assert.equal(await page.inputValue('#out-bezier'), `cubic-bezier(${s1.x1}, ${s1.y1}, ${s1.x2}, ${s1.y2})`);
  // Undo takes the whole drag back in one step.
  await page.click('button.undo');
  await settle(page);
  assert.deepEqual(await pageState(page), s0);
  // Typed text; a bad one says why in UI words and changes nothing.
  await page.fill('#bezier-text', 'cubic-bezier(0.1, 0.7, 1, 0.1)');
  await page.press('#bezier-text', 'Enter');
  await settle(page);
  const s2 = await pageState(page);
  assert.deepEqual([s2.x1, s2.y1, s2.x2, s2.y2], [0.1, 0.7, 1, 0.1]);
  await page.fill('#bezier-text', 'cubic-bezier(1.5, 0, 0, 1)');
  await page.press('#bezier-text', 'Enter');
  assert.match(await page.textContent('#bezier-error'), /between 0 and 1/);
  assert.deepEqual(await pageState(page), s2);

  // Gallery: one thumbnail per built-in ease; a click sets it. easeOutBack overshoots s = 1
  // and every sample of it stays inside the autoscaled s plot.
  const n = await page.locator('#gallery button').count();
  const pennerCount = await page.evaluate(() => window.__speed.ib.pennerNames().length);
  assert.equal(n, 9 + pennerCount, 'nine families and every Penner equation');
  await page.click('#gallery button[data-ease="easeOutBack"]');
  await settle(page);
  const s3 = await pageState(page);
  assert.equal(s3.e, 'penner');
  assert.equal(s3.pn, 'easeOutBack');
  assert.equal(await page.getAttribute('#gallery button[data-ease="easeOutBack"]', 'aria-pressed'), 'true');
  const maxS = await page.evaluate(() => Math.max(...window.__speed.model.plots.s));
  assert.ok(maxS > 1.05, `easeOutBack overshoots: ${maxS}`);
  for (const w of ['s', 'v', 'a']) assert.equal(await page.evaluate((x) => window.__speed.insidePlot(x), w), 1, `${w} plot holds every sample`);
  await page.click('#gallery button[data-ease="easeOutElastic"]');
  await settle(page);
  for (const w of ['s', 'v', 'a']) assert.equal(await page.evaluate((x) => window.__speed.insidePlot(x), w), 1, `elastic: ${w} plot holds every sample`);
  // The read-outs sit beside the plots (HTML), naming the value at the cursor.
  assert.match(await page.textContent('#readout-s'), /^s\(\d\.\d\d\) = -?\d/);
  // Compare with another ease: its curves are computed and drawn dashed.
  await page.selectOption('select[data-key="cmp"]', 'ease-in-out');
  await settle(page);
  const cmp = await page.evaluate(() => ({ s: window.__speed.model.plots.cmpS?.length, label: window.__speed.model.plots.cmpLabel }));
  assert.equal(cmp.label, 'CSS ease-in-out');
  assert.ok(cmp.s > 100);
  // linear(): its size in characters is shown and is the text's length; fewer digits than
  // the library's 6 significant ones.
  const lin = await page.inputValue('#out-linear');
  const info = await page.textContent('#linear-info');
  const chars = Number(/(\d+) characters/.exec(info)[1]);
  assert.equal(chars, lin.length);
  const six = Number(/6 digits: (\d+)/.exec(info)[1]);
  assert.ok(chars < six, `rounded linear() is shorter: ${chars} < ${six}`);
  assert.ok(await page.evaluate((css) => CSS.supports('animation-timing-function', css), lin));
  assert.deepEqual(problems, []);
  await page.close();
});
