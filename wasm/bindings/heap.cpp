// SPDX-License-Identifier: MIT
// Float64 buffers in the WASM heap (wasm/js/heap.js): the zero-copy path of the batch calls.
// JS fills a buffer in place and passes its address; the core reads and writes it directly,
// the same work as a native caller with its own arrays (no copy in, no copy out).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <malloc.h>
#include <new>

#include "common.hpp"

namespace inbetween::wasm {
namespace {

// 16-byte aligned (SIMD loads); 0 when the heap cannot grow that far. n > 0 (the JS layer checks).
double heapAlloc(double n) {
    const double bytes = n * sizeof(double);
    if (!(bytes > 0.0) || bytes > 2147483648.0) return 0.0;
    void* p = std::aligned_alloc(16, (static_cast<std::size_t>(bytes) + 15) & ~std::size_t{15});
    return static_cast<double>(reinterpret_cast<std::uintptr_t>(p));
}

void heapFree(double address) { std::free(reinterpret_cast<void*>(static_cast<std::uintptr_t>(address))); }

// Bytes malloc has handed out and not yet taken back (dlmalloc's mallinfo().uordblks): what a
// leak grows, unlike the memory's size, which only ever grows in 64 KiB pages and stays grown.
double heapInUse() { return static_cast<double>(mallinfo().uordblks); }

}  // namespace

EMSCRIPTEN_BINDINGS(inbetween_heap) {
    IB_FUNCTION_AS("heapAlloc", heapAlloc, "float64Buffer");
    IB_FUNCTION_AS("heapFree", heapFree, "Float64Buffer.dispose");
    IB_FUNCTION_AS("heapInUse", heapInUse, nullptr);  // for the tests' leak checks
}

}  // namespace inbetween::wasm
