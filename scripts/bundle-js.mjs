#!/usr/bin/env node
// SPDX-License-Identifier: MIT
// scripts/bundle-js.mjs: the JS layer (wasm/js/*.js, ~30 modules) as one ES module,
// dist/js/index.js, plus dist/js/worker.js for loadWorker() and dist/js/easing.js for the
// subpath 'inbetween/easing' (wasm/js/easing-entry.js). The package's entry point is
// the bundle: Node's ES module loader resolves, reads and compiles each file of a module
// graph separately, which costs about as much as compiling the WebAssembly. Run by
// scripts/build-wasm.sh (npm run build) with esbuild, a devDependency.
//
// dist/js/ sits two folders below the package root like wasm/js/, so the relative URLs in
// the sources ('../../dist/inbetween.wasm', '../../dist/inbetween.mjs', './worker.js') mean
// the same files from the bundle. The glue stays its own file (dynamic import()): load()
// fetches it beside the .wasm. Not minified: a user's bundler minifies, and stack traces in
// Node stay readable.
import { mkdirSync, readdirSync, renameSync, statSync, writeFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const ROOT = resolve(fileURLToPath(new URL('..', import.meta.url)));
const OUT = join(ROOT, 'dist/js');

// The bundles as esbuild makes them now, in memory: [{ path, contents }] (tests/node/bundle.test.mjs
// compares them with dist/js/ to catch a stale build).
export async function bundle() {
  let esbuild;
  try {
    esbuild = await import('esbuild');
  } catch (e) {
    throw new Error(`bundle-js: esbuild is missing (run npm ci): ${e.message}`, { cause: e });
  }
  const result = await esbuild.build({
    absWorkingDir: ROOT,
    entryPoints: { index: 'wasm/js/index.js', worker: 'wasm/js/worker.js', easing: 'wasm/js/easing-entry.js' },
    outdir: OUT,
    bundle: true,
    format: 'esm',
    platform: 'neutral',
    target: 'es2022',
    // Class and function names as written: error messages name the class (`this Ease has
    // been disposed`), and esbuild would otherwise rename colliding ones (`_Ease`).
    keepNames: true,
    write: false,
    logLevel: 'warning',
    plugins: [glueExternal],
    banner: { js: '// SPDX-License-Identifier: MIT\n// inbetween: wasm/js/*.js bundled by scripts/bundle-js.mjs (generated; edit the sources).' },
  });
  return result.outputFiles.map((f) => ({ path: f.path, contents: f.contents }));
}

// A message when dist/js/ is missing or older than a source in wasm/js/ (the tests import the
// package by name, so they would run the bundle of an earlier edit); null when it is fresh.
export function staleBundle() {
  const sources = readdirSync(join(ROOT, 'wasm/js')).filter((f) => f.endsWith('.js')).map((f) => join(ROOT, 'wasm/js', f));
  const newest = sources.reduce((a, f) => (statSync(f).mtimeMs > statSync(a).mtimeMs ? f : a));
  for (const name of ['index.js', 'worker.js', 'easing.js']) {
    let built;
    try {
      built = statSync(join(OUT, name)).mtimeMs;
    } catch {
      return `dist/js/${name} is missing: run \`npm run build\` (or node scripts/bundle-js.mjs)`;
    }
    if (built < statSync(newest).mtimeMs) {
      return `dist/js/${name} is older than ${newest.slice(ROOT.length + 1)}: run \`npm run build\` (or node scripts/bundle-js.mjs)`;
    }
  }
  return null;
}

// The Emscripten glue is loaded at run time, next to the .wasm: never inlined.
const glueExternal = {
  name: 'glue-external',
  setup(build) {
    build.onResolve({ filter: /\/dist\/inbetween(-[a-z]+)?\.mjs$/ }, (args) => ({ path: args.path, external: true }));
  },
};

if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  // Written beside and renamed, so a reader (a test running meanwhile) never sees half a file.
  for (const file of await bundle()) {
    mkdirSync(dirname(file.path), { recursive: true });
    writeFileSync(`${file.path}.tmp`, file.contents);
    renameSync(`${file.path}.tmp`, file.path);
  }
}
