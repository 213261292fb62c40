// SPDX-License-Identifier: MIT
// wasm/bindings/common.hpp: what every Embind topic file shares.
//
// - guard(): runs a call into the core and turns every C++ exception into a JS RangeError
//   (the core's message, with the JS name of the call), so JS callers never see an opaque
//   WASM exception.
// - IB_FUNCTION / IB_CLASS: the one way to register a binding (guarded, name recorded).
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
#include <new>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "inbetween/errors.hpp"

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

// Calls f(); a C++ exception leaves as a JS RangeError or TypeError, never as an opaque
// WebAssembly.Exception. `who` is the name the JS caller sees (the binding's registered name):
// it replaces C++ names (`DistanceTime::at:`, `vector`) the core's message may start with.
//   InvalidArgument and other std::logic_error   -> RangeError (the core's message)
//   std::bad_alloc, std::length_error             -> RangeError: the request was too big
//   any other exception                           -> RangeError naming the C++ type's what()
// Throwing from inside WASM skips the C-stack pops of the frames it unwinds: every Embind
// invoker saves the stack pointer before a call and puts it back after a failed one
// (wasm/glue/invokers.pre.js).
// The message is copied out of the catch block first so the C++ exception is fully released
// before the JS throw.
std::string jsMessage(const char* who, const std::string& what);

// The message for the exception being handled (call it inside a catch block only), with
// `who` put in front by jsMessage().
std::string currentExceptionMessage(const char* who);

// A wrong type at the boundary (enumArg below): leaves as a TypeError.
struct WrongType : std::invalid_argument {
    using std::invalid_argument::invalid_argument;
};

template <class F>
auto guard(F&& f, const char* who = nullptr) -> decltype(f()) {
    std::string message;
    const char* errorClass = "RangeError";
    try {
        return f();
    } catch (const WrongType& e) {
        message = jsMessage(who, e.what());
        errorClass = "TypeError";
    } catch (...) {
        message = currentExceptionMessage(who);
    }
    throwJs(errorClass, message);
}

// An enum argument by its JS name ('box', 'catmullRom', ...), looked up in the binding's
// table: a non-string is a TypeError, an unknown name a RangeError listing the names. The JS
// layer checks first with the same names; this keeps the boundary itself from casting a
// number it was handed into an enum.
template <class E, std::size_t N>
E enumArg(const val& v, const char* arg, const std::pair<const char*, E> (&names)[N]) {
    std::string list;
    for (std::size_t i = 0; i < N; ++i) list += std::string(i ? ", '" : "'") + names[i].first + "'";
    if (!v.isString()) throw WrongType(std::string(arg) + " must be one of " + list + " (got a " + v.typeOf().as<std::string>() + ")");
    const std::string s = v.as<std::string>();
    for (const auto& [name, e] : names)
        if (s == name) return e;
    throw InvalidArgument(std::string(arg) + " must be one of " + list + " (got '" + s + "')");
}

// String arguments arrive as `val` (then .as<std::string>()), not as std::string: Embind copies
// a std::string argument into a malloc'd buffer that its JS invoker frees after the call
// returns, and a binding that throws never returns there (24 bytes lost per failed call of a
// short string). A val is a handle; the std::string made from it is C++'s, freed by unwinding.

// ---- registration --------------------------------------------------------------------------
// Every binding goes through IB_FUNCTION(jsName, f) or IB_CLASS(T, jsName).method<&f>(name):
// they wrap f in guard() (so no binding can forget it) and record the name in registered(),
// which registeredBindings() lists (a test compares it with the module's exports, so no
// binding escapes guard()).

struct Registered {
    std::vector<std::string> functions;
    std::vector<std::string> methods;  // "Class.method"
};
inline Registered& registered() {
    static Registered r;
    return r;
}

template <auto F, class Sig = decltype(F)>
struct Guarded;
template <auto F, class R, class... A>
struct Guarded<F, R (*)(A...)> {
    static inline const char* who = nullptr;  // set once at registration
    static R call(A... a) {
        return guard([&]() -> R { return F(std::forward<A>(a)...); }, who);
    }
};

// `who` is the name JS users call it by when the binding's name is internal
// (meshTerrain is ib.terrain); nullptr for a binding behind several JS functions (the core's
// message then keeps its own function name).
template <auto F, class... Policies>
void bindFunction(const char* name, const char* who, Policies... policies) {
    Guarded<F>::who = who;
    emscripten::function(name, &Guarded<F>::call, policies...);
    registered().functions.emplace_back(name);
}

template <class T>
class BoundClass {
public:
    // `who` is the JS class users see (MeshHandle is wrapped by Mesh).
    BoundClass(const char* name, const char* who) : class_(name), name_(name), who_(who) {}
    // `jsMethod`: the JS method's name when it differs (Motion's positions is Motion.sample).
    template <auto F>
    BoundClass& method(const char* name, const char* jsMethod = nullptr) {
        // One name per instantiation: the same function bound as two methods would share it.
        static std::string who;
        who = who_ + "." + (jsMethod ? jsMethod : name);
        Guarded<F>::who = who.c_str();
        class_.function(name, &Guarded<F>::call);
        registered().methods.push_back(name_ + "." + name);
        return *this;
    }

private:
    emscripten::class_<T> class_;
    std::string name_, who_;
};

#define IB_FUNCTION(name, f) ::inbetween::wasm::bindFunction<&f>(name, name)
#define IB_FUNCTION_AS(name, f, who) ::inbetween::wasm::bindFunction<&f>(name, who)
#define IB_CLASS(T, name) ::inbetween::wasm::BoundClass<T>(name, name)
#define IB_CLASS_AS(T, name, who) ::inbetween::wasm::BoundClass<T>(name, who)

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
