// SPDX-License-Identifier: MIT
// scripts/longtasks.mjs: every playground page's long tasks and long animation frames while
// its heaviest build or interaction runs, in headless Chromium (tests/browser/longtasks.mjs
// explains the parts): the PerformanceObserver's line and the trace's (each task's wall and
// CPU time) per page, with the machine's load average. INBETWEEN_SERVE_ROOT serves another
// checkout (to compare with main in one run).
//
//   node scripts/longtasks.mjs [page key ...]     (keys: tests/browser/scenarios.mjs)
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir, loadavg } from 'node:os';
import { join } from 'node:path';
import { chromium } from 'playwright-core';
import { startServer } from './serve.mjs';
import { WATCH, mark, entries, describe, startTrace, tasksOf, describeCpu } from '../tests/browser/longtasks.mjs';
import { SCENARIOS } from '../tests/browser/scenarios.mjs';

const only = process.argv.slice(2);
const root = process.env.INBETWEEN_SERVE_ROOT;
const server = await startServer({ port: 0, ...(root ? { root } : {}) });
const dir = mkdtempSync(join(tmpdir(), 'inbetween-longtasks-'));
const context = await chromium.launchPersistentContext(dir, {
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium', headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run'],
  viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1,
});
await context.addInitScript(WATCH);
try {
  for (const s of SCENARIOS) {
    if (only.length && !only.includes(s.key)) continue;
    const page = await context.newPage();
    page.on('pageerror', (e) => console.log(`  pageerror: ${e.message}`));
    await page.goto(`${server.url}${s.path}`);
    await page.waitForFunction((f) => window[f] === true || document.body.dataset.ready === 'error', s.ready, { timeout: 60000 });
    await page.waitForTimeout(500);
    const stop = await startTrace(page);
    const t0 = await mark(page);
    const load0 = loadavg()[0];
    await s.run(page);
    const got = await entries(page, t0);
    const tasks = tasksOf(await stop(), server.url);
    console.log(`${describe(`${s.name} [${s.what}]`, got)}; load ${load0.toFixed(1)}`);
    console.log(`  ${s.name} (trace): ${describeCpu(tasks, 50)}`);
    await page.close();
  }
} finally {
  await context.close();
  await server.close();
  rmSync(dir, { recursive: true, force: true });
}
