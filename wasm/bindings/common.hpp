// SPDX-License-Identifier: MIT
// wasm/bindings/common.hpp: what every Embind topic file shares.
//
// - guard(): runs a call into the core and turns its C++ exceptions into JS errors with the
//   same message (InvalidArgument and other logic errors -> RangeError, anything else ->
//   Error), so JS callers never see an opaque WASM exception pointer.
// - Owned<T>: the C++ objects the JS layer holds, counted so ib.liveInstances() is exact.
// - Copy helpers: arrays in through a typed-array copy into the heap, results out as fresh
//   Float64Arrays (slice of a memory view; a live view would die when memory grows).
//
// Marshalling only: the maths lives in core/.
#pragma once

#include <emscripten/bind.h>
#include <emscripten/val.h>

#include <glm/vec3.hpp>

#include <cstddef>
#include <cstdint>
#include <exception>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace inbetween::wasm {

using emscripten::val;

// ---- Float64Buffer addresses ---------------------------------------------------------------
// The zero-copy batch calls (wasm/js/heap.js) pass heap addresses as numbers; the JS layer has
// checked them (live buffers, long enough, out not overlapping an input).
inline const double* heapIn(double address) {
    return reinterpret_cast<const double*>(static_cast<std::uintptr_t>(address));
}
inline double* heapOut(double address) { return reinterpret_cast<double*>(static_cast<std::uintptr_t>(address)); }

// ---- errors --------------------------------------------------------------------------------

[[noreturn]] inline void throwJs(const char* errorClass, const std::string& message) {
    val::global(errorClass).new_(val(message)).throw_();
    __builtin_unreachable();
}

// Calls f(); a C++ exception leaves as a JS error. Throwing from inside WASM skips the C-stack
// pops of the frames it unwinds: wasm/js/index.js resets the stack pointer after a failed
// call, for the names listed there (BOUND_FUNCTIONS / BOUND_CLASSES): add new bindings there.
// The message is copied out of the catch block first so the C++ exception is fully released
// before the JS throw.
template <class F>
auto guard(F&& f) -> decltype(f()) {
    std::string message;
    const char* errorClass = "Error";
    try {
        return f();
    } catch (const std::logic_error& e) {  // InvalidArgument is a std::invalid_argument
        message = e.what();
        errorClass = "RangeError";
    } catch (const std::exception& e) {
        message = std::string("inbetween: ") + e.what();
    }
    throwJs(errorClass, message);
}

// ---- lifetime ------------------------------------------------------------------------------

inline int liveCount = 0;

// A member that counts the objects holding it: every constructor (copies and moves included,
// as Embind moves return values onto the heap) adds one, the destructor removes one.
struct LiveCounter {
    LiveCounter() { ++liveCount; }
    LiveCounter(const LiveCounter&) { ++liveCount; }
    LiveCounter& operator=(const LiveCounter&) = default;
    ~LiveCounter() { --liveCount; }
};

// A core object owned by a JS handle.
template <class T>
struct Owned {
    explicit Owned(T v) : value(std::move(v)) {}
    T value;
    LiveCounter counter;
};

// ---- arrays in -----------------------------------------------------------------------------

inline std::size_t lengthOf(const val& array) { return array["length"].as<std::size_t>(); }

// Copies a JS Float64Array (or any array of numbers) into `into`: one TypedArray.set call,
// a memcpy for a Float64Array. The view is made after resizing, as resizing can grow memory.
inline void copyIn(const val& array, std::vector<double>& into) {
    into.resize(lengthOf(array));
    if (!into.empty())
        val(emscripten::typed_memory_view(into.size(), into.data())).call<void>("set", array);
}

inline std::vector<double> toVector(const val& array) {
    std::vector<double> v;
    copyIn(array, v);
    return v;
}

// Reusable buffers for the batch calls (points(us), parameters(ss)): after the first large
// call no allocation happens per call. They keep the largest size seen.
struct Scratch {
    std::vector<double> in, out;
};
inline Scratch& scratch() {
    static Scratch s;
    return s;
}

// ---- results out ---------------------------------------------------------------------------

// A fresh Float64Array holding a copy of p[0..n).
inline val copyOut(const double* p, std::size_t n) {
    return val(emscripten::typed_memory_view(n, p)).call<val>("slice");
}
inline val copyOut(const std::vector<double>& v) { return copyOut(v.data(), v.size()); }

// p[0..n) into the caller's Float64Array `out` (checked in JS to hold at least n numbers),
// or, when `out` is undefined, a fresh copy. Reusing `out` saves allocating (and touching
// fresh pages for) a new array per call: the fastest batch path.
inline val copyOut(const double* p, std::size_t n, const val& out) {
    if (out.isUndefined()) return copyOut(p, n);
    out.call<void>("set", val(emscripten::typed_memory_view(n, p)));
    return out;
}

// Points as an interleaved Float64Array of dim numbers each.
inline val copyOut(const std::vector<glm::dvec3>& points, int dim) {
    std::vector<double> flat;
    flat.reserve(points.size() * static_cast<std::size_t>(dim));
    for (const auto& p : points)
        for (int k = 0; k < dim; ++k) flat.push_back(p[k]);
    return copyOut(flat);
}

// One point as a plain JS array of dim numbers.
inline val toArray(const glm::dvec3& p, int dim) {
    val a = val::array();
    for (int k = 0; k < dim; ++k) a.set(k, p[k]);
    return a;
}

}  // namespace inbetween::wasm
