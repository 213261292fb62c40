// SPDX-License-Identifier: MIT
// scripts/longtasks.mjs: every playground page's long tasks and long animation frames while
// its heaviest build or interaction runs, in headless Chromium (tests/browser/longtasks.mjs
// explains the parts). Prints one line per page and the machine's load average.
//
//   node scripts/longtasks.mjs [page ...]     (run it under flock /work/coord/heavy.lock)
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir, loadavg } from 'node:os';
import { join } from 'node:path';
import { chromium } from 'playwright-core';
import { startServer } from './serve.mjs';
import { WATCH, mark, entries, describe } from '../tests/browser/longtasks.mjs';
import { SCENARIOS } from '../tests/browser/scenarios.mjs';

const only = process.argv.slice(2);
const server = await startServer({ port: 0 });
const dir = mkdtempSync(join(tmpdir(), 'inbetween-longtasks-'));
const context = await chromium.launchPersistentContext(dir, {
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium', headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run'],
  viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1,
});
if (process.env.INBETWEEN_TEST_HOOKS !== '0') await context.addInitScript(() => { window.__inbetweenTest = true; });
await context.addInitScript(WATCH);
try {
  for (const s of SCENARIOS) {
    if (only.length && !only.includes(s.key)) continue;
    const page = await context.newPage();
    page.on('pageerror', (e) => console.log(`  pageerror: ${e.message}`));
    await page.goto(`${server.url}${s.path}`);
    await page.waitForFunction((f) => window[f] === true || document.body.dataset.ready === 'error', s.ready, { timeout: 60000 });
    await page.waitForTimeout(500);
    const t0 = await mark(page);
    const load0 = loadavg()[0];
    await s.run(page);
    const got = await entries(page, t0);
    console.log(`${describe(`${s.name} [${s.what}]`, got)}; load ${load0.toFixed(1)}`);
    if (process.env.RAW) console.log(JSON.stringify({ tasks: got.tasks.map((t) => t.map(Math.round)), frames: got.frames.map((f) => [Math.round(f.start), Math.round(f.duration), Math.round(f.renderStart), Math.round(f.styleAndLayoutStart)]) }));
    if (process.env.VERBOSE) {
      const top = got.frames.sort((a, b) => b.duration - a.duration).slice(0, 3);
      for (const f of top) console.log('   ', Math.round(f.duration), 'render at', Math.round(f.renderStart - f.start), 'style at', Math.round(f.styleAndLayoutStart - f.start), JSON.stringify(f.scripts.map((x) => [Math.round(x.ms), x.where, Math.round(x.start - f.start)])));
    }
    await page.close();
  }
} finally {
  await context.close();
  await server.close();
  rmSync(dir, { recursive: true, force: true });
}
