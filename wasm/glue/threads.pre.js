// SPDX-License-Identifier: MIT
// Linked into dist/inbetween-threads.mjs with --pre-js (wasm/CMakeLists.txt); runs inside the
// Emscripten factory, on the main thread and in every pthread's Worker.
//
// The glue starts a pthread with `new Worker(url)`. Node has no Worker global: there
// wasm/js/threads.js passes Module.pthreadWorker, a class with the Web Worker interface the
// glue uses, built on worker_threads (and unref()'d, so that idle pthreads never keep Node
// running). This declaration shadows the global Worker for the whole glue.
var Worker = Module['pthreadWorker'] || globalThis.Worker;

// The memory's buffer as it is now. A SharedArrayBuffer does not detach when another thread
// grows the memory: a view made before stays valid but short. The glue's own heap accesses
// check for growth (GROWABLE_HEAP_U8 and co.); wasm/js/heap.js asks here before it makes a view.
Module['currentHeapBuffer'] = function () {
  return GROWABLE_HEAP_U8().buffer;
};
