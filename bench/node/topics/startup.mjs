// bench/node/topics/startup.mjs: what a user meets before the kernels' settled speed.
//   1. sizes: dist/inbetween.wasm, the glue and the JS layer, raw / gzip -9 / brotli -11
//      (scripts/sizes.mjs), against the goals (wasm <= 600 KB raw, <= 200 KB gzip; glue + JS
//      <= 40 KB gzip).
//   2. load: `import` + `await load()` of the package (dist/js/index.js) in a fresh Node
//      process against WebAssembly.compile of the same bytes in another fresh process (V8
//      reuses a module compiled from the same bytes within one process), and the same from
//      the unbundled sources (wasm/js/index.js); median of several processes. Goal: load()
//      <= 2x compile and <= 60 ms. load() is the default (in Node the hardware's threads: the
//      threaded module when there are 2 or more), and beside it load({ threads: 1 }) (the
//      single-thread module) and load({ threads: 2 }) against compiling the threaded .wasm.
//      The same for the subpath 'inbetween/easing' (its own, smaller .wasm). The machine's
//      load average is printed beside it.
//   3. first call: per kernel, a fresh process loads the package, times the kernel's first
//      call (cold: V8 runs new WebAssembly from its baseline compiler, Liftoff, and optimizes
//      hot functions in the background) and then its settled time (warm). Goals: a first
//      cubic-bezier ease (make it + one value) under 2 ms, a first 512^2 morph frame within 3x
//      of warm.
//   4. Chromium (Debian's /usr/bin/chromium, headless): a page that loads the package, first
//      and second visit in one profile (the second may use the code cache), with the same
//      first-call timings for the morph frame and the ease.
//
//   node bench/node/topics/startup.mjs [--json OUT.json] [--quick] [--no-browser]
import { writeFileSync, mkdirSync, existsSync } from 'node:fs';
import { dirname } from 'node:path';
import { execFileSync } from 'node:child_process';
import { loadavg } from 'node:os';

import { option, quick } from '../common.mjs';
import { sizes, formatSizes, GOALS } from '../../../scripts/sizes.mjs';

// The package's entry point as a user imports it (dist/js/index.js, the bundled JS layer);
// SOURCES is the unbundled module graph it is built from.
const INDEX = import.meta.resolve('inbetween');
const SOURCES = new URL('../../../wasm/js/index.js', import.meta.url).href;
// The subpath 'inbetween/easing' with its own module.
const EASING = import.meta.resolve('inbetween/easing');
const EASING_WASM = new URL('../../../dist/inbetween-easing.wasm', import.meta.url).href;
const WASM = new URL('../../../dist/inbetween.wasm', import.meta.url).href;
const THREADS_WASM = new URL('../../../dist/inbetween-threads.wasm', import.meta.url).href;
const PROCESSES = quick ? 3 : 7;
const median = (xs) => [...xs].sort((a, b) => a - b)[xs.length >> 1];
const ms = (x) => `${x.toFixed(x < 10 ? 2 : 1)} ms`;
const loadAverage = () => loadavg()[0].toFixed(1);
const json = { sizes: null, load: null, firstCall: {}, browser: null };

// ---- 1. sizes ---------------------------------------------------------------------------
json.sizes = await sizes();
console.log('## startup: sizes\n' + formatSizes(json.sizes));

// ---- 2. load() against compile ----------------------------------------------------------
const node = (code) => JSON.parse(execFileSync(process.execPath, ['--input-type=module', '-e', code]).toString());
const compileCode = (wasm) => `import { readFileSync } from 'node:fs';
  const b = readFileSync(new URL(${JSON.stringify(wasm)}));
  const t = performance.now(); await WebAssembly.compile(b); console.log(performance.now() - t);`;
const loadCode = (entry, options = '') => `const t = performance.now();
  const { load } = await import(${JSON.stringify(entry)}); await load(${options});
  console.log(performance.now() - t);`;
const compiles = [], loads = [], sourceLoads = [], easingCompiles = [], easingLoads = [];
const threadsCompiles = [], oneLoads = [], twoLoads = [];
const defaultThreads = node(`const { load } = await import(${JSON.stringify(INDEX)}); console.log((await load()).threads);`);
for (let i = 0; i < PROCESSES; i++) {
  compiles.push(node(compileCode(WASM)));
  loads.push(node(loadCode(INDEX)));
  threadsCompiles.push(node(compileCode(THREADS_WASM)));
  oneLoads.push(node(loadCode(INDEX, '{ threads: 1 }')));
  twoLoads.push(node(loadCode(INDEX, '{ threads: 2 }')));
  sourceLoads.push(node(loadCode(SOURCES)));
  easingCompiles.push(node(compileCode(EASING_WASM)));
  easingLoads.push(node(loadCode(EASING)));
}
json.load = { compileMs: median(compiles), loadMs: median(loads), sourcesLoadMs: median(sourceLoads), defaultThreads,
  threadsCompileMs: median(threadsCompiles), oneThreadLoadMs: median(oneLoads), twoThreadsLoadMs: median(twoLoads),
  easing: { compileMs: median(easingCompiles), loadMs: median(easingLoads) }, processes: PROCESSES };
const L = json.load;
// The default loads the threaded module where it has more than 1 thread: its compile is the reference.
const defaultCompileMs = defaultThreads > 1 ? L.threadsCompileMs : L.compileMs;
const ratio = L.loadMs / defaultCompileMs;
console.log(`\n## startup: load() in Node (median of ${PROCESSES} fresh processes each; load average ${loadAverage()})`);
console.log(`import + await load()          ${ms(L.loadMs)}   (the package: dist/js/index.js; the default, threads: ${defaultThreads})`);
console.log(`  the same from wasm/js/       ${ms(L.sourcesLoadMs)}   (the unbundled sources)`);
console.log(`import + load({ threads: 1 })  ${ms(L.oneThreadLoadMs)}   (dist/inbetween.wasm)`);
console.log(`import + load({ threads: 2 })  ${ms(L.twoThreadsLoadMs)}   (dist/inbetween-threads.wasm; resolves before the pthreads run)`);
console.log(`WebAssembly.compile(bytes)     ${ms(L.compileMs)} (dist/inbetween.wasm), ${ms(L.threadsCompileMs)} (dist/inbetween-threads.wasm)`);
console.log(`ratio ${ratio.toFixed(2)} (the default against its module's compile; goal: <= 2 and <= 60 ms: ${ratio <= 2 && L.loadMs <= 60 ? 'met' : 'missed'}); `
  + `threads 2 / threads 1: ${(L.twoThreadsLoadMs / L.oneThreadLoadMs).toFixed(2)}`);
const e = json.load.easing, easingRatio = e.loadMs / e.compileMs;
console.log(`subpath 'inbetween/easing': import + await load() ${ms(e.loadMs)}, WebAssembly.compile of its .wasm ${ms(e.compileMs)}, `
  + `ratio ${easingRatio.toFixed(2)} (${easingRatio <= 2 && e.loadMs <= 60 ? 'met' : 'missed'})`);

// ---- 3. first call, per kernel ----------------------------------------------------------
// Each kernel: set-up (not timed), then run() timed. The same source runs in the browser.
const KERNELS = `
const rng = (() => { let a = 5969; return () => { a |= 0; a = (a + 0x6d2b79f5) | 0; let t = Math.imul(a ^ (a >>> 15), 1 | a);
  t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t; return ((t ^ (t >>> 14)) >>> 0) / 4294967296; }; })();
const keys = Array.from({ length: 16 }, (_, i) => [i, Math.sin(i) * 3]);
const image = (n, seed) => { const d = new Uint8ClampedArray(4 * n * n); for (let i = 0; i < d.length; i++) d[i] = (i * seed) & 255; return { width: n, height: n, data: d }; };
const KERNELS = {
  'batch eval (Catmull-Rom, 1M points)': (ib) => { const c = ib.catmullRom(keys); const us = new Float64Array(1e6).map((_, i) => 15 * i / 1e6);
    const out = new Float64Array(2e6); return () => c.points(us, out); },
  'arc-length table build (16 keys)': (ib) => { const c = ib.catmullRom(keys); return () => c.arcLength().dispose(); },
  'cubic-bezier ease (make + one value)': (ib) => () => { const e = ib.cubicBezierEase(0.25, 0.1, 0.25, 1); e.at(0.3); e.dispose(); },
  'slerpBatch (100k pairs)': (ib) => { const n = 1e5; const q = () => { const a = new Float64Array(4 * n); for (let i = 0; i < n; i++) {
      let x = rng() - 0.5, y = rng() - 0.5, z = rng() - 0.5, w = rng() - 0.5; const l = Math.hypot(x, y, z, w); a.set([x / l, y / l, z / l, w / l], 4 * i); } return a; };
    const a = q(), b = q(), u = new Float64Array(n).map(() => rng()), out = new Float64Array(4 * n); return () => ib.slerpBatch(a, b, u, out); },
  'FFD (100k vertices)': (ib) => { const L = ib.lattice({}); const cp = L.controlPoints(); for (let i = 0; i < cp.length; i++) cp[i] += (rng() - 0.5) * 0.3;
    L.setControlPoints(cp); const v = new Float64Array(3e5).map(() => rng()); return () => L.deform(v); },
  'morph frame (512^2, 4 line pairs)': (ib) => { const m = ib.featureMorph(image(512, 7), image(512, 13), [
      [[[100, 100], [400, 120]], [[110, 90], [380, 140]]], [[[100, 400], [400, 380]], [[120, 420], [390, 360]]],
      [[[250, 50], [260, 450]], [[240, 60], [270, 430]]], [[[50, 250], [450, 260]], [[60, 240], [440, 270]]]]);
    const out = new Uint8ClampedArray(4 * 512 * 512); return () => m.frame(0.5, out); },
  'shape set-up (2 keys, 64 + 96 vertices)': (ib) => { const ring = (n, r) => Array.from({ length: n }, (_, i) => [r * Math.cos(2 * Math.PI * i / n), r * Math.sin(2 * Math.PI * i / n)]);
    const A = ring(64, 1), B = ring(96, 2); return () => ib.shapeInterpolator([A, B]).dispose(); },
};`;

// In a fresh process: load, set up, first call (cold), then warm = median of 15 further calls.
const firstCallCode = (name) => `${KERNELS}
const { load } = await import(${JSON.stringify(INDEX)});
const ib = await load();
const run = KERNELS[${JSON.stringify(name)}](ib);
let t = performance.now(); run(); const cold = performance.now() - t;
const warm = [];
for (let i = 0; i < 15; i++) { t = performance.now(); run(); warm.push(performance.now() - t); }
warm.sort((a, b) => a - b);
console.log(JSON.stringify({ cold, warm: warm[7] }));`;

const kernelNames = Object.keys(new Function(`${KERNELS}; return KERNELS;`)());
console.log(`\n## startup: first call after load() in Node (the default, threads: ${defaultThreads}; median of ${PROCESSES} fresh processes; load average ${loadAverage()})`);
console.log('kernel                                        cold         warm      cold/warm');
for (const name of kernelNames) {
  const runs = Array.from({ length: PROCESSES }, () => node(firstCallCode(name)));
  const cold = median(runs.map((r) => r.cold)), warm = median(runs.map((r) => r.warm));
  json.firstCall[name] = { cold, warm };
  console.log(`${name.padEnd(44)}${ms(cold).padStart(11)}  ${ms(warm).padStart(11)}  ${(cold / warm).toFixed(1).padStart(9)}x`);
}

// ---- 4. Chromium: first and second visit ------------------------------------------------
if (!process.argv.includes('--no-browser') && existsSync('/usr/bin/chromium')) {
  const { browserStartup } = await import('../startup_browser.mjs');
  json.browser = await browserStartup(KERNELS, { visits: 2 });
}

const jsonOut = option('--json');
if (jsonOut) {
  mkdirSync(dirname(jsonOut), { recursive: true });
  writeFileSync(jsonOut, JSON.stringify({ ...json, goals: GOALS }, null, 2));
}
