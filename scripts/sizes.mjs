#!/usr/bin/env node
// SPDX-License-Identifier: MIT
// scripts/sizes.mjs: what the package weighs, and where the WebAssembly's bytes go.
//
//   node scripts/sizes.mjs                 raw / gzip -9 / brotli -11 sizes of dist/inbetween.wasm,
//                                          the glue (dist/inbetween.mjs) and the JS layer (wasm/js/*.js);
//                                          the eases' module and the threaded module's files beside
//   node scripts/sizes.mjs --breakdown [N] also the wasm's sections and its code by origin and
//                                          the N biggest functions (default 25); names come
//                                          from build-wasm/wasm/inbetween.mjs.symbols (emcc --emit-symbol-map)
//   --json FILE                            writes the numbers as JSON too
//   --check                                exit 1 when a size goal is missed (GOALS below)
//
// As a module: await sizes() -> { wasm, glue, js, glueAndJs, glueAndJsMinified } with
// { raw, gzip, brotli } each (glueAndJsMinified: esbuild --bundle --minify of the JS layer
// with the glue, null without esbuild).
import { readFileSync, readdirSync, existsSync, writeFileSync } from 'node:fs';
import { gzipSync, brotliCompressSync, constants } from 'node:zlib';
import { resolve, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const ROOT = resolve(fileURLToPath(new URL('..', import.meta.url)));
const WASM = join(ROOT, 'dist/inbetween.wasm');
const EASING_WASM = join(ROOT, 'dist/inbetween-easing.wasm');  // the subpath 'inbetween/easing'
// load({ threads }) with threads > 1: the threaded module, its glue and its pthreads' worker script.
const THREADS_FILES = ['inbetween-threads.wasm', 'inbetween-threads.mjs', 'inbetween-threads.worker.js'].map((f) => join(ROOT, 'dist', f));
const GLUE = join(ROOT, 'dist/inbetween.mjs');
const JS_DIR = join(ROOT, 'wasm/js');
const SYMBOLS = join(ROOT, 'build-wasm/wasm/inbetween.mjs.symbols');

// The package's size goals, in bytes (KB = 1000 bytes).
export const GOALS = { wasmRaw: 600e3, wasmGzip: 200e3, glueAndJsGzip: 40e3 };

export function measure(bytes) {
  return {
    raw: bytes.length,
    gzip: gzipSync(bytes, { level: 9 }).length,
    brotli: brotliCompressSync(bytes, { params: { [constants.BROTLI_PARAM_QUALITY]: 11 } }).length,
  };
}

// The JS layer a user downloads: every wasm/js/*.js (the .d.ts files are for the editor).
function jsLayer() {
  const files = readdirSync(JS_DIR).filter((f) => f.endsWith('.js')).sort();
  return Buffer.concat(files.map((f) => readFileSync(join(JS_DIR, f))));
}

// What a bundler ships of the glue + JS layer: esbuild (a devDependency) bundling and
// minifying wasm/js/index.js; null where esbuild is not installed.
export async function minifiedBundle() {
  let esbuild;
  try {
    esbuild = await import('esbuild');
  } catch {
    return null;
  }
  const out = await esbuild.build({ entryPoints: [join(JS_DIR, 'index.js')], bundle: true, minify: true,
    format: 'esm', write: false, logLevel: 'silent', external: ['node:*'] });
  return measure(Buffer.from(out.outputFiles[0].contents));
}

export async function sizes() {
  const wasm = readFileSync(WASM);
  const glue = readFileSync(GLUE);
  const js = jsLayer();
  return { wasm: measure(wasm), glue: measure(glue), js: measure(js), glueAndJs: measure(Buffer.concat([glue, js])),
    glueAndJsMinified: await minifiedBundle(), easingWasm: existsSync(EASING_WASM) ? measure(readFileSync(EASING_WASM)) : null,
    threads: THREADS_FILES.every((f) => existsSync(f)) ? THREADS_FILES.map((f) => measure(readFileSync(f))) : null };
}

const kb = (n) => `${(n / 1000).toFixed(1)} KB`;
// The glue + JS goal is on what a user's bundle carries: minified when esbuild is at hand.
const glueMet = (s) => (s.glueAndJsMinified ?? s.glueAndJs).gzip <= GOALS.glueAndJsGzip;

export function formatSizes(s) {
  const rows = [['dist/inbetween.wasm', s.wasm], ['dist/inbetween.mjs (glue)', s.glue],
    ['wasm/js/*.js (JS layer)', s.js], ['glue + JS layer', s.glueAndJs],
    ...(s.glueAndJsMinified ? [['glue + JS, bundled + minified', s.glueAndJsMinified]] : []),
    ...(s.easingWasm ? [['dist/inbetween-easing.wasm', s.easingWasm]] : []),
    ...(s.threads ? [['dist/inbetween-threads.wasm', s.threads[0]], ['dist/inbetween-threads.mjs', s.threads[1]],
      ['dist/inbetween-threads.worker.js', s.threads[2]]] : [])];
  const lines = ['size                          raw         gzip -9     brotli -11'];
  for (const [name, m] of rows) {
    lines.push(`${name.padEnd(30)}${kb(m.raw).padEnd(12)}${kb(m.gzip).padEnd(12)}${kb(m.brotli)}`);
  }
  lines.push(`goals: wasm <= ${kb(GOALS.wasmRaw)} raw (${s.wasm.raw <= GOALS.wasmRaw ? 'met' : 'missed'}), `
    + `<= ${kb(GOALS.wasmGzip)} gzip (${s.wasm.gzip <= GOALS.wasmGzip ? 'met' : 'missed'}); `
    + `glue + JS <= ${kb(GOALS.glueAndJsGzip)} gzip (${glueMet(s) ? 'met' : 'missed'}`
    + `${s.glueAndJsMinified ? ', as a bundler ships it: minified' : ', as source'})`);
  if (s.easingWasm) {
    const met = s.easingWasm.raw <= GOALS.wasmRaw && s.easingWasm.gzip <= GOALS.wasmGzip;
    lines.push(`subpath 'inbetween/easing' (dist/inbetween-easing.wasm): ${kb(s.easingWasm.raw)} raw, `
      + `${kb(s.easingWasm.gzip)} gzip (the wasm goals: ${met ? 'met' : 'missed'})`);
  }
  return lines.join('\n');
}

// ---- the wasm binary: sections and function bodies ------------------------------------

function reader(bytes) {
  let pos = 0;
  const r = {
    get pos() { return pos; },
    set pos(p) { pos = p; },
    byte: () => bytes[pos++],
    u32() {
      let result = 0;
      let shift = 0;
      for (;;) {
        const b = bytes[pos++];
        result += (b & 0x7f) * 2 ** shift;
        if ((b & 0x80) === 0) return result;
        shift += 7;
      }
    },
    name() {
      const n = r.u32();
      const s = Buffer.from(bytes.subarray(pos, pos + n)).toString('utf8');
      pos += n;
      return s;
    },
  };
  return r;
}

const SECTION_NAMES = ['custom', 'type', 'import', 'function', 'table', 'memory', 'global', 'export',
  'start', 'element', 'code', 'data', 'datacount', 'tag'];

export function parseWasm(bytes) {
  const r = reader(bytes);
  r.pos = 8;  // magic + version
  const sections = [];
  let importedFunctions = 0;
  const bodies = [];
  while (r.pos < bytes.length) {
    const id = r.byte();
    const size = r.u32();
    const start = r.pos;
    let name = SECTION_NAMES[id] ?? `id ${id}`;
    if (id === 0) name = `custom "${r.name()}"`;
    if (id === 2) {
      const count = r.u32();
      for (let i = 0; i < count; i++) {
        r.name();
        r.name();
        const kind = r.byte();
        if (kind === 0) { importedFunctions++; r.u32(); }
        else if (kind === 1) { r.byte(); const f = r.byte(); r.u32(); if (f & 1) r.u32(); }
        else if (kind === 2) { const f = r.byte(); r.u32(); if (f & 1) r.u32(); }
        else if (kind === 3) { r.byte(); r.byte(); }
        else if (kind === 4) { r.byte(); r.u32(); }
      }
    }
    if (id === 10) {
      const count = r.u32();
      for (let i = 0; i < count; i++) {
        const n = r.u32();
        bodies.push({ index: importedFunctions + i, size: n });
        r.pos += n;
      }
    }
    sections.push({ name, size });
    r.pos = start + size;
  }
  return { sections, bodies };
}

// index:name lines from emcc --emit-symbol-map: demangled names with their punctuation
// escaped as \XX (hex).
function symbolNames() {
  if (!existsSync(SYMBOLS)) return null;
  const lines = readFileSync(SYMBOLS, 'utf8').split('\n').filter(Boolean);
  const unescape = (n) => n.replace(/\\([0-9a-f]{2})/g, (_, h) => String.fromCharCode(parseInt(h, 16)));
  return new Map(lines.map((l) => [Number(l.slice(0, l.indexOf(':'))), unescape(l.slice(l.indexOf(':') + 1))]));
}

// Where a function comes from, by its (demangled) name.
function origin(name) {
  if (name === undefined) return 'unnamed';
  if (/inbetween::wasm::/.test(name)) return 'bindings (wasm/bindings)';
  if (/emscripten::|_embind_|embind/.test(name)) return 'Embind';
  if (/inbetween::/.test(name)) return 'inbetween core';
  if (/std::|^__cxx|__cxa|__gxx|_Unwind|^operator (new|delete)/.test(name)) return 'libc++ / libc++abi';
  return 'libc, malloc, compiler-rt, other';
}

export function breakdown(top = 25) {
  const bytes = readFileSync(WASM);
  const { sections, bodies } = parseWasm(bytes);
  const names = symbolNames();
  const byOrigin = new Map();
  for (const b of bodies) {
    b.name = names?.get(b.index);
    const o = origin(b.name);
    const e = byOrigin.get(o) ?? { origin: o, functions: 0, bytes: 0 };
    e.functions++;
    e.bytes += b.size;
    byOrigin.set(o, e);
  }
  const biggest = [...bodies].sort((a, b) => b.size - a.size).slice(0, top);
  return { sections, byOrigin: [...byOrigin.values()].sort((a, b) => b.bytes - a.bytes), biggest, named: !!names };
}

export function formatBreakdown(b) {
  const lines = ['sections of dist/inbetween.wasm:'];
  for (const s of b.sections) lines.push(`  ${s.name.padEnd(28)}${kb(s.size)}`);
  lines.push(b.named ? 'code by origin (function bodies):' : 'code by origin: no symbol map (build-wasm/wasm/inbetween.mjs.symbols)');
  for (const o of b.byOrigin) lines.push(`  ${o.origin.padEnd(34)}${String(o.functions).padStart(5)} functions  ${kb(o.bytes)}`);
  lines.push(`${b.biggest.length} biggest functions:`);
  for (const f of b.biggest) lines.push(`  ${kb(f.size).padStart(9)}  ${(f.name ?? `#${f.index}`).slice(0, 130)}`);
  return lines.join('\n');
}

const isMain = process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url);
if (isMain) {
  const args = process.argv.slice(2);
  const s = await sizes();
  console.log(formatSizes(s));
  const at = args.indexOf('--breakdown');
  let b;
  if (at >= 0) {
    const n = Number(args[at + 1]);
    b = breakdown(Number.isInteger(n) && n > 0 ? n : 25);
    console.log(formatBreakdown(b));
  }
  const json = args.indexOf('--json');
  if (json >= 0) writeFileSync(args[json + 1], JSON.stringify({ sizes: s, goals: GOALS, ...(b && { breakdown: b }) }, null, 2));
  if (args.includes('--check')) {
    const missed = s.wasm.raw > GOALS.wasmRaw || s.wasm.gzip > GOALS.wasmGzip || !glueMet(s);
    process.exit(missed ? 1 : 0);
  }
}
