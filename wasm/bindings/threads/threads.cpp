// SPDX-License-Identifier: MIT
// The thread count of the threaded module (dist/inbetween-threads.wasm, built with -pthread):
// wasm/js/threads.js sets it once, after instantiation, to load()'s `threads`. Only that module
// links this file; the single-thread module has no threads to count.
#include "inbetween/parallel.hpp"

#include "../common.hpp"
#include "../../../core/src/parallel.hpp"

namespace inbetween::wasm {
namespace {

// n is checked by the JS layer (an integer in 1..64); the core checks it again.
void setThreadCount(double n) { set_thread_count(static_cast<unsigned>(n)); }

double threadCount() { return static_cast<double>(thread_count()); }

// Pool threads running and able to take parts (threadsStarted() waits for thread_count() - 1).
double readyThreads() { return static_cast<double>(detail::parallelReadyWorkers()); }

}  // namespace

EMSCRIPTEN_BINDINGS(inbetween_threads) {
    IB_FUNCTION_AS("setThreadCount", setThreadCount, "load");
    IB_FUNCTION_AS("threadCount", threadCount, nullptr);
    IB_FUNCTION_AS("readyThreads", readyThreads, nullptr);
}

}  // namespace inbetween::wasm
