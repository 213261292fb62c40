// SPDX-License-Identifier: MIT
// Internal: what the deformation sources (deform.cpp, deform_polyline.cpp) share.
#pragma once

#include <glm/vec2.hpp>

#include <cmath>
#include <vector>

#include "check.hpp"

namespace inbetween {
namespace deform_detail {

using glm::dvec2;
using detail::fail;

// Positions and offsets: finite and within +-kMaxCoordinate (inbetween/limits.hpp), where
// the squared lengths and cross products of the deformers stay far from overflow.
inline bool inRange(dvec2 p) { return std::fabs(p.x) <= kMaxCoordinate && std::fabs(p.y) <= kMaxCoordinate; }

inline void requireFinite2(dvec2 p, const char* fn, const char* arg) {
    if (!inRange(p))
        fail(fn, ": ", arg, " must have finite coordinates within +-", kMaxCoordinateText, " (got (", p.x, ", ", p.y, "))");
}

inline void requireFinitePoints2(const std::vector<dvec2>& pts, const char* fn, const char* arg) {
    for (std::size_t i = 0; i < pts.size(); ++i)
        if (!inRange(pts[i])) {
            if (!(std::isfinite(pts[i].x) && std::isfinite(pts[i].y)))
                fail(fn, ": ", arg, "[", i, "] has a NaN or infinite coordinate");
            fail(fn, ": ", arg, "[", i, "] must have coordinates within +-", kMaxCoordinateText, " (got (", pts[i].x,
                 ", ", pts[i].y, "))");
        }
}

}  // namespace deform_detail
}  // namespace inbetween
