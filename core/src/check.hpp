// SPDX-License-Identifier: MIT
// Internal: argument checks shared by the core's sources. Every failure throws
// InvalidArgument with "<function>: <argument> <rule>".
#pragma once

#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <type_traits>
#include <vector>

#include "inbetween/errors.hpp"
#include "constants.hpp"
#include "inbetween/limits.hpp"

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

// |v| without overflow or underflow in the squares: scaled by the largest component first,
// so [1e-300, 0, 0] has length 1e-300 and [1e308, 1e308, 1e308] length 1.7e308 (not 0 or
// Infinity). NaN for a NaN component.
inline double robustLength(const glm::dvec3& v) {
    const double m = std::fmax(std::fabs(v.x), std::fmax(std::fabs(v.y), std::fabs(v.z)));
    if (!(m > 0.0) || !std::isfinite(m)) return std::isnan(v.x + v.y + v.z) ? NAN : m;
    const glm::dvec3 u = v / m;
    return m * std::sqrt(u.x * u.x + u.y * u.y + u.z * u.z);
}

// v / |v| for any finite non-zero v (tiny or huge): the scaled vector is normalized.
inline glm::dvec3 robustNormalize(const glm::dvec3& v) {
    const double m = std::fmax(std::fabs(v.x), std::fmax(std::fabs(v.y), std::fabs(v.z)));
    const glm::dvec3 u = v / m;
    return u / std::sqrt(u.x * u.x + u.y * u.y + u.z * u.z);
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

// Every coordinate within +-kMaxCoordinate (inbetween/limits.hpp); NaN and Infinity fail too.
inline void requireCoordinate(double v, const char* fn, const char* arg) {
    if (!(std::fabs(v) <= kMaxCoordinate))
        fail(fn, ": ", arg, " must be finite and within +-", kMaxCoordinateText, " (got ", v, ")");
}
inline void requireCoordinates(const glm::dvec3& p, const char* fn, const char* arg) {
    for (int k = 0; k < 3; ++k)
        if (!(std::fabs(p[k]) <= kMaxCoordinate))
            fail(fn, ": ", arg, " must have finite coordinates within +-", kMaxCoordinateText, " (got ", p[k], ")");
}
inline void requireCoordinates(const std::vector<glm::dvec3>& pts, const char* fn, const char* arg) {
    for (std::size_t i = 0; i < pts.size(); ++i)
        for (int k = 0; k < 3; ++k)
            if (!(std::fabs(pts[i][k]) <= kMaxCoordinate)) {
                if (!std::isfinite(pts[i][k])) fail(fn, ": ", arg, "[", i, "] has a NaN or infinite coordinate");
                fail(fn, ": ", arg, "[", i, "][", k, "] must lie within +-", kMaxCoordinateText, " (got ", pts[i][k], ")");
            }
}

// v checked to lie in the domain [lo, hi] (a curve's parameter range, an ease's [0, 1]) and
// returned clamped into it. Round-off of up to kDomainSlack * (hi - lo) outside is accepted;
// NaN, Infinity and anything farther out throw "<fn>: <arg> must be finite (got v)" or
// "<fn>: <arg> must lie in [lo, hi] (got v)".
inline double clampIntoDomain(double v, double lo, double hi, const char* fn, const char* arg) {
    if (!std::isfinite(v)) fail(fn, ": ", arg, " must be finite (got ", v, ")");
    const double slack = kDomainSlack * (hi - lo);
    if (v < lo - slack || v > hi + slack) fail(fn, ": ", arg, " must lie in [", num(lo), ", ", num(hi), "] (got ", num(v), ")");
    return std::min(std::max(v, lo), hi);
}
// The same for element `index` of the array argument `arg` (named "arg[index]" in messages).
inline double clampIntoDomain(double v, double lo, double hi, const char* fn, const char* arg, std::size_t index) {
    const double slack = kDomainSlack * (hi - lo);
    if (!(std::isfinite(v) && v >= lo - slack && v <= hi + slack))
        clampIntoDomain(v, lo, hi, fn, (std::string(arg) + "[" + std::to_string(index) + "]").c_str());
    return std::min(std::max(v, lo), hi);
}

inline void requireCount(std::size_t n, std::size_t min, const char* fn, const char* arg) {
    if (n < min) fail(fn, ": ", arg, " needs at least ", min, " points (got ", n, ")");
}

}  // namespace detail
}  // namespace inbetween
