// SPDX-License-Identifier: MIT
// tests/browser/harness.mjs: shared set-up for the browser tests (not a test file itself).
//
// useBrowser() registers node:test before/after hooks that start scripts/serve.mjs on a free
// port and one headless Chromium (playwright-core) context, and returns url() for the
// server and openPage() for a fresh page that records its problems. The other exports are
// small page helpers the demo tests share: waiting until a page is ready, settling
// renders, reading / comparing canvas pixels, touch swipes that must scroll, labels that must
// not cover a drawing, and counting the 3D views' renders.
// Pages see window.__inbetweenTest = true (kit/view3d.js then preserves the drawing buffer).
//
// Set CHROMIUM to use another browser binary, INBETWEEN_SERVE_ROOT to serve another folder,
// INBETWEEN_SERVE_ISOLATED=1 to serve the pages cross-origin isolated (scripts/serve.mjs).
import { before, after } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { chromium } from 'playwright-core';
import { startServer } from '../../scripts/serve.mjs';

const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';
const root = process.env.INBETWEEN_SERVE_ROOT;
const isolated = process.env.INBETWEEN_SERVE_ISOLATED === '1';  // pages cross-origin isolated

// Call once at the top level of a test file.
export function useBrowser() {
  let server;
  let context;
  let userDataDir;

  before(async () => {
    assert.ok(existsSync(CHROMIUM), `Chromium not found at ${CHROMIUM}`);
    server = await startServer({ port: 0, isolated, ...(root ? { root } : {}) });
    userDataDir = mkdtempSync(join(tmpdir(), 'inbetween-chromium-'));
    context = await chromium.launchPersistentContext(userDataDir, {
      executablePath: CHROMIUM,
      headless: true,
      args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking',
        '--disable-component-update', '--disable-sync', '--no-first-run'],
      viewport: { width: 1280, height: 900 },
      deviceScaleFactor: 1,
    });
    // The 3D views keep their drawing buffer (readable by toDataURL) only under test.
    await context.addInitScript(() => { window.__inbetweenTest = true; });
  });

  after(async () => {
    await context?.close();
    await server?.close();
    if (userDataDir) rmSync(userDataDir, { recursive: true, force: true });
  });

  return {
    // The server's address (ends in "/") followed by path.
    url: (path = '') => `${server.url}${path}`,
    // A page that records console errors, page errors and failed requests in problems.
    async openPage() {
      const page = await context.newPage();
      const problems = [];
      page.on('console', (m) => {
        if (m.type() === 'error') problems.push(`console.error: ${m.text()}`);
      });
      page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
      page.on('requestfailed', (r) => problems.push(`request failed: ${r.url()} ${r.failure()?.errorText}`));
      page.on('response', (r) => {
        if (r.status() >= 400) problems.push(`HTTP ${r.status()}: ${r.url()}`);
      });
      return { page, problems };
    },
  };
}

// Waits until window[flag] === true.
export const waitForReady = (page, flag) =>
  page.waitForFunction((f) => window[f] === true, flag, { timeout: 15000 });

// Waits until window[flag] === true or the page reports a failed start (body data-ready
// "error"); fails with the #status text unless body data-ready is "true".
export async function waitForReadyOrError(page, flag) {
  await page.waitForFunction((f) => window[f] === true || document.body.dataset.ready === 'error', flag, { timeout: 15000 });
  const status = await page.evaluate(() => document.getElementById('status').textContent);
  assert.equal(await page.evaluate(() => document.body.dataset.ready), 'true', `page failed: ${status}`);
}

// Two animation frames: every scheduled render has run; on a page whose builds run in a
// worker (web/kit/offthread.js), after those builds and the frames they schedule.
export const settle = (page) => page.evaluate(async () => {
  const frames = () => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
  await frames();
  for (let i = 0; i < 100 && window.__offThreadBusy; i++) {
    await window.__offThreadIdle();
    await frames();
  }
});

// The #status element as "kind: text", or '' while it is hidden; for a library error the
// text is the library's own message (its details line, kit/status.js), which the tests match.
export const statusText = (page) => page.evaluate(() => {
  const el = document.getElementById('status');
  return el.hidden ? '' : `${el.dataset.kind}: ${el.dataset.message ?? el.textContent}`;
});

// The #status line as the user reads it (without the details), or '' while it is hidden.
export const statusLineText = (page) => page.evaluate(() => {
  const el = document.getElementById('status');
  return el.hidden ? '' : (el.querySelector('.status-text')?.textContent ?? el.textContent);
});

// The canvas with this id as a PNG data URL.
export const canvasPixels = (page, id) =>
  page.evaluate((i) => document.getElementById(i).toDataURL('image/png'), id);

// Share of the canvas's pixels that differ from the background colour (#fdfdfb).
export const inkedShare = (page, id) => page.evaluate((i) => {
  const src = document.getElementById(i);
  const c = document.createElement('canvas');
  c.width = src.width;
  c.height = src.height;
  const ctx = c.getContext('2d');
  ctx.drawImage(src, 0, 0);
  const d = ctx.getImageData(0, 0, c.width, c.height).data;
  let n = 0;
  for (let k = 0; k < d.length; k += 4) if (Math.abs(d[k] - 253) + Math.abs(d[k + 1] - 253) + Math.abs(d[k + 2] - 251) > 24) n++;
  return n / (d.length / 4);
}, id);

// Compares two canvas data URLs; on a mismatch both images go to test-results/.
export function assertSamePixels(a, b, what) {
  if (a === b) return;
  const dir = new URL('../../test-results/', import.meta.url);
  mkdirSync(dir, { recursive: true });
  const name = what.replace(/[^a-z0-9]+/gi, '-');
  for (const [tag, d] of [['a', a], ['b', b]]) {
    writeFileSync(new URL(`${name}-${tag}.png`, dir), Buffer.from(d.split(',')[1], 'base64'));
  }
  assert.fail(`${what}: canvas pixels differ (images in test-results/${name}-*.png)`);
}

// How far a swipe has scrolled: window.scrollY plus the scrollTop of the .stage elements (on
// phones the stage is sticky and scrolls inside its 62vh first, kit/kit.css; a swipe over it
// scrolls the stage until its end, then the page).
export const scrollOffset = (page) => page.evaluate(() =>
  window.scrollY + [...document.querySelectorAll('.stage')].reduce((sum, el) => sum + el.scrollTop, 0));

// Scrolls the page and the stages back to the top.
export const scrollHome = (page) => page.evaluate(() => {
  for (const el of document.querySelectorAll('.stage')) el.scrollTop = 0;
  window.scrollTo(0, 0);
});

// scrollOffset(page) once a scroll that started from `from` has come to rest (a touch swipe
// starts scrolling a little after its touches and keeps going with momentum after touchEnd):
// moved away from `from` and unchanged over one `step` ms, or the last value after `max` ms.
export async function scrollAtRest(page, from, { step = 100, max = 3000 } = {}) {
  let y = await scrollOffset(page);
  for (let waited = 0; waited < max; waited += step) {
    await page.waitForTimeout(step);
    const next = await scrollOffset(page);
    if (next === y && next !== from) return y;
    y = next;
  }
  return y;
}

// A one-finger touch driver for a page (CDP touch emulation, as a phone sends touches):
// returns touch(points), which presses at points[0], moves through the rest and lifts.
// Points are viewport CSS pixels; a single point is a tap.
export async function touchScreen(page) {
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Emulation.setTouchEmulationEnabled', { enabled: true, maxTouchPoints: 5 });
  return async (points) => {
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x: points[0][0], y: points[0][1] }] });
    for (const [x, y] of points.slice(1)) {
      await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x, y }] });
    }
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  };
}

// Asserts that a one-finger swipe up from viewport point [x, y] (ten moves of 12 px) scrolls
// the page or its stage (scrollOffset) by more than 20 px once at rest, and leaves what
// readState() reads as it was: a swipe over a picture scrolls, only a touch on a handle edits.
export async function assertSwipeScrolls(page, touch, [x, y], readState) {
  const before = await readState();
  const from = await scrollOffset(page);
  await touch(Array.from({ length: 10 }, (_, k) => [x, y - 12 * k]));
  const to = await scrollAtRest(page, from);
  assert.ok(to > from + 20, `the swipe scrolled (${from} -> ${to})`);
  await settle(page);
  assert.deepEqual(await readState(), before, 'the swipe edited nothing');
}

// Asserts that every element matching one of selectors is visible and covers no drawn pixel
// of the canvas with this id (inkedUnder is 0); what names the case in the messages.
export async function assertLabelsClear(page, id, selectors, what) {
  for (const sel of selectors) {
    assert.equal(await page.locator(sel).isVisible(), true, `${what}: ${sel} shown`);
    assert.equal(await inkedUnder(page, id, sel), 0, `${what}: ${sel} covers drawn pixels`);
  }
}

// Frames drawn so far by the page's 3D views (kit/view3d.js lists them in window.__views3d).
export const renders3d = (page) =>
  page.evaluate(() => (window.__views3d || []).reduce((n, v) => n + v.frames, 0));

// Asserts that an untouched page draws no 3D frame in `ms` (render on change: an idle page
// costs no CPU), and, when poke is given, that poke() makes it draw again.
export async function assertIdle(page, what, { ms = 700, poke = null } = {}) {
  await settle(page);
  const a = await renders3d(page);
  await page.waitForTimeout(ms);
  const b = await renders3d(page);
  assert.equal(b, a, `${what}: ${b - a} 3D frames drawn in ${ms} ms while idle`);
  if (poke) {
    await poke();
    await settle(page);
    assert.ok(await renders3d(page) > b, `${what}: a change draws a frame`);
  }
}

// Share of the canvas's pixels under the element matching selector (its bounding box,
// clipped to the canvas) that differ from the background: 0 when a label covers no drawing.
export const inkedUnder = (page, id, selector) => page.evaluate(([i, sel]) => {
  const src = document.getElementById(i);
  const el = document.querySelector(sel);
  const r = src.getBoundingClientRect();
  const e = el.getBoundingClientRect();
  const sx = src.width / r.width;
  const x0 = Math.max(0, Math.floor((e.left - r.left) * sx));
  const y0 = Math.max(0, Math.floor((e.top - r.top) * sx));
  const x1 = Math.min(src.width, Math.ceil((e.right - r.left) * sx));
  const y1 = Math.min(src.height, Math.ceil((e.bottom - r.top) * sx));
  if (x1 <= x0 || y1 <= y0) return 0;
  const c = document.createElement('canvas');
  c.width = src.width;
  c.height = src.height;
  const ctx = c.getContext('2d');
  ctx.drawImage(src, 0, 0);
  const d = ctx.getImageData(x0, y0, x1 - x0, y1 - y0).data;
  let n = 0;
  for (let k = 0; k < d.length; k += 4) if (Math.abs(d[k] - 253) + Math.abs(d[k + 1] - 253) + Math.abs(d[k + 2] - 251) > 24) n++;
  return n / (d.length / 4);
}, [id, selector]);
