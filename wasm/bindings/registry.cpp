// SPDX-License-Identifier: MIT
// wasm/bindings/registry.cpp: the list of registered bindings (IB_FUNCTION / IB_CLASS in
// common.hpp), the live-instance count, and the JS names put into error messages.
#include "common.hpp"

#include <cctype>
#include <new>
#include <stdexcept>

namespace inbetween::wasm {

// The core names its C++ function or class (`DistanceTime::at: t must ...`,
// `ArcLengthTable: s must ...`, `regularGrid: ...`); a JS caller needs the name it called
// (`Ease.at`, `morphGrid`). The message's leading name, or its absence, becomes `who`; with no
// `who` (a binding shared by several JS functions) a present name is kept.
std::string jsMessage(const char* who, const std::string& what) {
    const std::size_t colon = what.find(": ");
    bool prefixed = colon != std::string::npos && colon > 0;
    for (std::size_t i = 0; prefixed && i < colon; ++i) {
        const char c = what[i];
        prefixed = std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == ':' || c == '.';
    }
    if (!prefixed) return std::string(who ? who : "inbetween") + ": " + what;
    if (!who) return what;
    return std::string(who) + what.substr(colon);
}

std::string currentExceptionMessage(const char* who) {
    std::string message;
    try {
        throw;
    } catch (const std::bad_alloc&) {
        message = "out of memory: the arguments ask for more memory than WebAssembly can give "
                  "(reduce the sizes or counts passed)";
    } catch (const std::length_error&) {
        message = "a size or count is too large to allocate (reduce the sizes or counts passed)";
    } catch (const std::exception& e) {  // InvalidArgument is a std::invalid_argument
        message = e.what();
    } catch (...) {
        message = "unexpected C++ exception (please report it)";
    }
    return jsMessage(who, message);
}

namespace {

// { functions: [names], methods: ['Class.method'] }
val registeredBindings() {
    val functions = val::array(), methods = val::array();
    int i = 0;
    for (const std::string& n : registered().functions) functions.set(i++, n);
    i = 0;
    for (const std::string& n : registered().methods) methods.set(i++, n);
    val out = val::object();
    out.set("functions", functions);
    out.set("methods", methods);
    return out;
}

int liveInstances() { return liveCount; }

}  // namespace
}  // namespace inbetween::wasm

EMSCRIPTEN_BINDINGS(inbetween_registry) {
    using namespace inbetween::wasm;
    // registeredBindings lists the others; it is not itself guarded (it cannot fail).
    emscripten::function("registeredBindings", &registeredBindings);
    IB_FUNCTION("liveInstances", liveInstances);
}
