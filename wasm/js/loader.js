// SPDX-License-Identifier: MIT
// Finds and compiles a WebAssembly module of the package, then instantiates it through its
// Emscripten factory. moduleLoader() makes the load() of an entry point: index.js (every
// topic: dist/inbetween.wasm + dist/inbetween.mjs) and easing-entry.js (the subpath
// 'inbetween/easing': dist/inbetween-easing.wasm + .mjs).
//
// Each entry point writes its default location as `new URL('<literal>', import.meta.url)`:
// the form vite, webpack 5 and rollup recognise, so a bundled app ships that .wasm (and only
// that one) as an asset. Browsers and workers fetch it (streaming compilation, and Chromium
// keeps the compiled code in its code cache between visits); Node, Deno and Bun read the
// file: URL from disk.

import { describe, isTypedArray, options as checkedOptions } from './args.js';
import { checkThreads, defaultThreads, isThreadedModule, pthreadsStarted, threadedModuleOptions, threadsAvailable } from './threads.js';

const WHAT = 'a URL, a Response (or a promise of one), bytes (ArrayBuffer or a typed array) '
  + 'or a WebAssembly.Module';

const isResponse = (v) => typeof Response === 'function' && v instanceof Response;
const isThenable = (v) => v !== null && typeof v === 'object' && typeof v.then === 'function';

// A string names a URL; relative ones resolve against the page or worker (location.href).
function toUrl(s) {
  try {
    return new URL(s, globalThis.location?.href);
  } catch {
    throw new TypeError(`load: options.wasm ${describe(s)} is not a URL`
      + (globalThis.location ? '' : ' (outside a browser, pass an absolute URL, e.g. pathToFileURL(path))'));
  }
}

async function fromResponse(response) {
  if (!response.ok) {
    throw new Error(`load: fetching the WebAssembly ${response.url || ''} failed: HTTP ${response.status}`);
  }
  // compileStreaming insists on Content-Type application/wasm; a server that sends another
  // type still works, only without streaming.
  const type = response.headers.get('Content-Type') ?? '';
  if (typeof WebAssembly.compileStreaming === 'function' && type.split(';')[0].trim() === 'application/wasm') {
    return WebAssembly.compileStreaming(response);
  }
  return WebAssembly.compile(await response.arrayBuffer());
}

async function fromUrl(url, defaultUrl) {
  if (url.protocol === 'file:') {
    // A computed specifier: bundlers for the browser leave it alone, and it only runs where
    // file: URLs exist (Node, Deno, Bun).
    const fsModule = 'node:fs/promises';
    const { readFile } = await import(/* @vite-ignore */ fsModule);
    let bytes;
    try {
      bytes = await readFile(url);
    } catch (e) {
      const hint = url.href === defaultUrl?.href ? ' (build it with `npm run build`)' : '';
      throw new Error(`load: cannot read the WebAssembly at ${url.href}${hint}: ${e.message}`, { cause: e });
    }
    return WebAssembly.compile(bytes);
  }
  let response;
  try {
    response = await fetch(url);
  } catch (e) {
    throw new Error(`load: cannot fetch the WebAssembly at ${url.href}: ${e.message}`, { cause: e });
  }
  return fromResponse(response);
}

// options.wasm (default: the entry point's own .wasm) -> a compiled WebAssembly.Module.
// Argument errors are TypeErrors naming load's options.wasm; a file that is missing or not
// WebAssembly rejects with the cause.
export async function compileWasm(source, defaultUrl) {
  if (source === undefined) return fromUrl(defaultUrl, defaultUrl);
  if (source instanceof WebAssembly.Module) return source;
  if (source instanceof URL) return fromUrl(source);
  if (typeof source === 'string') return fromUrl(toUrl(source));
  if (isResponse(source)) return fromResponse(source);
  if (source instanceof ArrayBuffer || isTypedArray(source)) return WebAssembly.compile(source);
  // WebAssembly.compile refuses a DataView and a bare SharedArrayBuffer: their bytes as a
  // Uint8Array view (no copy).
  if (ArrayBuffer.isView(source)) {
    return WebAssembly.compile(new Uint8Array(source.buffer, source.byteOffset, source.byteLength));
  }
  if (typeof SharedArrayBuffer === 'function' && source instanceof SharedArrayBuffer) {
    return WebAssembly.compile(new Uint8Array(source));
  }
  if (isThenable(source)) {
    const settled = await source;
    if (!isResponse(settled)) {
      throw new TypeError(`load: options.wasm is a promise of ${describe(settled)}; expected a promise of a Response`);
    }
    return fromResponse(settled);
  }
  throw new TypeError(`load: options.wasm must be ${WHAT}; got ${describe(source)}`);
}

// Runs the Emscripten factory on a compiled module. The factory's own loader never runs
// (instantiateWasm replaces it), and an instantiation failure rejects instead of leaving the
// factory's promise pending forever.
export async function instantiateModule(createModule, module, moduleOptions) {
  let fail;
  const failed = new Promise((_, reject) => { fail = reject; });
  return Promise.race([failed, createModule({
    ...moduleOptions,
    instantiateWasm(imports, receive) {
      WebAssembly.instantiate(module, imports).then((instance) => receive(instance, module), fail);
      return {};  // the exports arrive later, through receive()
    },
  })]);
}

// Imports an entry point's glue and instantiates `module` (a compiled module or a promise of
// one, compiled meanwhile) with it: the frozen API object api(m, extra(m)) builds.
// moduleOptions go to the factory besides print / printErr.
async function instantiateApi({ importGlue, glueName, module, api, print, printErr, moduleOptions, extra }) {
  const glue = importGlue().catch((e) => {
    throw new Error(`inbetween: cannot load ${glueName} (build it with \`npm run build\`): ${e.message}`, { cause: e });
  });
  // The glue builds each binding's invoker on its first call and restores the C stack after
  // a failed one (wasm/glue/invokers.pre.js).
  const [{ default: createModule }, compiled] = await Promise.all([glue, module]);
  const m = await instantiateModule(createModule, compiled, {
    ...moduleOptions,
    ...(print && { print }),
    ...(printErr && { printErr }),
  });
  return Object.freeze(api(m, extra?.(m)));
}

function checkHooks(print, printErr) {
  for (const [name, hook] of [['print', print], ['printErr', printErr]]) {
    if (hook !== undefined && typeof hook !== 'function') throw new TypeError(`load: options.${name} must be a function (got ${describe(hook)})`);
  }
}

// The load() of an entry point with one module. Its first call instantiates the module and
// resolves to the frozen API object api(m) builds; every later call returns the same promise,
// and a failed load may be retried. importGlue() imports the Emscripten glue (glueName, for
// messages); wasmUrl is the default .wasm.
export function moduleLoader({ importGlue, glueName, wasmUrl, api }) {
  let ready;
  async function instantiate(options) {
    const { print, printErr, wasm } = checkedOptions('load', options, { print: undefined, printErr: undefined, wasm: undefined });
    checkHooks(print, printErr);
    return instantiateApi({ importGlue, glueName, module: compileWasm(wasm, wasmUrl), api, print, printErr });
  }
  return async function load(options = {}) {
    ready ??= instantiate(options).catch((e) => {
      ready = undefined;
      throw e;
    });
    return ready;
  };
}

// The load() of the package's main entry point: the single-thread module (`single`) for
// threads = 1, the threaded one (`threaded`, with its worker script) for threads > 1
// (threads.js). One instance per thread count: the first call for a count instantiates it and
// every later call for that count returns the same promise (a failed one may be retried).
// The thread count: options.threads if given; else that of options.wasm if given (the
// single-thread or the threaded module); else defaultThreads(). Where the threaded module
// cannot run, threads > 1 gets the single-thread module; api(m, { threads, started }) reports
// the count and threadsStarted() (threads.js).
export function threadsLoader({ single, threaded, api }) {
  const ready = new Map();
  let defaultCompile;  // the threaded module's default .wasm, compiled once for every count
  const compileThreaded = () => (defaultCompile ??= compileWasm(undefined, threaded.wasmUrl).catch((e) => {
    defaultCompile = undefined;
    throw e;
  }));

  async function plan(options) {
    const o = checkedOptions('load', options, { print: undefined, printErr: undefined, wasm: undefined, threads: undefined });
    checkHooks(o.print, o.printErr);
    let threads = checkThreads(o.threads);
    let module;
    if (o.wasm !== undefined) {
      module = await compileWasm(o.wasm, single.wasmUrl);
      const isThreaded = isThreadedModule(module);
      if (threads === undefined) threads = isThreaded ? await defaultThreads() : 1;
      if (isThreaded !== threads > 1 || (isThreaded && !threadsAvailable())) {
        throw new TypeError(`load: options.wasm is the ${isThreaded ? 'threaded module (dist/inbetween-threads.wasm)' : 'single-thread module (dist/inbetween.wasm)'}`
          + `, which cannot run ${threads > 1 ? `threads: ${threads}` : 'with threads: 1'}${isThreaded && !threadsAvailable() ? ' here (no shared memory: the page is not cross-origin isolated)' : ''}`);
      }
    }
    threads ??= await defaultThreads();
    if (threads > 1 && !threadsAvailable()) threads = 1;
    return { o, threads, module };
  }

  async function instantiate({ o, threads, module }) {
    const { print, printErr } = o;
    if (threads === 1) {
      const started = () => Promise.resolve();
      return instantiateApi({ ...single, module: module ?? compileWasm(undefined, single.wasmUrl), api, print, printErr,
        extra: () => ({ threads: 1, started }) });
    }
    const compiled = module ?? compileThreaded();
    const moduleOptions = await threadedModuleOptions(threaded.glueUrl, threaded.workerUrl);
    // load() does not wait for the pthreads: they are started after it resolves, one per task
    // (making a pthread's Worker costs ~5-10 ms: 16 in one task would hold the page for over
    // 50 ms), each in a Worker of its own, and a kernel called before they run splits over the
    // threads already running (none: serial, the same bytes).
    return instantiateApi({ ...threaded, module: compiled, api, print, printErr, moduleOptions,
      extra: (m) => {
        const starting = new Promise((resolve, reject) => {
          let count = 1;
          const next = () => {
            try {
              m.setThreadCount(++count);
            } catch (e) {
              reject(e);
              return;
            }
            if (count < threads) setTimeout(next, 0);
            else resolve();
          };
          setTimeout(next, 0);
        });
        starting.catch(() => {});  // threadsStarted() reports it
        return { threads, started: pthreadsStarted(m, starting) };
      } });
  }

  return async function load(options = {}) {
    const p = await plan(options);
    let promise = ready.get(p.threads);
    if (promise === undefined) {
      promise = instantiate(p).catch((e) => {
        ready.delete(p.threads);
        throw e;
      });
      ready.set(p.threads, promise);
    }
    return promise;
  };
}
