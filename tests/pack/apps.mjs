// SPDX-License-Identifier: MIT
// tests/pack/apps.mjs APP_DIR: the packed package as browser users meet it (the pack stage of
// scripts/test.sh runs this after installing the tarball into APP_DIR).
//
// In APP_DIR it writes and builds small apps, serves APP_DIR over HTTP and runs each in
// headless Chromium (Debian's /usr/bin/chromium through playwright-core):
//   esbuild      a two-line app bundled by esbuild (the .wasm imported as a file asset)
//   vite         a two-line app built by vite (the .wasm found through new URL(..., import.meta.url))
//   vite-easing  the same app on the subpath 'inbetween/easing': it must ship the eases' .wasm only
//   importmap    a plain page importing the installed package through an import map
//   worker       a module Web Worker that loads the package itself
//   module       a worker handed a WebAssembly.Module compiled by the page: load({ wasm: module })
// Each page computes ease-in-out (0.42, 0, 0.58, 1) at 1/2, which is 1/2 by the curve's point
// symmetry, and must fetch the .wasm as its own file (application/wasm). esbuild and vite come
// from the repository's pinned devDependencies. Budget: ~2 min on the 2-core machine.
import assert from 'node:assert/strict';
import { createServer } from 'node:http';
import { mkdirSync, writeFileSync, readFileSync, readdirSync, statSync, mkdtempSync, rmSync, copyFileSync } from 'node:fs';
import { join, resolve, extname, sep } from 'node:path';
import { tmpdir } from 'node:os';
import { fileURLToPath } from 'node:url';
import { gzipSync } from 'node:zlib';
import { chromium } from 'playwright-core';

const REPO = resolve(fileURLToPath(new URL('../..', import.meta.url)));
const APP = resolve(process.argv[2] ?? '');
const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';
const t0 = performance.now();
assert.ok(process.argv[2] && statSync(join(APP, 'node_modules/inbetween/package.json')).isFile(),
  `usage: node tests/pack/apps.mjs APP_DIR (with the package installed in APP_DIR/node_modules)`);

const PROBE = `ib.cubicBezierEase(0.42, 0, 0.58, 1).at(0.5)`;
const write = (rel, text) => {
  mkdirSync(join(APP, rel, '..'), { recursive: true });
  writeFileSync(join(APP, rel), text);
};
const page = (script) => `<!doctype html><meta charset="utf-8"><title>app</title>${script}\n`;

// ---- the apps ----------------------------------------------------------------------------
write('esbuild/main.js', `import { load } from 'inbetween';
import wasm from 'inbetween/inbetween.wasm';
window.__result = load({ wasm }).then((ib) => ${PROBE});
`);
write('vite/main.js', `import { load } from 'inbetween';
window.__result = load().then((ib) => ${PROBE});
`);
write('vite/index.html', page('<script type="module" src="./main.js"></script>'));
write('vite-easing/main.js', `import { load } from 'inbetween/easing';
window.__result = load().then((ib) => ${PROBE});
`);
write('vite-easing/index.html', page('<script type="module" src="./main.js"></script>'));
write('importmap.html', page(`<script type="importmap">{ "imports": { "inbetween": "./node_modules/inbetween/wasm/js/index.js" } }</script>
<script type="module">import { load } from 'inbetween'; window.__result = load().then((ib) => ${PROBE});</script>`));
write('worker.js', `import { load } from './node_modules/inbetween/wasm/js/index.js';
self.onmessage = async (e) => {
  try { const ib = await load(e.data ? { wasm: e.data } : {}); self.postMessage(${PROBE}); }
  catch (err) { self.postMessage('worker failed: ' + err.message); }
};
`);
const inWorker = (makeMessage) => `<script type="module">
const w = new Worker('./worker.js', { type: 'module' });
window.__result = (async () => { const message = ${makeMessage};
  return new Promise((resolve) => { w.onmessage = (e) => resolve(e.data); w.onerror = (e) => resolve('worker error: ' + e.message); w.postMessage(message); }); })();
</script>`;
write('worker.html', page(inWorker('null')));
write('module.html', page(inWorker(`await WebAssembly.compileStreaming(fetch('./node_modules/inbetween/dist/inbetween.wasm'))`)));

// ---- the builds ----------------------------------------------------------------------------
let t = performance.now();
const esbuild = await import('esbuild');
await esbuild.build({ absWorkingDir: APP, entryPoints: ['esbuild/main.js'], bundle: true, format: 'esm',
  loader: { '.wasm': 'file' }, outdir: 'out-esbuild', logLevel: 'warning' });
copyFileSync(join(APP, 'vite/index.html'), join(APP, 'out-esbuild/index.html'));
const esbuildMs = performance.now() - t;
const vite = await import('vite');
const viteBuild = async (app) => {
  const started = performance.now();
  await vite.build({ root: join(APP, app), base: './', configFile: false, logLevel: 'warn',
    build: { outDir: join(APP, `out-${app}`), emptyOutDir: true } });
  return performance.now() - started;
};
const viteMs = await viteBuild('vite');
const viteEasingMs = await viteBuild('vite-easing');

function listing(dir) {
  const out = [];
  const walk = (d) => {
    for (const f of readdirSync(d)) {
      const p = join(d, f);
      if (statSync(p).isDirectory()) walk(p);
      else out.push({ path: p.slice(dir.length + 1), raw: statSync(p).size, gzip: gzipSync(readFileSync(p), { level: 9 }).length });
    }
  };
  walk(dir);
  return out;
}
// Each app ships one .wasm, as its own file: the subpath app the eases' module, not the full one.
const fullWasm = /(^|\/)inbetween(?!-easing)(-[\w-]+)?\.wasm$/, easingWasm = /(^|\/)inbetween-easing(-[\w-]+)?\.wasm$/;
for (const [name, ms, wasmName] of [['out-esbuild', esbuildMs, fullWasm], ['out-vite', viteMs, fullWasm],
  ['out-vite-easing', viteEasingMs, easingWasm]]) {
  const files = listing(join(APP, name));
  console.log(`${name} (built in ${(ms / 1000).toFixed(1)} s):`);
  for (const f of files) console.log(`  ${f.path.padEnd(40)} ${(f.raw / 1000).toFixed(1).padStart(8)} KB  ${(f.gzip / 1000).toFixed(1).padStart(7)} KB gzip`);
  const wasms = files.filter((f) => f.path.endsWith('.wasm'));
  assert.equal(wasms.length, 1, `${name} ships the .wasm once, as its own file`);
  assert.match(wasms[0].path, wasmName, `${name} ships the module of its entry point`);
  assert.ok(!files.some((f) => f.path.endsWith('.js') && /[A-Za-z0-9+/]{10000}/.test(readFileSync(join(APP, name, f.path), 'latin1'))),
    `${name}: no wasm inlined as base64`);
}

// ---- serve and run -------------------------------------------------------------------------
// A static server over APP with the MIME types a CDN sends.
const MIME = { '.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript', '.wasm': 'application/wasm', '.json': 'application/json' };
const server = createServer((req, res) => {
  const path = decodeURIComponent(new URL(req.url, 'http://x').pathname);
  if (path === '/favicon.ico') {  // asked by Chromium for the first page; none here
    res.writeHead(204).end();
    return;
  }
  const file = resolve(APP, '.' + (path.endsWith('/') ? path + 'index.html' : path));
  let body;
  try {
    if (!file.startsWith(APP + sep)) throw new Error('outside');
    body = readFileSync(file);
  } catch {
    res.writeHead(404).end();
    return;
  }
  res.writeHead(200, { 'Content-Type': MIME[extname(file)] ?? 'application/octet-stream' }).end(body);
});
await new Promise((r) => server.listen(0, '127.0.0.1', r));
const base = `http://127.0.0.1:${server.address().port}/`;
const userDataDir = mkdtempSync(join(tmpdir(), 'inbetween-pack-chromium-'));
const browser = await chromium.launchPersistentContext(userDataDir, {
  executablePath: CHROMIUM,
  headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update',
    '--disable-sync', '--no-first-run'],
});
const failures = [];
try {
  for (const [name, path] of [['esbuild', 'out-esbuild/'], ['vite', 'out-vite/'], ['vite-easing', 'out-vite-easing/'],
    ['importmap', 'importmap.html'], ['worker', 'worker.html'], ['module', 'module.html']]) {
    const p = await browser.newPage();
    const problems = [];
    const wasmFetches = [];
    p.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
    p.on('console', (m) => { if (m.type() === 'error') problems.push(`console.error: ${m.text()}`); });
    p.on('response', (r) => {
      if (r.status() >= 400) problems.push(`HTTP ${r.status()} ${r.url()}`);
      if (r.url().endsWith('.wasm')) wasmFetches.push(r.headers()['content-type']);
    });
    const started = performance.now();
    await p.goto(base + path);
    const value = await p.evaluate(() => window.__result);
    const ms = performance.now() - started;
    try {
      assert.equal(typeof value, 'number', `${name}: result ${value}`);
      assert.ok(Math.abs(value - 0.5) < 1e-12, `${name}: ease-in-out at 1/2 = ${value}`);
      assert.ok(wasmFetches.length >= 1 && wasmFetches.every((type) => type === 'application/wasm'), `${name}: .wasm fetched as application/wasm (${wasmFetches})`);
      assert.deepEqual(problems, [], `${name}: page problems`);
      console.log(`pack app ${name}: ok (${ms.toFixed(0)} ms to a result)`);
    } catch (e) {
      failures.push(e.message);
      console.log(`pack app ${name}: FAILED ${e.message}`);
    }
    await p.close();
  }
} finally {
  await browser.close();
  await new Promise((r) => server.close(r));
  rmSync(userDataDir, { recursive: true, force: true });
}
console.log(`pack apps: ${failures.length === 0 ? 'all ok' : `${failures.length} failed`} in ${((performance.now() - t0) / 1000).toFixed(1)} s`);
process.exit(failures.length === 0 ? 0 : 1);
