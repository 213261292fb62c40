#!/usr/bin/env node
// SPDX-License-Identifier: MIT
// scripts/thumbnails.mjs: the figure index's thumbnails, web/thumbs/fig-N.png, made from the
// live states in web/figures.json by headless Chromium (playwright-core with Debian's
// /usr/bin/chromium; no browser is downloaded).
//
//   node scripts/thumbnails.mjs                 every figure that opens a page
//   node scripts/thumbnails.mjs 31 51 113       only these figures
//   node scripts/thumbnails.mjs --shots DIR     also a full-window screenshot of each state
//                                               in DIR (to look at the states, not checked in)
//
// Needs dist/inbetween.mjs and dist/inbetween.wasm (npm run build). Each page is opened at
// 1280 x 900 in its figure's state (figures.html's link: PAGE?STATE&figure=N), and once it
// is ready (body data-ready),
// the top 16:10 of its .stage section (or of the element f.shot names) is scaled to fit
// 240 x 150 in the browser and written as
// an indexed PNG (scripts/png8.mjs), a few kB each. A page that fails to start, logs a
// console error or shows an error status fails the run (exit 1) and keeps its old thumbnail.
// Set CHROMIUM for another browser binary.
import { mkdirSync, readFileSync, writeFileSync, existsSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { startServer } from './serve.mjs';
import { encodePng8 } from './png8.mjs';

const REPO = resolve(fileURLToPath(new URL('..', import.meta.url)));
const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';
const WIDTH = 240;
const HEIGHT = 150;

const args = process.argv.slice(2);
let shotsDir = null;
const only = new Set();
for (let i = 0; i < args.length; i++) {
  if (args[i] === '--shots') shotsDir = args[++i];
  else if (/^\d+$/.test(args[i])) only.add(Number(args[i]));
  else {
    console.error(`thumbnails: unknown argument '${args[i]}' (expected figure numbers or --shots DIR)`);
    process.exit(2);
  }
}
if (!existsSync(CHROMIUM)) {
  console.error(`thumbnails: Chromium not found at ${CHROMIUM} (apt-get install chromium, or set CHROMIUM)`);
  process.exit(1);
}

const { figures } = JSON.parse(readFileSync(join(REPO, 'web/figures.json'), 'utf8'));
const todo = figures.filter((f) => f.page && (only.size === 0 || only.has(f.n)));
const outDir = join(REPO, 'web/thumbs');
mkdirSync(outDir, { recursive: true });
if (shotsDir) mkdirSync(shotsDir, { recursive: true });

const href = (f) => `web/${f.page}?${f.state ? `${f.state}&` : ''}figure=${f.n}`;

const server = await startServer({ port: 0 });
const browser = await chromium.launch({
  executablePath: CHROMIUM,
  headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update', '--no-first-run'],
});
const context = await browser.newContext({ viewport: { width: 1280, height: 900 }, deviceScaleFactor: 1 });
const failed = [];
let bytes = 0;
try {
  for (const f of todo) {
    const page = await context.newPage();
    const problems = [];
    page.on('console', (m) => { if (m.type() === 'error') problems.push(m.text()); });
    page.on('pageerror', (e) => problems.push(e.message));
    try {
      await page.goto(server.url + href(f));
      await page.waitForFunction(() => document.body.dataset.ready, null, { timeout: 30000 });
      await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
      await page.waitForTimeout(300);
      const state = await page.evaluate(() => ({
        ready: document.body.dataset.ready,
        status: document.getElementById('status')?.dataset.kind === 'error' ? document.getElementById('status').textContent : '',
      }));
      if (state.ready !== 'true') problems.push(`page did not start: ${state.status}`);
      else if (state.status) problems.push(`error shown: ${state.status}`);
      if (shotsDir) await page.screenshot({ path: join(shotsDir, `fig-${f.n}.png`) });
      const png = await page.locator(f.shot || '.stage').first().screenshot();
      // Crop to the top 16:10 and scale down in the browser (its resampling is good), read
      // the pixels back.
      const rgba = await page.evaluate(async ({ b64, w, h }) => {
        const img = new Image();
        img.src = `data:image/png;base64,${b64}`;
        await img.decode();
        const c = document.createElement('canvas');
        c.width = w;
        c.height = h;
        const ctx = c.getContext('2d');
        ctx.imageSmoothingQuality = 'high';
        ctx.fillStyle = '#fdfdfb';
        ctx.fillRect(0, 0, w, h);
        const sh = Math.min(img.height, (img.width * h) / w);
        const s = Math.min(w / img.width, h / sh);
        ctx.drawImage(img, 0, 0, img.width, sh, (w - img.width * s) / 2, (h - sh * s) / 2, img.width * s, sh * s);
        return Array.from(ctx.getImageData(0, 0, w, h).data);
      }, { b64: png.toString('base64'), w: WIDTH, h: HEIGHT });
      if (problems.length) throw new Error(problems.join('; '));
      const out = encodePng8(Uint8Array.from(rgba), WIDTH, HEIGHT);
      writeFileSync(join(outDir, `fig-${f.n}.png`), out);
      bytes += out.length;
      console.log(`fig ${f.n}: ${out.length} bytes`);
    } catch (err) {
      failed.push(f.n);
      console.error(`fig ${f.n} (${href(f)}): ${err.message}`);
    } finally {
      await page.close();
    }
  }
} finally {
  await context.close();
  await browser.close();
  await server.close();
}
console.log(`thumbnails: ${todo.length - failed.length} of ${todo.length} written to web/thumbs/ (${(bytes / 1024).toFixed(0)} KiB)`);
if (failed.length) {
  console.error(`thumbnails: failed: ${failed.join(', ')}`);
  process.exit(1);
}
