// bench/node/startup_browser.mjs: the browser half of topics/startup.mjs. Serves the
// repository with scripts/serve.mjs (the .wasm cacheable, as the playground serves it), opens
// a plain page that imports the package (dist/js/index.js) through an import map, and times in Chromium:
// import + load(), and the first (cold) and settled (warm) call of the morph frame and the
// cubic-bezier ease. Visit 1 starts from an empty profile; visit 2 is the same page again in
// the same profile after a pause, when Chromium may use its code cache for the .wasm (the
// compiled, optimized code it stored after visit 1).
import { mkdtempSync, mkdirSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { startServer } from '../../scripts/serve.mjs';

const ms = (x) => `${x.toFixed(x < 10 ? 2 : 1)} ms`;
const BROWSER_KERNELS = ['morph frame (512^2, 4 line pairs)', 'cubic-bezier ease (make + one value)'];

const REPO = fileURLToPath(new URL('../..', import.meta.url));

// The page is served, not routed: Playwright turns Chromium's HTTP cache (and with it the code
// cache) off for a context with routes. A folder of links to the package plus the page.
export async function browserStartup(kernelsSource, { visits = 2, pauseMs = 4000 } = {}) {
  const root = mkdtempSync(join(tmpdir(), 'inbetween-bench-root-'));
  mkdirSync(join(root, 'wasm'));
  symlinkSync(join(REPO, 'wasm/js'), join(root, 'wasm/js'));
  symlinkSync(join(REPO, 'dist'), join(root, 'dist'));
  mkdirSync(join(root, 'web'));
  const server = await startServer({ port: 0, root });
  const userDataDir = mkdtempSync(join(tmpdir(), 'inbetween-bench-chromium-'));
  const context = await chromium.launchPersistentContext(userDataDir, {
    executablePath: '/usr/bin/chromium',
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update',
      '--disable-sync', '--no-first-run'],
  });
  const pageUrl = `${server.url}web/__startup-bench.html`;
  const html = `<!doctype html><meta charset="utf-8"><title>startup bench</title>
<script type="importmap">{ "imports": { "inbetween": "/dist/js/index.js" } }</script>
<script type="module">
${kernelsSource}
const t0 = performance.now();
const { load } = await import('inbetween');
const ib = await load();
const result = { loadMs: performance.now() - t0, kernels: {} };
const entry = performance.getEntriesByType('resource').find((e) => e.name.endsWith('/dist/inbetween.wasm'));
result.wasmTransferBytes = entry ? entry.transferSize : null;
for (const name of ${JSON.stringify(BROWSER_KERNELS)}) {
  const run = KERNELS[name](ib);
  let t = performance.now(); run(); const cold = performance.now() - t;
  const warm = [];
  for (let i = 0; i < 15; i++) { t = performance.now(); run(); warm.push(performance.now() - t); }
  warm.sort((a, b) => a - b);
  result.kernels[name] = { cold, warm: warm[7] };
}
window.__startup = result;
</script>`;
  const results = [];
  try {
    writeFileSync(join(root, 'web/__startup-bench.html'), html);
    for (let v = 0; v < visits; v++) {
      const page = await context.newPage();
      await page.goto(pageUrl);
      await page.waitForFunction(() => window.__startup, null, { timeout: 120000 });
      results.push(await page.evaluate(() => window.__startup));
      await page.close();
      await new Promise((r) => setTimeout(r, pauseMs));  // lets Chromium write its code cache
    }
  } finally {
    await context.close();
    await server.close();
    rmSync(userDataDir, { recursive: true, force: true });
    rmSync(root, { recursive: true, force: true });
  }
  console.log('\n## startup: Chromium (headless), a page importing the package, visit 1 = empty profile, visit 2 = same profile');
  console.log('visit  import+load()  .wasm transferred   ' + BROWSER_KERNELS.map((k) => `${k.split(' (')[0]}: cold / warm`).join('   '));
  results.forEach((r, i) => {
    const k = BROWSER_KERNELS.map((name) => `${ms(r.kernels[name].cold)} / ${ms(r.kernels[name].warm)} (${(r.kernels[name].cold / r.kernels[name].warm).toFixed(1)}x)`);
    console.log(`${String(i + 1).padEnd(7)}${ms(r.loadMs).padStart(12)}  ${String(r.wasmTransferBytes ?? '?').padStart(12)} B       ${k.join('      ')}`);
  });
  return results;
}
