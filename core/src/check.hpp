// SPDX-License-Identifier: MIT
// Internal: argument checks shared by the core's sources. Every failure throws
// InvalidArgument with "<function>: <argument> <rule>".
#pragma once

#include <glm/vec3.hpp>

#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>
#include <vector>

#include "inbetween/errors.hpp"

namespace inbetween {
namespace detail {

// Numbers print as JS would show them (NaN, Infinity), so messages read the same in both.
template <class T>
void put(std::ostream& os, const T& v) { os << v; }
inline void put(std::ostream& os, double v) {
    if (std::isnan(v)) os << "NaN";
    else if (std::isinf(v)) os << (v > 0 ? "Infinity" : "-Infinity");
    else os << v;
}

// Shortest decimal text that reads back as the same double (NaN / Infinity as JS shows them).
inline std::string num(double v) {
    if (std::isnan(v)) return "NaN";
    if (std::isinf(v)) return v > 0 ? "Infinity" : "-Infinity";
    std::ostringstream os;
    os.precision(15);
    os << v;
    if (std::stod(os.str()) != v) {
        os.str("");
        os.precision(17);
        os << v;
    }
    return os.str();
}

template <class... Parts>
[[noreturn]] void fail(const Parts&... parts) {
    std::ostringstream os;
    os.precision(17);
    (put(os, parts), ...);
    throw InvalidArgument(os.str());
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
