// SPDX-License-Identifier: MIT
// tests/pack/apps.mjs APP_DIR: the packed package as browser users meet it (the pack stage of
// scripts/test.sh runs this after installing the tarball into APP_DIR).
//
// In APP_DIR it writes and builds small apps, serves APP_DIR over HTTP and runs each in
// headless Chromium (Debian's /usr/bin/chromium through playwright-core):
//   esbuild      a two-line app bundled by esbuild (the .wasm imported as a file asset)
//   vite         a small app built by vite (the .wasm found through new URL(..., import.meta.url));
//                vite also ships the threaded module's files (load() may default to them), which
//                the page, not cross-origin isolated, must not fetch
//   vite-isolated  the same build served with COOP / COEP: load() runs the threaded module
//                (threads = the hardware's), its FFD the bytes of load({ threads: 1 })
//   vite-easing  the same app on the subpath 'inbetween/easing': it must ship the eases' .wasm only
//   importmap    a plain page importing the installed package's entry point (dist/js/index.js)
//                through an import map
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
// The default thread count, and an FFD (a split kernel) on it against load({ threads: 1 }).
const deform = (ib) => { const l = ib.lattice(); l.setControlPoint(1, 1, 1, [0.6, 0.5, 0.4]);
  const v = new Float64Array(3 * 60000).map((_, i) => (i % 101) / 101); const r = l.deform(v); l.dispose(); return r; };
window.__threads = Promise.all([load(), load({ threads: 1 })]).then(async ([ib, one]) => {
  await ib.threadsStarted();
  const a = deform(ib), b = deform(one);
  return { threads: ib.threads, same: a.length === b.length && a.every((x, i) => Object.is(x, b[i])) };
});
`);
write('vite/index.html', page('<script type="module" src="./main.js"></script>'));
write('vite-easing/main.js', `import { load } from 'inbetween/easing';
window.__result = load().then((ib) => ${PROBE});
`);
write('vite-easing/index.html', page('<script type="module" src="./main.js"></script>'));
write('importmap.html', page(`<script type="importmap">{ "imports": { "inbetween": "./node_modules/inbetween/dist/js/index.js" } }</script>
<script type="module">import { load } from 'inbetween'; window.__result = load().then((ib) => ${PROBE});</script>`));
write('worker.js', `import { load } from './node_modules/inbetween/dist/js/index.js';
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
// Each app ships its .wasm files as files of their own: esbuild the one it imports, vite the
// package's two modules (single-thread and threaded, with the threaded glue and its pthread
// worker script as assets: load() may default to threads), the subpath app the eases' module
// only.
const fullWasm = /(^|\/)inbetween(?!-easing|-threads)(-[\w-]+)?\.wasm$/, easingWasm = /(^|\/)inbetween-easing(-[\w-]+)?\.wasm$/;
const threadsWasm = /(^|\/)inbetween-threads(-[\w-]+)?\.wasm$/;
for (const [name, ms, wasmNames] of [['out-esbuild', esbuildMs, [fullWasm]], ['out-vite', viteMs, [fullWasm, threadsWasm]],
  ['out-vite-easing', viteEasingMs, [easingWasm]]]) {
  const files = listing(join(APP, name));
  console.log(`${name} (built in ${(ms / 1000).toFixed(1)} s):`);
  for (const f of files) console.log(`  ${f.path.padEnd(40)} ${(f.raw / 1000).toFixed(1).padStart(8)} KB  ${(f.gzip / 1000).toFixed(1).padStart(7)} KB gzip`);
  const wasms = files.filter((f) => f.path.endsWith('.wasm'));
  assert.equal(wasms.length, wasmNames.length, `${name} ships each .wasm once, as its own file`);
  for (const pattern of wasmNames) assert.ok(wasms.some((f) => pattern.test(f.path)), `${name} ships ${pattern}`);
  if (wasmNames.includes(threadsWasm)) {
    assert.ok(files.some((f) => /inbetween-threads(-[\w-]+)?\.mjs$/.test(f.path)), `${name} ships the threaded module's glue`);
    // The pthreads' worker script (2 KB): a file, or inlined by vite as a data: URL (load()
    // starts it from a blob: URL then, wasm/js/threads.js).
    assert.ok(files.some((f) => /inbetween-threads\.worker(-[\w-]+)?\.js$/.test(f.path)
      || (f.path.endsWith('.js') && readFileSync(join(APP, name, f.path), 'latin1').includes('data:text/javascript;base64,InVzZSBzdHJpY3Qi'))),
    `${name} ships the threaded module's worker script`);
  }
  assert.ok(!files.some((f) => f.path.endsWith('.js') && /[A-Za-z0-9+/]{10000}/.test(readFileSync(join(APP, name, f.path), 'latin1'))),
    `${name}: no wasm inlined as base64`);
}

// ---- serve and run -------------------------------------------------------------------------
// A static server over APP with the MIME types a CDN sends; under /isolated/ the same files with
// the cross-origin isolation headers (COOP + COEP), as a site that enables threads sends them.
const MIME = { '.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript', '.wasm': 'application/wasm', '.json': 'application/json' };
const server = createServer((req, res) => {
  let path = decodeURIComponent(new URL(req.url, 'http://x').pathname);
  if (path.startsWith('/isolated/')) {
    path = path.slice('/isolated'.length);
    res.setHeader('Cross-Origin-Opener-Policy', 'same-origin');
    res.setHeader('Cross-Origin-Embedder-Policy', 'require-corp');
  }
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
  for (const [name, path] of [['esbuild', 'out-esbuild/'], ['vite', 'out-vite/'], ['vite-isolated', 'isolated/out-vite/'], ['vite-easing', 'out-vite-easing/'],
    ['importmap', 'importmap.html'], ['worker', 'worker.html'], ['module', 'module.html']]) {
    const p = await browser.newPage();
    const problems = [];
    const wasmFetches = [];
    p.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
    p.on('console', (m) => { if (m.type() === 'error') problems.push(`console.error: ${m.text()}`); });
    p.on('response', (r) => {
      if (r.status() >= 400) problems.push(`HTTP ${r.status()} ${r.url()}`);
      if (r.url().endsWith('.wasm')) wasmFetches.push({ type: r.headers()['content-type'], threaded: /inbetween-threads/.test(r.url()) });
    });
    const started = performance.now();
    await p.goto(base + path);
    const value = await p.evaluate(() => window.__result);
    const ms = performance.now() - started;
    try {
      assert.equal(typeof value, 'number', `${name}: result ${value}`);
      assert.ok(Math.abs(value - 0.5) < 1e-12, `${name}: ease-in-out at 1/2 = ${value}`);
      assert.ok(wasmFetches.length >= 1 && wasmFetches.every((f) => f.type === 'application/wasm'), `${name}: .wasm fetched as application/wasm (${JSON.stringify(wasmFetches)})`);
      if (name === 'vite' || name === 'vite-isolated') {
        const isolated = name === 'vite-isolated';
        const threads = await p.evaluate(() => window.__threads);
        const cores = await p.evaluate(() => Math.min(64, navigator.hardwareConcurrency));
        assert.deepEqual(threads, { threads: isolated ? cores : 1, same: true }, `${name}: load()'s default threads and its FFD bytes`);
        assert.equal(wasmFetches.some((f) => f.threaded), isolated && cores > 1, `${name}: the threaded .wasm is fetched only where threads run`);
      }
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
