// SPDX-License-Identifier: MIT
// Polyline deformation (inbetween/deform.hpp, Figs. 87-89).
//
// Decisions where the header leaves room: "nearest segment" is the Euclidean distance to the
// closed segment. The chord between the two boundary lines at offset d counts as reversed
// when it is shorter than 1e-9 of the segment's length.
#include "inbetween/deform.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "check.hpp"
#include "deform_internal.hpp"
#include "parallel.hpp"

namespace inbetween {

using deform_detail::requireFinitePoints2;
using detail::fail;
using glm::dvec2;

namespace {

struct Frame2 {
    std::vector<dvec2> t, n;   // per segment: unit tangent, left normal
    std::vector<double> len;   // per segment
    std::vector<dvec2> b, m;   // per vertex: boundary direction, its forward normal
};

// Segment and boundary-line geometry of a polyline, checked.
Frame2 polylineFrame(const std::vector<dvec2>& p, const char* fn, const char* arg) {
    if (p.size() < 2) fail(fn, ": ", arg, " needs at least 2 vertices (got ", p.size(), ")");
    requireFinitePoints2(p, fn, arg);
    Frame2 f;
    const std::size_t s = p.size() - 1;
    f.t.resize(s);
    f.n.resize(s);
    f.len.resize(s);
    double scale = 0.0;
    for (const dvec2& q : p) scale = std::max({scale, std::abs(q.x), std::abs(q.y)});
    for (std::size_t j = 0; j < s; ++j) {
        const dvec2 d = p[j + 1] - p[j];
        const double l = glm::length(d);
        if (!(l > 1e-12 * std::max(scale, 1e-300)))
            fail(fn, ": ", arg, "[", j, "] and [", j + 1, "] must be distinct vertices (got (", p[j].x, ", ",
                 p[j].y, ") twice)");
        f.len[j] = l;
        f.t[j] = d / l;
        f.n[j] = dvec2(-f.t[j].y, f.t[j].x);
    }
    f.b.resize(p.size());
    f.m.resize(p.size());
    f.b[0] = f.n[0];
    f.m[0] = f.t[0];
    f.b[s] = f.n[s - 1];
    f.m[s] = f.t[s - 1];
    for (std::size_t i = 1; i < s; ++i) {
        if (glm::dot(f.t[i - 1], f.t[i]) <= -1.0 + 1e-12)
            fail(fn, ": ", arg, "[", i, "] turns back by 180 degrees (segments ", i - 1, " and ", i,
                 " are opposite), so it has no bisector");
        f.b[i] = glm::normalize(f.n[i - 1] + f.n[i]);
        f.m[i] = glm::normalize(f.t[i - 1] + f.t[i]);
    }
    return f;
}

// The chord of segment j at offset d, from A on vertex j's boundary line to B on j + 1's:
// A - p[j] and B - A. B - A is built from the segment and the difference of the boundary
// offsets, never as the difference of two far points (far from the polyline that cancels
// catastrophically; with parallel boundaries it is the segment exactly).
struct Chord {
    dvec2 fromVertex;  // A - p[j]
    dvec2 span;        // B - A
};
Chord chordAt(const std::vector<dvec2>& p, const Frame2& f, std::size_t j, double d) {
    const dvec2 ua = f.b[j] / glm::dot(f.b[j], f.n[j]), ub = f.b[j + 1] / glm::dot(f.b[j + 1], f.n[j]);
    return {d * ua, (p[j + 1] - p[j]) + d * (ub - ua)};
}

double segmentDistance(dvec2 q, dvec2 a, dvec2 t, double len) {
    const double s = std::clamp(glm::dot(q - a, t), 0.0, len);
    return glm::length(q - (a + s * t));
}

}  // namespace

PolylineDeformer::PolylineDeformer(std::vector<dvec2> polyline) : polyline_(std::move(polyline)) {
    polylineFrame(polyline_, "polylineDeformer", "polyline");
}

std::vector<glm::dvec2> PolylineDeformer::boundaries() const {
    return polylineFrame(polyline_, "PolylineDeformer.boundaries", "polyline").b;
}

PolylineCoord PolylineDeformer::locate(dvec2 q) const {
    return locate(std::vector<dvec2>{q}).front();
}

std::vector<PolylineCoord> PolylineDeformer::locate(const std::vector<dvec2>& points) const {
    constexpr const char* fn = "PolylineDeformer.locate";
    requireFinitePoints2(points, fn, "points");
    const auto& p = polyline_;
    const Frame2 f = polylineFrame(p, fn, "polyline");
    const std::size_t segs = p.size() - 1;
    std::vector<PolylineCoord> out(points.size());
    // Each point on its own, in parts of ~64k segment tests (at least 64 points) across the pool.
    const std::size_t grain = std::max<std::size_t>(64, 65536 / segs);
    detail::parallel_for(points.size(), grain, [&](std::size_t begin, std::size_t end) {
        for (std::size_t k = begin; k < end; ++k) {
            const dvec2 q = points[k];
            std::size_t best = segs, nearest = 0;
            double bestDist = std::numeric_limits<double>::infinity(), nearestDist = bestDist;
            for (std::size_t j = 0; j < segs; ++j) {
                const double dist = segmentDistance(q, p[j], f.t[j], f.len[j]);
                if (dist < nearestDist) {
                    nearestDist = dist;
                    nearest = j;
                }
                const bool afterStart = j == 0 || glm::dot(q - p[j], f.m[j]) >= 0.0;
                const bool beforeEnd = j + 1 == segs || glm::dot(q - p[j + 1], f.m[j + 1]) <= 0.0;
                if (afterStart && beforeEnd && dist < bestDist) {
                    bestDist = dist;
                    best = j;
                }
            }
            const std::size_t j = best < segs ? best : nearest;
            PolylineCoord c;
            c.segment = static_cast<int>(j);
            c.offset = glm::dot(q - p[j], f.n[j]);
            const Chord ch = chordAt(p, f, j, c.offset);
            const double chord = glm::dot(ch.span, f.t[j]);
            if (chord > 1e-9 * f.len[j]) {
                c.along = glm::dot((q - p[j]) - ch.fromVertex, f.t[j]) / chord;
            } else {
                c.alongSegment = true;
                c.along = glm::dot(q - p[j], f.t[j]) / f.len[j];
            }
            out[k] = c;
        }
    });
    return out;
}

namespace {

// Points per part of a split remap (inbetween/parallel.hpp): fewer than twice as many stay on
// the calling thread.
constexpr std::size_t kPointsPerPart = 4096;

// Fig. 89: points rebuilt from their coordinates against np; fn names the caller.
std::vector<dvec2> remapPoints(const std::vector<dvec2>& rest, const std::vector<PolylineCoord>& coords,
                               const std::vector<dvec2>& np, const char* fn) {
    if (np.size() != rest.size())
        fail(fn, ": newPolyline must have the rest polyline's ", rest.size(), " vertices (got ", np.size(), ")");
    const Frame2 f = polylineFrame(np, fn, "newPolyline");
    const int segs = static_cast<int>(np.size()) - 1;
    std::vector<dvec2> out(coords.size());
    // Each point on its own; a part stops at its first bad coords[k], and the lowest part's
    // error is the serial loop's.
    detail::parallel_for(coords.size(), kPointsPerPart, [&](std::size_t begin, std::size_t end) {
        for (std::size_t k = begin; k < end; ++k) {
            const PolylineCoord& c = coords[k];
            if (c.segment < 0 || c.segment >= segs || !std::isfinite(c.along) || !std::isfinite(c.offset))
                fail(fn, ": coords[", k, "] must have a segment in 0..", segs - 1, " and finite along and offset");
            const std::size_t j = static_cast<std::size_t>(c.segment);
            if (c.alongSegment) {
                out[k] = np[j] + c.along * f.len[j] * f.t[j] + c.offset * f.n[j];
                continue;
            }
            const Chord ch = chordAt(np, f, j, c.offset);
            out[k] = np[j] + (ch.fromVertex + c.along * ch.span);
        }
    });
    for (std::size_t k = 0; k < out.size(); ++k)
        if (!(std::isfinite(out[k].x) && std::isfinite(out[k].y)))
            fail(fn, ": coords[", k, "] (along ", coords[k].along, ", offset ", coords[k].offset,
                 ") maps beyond the double range");
    return out;
}

}  // namespace

std::vector<glm::dvec2> PolylineDeformer::remap(const std::vector<PolylineCoord>& coords,
                                                const std::vector<dvec2>& np) const {
    return remapPoints(polyline_, coords, np, "PolylineDeformer.remap");
}

std::vector<glm::dvec2> PolylineDeformer::deform(const std::vector<dvec2>& points,
                                                 const std::vector<dvec2>& newPolyline) const {
    if (newPolyline.size() != polyline_.size())
        fail("PolylineDeformer.deform: newPolyline must have the rest polyline's ", polyline_.size(),
             " vertices (got ", newPolyline.size(), ")");
    requireFinitePoints2(points, "PolylineDeformer.deform", "points");  // named as called, before locate
    return remapPoints(polyline_, locate(points), newPolyline, "PolylineDeformer.deform");
}

void PolylineDeformer::embed(const std::vector<dvec2>& points) {
    requireFinitePoints2(points, "PolylineDeformer.embed", "points");
    embedded_ = locate(points);
}

std::vector<glm::dvec2> PolylineDeformer::deformed(const std::vector<dvec2>& newPolyline) const {
    return remapPoints(polyline_, embedded_, newPolyline, "PolylineDeformer.deformed");
}

}  // namespace inbetween
