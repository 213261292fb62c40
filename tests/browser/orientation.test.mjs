// tests/browser/orientation.test.mjs: the Orientation page in headless Chromium (playwright-core).
//
// Checks: no console or page errors; a WebGL2 context; the views render more than the
// background; the four methods are present and the angular-speed plot has data (finite,
// positive, piecewise constant for slerp); a trackball drag and a slider change the key and
// the picture; Play moves the objects; negating a key without closer() sends piecewise slerp
// the long way (negative dot shown); URL round trip; a garbage URL falls back; no leaks.
//
// Needs dist/inbetween.mjs with the quaternion API and /usr/bin/chromium. Set
// INBETWEEN_SERVE_ROOT to serve another folder (holding web/, wasm/js/, dist/, node_modules/three).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { chromium } from 'playwright-core';
import { startServer } from '../../scripts/serve.mjs';

const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';
const root = process.env.INBETWEEN_SERVE_ROOT;
let server;
let context;
let userDataDir;

before(async () => {
  assert.ok(existsSync(CHROMIUM), `Chromium not found at ${CHROMIUM}`);
  server = await startServer({ port: 0, ...(root ? { root } : {}) });
  userDataDir = mkdtempSync(join(tmpdir(), 'inbetween-chromium-'));
  context = await chromium.launchPersistentContext(userDataDir, {
    executablePath: CHROMIUM,
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking',
      '--disable-component-update', '--disable-sync', '--no-first-run'],
    viewport: { width: 1280, height: 900 },
    deviceScaleFactor: 1,
  });
});

after(async () => {
  await context?.close();
  await server?.close();
  if (userDataDir) rmSync(userDataDir, { recursive: true, force: true });
});

async function openPage() {
  const page = await context.newPage();
  const problems = [];
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console.error: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  page.on('requestfailed', (r) => problems.push(`request failed: ${r.url()} ${r.failure()?.errorText}`));
  page.on('response', (r) => { if (r.status() >= 400) problems.push(`HTTP ${r.status()}: ${r.url()}`); });
  return { page, problems };
}

const settle = (page) => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));

async function goto(page, search = '') {
  await page.goto(`${server.url}web/orientation.html${search}`);
  await page.waitForFunction(() => window.__orientationReady === true || document.body.dataset.ready === 'error', null, { timeout: 15000 });
  const status = await page.evaluate(() => document.getElementById('status').textContent);
  assert.equal(await page.evaluate(() => document.body.dataset.ready), 'true', `page failed: ${status}`);
  await settle(page);
}

const pixels = (page) => page.evaluate(() => document.getElementById('views').toDataURL('image/png'));
// Share of pixels that differ from the background colour (#fdfdfb).
const inked = (page) => page.evaluate(() => {
  const src = document.getElementById('views');
  const c = document.createElement('canvas');
  c.width = src.width;
  c.height = src.height;
  const ctx = c.getContext('2d');
  ctx.drawImage(src, 0, 0);
  const d = ctx.getImageData(0, 0, c.width, c.height).data;
  let n = 0;
  for (let i = 0; i < d.length; i += 4) if (Math.abs(d[i] - 253) + Math.abs(d[i + 1] - 253) + Math.abs(d[i + 2] - 251) > 24) n++;
  return n / (d.length / 4);
});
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

test('garbage URL falls back to the defaults', async () => {
  const { page, problems } = await openPage();
  await goto(page);
  const defaults = await st(page);
  await goto(page, '?k=1,2;x&sel=99&u=7&bk=nan&ax=w&neg=-5&fix=maybe&dur=0&tr=2');
  assert.deepEqual(await st(page), defaults);
  assert.ok((await inked(page)) > 0.03);
  assert.deepEqual(problems, []);
  await page.close();
});

test('landing page links the Orientation demo', async () => {
  const { page, problems } = await openPage();
  await page.goto(`${server.url}web/index.html`);
  const link = page.locator('a[href="orientation.html"]');
  assert.equal(await link.count(), 1);
  await link.click();
  await page.waitForFunction(() => window.__orientationReady === true, null, { timeout: 15000 });
  assert.deepEqual(problems, []);
  await page.close();
});
