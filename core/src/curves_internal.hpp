// SPDX-License-Identifier: MIT
// Internal: what the curve families' sources share.
#pragma once

#include <cstddef>
#include <vector>

#include "check.hpp"
#include "inbetween/curves.hpp"

namespace inbetween {
namespace detail {

// A family's point list: 1D to 3D, at least `min` points, coordinates within kMaxCoordinate.
inline void checkPointList(const PointList& p, const char* fn, const char* arg, std::size_t min) {
    if (p.dim < 1 || p.dim > 3) fail(fn, ": ", arg, " must be 1D, 2D or 3D (got dim ", p.dim, ")");
    requireCount(p.size(), min, fn, arg);
    requireCoordinates(p.points, fn, arg);
}

// Breakpoints 0, 1, ..., segments: one unit of u per segment.
inline std::vector<double> unitBreakpoints(std::size_t segments) {
    std::vector<double> b(segments + 1);
    for (std::size_t i = 0; i <= segments; ++i) b[i] = static_cast<double>(i);
    return b;
}

}  // namespace detail
}  // namespace inbetween
