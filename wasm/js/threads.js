// SPDX-License-Identifier: MIT
// load({ threads }): which module a thread count gets, and what the threaded module
// (dist/inbetween-threads.wasm, built with -pthread; wasm/CMakeLists.txt) needs to start its
// pthreads on this platform.
//
// threads = 1 is the single-thread module (dist/inbetween.wasm), exactly as without the
// option. threads > 1 is the threaded module: one shared WebAssembly.Memory, its kernels split
// over threads - 1 pthreads plus the calling thread (core/src/parallel.cpp). It runs where
// shared memory and workers exist: Node (worker_threads), and pages and workers that are
// cross-origin isolated (crossOriginIsolated === true). Elsewhere a request for threads > 1
// gets the single-thread module, and the API object's `threads` says 1.
import { describe } from './args.js';
import { nodeModule } from './wire.js';

/** The most threads load() accepts (inbetween::max_thread_count). */
export const MAX_LOAD_THREADS = 64;

const inNode = () => typeof process === 'object' && typeof process.versions?.node === 'string';

/** Whether the threaded module can run here. */
export function threadsAvailable() {
  if (typeof SharedArrayBuffer !== 'function') return false;
  if (inNode()) return true;
  return globalThis.crossOriginIsolated === true && typeof globalThis.Worker === 'function';
}

/** options.threads checked: an integer in 1..MAX_LOAD_THREADS, or undefined. */
export function checkThreads(threads) {
  if (threads === undefined) return undefined;
  if (typeof threads !== 'number' || !Number.isInteger(threads))
    throw new TypeError(`load: options.threads must be an integer in 1..${MAX_LOAD_THREADS} (got ${describe(threads)})`);
  if (threads < 1 || threads > MAX_LOAD_THREADS)
    throw new RangeError(`load: options.threads must be in 1..${MAX_LOAD_THREADS} (got ${threads})`);
  return threads;
}

/** The default thread count: the hardware's threads where the threaded module runs, else 1. */
export async function defaultThreads() {
  if (!threadsAvailable()) return 1;
  let n = 1;
  if (typeof navigator === 'object' && navigator.hardwareConcurrency > 0) n = navigator.hardwareConcurrency;
  else if (inNode()) {
    const os = await import(/* @vite-ignore */ nodeModule('os'));
    n = os.availableParallelism?.() ?? os.cpus().length;
  }
  return Math.max(1, Math.min(MAX_LOAD_THREADS, n));
}

/** True when a compiled module is the threaded one (it imports its memory: a shared one). */
export const isThreadedModule = (module) =>
  WebAssembly.Module.imports(module).some((entry) => entry.kind === 'memory');

// In Node, each pthread runs in a worker_thread. The glue's worker script
// (dist/inbetween-threads.worker.js) is written for a Web Worker: this bootstrap gives the
// thread the globals it uses (self, postMessage, onmessage, location; importScripts only
// tells the glue it is in a worker), imports it, and only then listens, so the glue's
// first message waits in the port's queue until its handler exists. Evaluated code, not a
// file: it needs no path of its own, bundled or not; import() only, no require: Node runs it
// as CommonJS or as an ES module (--input-type=module) as the process was started.
const NODE_PTHREAD_BOOTSTRAP = `
const workerThreads = 'node:worker_threads';
import(workerThreads).then(({ parentPort, workerData }) => {
  Object.assign(globalThis, {
    self: globalThis,
    location: { href: workerData.url },
    importScripts() { throw new Error('inbetween: importScripts is not available in a pthread'); },
    postMessage: (message, transfer) => parentPort.postMessage(message, transfer),
  });
  return import(workerData.url).then(() => parentPort.on('message', (data) => globalThis.onmessage({ data })));
});
`;

// The Web Worker interface the glue uses (onmessage, onerror, postMessage, terminate) on a
// worker_thread. unref()'d: a pthread never keeps Node running; when the script is done,
// Node exits and ends the pthreads.
function nodePthreadWorker(NodeWorker) {
  return class PthreadWorker {
    #thread;
    onmessage = null;
    onerror = null;
    constructor(url) {
      this.#thread = new NodeWorker(NODE_PTHREAD_BOOTSTRAP, { eval: true, workerData: { url: String(url) } });
      this.#thread.on('message', (data) => this.onmessage?.({ data }));
      this.#thread.on('error', (e) => this.onerror?.(e));
      this.#thread.unref();
    }
    postMessage(message, transfer) {
      this.#thread.postMessage(message, transfer);
    }
    terminate() {
      this.#thread.terminate();
    }
  };
}

/**
 * The factory options the threaded glue needs: where its worker script is (locateFile), the
 * URL each pthread imports the glue from (mainScriptUrlOrBlob: the same file this thread
 * imported), and in Node the Worker class above.
 */
export async function threadedModuleOptions(glueUrl, workerUrl) {
  // A bundler may inline the small worker script as a data: URL (vite does under 4 KB); a
  // Worker started from one runs in an opaque origin, which cannot share memory with the page.
  // A blob: URL of the same script keeps the page's origin (and its cross-origin isolation).
  if (workerUrl.protocol === 'data:' && !inNode()) {
    const script = await (await fetch(workerUrl)).blob();
    workerUrl = new URL(URL.createObjectURL(new Blob([script], { type: 'text/javascript' })));
  }
  const options = {
    locateFile: (path, prefix) => (path.endsWith('.worker.js') ? workerUrl.href : prefix + path),
    mainScriptUrlOrBlob: glueUrl.href,
  };
  if (inNode() && typeof globalThis.Worker !== 'function') {
    const { Worker: NodeWorker } = await import(/* @vite-ignore */ nodeModule('worker_threads'));
    options.pthreadWorker = nodePthreadWorker(NodeWorker);
  }
  return options;
}

/** How long threadsStarted() waits before it gives up. */
export const THREADS_START_TIMEOUT_MS = 60000;

/**
 * threadsStarted() of a threaded instance: a promise that resolves when its pthreads are up,
 * each one's Worker having loaded the module and its pool thread waiting for parts (a split
 * call made after it uses them); it rejects if they are not up after THREADS_START_TIMEOUT_MS,
 * or with the error that stopped their start. The glue's PThread keeps the Workers that host a
 * pthread (runningWorkers, `loaded` once the Worker has instantiated the module);
 * set_thread_count has made them all when `starting` resolves, and readyThreads() counts the
 * pool threads that run. Polled only while someone waits: the timer keeps Node running until
 * the answer.
 */
export function pthreadsStarted(m, starting) {
  let started;
  return () => (started ??= starting.then(() => new Promise((resolve, reject) => {
    const workers = m.PThread?.runningWorkers ?? [];
    const t0 = performance.now();
    const check = () => {
      if (workers.every((w) => w.loaded) && m.readyThreads() >= workers.length) resolve();
      else if (performance.now() - t0 > THREADS_START_TIMEOUT_MS)
        reject(new Error(`threadsStarted: the threads did not start in ${THREADS_START_TIMEOUT_MS / 1000} s`));
      else setTimeout(check, 5);
    };
    check();
  })));
}
