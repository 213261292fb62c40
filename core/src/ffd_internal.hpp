// SPDX-License-Identifier: MIT
// Internal: what the FFD sources (ffd.cpp, ffd_batch.cpp) share.
#pragma once

#include <glm/geometric.hpp>

#include <cmath>
#include <vector>

#include "inbetween/ffd.hpp"

#include "check.hpp"

namespace inbetween {
namespace ffd_detail {

constexpr int kMaxDegree = 20;

// Control points within +-kMaxCoordinate, like every position (fn names the caller: the
// ones that compute control points, a transform, a join, a key blend, check them too).
inline void requireControlPoints(const std::vector<glm::dvec3>& pts, const char* fn, const char* arg) {
    detail::requireCoordinates(pts, fn, arg);
}
// A point on a face (round-off either way) must not flip between deformed and left alone.
constexpr double kMargin = 1e-12;
constexpr double kTwoPi = 6.283185307179586476925286766559;

// floor(x * spans) clamped to [0, spans - 1]: the span (or cell) a local coordinate falls in.
// Clamped before the conversion to int, since a point far outside a small lattice gives a
// product beyond int's range (NaN gives 0).
inline int spanIndex(double x, int spans) {
    const double s = std::floor(x * spans);
    if (!(s >= 1.0)) return 0;
    return s >= spans - 1 ? spans - 1 : static_cast<int>(s);
}

// R l = Q^T d by back substitution.
inline glm::dvec3 solveFrame(const Lattice::Frame& f, const glm::dvec3& d) {
    const double y0 = glm::dot(f.q[0], d), y1 = glm::dot(f.q[1], d), y2 = glm::dot(f.q[2], d);
    const double l2 = y2 * f.inv[2];
    const double l1 = (y1 - f.r12 * l2) * f.inv[1];
    const double l0 = (y0 - f.r01 * l1 - f.r02 * l2) * f.inv[0];
    return {l0, l1, l2};
}

}  // namespace ffd_detail
}  // namespace inbetween
