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

// The calling thread waits for the parts of a split call that pthreads are running (with
// Atomics.wait in Node and workers; a browser page spins instead, as Emscripten does on the
// page's thread). Emscripten warns once on the console about blocking the main thread, because
// a thread that waits for work only the main thread can do would deadlock it. The core's pool
// never does: the caller waits only for parts already running, and a running part needs
// nothing from the caller (core/src/parallel.cpp). The warning would only alarm every page
// that uses threads; reassigning the hoisted library function here replaces it.
_emscripten_check_blocking_allowed = function () {};
