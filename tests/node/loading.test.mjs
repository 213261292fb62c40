// SPDX-License-Identifier: MIT
// tests/node/loading.test.mjs: load() finds dist/inbetween.wasm by itself, and load({ wasm })
// takes every documented source (URL, URL string, Response or a promise of one, bytes,
// WebAssembly.Module); wrong sources fail with a TypeError naming load's options.wasm; a
// failed load can be retried; the package loads in a worker_thread. Also prints load() time
// against WebAssembly.compile of the same bytes, each in a fresh process (the goal, load() at
// most 2x compile and <= 60 ms, lives in the bench: printed here, not asserted).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { execFileSync } from 'node:child_process';
import { Worker } from 'node:worker_threads';

const INDEX = new URL('../../wasm/js/index.js', import.meta.url);
const WASM = new URL('../../dist/inbetween.wasm', import.meta.url);
const bytes = readFileSync(WASM);

// load() keeps its first instantiation: each case imports a fresh copy of index.js.
let copies = 0;
const freshLoad = async (options) => {
  const { load } = await import(`${INDEX.href}?copy=${++copies}`);
  return { load, ib: await load(options) };
};

// Catmull-Rom interpolates its keys: point(1) is the second key, whatever loaded the module.
function assertWorks(ib, what = 'load()') {
  const c = ib.catmullRom([[0, 0], [1, 2], [3, 1], [4, 4]]);
  assert.deepEqual(c.point(1).map((v) => Math.round(v * 1e9) / 1e9), [1, 2], `${what}: catmullRom point(1)`);
  c.dispose();
}

test('load() reads dist/inbetween.wasm next to the package and returns one API object', async () => {
  const { load, ib } = await freshLoad();
  assertWorks(ib);
  assert.equal(await load(), ib, 'a second load() returns the same object');
});

test('load({ wasm }) takes a URL, a URL string, bytes (any view or buffer), a Module, a Response and a promise of one', async () => {
  const compiled = await WebAssembly.compile(bytes);
  const wasmResponse = () => new Response(bytes, { headers: { 'Content-Type': 'application/wasm' } });
  const sources = {
    'file URL': WASM,
    'URL string': WASM.href,
    Uint8Array: new Uint8Array(bytes),
    ArrayBuffer: bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.length),
    DataView: new DataView(bytes.buffer, bytes.byteOffset, bytes.length),
    SharedArrayBuffer: (() => { const sab = new SharedArrayBuffer(bytes.length); new Uint8Array(sab).set(bytes); return sab; })(),
    'WebAssembly.Module': compiled,
    'Response (application/wasm, streaming)': wasmResponse(),
    'Response (octet-stream, not streaming)': new Response(bytes, { headers: { 'Content-Type': 'application/octet-stream' } }),
    'promise of a Response': Promise.resolve(wasmResponse()),
  };
  for (const [what, wasm] of Object.entries(sources)) {
    const { ib } = await freshLoad({ wasm });
    assertWorks(ib, `load({ wasm: ${what} })`);
  }
});

test('wrong sources: TypeError naming load options.wasm; missing or broken files reject with the cause', async () => {
  for (const wasm of [42, null, {}, [1, 2], true]) {
    await assert.rejects(freshLoad({ wasm }), { name: 'TypeError', message: /^load: options\.wasm must be a URL, a Response/ });
  }
  await assert.rejects(freshLoad({ wasm: 'not a url' }), { name: 'TypeError', message: /^load: options\.wasm string "not a url" is not a URL/ });
  await assert.rejects(freshLoad({ wasm: Promise.resolve(bytes) }), { name: 'TypeError', message: /^load: options\.wasm is a promise of a Buffer; expected a promise of a Response/ });
  await assert.rejects(freshLoad({ wasm: new URL('missing.wasm', WASM) }), { message: /^load: cannot read the WebAssembly at file:.*missing\.wasm: ENOENT/ });
  await assert.rejects(freshLoad({ wasm: new Response('gone', { status: 404 }) }), { message: /^load: fetching the WebAssembly .*failed: HTTP 404/ });
  await assert.rejects(freshLoad({ wasm: new Uint8Array([0, 97, 115, 109, 9, 9, 9, 9]) }), { name: 'CompileError' });
  // The other options are checked too.
  await assert.rejects(freshLoad({ wasmUrl: WASM }), { name: 'TypeError', message: /^load: unknown option 'wasmUrl'/ });
  await assert.rejects(freshLoad({ print: 'yes' }), { name: 'TypeError', message: /^load: options\.print must be a function/ });
});

test('a failed load() may be retried with a good source', async () => {
  const { load } = await import(`${INDEX.href}?copy=${++copies}`);
  await assert.rejects(load({ wasm: new Uint8Array(8) }), { name: 'CompileError' });
  assertWorks(await load({ wasm: bytes }));
});

test('loads in a worker_thread', async () => {
  const code = `
    import { parentPort } from 'node:worker_threads';
    const { load } = await import(${JSON.stringify(INDEX.href)});
    const ib = await load();
    const e = ib.cubicBezierEase(0.42, 0, 0.58, 1);
    parentPort.postMessage({ half: e.at(0.5), keys: Object.keys(ib).length });`;
  const worker = new Worker(new URL(`data:text/javascript,${encodeURIComponent(code)}`));
  const reply = await new Promise((resolve, reject) => {
    worker.once('message', resolve);
    worker.once('error', reject);
  });
  await worker.terminate();
  // ease-in-out (0.42, 0, 0.58, 1) is symmetric about (1/2, 1/2).
  assert.ok(Math.abs(reply.half - 0.5) < 1e-12, `at(0.5) = ${reply.half}`);
  assert.ok(reply.keys > 50);
});

test('load() time against WebAssembly.compile of the same bytes (printed; the goal is in the bench)', () => {
  // Each in its own process: V8 caches compiled modules by their bytes within a process.
  const run = (code) => Number(execFileSync(process.execPath, ['--input-type=module', '-e', code]).toString());
  const compileMs = run(`import { readFileSync } from 'node:fs';
    const b = readFileSync(new URL(${JSON.stringify(WASM.href)}));
    const t = performance.now(); await WebAssembly.compile(b); console.log(performance.now() - t);`);
  const loadMs = run(`const t = performance.now();
    const { load } = await import(${JSON.stringify(INDEX.href)}); await load();
    console.log(performance.now() - t);`);
  assert.ok(compileMs > 0 && loadMs > 0);
  console.log(`# import + load(): ${loadMs.toFixed(1)} ms; WebAssembly.compile of the same ${(bytes.length / 1000).toFixed(0)} KB: `
    + `${compileMs.toFixed(1)} ms; ratio ${(loadMs / compileMs).toFixed(2)} (goal <= 2, and <= 60 ms on a quiet machine)`);
});
