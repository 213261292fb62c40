// SPDX-License-Identifier: MIT
// Internal: argument checks shared by the core's sources. Every failure throws
// InvalidArgument with "<function>: <argument> <rule>".
#pragma once

#include <glm/vec3.hpp>

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <type_traits>
#include <vector>

#include "inbetween/errors.hpp"

namespace inbetween {
namespace detail {

// Messages are built with std::string and snprintf, not iostreams: <sstream> would pull
// libc++'s locale machinery (~100 KB) into the WASM module. Numbers print as JS would show
// them (NaN, Infinity); other doubles as %.17g, which is what an ostream at precision 17
// prints.
inline void put(std::string& s, const char* v) { s += v; }
inline void put(std::string& s, const std::string& v) { s += v; }
inline void put(std::string& s, char v) { s += v; }
inline void put(std::string& s, double v) {
    if (std::isnan(v)) s += "NaN";
    else if (std::isinf(v)) s += v > 0 ? "Infinity" : "-Infinity";
    else {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.17g", v);
        s += buf;
    }
}
template <class T, std::enable_if_t<std::is_integral_v<T>, int> = 0>
void put(std::string& s, T v) { s += std::to_string(v); }

// Shortest decimal text that reads back as the same double (NaN / Infinity as JS shows them).
inline std::string num(double v) {
    if (std::isnan(v)) return "NaN";
    if (std::isinf(v)) return v > 0 ? "Infinity" : "-Infinity";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.15g", v);  // what an ostream at precision 15 prints
    if (std::strtod(buf, nullptr) != v) std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

template <class... Parts>
[[noreturn]] void fail(const Parts&... parts) {
    std::string message;
    (put(message, parts), ...);
    throw InvalidArgument(message);
}

inline bool finite(const glm::dvec3& p) {
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

inline void requireFinite(double v, const char* fn, const char* arg) {
    if (!std::isfinite(v)) fail(fn, ": ", arg, " must be finite (got ", v, ")");
}

inline void requirePositive(double v, const char* fn, const char* arg) {
    if (!(std::isfinite(v) && v > 0.0)) fail(fn, ": ", arg, " must be a finite number > 0 (got ", v, ")");
}

inline void requireFinitePoints(const std::vector<glm::dvec3>& pts, const char* fn, const char* arg) {
    for (std::size_t i = 0; i < pts.size(); ++i)
        if (!finite(pts[i])) fail(fn, ": ", arg, "[", i, "] has a NaN or infinite coordinate");
}

inline void requireCount(std::size_t n, std::size_t min, const char* fn, const char* arg) {
    if (n < min) fail(fn, ": ", arg, " needs at least ", min, " points (got ", n, ")");
}

}  // namespace detail
}  // namespace inbetween
