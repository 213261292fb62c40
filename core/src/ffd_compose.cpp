// SPDX-License-Identifier: MIT
// Lattices used together: in sequence (each deforms the previous one's output, Fig. 97), in a
// hierarchy (children carried by a parent, Fig. 98), and key-framed in time (Figs. 102-103: a
// cubic Hermite spline through the keys' control points, tangents from the neighbouring keys).
#include "inbetween/ffd.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "check.hpp"
#include "ffd_internal.hpp"

namespace inbetween {

using glm::dvec3;
using detail::fail;

namespace {

// Extrapolating lattices grow like |x|^degree outside their box, and a chain multiplies the
// growth: a point far outside can leave the double range without any input being too big.
void requireFiniteResult(const std::vector<dvec3>& out, const char* fn) {
    for (std::size_t i = 0; i < out.size(); ++i)
        if (!detail::finite(out[i]))
            fail(fn, ": points[", i, "] leaves the double range after the lattices (extrapolated too far outside them)");
}

}  // namespace

std::vector<glm::dvec3> deformSequential(const std::vector<const Lattice*>& lattices,
                                         const std::vector<glm::dvec3>& points) {
    for (std::size_t i = 0; i < lattices.size(); ++i)
        if (!lattices[i]) fail("deformSequential: lattices[", i, "] must not be null");
    detail::requireFinitePoints(points, "deformSequential", "points");
    std::vector<dvec3> out = points;
    for (const Lattice* l : lattices)
        if (!out.empty()) l->deform(&out[0].x, &out[0].x, out.size());
    requireFiniteResult(out, "deformSequential");
    return out;
}

std::vector<glm::dvec3> deformHierarchical(const Lattice& parent, const std::vector<const Lattice*>& children,
                                           const std::vector<glm::dvec3>& points) {
    for (std::size_t i = 0; i < children.size(); ++i)
        if (!children[i]) fail("deformHierarchical: children[", i, "] must not be null");
    detail::requireFinitePoints(points, "deformHierarchical", "points");
    std::vector<Lattice> carried;
    carried.reserve(children.size());
    for (const Lattice* c : children) carried.push_back(c->deformedBy(parent));
    std::vector<dvec3> out(points.size());
    for (std::size_t p = 0; p < points.size(); ++p) {
        const Lattice* use = &parent;
        for (std::size_t c = 0; c < children.size(); ++c)
            if (children[c]->contains(points[p])) {
                use = &carried[c];
                break;
            }
        out[p] = use->deform(points[p]);
    }
    requireFiniteResult(out, "deformHierarchical");
    return out;
}

// ---- key-framed lattices -------------------------------------------------------------------

LatticeKeys::LatticeKeys(std::vector<double> times, std::vector<Lattice> keys)
    : times_(std::move(times)), keys_(std::move(keys)) {
    const char* fn = "latticeKeys";
    if (keys_.size() > kMaxLatticeKeys) fail(fn, ": lattices must number <= ", kMaxLatticeKeys, " (got ", keys_.size(), ")");
    if (keys_.size() < 2) fail(fn, ": lattices needs at least 2 keys (got ", keys_.size(), ")");
    if (times_.size() != keys_.size())
        fail(fn, ": times must hold one time per key (got ", times_.size(), " for ", keys_.size(), " keys)");
    for (std::size_t i = 0; i < times_.size(); ++i) {
        detail::requireFinite(times_[i], fn, "times");
        if (i > 0 && !(times_[i] > times_[i - 1]))
            fail(fn, ": times must be strictly increasing (times[", i, "] = ", times_[i], " after ", times_[i - 1], ")");
    }
    const Lattice& k0 = keys_[0];
    const LatticeOptions& o0 = k0.options();
    const double size = std::max({glm::length(o0.s), glm::length(o0.t), glm::length(o0.u)});
    for (std::size_t i = 1; i < keys_.size(); ++i) {
        const LatticeOptions& oi = keys_[i].options();
        if (oi.kind != o0.kind || k0.counts() != keys_[i].counts() || oi.degree != o0.degree)
            fail(fn, ": lattices[", i, "] must have the kind, divisions and degree of lattices[0]");
        const double off = glm::length(oi.origin - o0.origin) + glm::length(oi.s - o0.s) +
                           glm::length(oi.t - o0.t) + glm::length(oi.u - o0.u);
        if (off > 1e-9 * size)
            fail(fn, ": lattices[", i, "] must have the frame (origin, s, t, u) of lattices[0] (differs by ", off, ")");
    }
}

Lattice LatticeKeys::at(double t) const {
    detail::requireFinite(t, "LatticeKeys.at", "t");
    const std::size_t n = keys_.size();
    t = std::min(std::max(t, times_.front()), times_.back());
    std::size_t seg = static_cast<std::size_t>(std::upper_bound(times_.begin(), times_.end(), t) - times_.begin());
    seg = seg == 0 ? 0 : std::min(seg - 1, n - 2);
    const double t0 = times_[seg], t1 = times_[seg + 1], h = t1 - t0;
    const double x = (t - t0) / h;
    const double h00 = (1 + 2 * x) * (1 - x) * (1 - x), h10 = x * (1 - x) * (1 - x);
    const double h01 = x * x * (3 - 2 * x), h11 = x * x * (x - 1);
    auto tangent = [&](std::size_t k, std::size_t idx) {
        const std::size_t a = k == 0 ? 0 : k - 1, b = k + 1 >= n ? n - 1 : k + 1;
        return (keys_[b].controlPoints()[idx] - keys_[a].controlPoints()[idx]) / (times_[b] - times_[a]);
    };
    const std::size_t count = keys_[0].controlPoints().size();
    std::vector<dvec3> pts(count);
    for (std::size_t i = 0; i < count; ++i) {
        const dvec3 p0 = keys_[seg].controlPoints()[i], p1 = keys_[seg + 1].controlPoints()[i];
        pts[i] = h00 * p0 + h10 * h * tangent(seg, i) + h01 * p1 + h11 * h * tangent(seg + 1, i);
    }
    ffd_detail::requireControlPoints(pts, "LatticeKeys.at", "the interpolated control points");
    Lattice out = keys_[0];
    out.setControlPoints(pts);
    return out;
}

std::vector<glm::dvec3> LatticeKeys::deform(double t, const std::vector<glm::dvec3>& points) const {
    return at(t).deform(points);
}

}  // namespace inbetween
