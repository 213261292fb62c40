// SPDX-License-Identifier: MIT
// Deformations (inbetween/deform.hpp): warping (Fig. 82, EQ 64), 2D grid deformation
// (EQ 65) and Barr's taper, twist and bend (EQ 66); the polyline deformer (Figs. 87-89) is
// in deform_polyline.cpp.
//
// Decisions where the header leaves room:
// - Warp by hops: breadth-first over MeshTopology::vertexNeighbours, so i is the fewest
//   edges from the seed. By 'edges': Dijkstra with edge lengths, stopped past the radius.
//   Vertices at x >= 1 (i = n + 1 hops, d >= r) have S = 0 and do not move.
// - Grid: a point exactly on the far edge of the grid belongs to the last cell (u or v = 1),
//   so the whole closed rectangle is inside.
// - Polyline: deform_polyline.cpp.
// - Bend: the bend direction is made perpendicular to the axis (Gram-Schmidt); a direction
//   within 1e-9 (relative) of the axis is rejected.
#include "inbetween/deform.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>
#include <string>

#include "check.hpp"
#include "deform_internal.hpp"
#include "parallel.hpp"

namespace inbetween {

namespace {

using glm::dvec2;
using glm::dvec3;
using detail::fail;
using deform_detail::requireFinite2;
using deform_detail::requireFinitePoints2;

// Vertices per part of a split batch (inbetween/parallel.hpp): fewer than twice as many stay
// on the calling thread.
constexpr std::size_t kVerticesPerPart = 4096;

// out[i] = map(in[i]) for every i, in parts across the pool: each vertex on its own.
template <class In, class Out, class Map>
void mapEach(const std::vector<In>& in, std::vector<Out>& out, const Map& map) {
    detail::parallel_for(in.size(), kVerticesPerPart, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) out[i] = map(in[i]);
    });
}

constexpr int kMaxHops = 1000000;
constexpr int kMaxCells = 1024;

// What a deformation returns: finite, or the call throws (a taper profile or a bend rate can
// scale coordinates beyond the double range).
void requireDeformed(const std::vector<dvec3>& out, const char* fn) {
    for (std::size_t i = 0; i < out.size(); ++i)
        if (!detail::finite(out[i]))
            fail(fn, ": the deformed vertices[", i, "] exceed the double range; the profile or rate scales them too far");
}

void requireFinite3(const dvec3& p, const char* fn, const char* arg) {
    if (!detail::finite(p)) fail(fn, ": ", arg, " must be finite (got (", p.x, ", ", p.y, ", ", p.z, "))");
}

// sin(x) / x given sx = sin(x) (series near 0, where the quotient loses digits).
double sinc(double x, double sx) {
    return std::abs(x) < 1e-4 ? 1.0 - x * x / 6.0 : sx / x;
}

// ---- warp ------------------------------------------------------------------------------

void checkWarpOptions(const WarpOptions& o, const char* fn) {
    detail::requireFinite(o.k, fn, "options.k");
    if (o.metric == WarpMetric::Hops) {
        if (o.hops < 0 || o.hops > kMaxHops)
            fail(fn, ": options.hops must be an integer in 0..", kMaxHops, " (got ", o.hops, ")");
    } else {
        detail::requirePositive(o.radius, fn, "options.radius");
    }
}

void checkSeed(std::size_t seed, std::size_t n, const char* fn) {
    if (seed >= n) fail(fn, ": seed must be a vertex index < ", n, " (got ", seed, ")");
}

std::vector<double> euclideanWeights(const std::vector<dvec3>& pts, std::size_t seed, double radius, double k) {
    std::vector<double> w(pts.size(), 0.0);
    const dvec3 s = pts[seed];
    for (std::size_t i = 0; i < pts.size(); ++i) {
        const double d = glm::length(pts[i] - s);
        if (d < radius) w[i] = warpAttenuation(d / radius, k);
    }
    w[seed] = 1.0;
    return w;
}

std::vector<dvec3> displaced(const std::vector<dvec3>& pts, const std::vector<double>& w, const dvec3& disp) {
    std::vector<dvec3> out(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i) out[i] = pts[i] + w[i] * disp;
    return out;
}

// ---- grid --------------------------------------------------------------------------------

void checkCells(int nx, int ny, const char* fn) {
    if (nx < 1 || nx > kMaxCells) fail(fn, ": cellsX must be an integer in 1..", kMaxCells, " (got ", nx, ")");
    if (ny < 1 || ny > kMaxCells) fail(fn, ": cellsY must be an integer in 1..", kMaxCells, " (got ", ny, ")");
}

// ---- global deformations -------------------------------------------------------------------

struct AxisFrame {
    dvec3 a, o;
};

AxisFrame checkAxis(const DeformAxis& ax, const char* fn) {
    requireFinite3(ax.axis, fn, "axis");
    detail::requireCoordinates(ax.origin, fn, "origin");
    // Any non-zero length, however small or large: only the direction counts.
    const double l = detail::robustLength(ax.axis);
    if (!(l > 0.0) || !std::isfinite(l)) fail(fn, ": axis must be a non-zero direction (got (", ax.axis.x, ", ",
                                              ax.axis.y, ", ", ax.axis.z, "))");
    return {detail::robustNormalize(ax.axis), ax.origin};
}

// A taper profile with its slopes for the smooth (monotone cubic) interpolation.
struct Profile {
    std::vector<dvec2> keys;
    std::vector<double> slopes;  // Smooth only
    bool smooth = false;

    double operator()(double a) const {
        const std::size_t n = keys.size();
        if (n == 1 || a <= keys[0].x) return keys[0].y;
        if (a >= keys[n - 1].x) return keys[n - 1].y;
        const auto it = std::upper_bound(keys.begin(), keys.end(), a,
                                         [](double v, const dvec2& k) { return v < k.x; });
        const std::size_t i = static_cast<std::size_t>(it - keys.begin()) - 1;
        const double h = keys[i + 1].x - keys[i].x;
        const double s = (a - keys[i].x) / h;
        if (!smooth) return keys[i].y + s * (keys[i + 1].y - keys[i].y);
        // Cubic Hermite on [0, 1] with slopes scaled by h.
        const double s2 = s * s, s3 = s2 * s;
        return (2 * s3 - 3 * s2 + 1) * keys[i].y + (s3 - 2 * s2 + s) * h * slopes[i] +
               (-2 * s3 + 3 * s2) * keys[i + 1].y + (s3 - s2) * h * slopes[i + 1];
    }
};

Profile makeProfile(const Taper& t, const char* fn) {
    const auto& k = t.profile;
    if (k.empty()) fail(fn, ": profile needs at least 1 key (got 0)");
    for (std::size_t i = 0; i < k.size(); ++i) {
        if (!(std::isfinite(k[i].x) && std::isfinite(k[i].y)))
            fail(fn, ": profile[", i, "] must be finite (got (", k[i].x, ", ", k[i].y, "))");
        if (i > 0 && !(k[i].x > k[i - 1].x))
            fail(fn, ": profile keys must have strictly increasing axis coordinates (profile[", i, "] at ", k[i].x,
                 " after ", k[i - 1].x, ")");
    }
    Profile p;
    p.keys = k;
    p.smooth = t.interpolation == ProfileInterpolation::Smooth;
    if (p.smooth && k.size() >= 2) {
        // Fritsch-Carlson / Fritsch-Butland: weighted harmonic mean of the neighbouring
        // secants where they agree in sign, 0 at a local extremum; one-sided at the ends.
        const std::size_t n = k.size();
        std::vector<double> h(n - 1), delta(n - 1);
        for (std::size_t i = 0; i + 1 < n; ++i) {
            h[i] = k[i + 1].x - k[i].x;
            delta[i] = (k[i + 1].y - k[i].y) / h[i];
        }
        p.slopes.assign(n, 0.0);
        p.slopes[0] = delta[0];
        p.slopes[n - 1] = delta[n - 2];
        for (std::size_t i = 1; i + 1 < n; ++i) {
            const double d0 = delta[i - 1], d1 = delta[i];
            if (d0 * d1 <= 0.0) continue;
            const double w1 = 2 * h[i] + h[i - 1], w2 = h[i] + 2 * h[i - 1];
            p.slopes[i] = (w1 + w2) / (w1 / d0 + w2 / d1);
        }
    } else if (p.smooth) {
        p.slopes.assign(1, 0.0);
    }
    return p;
}

void checkTwist(const Twist& t, const char* fn) {
    checkAxis(t.axis, fn);
    detail::requireFinite(t.rate, fn, "rate");
}

struct BendFrame {
    dvec3 x, y, z, o;
};

BendFrame checkBend(const Bend& b, const char* fn) {
    const AxisFrame af = checkAxis(b.axis, fn);
    requireFinite3(b.direction, fn, "direction");
    detail::requireFinite(b.rate, fn, "rate");
    detail::requireFinite(b.center, fn, "center");
    if (std::isnan(b.regionMin) || std::isnan(b.regionMax) || !(b.regionMin <= b.regionMax) ||
        b.regionMin == std::numeric_limits<double>::infinity() || b.regionMax == -std::numeric_limits<double>::infinity())
        fail(fn, ": region must be [min, max] with min <= max (got [", b.regionMin, ", ", b.regionMax, "])");
    if (!(detail::robustLength(b.direction) > 0.0))
        fail(fn, ": direction must be a non-zero vector (got (", b.direction.x, ", ", b.direction.y, ", ",
             b.direction.z, "))");
    const dvec3 dir = detail::robustNormalize(b.direction);  // only its direction counts
    const dvec3 d = dir - glm::dot(dir, af.a) * af.a;
    const double l = glm::length(d);
    if (!(l > 1e-9))
        fail(fn, ": direction must not be parallel to the axis (got (", b.direction.x, ", ", b.direction.y, ", ",
             b.direction.z, "))");
    BendFrame f;
    f.y = af.a;
    f.z = d / l;
    f.x = glm::cross(f.y, f.z);
    f.o = af.o;
    return f;
}

dvec3 taperPoint(const dvec3& p, const AxisFrame& f, const Profile& prof) {
    const dvec3 q = p - f.o;
    const double a = glm::dot(q, f.a);
    const dvec3 r = q - a * f.a;
    return f.o + a * f.a + prof(a) * r;
}

dvec3 twistPoint(const dvec3& p, const AxisFrame& f, double rate) {
    const dvec3 q = p - f.o;
    const double a = glm::dot(q, f.a);
    const dvec3 r = q - a * f.a;
    const double th = rate * a;
    return f.o + a * f.a + std::cos(th) * r + std::sin(th) * glm::cross(f.a, r);
}

// Barr's bend in the frame (x, y = axis, z = direction); see deform.hpp.
dvec3 bendPoint(const dvec3& p, const BendFrame& f, const Bend& b) {
    const dvec3 q = p - f.o;
    const double x = glm::dot(q, f.x), y = glm::dot(q, f.y), z = glm::dot(q, f.z);
    const double yt = std::clamp(y, b.regionMin, b.regionMax);
    const double d = yt - b.center;
    // Everything from the half angle h = theta / 2 (two transcendentals per point), in forms
    // that stay exact as k -> 0: sin(theta) / k = d sinc(h) cos(h), (1 - cos theta) / k =
    // 2 sin^2(h) / k = d sin(h) sinc(h).
    const double h = 0.5 * b.rate * d;
    const double sh = std::sin(h), chh = std::cos(h);
    const double sinch = sinc(h, sh);
    const double s = 2.0 * sh * chh, c = 1.0 - 2.0 * sh * sh;
    const double sk = d * sinch * chh;  // sin(theta) / k
    const double ck = d * sh * sinch;   // (1 - cos(theta)) / k
    const double rest = y - yt;                                 // beyond the region: straight on
    const double Y = -s * z + sk + b.center + c * rest;
    const double Z = c * z + ck + s * rest;
    return f.o + x * f.x + Y * f.y + Z * f.z;
}

void checkVertices(const std::vector<dvec3>& v, const char* fn) {
    detail::requireCoordinates(v, fn, "vertices");
}

}  // namespace

// ---- warp --------------------------------------------------------------------------------

double warpAttenuation(double x, double k) {
    constexpr const char* fn = "warpAttenuation";
    if (std::isnan(x)) fail(fn, ": x must be a number in [0, 1] (got ", x, ")");
    detail::requireFinite(k, fn, "k");
    x = std::clamp(x, 0.0, 1.0);
    // EQ 64, with the k < 0 exponent 1 - k (see deform.hpp).
    return k >= 0.0 ? 1.0 - std::pow(x, k + 1.0) : std::pow(1.0 - x, 1.0 - k);
}

std::vector<double> warpWeights(const Mesh& mesh, std::size_t seed, const WarpOptions& o) {
    constexpr const char* fn = "warp";
    checkMesh(mesh, fn);
    checkWarpOptions(o, fn);
    const std::size_t n = mesh.positions.size();
    checkSeed(seed, n, fn);
    if (o.metric == WarpMetric::Euclidean) return euclideanWeights(mesh.positions, seed, o.radius, o.k);

    const MeshTopology topo(mesh);
    std::vector<double> w(n, 0.0);
    if (o.metric == WarpMetric::Hops) {
        // Breadth first: ring i gets S(i / (n + 1)); each vertex is visited once.
        std::vector<int> hop(n, -1);
        std::vector<std::uint32_t> ring{static_cast<std::uint32_t>(seed)}, next;
        hop[seed] = 0;
        for (int i = 0; i <= o.hops && !ring.empty(); ++i) {
            const double s = warpAttenuation(static_cast<double>(i) / (o.hops + 1.0), o.k);
            next.clear();
            for (std::uint32_t v : ring) {
                w[v] = s;
                if (i == o.hops) continue;
                for (std::uint32_t nb : topo.vertexNeighbours(v))
                    if (hop[nb] < 0) {
                        hop[nb] = i + 1;
                        next.push_back(nb);
                    }
            }
            ring.swap(next);
        }
        w[seed] = 1.0;
        return w;
    }
    // Edges: Dijkstra along mesh edges, stopped at the radius.
    std::vector<double> dist(n, std::numeric_limits<double>::infinity());
    using Item = std::pair<double, std::uint32_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    dist[seed] = 0.0;
    queue.push({0.0, static_cast<std::uint32_t>(seed)});
    while (!queue.empty()) {
        const auto [d, v] = queue.top();
        queue.pop();
        if (d > dist[v]) continue;
        for (std::uint32_t nb : topo.vertexNeighbours(v)) {
            const double nd = d + glm::length(mesh.positions[nb] - mesh.positions[v]);
            if (nd < dist[nb] && nd < o.radius) {
                dist[nb] = nd;
                queue.push({nd, nb});
            }
        }
    }
    for (std::size_t i = 0; i < n; ++i)
        if (dist[i] < o.radius) w[i] = warpAttenuation(dist[i] / o.radius, o.k);
    w[seed] = 1.0;
    return w;
}

std::vector<double> warpWeights(const std::vector<dvec3>& points, std::size_t seed, double radius, double k) {
    constexpr const char* fn = "warp";
    detail::requireCount(points.size(), 1, fn, "points");
    detail::requireCoordinates(points, fn, "points");
    WarpOptions o;
    o.metric = WarpMetric::Euclidean;
    o.radius = radius;
    o.k = k;
    checkWarpOptions(o, fn);
    checkSeed(seed, points.size(), fn);
    return euclideanWeights(points, seed, radius, k);
}

std::vector<dvec3> warp(const Mesh& mesh, std::size_t seed, const dvec3& displacement, const WarpOptions& o) {
    detail::requireCoordinates(displacement, "warp", "displacement");
    return displaced(mesh.positions, warpWeights(mesh, seed, o), displacement);
}

std::vector<dvec3> warp(const std::vector<dvec3>& points, std::size_t seed, const dvec3& displacement,
                        double radius, double k) {
    detail::requireCoordinates(displacement, "warp", "displacement");
    return displaced(points, warpWeights(points, seed, radius, k), displacement);
}

// ---- grid --------------------------------------------------------------------------------

GridDeformer::GridDeformer(dvec2 origin, dvec2 size, int cellsX, int cellsY, GridOutside outside)
    : origin_(origin), size_(size), nx_(cellsX), ny_(cellsY), outside_(outside) {
    constexpr const char* fn = "gridDeformer";
    requireFinite2(origin, fn, "origin");
    if (!(std::isfinite(size.x) && std::isfinite(size.y) && size.x > 0.0 && size.y > 0.0))
        fail(fn, ": size must be finite and > 0 in both coordinates (got (", size.x, ", ", size.y, "))");
    detail::requireCoordinates(dvec3(origin, 0.0), fn, "origin");
    detail::requireCoordinates(dvec3(size, 0.0), fn, "size");
    checkCells(cellsX, cellsY, fn);
    reset();
}

void GridDeformer::checkIndex(const char* fn, int i, int j) const {
    if (i < 0 || i > nx_) fail(fn, ": i must be an integer in 0..", nx_, " (got ", i, ")");
    if (j < 0 || j > ny_) fail(fn, ": j must be an integer in 0..", ny_, " (got ", j, ")");
}

glm::dvec2 GridDeformer::restVertex(int i, int j) const {
    checkIndex("GridDeformer.restVertex", i, j);
    return origin_ + dvec2(size_.x * i / nx_, size_.y * j / ny_);
}

glm::dvec2 GridDeformer::vertex(int i, int j) const {
    checkIndex("GridDeformer.vertex", i, j);
    return vertices_[static_cast<std::size_t>(j) * (nx_ + 1) + i];
}

void GridDeformer::setVertex(int i, int j, dvec2 p) {
    constexpr const char* fn = "GridDeformer.setVertex";
    checkIndex(fn, i, j);
    requireFinite2(p, fn, "p");
    vertices_[static_cast<std::size_t>(j) * (nx_ + 1) + i] = p;
}

void GridDeformer::setVertices(const std::vector<dvec2>& v) {
    constexpr const char* fn = "GridDeformer.setVertices";
    const std::size_t n = static_cast<std::size_t>(nx_ + 1) * (ny_ + 1);
    if (v.size() != n)
        fail(fn, ": vertices must hold (cellsX + 1) (cellsY + 1) = ", n, " points (got ", v.size(), ")");
    requireFinitePoints2(v, fn, "vertices");
    vertices_ = v;
}

void GridDeformer::reset() {
    vertices_.resize(static_cast<std::size_t>(nx_ + 1) * (ny_ + 1));
    for (int j = 0; j <= ny_; ++j)
        for (int i = 0; i <= nx_; ++i)
            vertices_[static_cast<std::size_t>(j) * (nx_ + 1) + i] =
                origin_ + dvec2(size_.x * i / nx_, size_.y * j / ny_);
}

GridDeformer::Cell GridDeformer::locate(dvec2 p) const {
    Cell c;
    c.rest = p;
    const double gu = (p.x - origin_.x) / size_.x * nx_;
    const double gv = (p.y - origin_.y) / size_.y * ny_;
    const bool inside = gu >= 0.0 && gu <= nx_ && gv >= 0.0 && gv <= ny_;
    if (!inside && outside_ == GridOutside::Keep) return c;
    c.i = std::clamp(static_cast<int>(std::floor(std::clamp(gu, 0.0, double(nx_)))), 0, nx_ - 1);
    c.j = std::clamp(static_cast<int>(std::floor(std::clamp(gv, 0.0, double(ny_)))), 0, ny_ - 1);
    c.u = gu - c.i;
    c.v = gv - c.j;
    return c;
}

glm::dvec2 GridDeformer::apply(const Cell& c) const {
    if (c.i < 0) return c.rest;
    const std::size_t row = static_cast<std::size_t>(nx_ + 1);
    const std::size_t k = static_cast<std::size_t>(c.j) * row + c.i;
    const dvec2 p00 = vertices_[k], p10 = vertices_[k + 1], p01 = vertices_[k + row], p11 = vertices_[k + row + 1];
    // EQ 65: bilinear in the cell, u along i, v along j.
    const double u = c.u, v = c.v;
    return (1 - u) * (1 - v) * p00 + (1 - u) * v * p01 + u * (1 - v) * p10 + u * v * p11;
}

namespace {

// A point far outside a small grid extrapolates by its distance in cell widths (1e150 / 1e-300
// is not a double): such an image is refused, not returned as Infinity / NaN.
void requireMapped(const std::vector<dvec2>& out, const char* fn, const char* arg) {
    for (std::size_t i = 0; i < out.size(); ++i)
        if (!(std::isfinite(out[i].x) && std::isfinite(out[i].y)))
            fail(fn, ": ", arg, "[", i, "] lies so many cell widths outside the grid that its extrapolated image "
                 "exceeds the double range");
}

}  // namespace

glm::dvec2 GridDeformer::map(dvec2 p) const {
    requireFinite2(p, "GridDeformer.map", "p");
    const dvec2 q = apply(locate(p));
    requireMapped({q}, "GridDeformer.map", "p");
    return q;
}

std::vector<glm::dvec2> GridDeformer::deform(const std::vector<dvec2>& points) const {
    requireFinitePoints2(points, "GridDeformer.deform", "points");
    std::vector<dvec2> out(points.size());
    mapEach(points, out, [this](const dvec2& p) { return apply(locate(p)); });
    requireMapped(out, "GridDeformer.deform", "points");
    return out;
}

void GridDeformer::embed(const std::vector<dvec2>& points) {
    requireFinitePoints2(points, "GridDeformer.embed", "points");
    std::vector<Cell> cells(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) cells[i] = locate(points[i]);
    embedded_ = std::move(cells);
}

std::vector<glm::dvec2> GridDeformer::deformed() const {
    std::vector<dvec2> out(embedded_.size());
    mapEach(embedded_, out, [this](const Cell& c) { return apply(c); });
    requireMapped(out, "GridDeformer.deformed", "the embedded points");
    return out;
}

// ---- global deformations -------------------------------------------------------------------

double taperProfile(const Taper& t, double a) {
    detail::requireFinite(a, "taperProfile", "a");
    return makeProfile(t, "taperProfile")(a);
}

std::vector<dvec3> taper(const std::vector<dvec3>& vertices, const Taper& t) {
    constexpr const char* fn = "taper";
    const AxisFrame f = checkAxis(t.axis, fn);
    const Profile prof = makeProfile(t, fn);
    checkVertices(vertices, fn);
    std::vector<dvec3> out(vertices.size());
    mapEach(vertices, out, [&](const dvec3& p) { return taperPoint(p, f, prof); });
    requireDeformed(out, fn);
    return out;
}

std::vector<dvec3> twist(const std::vector<dvec3>& vertices, const Twist& t) {
    constexpr const char* fn = "twist";
    checkTwist(t, fn);
    const AxisFrame f = checkAxis(t.axis, fn);
    checkVertices(vertices, fn);
    std::vector<dvec3> out(vertices.size());
    mapEach(vertices, out, [&](const dvec3& p) { return twistPoint(p, f, t.rate); });
    requireDeformed(out, fn);
    return out;
}

std::vector<dvec3> bend(const std::vector<dvec3>& vertices, const Bend& b) {
    constexpr const char* fn = "bend";
    const BendFrame f = checkBend(b, fn);
    checkVertices(vertices, fn);
    std::vector<dvec3> out(vertices.size());
    mapEach(vertices, out, [&](const dvec3& p) { return bendPoint(p, f, b); });
    requireDeformed(out, fn);
    return out;
}

namespace {

void checkStep(const GlobalDeformation::Step& s, std::size_t i) {
    const std::string name = "GlobalDeformation: steps[" + std::to_string(i) + "]";
    if (const auto* t = std::get_if<Taper>(&s)) {
        checkAxis(t->axis, name.c_str());
        makeProfile(*t, name.c_str());
    } else if (const auto* w = std::get_if<Twist>(&s)) {
        checkTwist(*w, name.c_str());
    } else {
        checkBend(std::get<Bend>(s), name.c_str());
    }
}

}  // namespace

GlobalDeformation::GlobalDeformation(std::vector<Step> steps) {
    if (steps.size() > kMaxDeformSteps)
        fail("deformChain: steps must number <= ", kMaxDeformSteps, " (got ", steps.size(), ")");
    for (std::size_t i = 0; i < steps.size(); ++i) checkStep(steps[i], i);
    steps_ = std::move(steps);
}

GlobalDeformation& GlobalDeformation::then(Step step) {
    if (steps_.size() >= kMaxDeformSteps)
        fail("deformChain: steps must number <= ", kMaxDeformSteps, " (got ", steps_.size() + 1, ")");
    checkStep(step, steps_.size());
    steps_.push_back(std::move(step));
    return *this;
}

glm::dvec3 GlobalDeformation::apply(const dvec3& p) const {
    return apply(std::vector<dvec3>{p}).front();
}

std::vector<dvec3> GlobalDeformation::apply(const std::vector<dvec3>& vertices) const {
    checkVertices(vertices, "GlobalDeformation.apply");
    std::vector<dvec3> v = vertices;
    for (std::size_t i = 0; i < steps_.size(); ++i) {
        const Step& s = steps_[i];
        const std::string name = "GlobalDeformation: steps[" + std::to_string(i) + "]";
        if (const auto* t = std::get_if<Taper>(&s)) {
            const AxisFrame f = checkAxis(t->axis, name.c_str());
            const Profile prof = makeProfile(*t, name.c_str());
            mapEach(v, v, [&](const dvec3& p) { return taperPoint(p, f, prof); });
        } else if (const auto* w = std::get_if<Twist>(&s)) {
            const AxisFrame f = checkAxis(w->axis, name.c_str());
            mapEach(v, v, [&](const dvec3& p) { return twistPoint(p, f, w->rate); });
        } else {
            const Bend& b = std::get<Bend>(s);
            const BendFrame f = checkBend(b, name.c_str());
            mapEach(v, v, [&](const dvec3& p) { return bendPoint(p, f, b); });
        }
        requireDeformed(v, name.c_str());
    }
    return v;
}

}  // namespace inbetween
