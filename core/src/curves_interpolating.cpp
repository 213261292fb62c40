// SPDX-License-Identifier: MIT
// The interpolating spline families: Hermite, cardinal, Kochanek-Bartels, Catmull-Rom (uniform,
// centripetal, chordal) and the natural cubic, each built as cubic Hermite segments. See
// curves.hpp.
#include "inbetween/curves.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "check.hpp"
#include "curves_internal.hpp"

namespace inbetween {

using glm::dvec3;
using detail::checkPointList;
using detail::fail;
using detail::unitBreakpoints;

namespace {

void checkFinite(double v, const char* fn, const char* arg) { detail::requireFinite(v, fn, arg); }

// Cubic Hermite segment from p0 to p1 with tangents m0, m1 (per unit local t), appended in
// ascending power order d, c, b, a.
void appendHermite(std::vector<dvec3>& c, const dvec3& p0, const dvec3& p1, const dvec3& m0,
                   const dvec3& m1) {
    c.push_back(p0);
    c.push_back(m0);
    c.push_back(-3.0 * p0 + 3.0 * p1 - 2.0 * m0 - m1);
    c.push_back(2.0 * p0 - 2.0 * p1 + m0 + m1);
}

// Point i of an interpolating family, with the open ends extended by reflection
// (P[-1] = 2 P[0] - P[1], P[n] = 2 P[n-1] - P[n-2]) and closed curves wrapping around.
dvec3 extended(const std::vector<dvec3>& p, long i, bool closed) {
    const long n = static_cast<long>(p.size());
    if (closed) return p[static_cast<std::size_t>(((i % n) + n) % n)];
    if (i < 0) return 2.0 * p[0] - p[1];
    if (i >= n) return 2.0 * p[n - 1] - p[n - 2];
    return p[static_cast<std::size_t>(i)];
}

// Builds the Hermite curve through p with outgoing tangent out(i) at the start of segment i
// and incoming tangent in(i+1) at its end.
// fn names the factory: the tangents its options give must lie within +-kMaxCurveControl.
template <class Out, class In>
Curve hermiteFrom(const char* fn, const PointList& pts, bool closed, Out outgoing, In incoming) {
    const auto& p = pts.points;
    const std::size_t n = p.size();
    const std::size_t segs = closed ? n : n - 1;
    auto checked = [&](const dvec3& m, std::size_t i) {
        for (int k = 0; k < 3; ++k)
            if (!(std::fabs(m[k]) <= kMaxCurveControl))
                fail(fn, ": the tangent at points[", i, "] (from the points and options) must lie within +-",
                     kMaxCurveControlText, " (got ", m[k], "); options far from 0 scale the tangents");
        return m;
    };
    std::vector<dvec3> c;
    c.reserve(segs * 4);
    for (std::size_t i = 0; i < segs; ++i)
        appendHermite(c, p[i], p[(i + 1) % n], checked(outgoing(i), i), checked(incoming((i + 1) % n, i), (i + 1) % n));
    return Curve(pts.dim, 3, unitBreakpoints(segs), std::move(c), closed);
}

}  // namespace

// ---- Interpolating families --------------------------------------------------------

Curve hermite(const PointList& points, const PointList& tangents, const HermiteOptions& opt) {
    checkPointList(points, "hermite", "points", 2);
    if (tangents.size() != points.size())
        fail("hermite: tangents must have one tangent per point (got ", tangents.size(), " for ",
             points.size(), " points)");
    if (tangents.dim != points.dim)
        fail("hermite: tangents must have the dimension of points (", tangents.dim, " vs ", points.dim, ")");
    detail::requireCoordinates(tangents.points, "hermite", "tangents");
    const auto& m = tangents.points;
    return hermiteFrom("hermite", points, opt.closed, [&](std::size_t i) { return m[i]; },
                       [&](std::size_t j, std::size_t) { return m[j]; });
}

Curve cardinal(const PointList& points, const CardinalOptions& opt) {
    checkPointList(points, "cardinal", "points", opt.closed ? 3 : 2);
    checkFinite(opt.tension, "cardinal", "tension");
    const auto& p = points.points;
    const bool closed = opt.closed;
    const double k = (1.0 - opt.tension) / 2.0;
    auto tangent = [&](std::size_t i) {
        const long j = static_cast<long>(i);
        return k * (extended(p, j + 1, closed) - extended(p, j - 1, closed));
    };
    return hermiteFrom("cardinal", points, closed, tangent, [&](std::size_t j, std::size_t) { return tangent(j); });
}

Curve kochanekBartels(const PointList& points, const KochanekBartelsOptions& opt) {
    checkPointList(points, "kochanekBartels", "points", opt.closed ? 3 : 2);
    checkFinite(opt.tension, "kochanekBartels", "tension");
    checkFinite(opt.continuity, "kochanekBartels", "continuity");
    checkFinite(opt.bias, "kochanekBartels", "bias");
    const auto& p = points.points;
    const bool closed = opt.closed;
    const double t = opt.tension, c = opt.continuity, b = opt.bias;
    auto chords = [&](std::size_t i, dvec3& back, dvec3& ahead) {
        const long j = static_cast<long>(i);
        back = extended(p, j, closed) - extended(p, j - 1, closed);
        ahead = extended(p, j + 1, closed) - extended(p, j, closed);
    };
    // Kochanek & Bartels 1984: source (outgoing) and destination (incoming) tangents at P_i.
    auto outgoing = [&](std::size_t i) {
        dvec3 back, ahead;
        chords(i, back, ahead);
        return (1 - t) * (1 + b) * (1 + c) / 2 * back + (1 - t) * (1 - b) * (1 - c) / 2 * ahead;
    };
    auto incoming = [&](std::size_t i, std::size_t) {
        dvec3 back, ahead;
        chords(i, back, ahead);
        return (1 - t) * (1 + b) * (1 - c) / 2 * back + (1 - t) * (1 - b) * (1 + c) / 2 * ahead;
    };
    return hermiteFrom("kochanekBartels", points, closed, outgoing, incoming);
}

Curve catmullRom(const PointList& points, const CatmullRomOptions& opt) {
    checkPointList(points, "catmullRom", "points", opt.closed ? 3 : 2);
    checkFinite(opt.alpha, "catmullRom", "alpha");
    if (opt.alpha < 0.0 || opt.alpha > 1.0)
        fail("catmullRom: alpha must lie in [0, 1] (got ", opt.alpha, ")");
    const auto& p = points.points;
    const bool closed = opt.closed;
    const long n = static_cast<long>(p.size());
    // Knot interval of the chord from extended point i to i + 1, for i in [-1, n - 1].
    std::vector<double> d(static_cast<std::size_t>(n + 1));
    double largest = 0.0;
    for (long i = -1; i < n; ++i) {
        const double len = glm::length(extended(p, i + 1, closed) - extended(p, i, closed));
        d[static_cast<std::size_t>(i + 1)] = std::pow(len, opt.alpha);
        largest = std::max(largest, d[static_cast<std::size_t>(i + 1)]);
    }
    // A repeated point makes a zero interval: give it a tiny one instead. The chord across it
    // is exactly zero, so its terms vanish rather than becoming 0/0.
    const double tiny = largest > 0.0 ? largest * 1e-12 : 1.0;
    for (auto& v : d) v = std::max(v, tiny);
    auto interval = [&](long i) { return d[static_cast<std::size_t>(i + 1)]; };  // chord i -> i+1
    // Tangent at P_i in the knot parameter (Barry-Goldman / non-uniform Catmull-Rom).
    auto knotTangent = [&](long i) {
        const double d0 = interval(closed ? ((i - 1) % n + n) % n : i - 1);
        const double d1 = interval(closed ? (i % n + n) % n : i);
        const dvec3 pm = extended(p, i - 1, closed), pi = extended(p, i, closed),
                    pp = extended(p, i + 1, closed);
        return (pi - pm) / d0 - (pp - pm) / (d0 + d1) + (pp - pi) / d1;
    };
    // Segment i spans knot interval d_i; mapped to unit u its tangents scale by d_i.
    auto outgoing = [&](std::size_t i) { return interval(static_cast<long>(i)) * knotTangent(static_cast<long>(i)); };
    auto incoming = [&](std::size_t j, std::size_t seg) {
        return interval(static_cast<long>(seg)) * knotTangent(static_cast<long>(j));
    };
    return hermiteFrom("catmullRom", points, closed, outgoing, incoming);
}

namespace {

// Solves the tridiagonal system sub[i] x[i-1] + diag[i] x[i] + sup[i] x[i+1] = r[i]
// (Thomas algorithm; the natural-spline matrices are diagonally dominant, so no pivoting).
std::vector<dvec3> solveTridiagonal(std::vector<double> sub, std::vector<double> diag,
                                    std::vector<double> sup, std::vector<dvec3> r) {
    const std::size_t n = diag.size();
    for (std::size_t i = 1; i < n; ++i) {
        const double w = sub[i] / diag[i - 1];
        diag[i] -= w * sup[i - 1];
        r[i] -= w * r[i - 1];
    }
    std::vector<dvec3> x(n);
    x[n - 1] = r[n - 1] / diag[n - 1];
    for (std::size_t i = n - 1; i-- > 0;) x[i] = (r[i] - sup[i] * x[i + 1]) / diag[i];
    return x;
}

}  // namespace

Curve naturalCubic(const PointList& points, const NaturalCubicOptions& opt) {
    checkPointList(points, "naturalCubic", "points", opt.closed ? 3 : 2);
    const auto& p = points.points;
    const std::size_t n = p.size();
    std::vector<dvec3> m;
    if (!opt.closed) {
        // P'' = 0 at both ends; C2 at interior joints: m[i-1] + 4 m[i] + m[i+1] = 3 (P[i+1] - P[i-1]).
        std::vector<double> sub(n, 1.0), diag(n, 4.0), sup(n, 1.0);
        std::vector<dvec3> r(n);
        diag[0] = 2.0;
        diag[n - 1] = 2.0;
        r[0] = 3.0 * (p[1] - p[0]);
        r[n - 1] = 3.0 * (p[n - 1] - p[n - 2]);
        for (std::size_t i = 1; i + 1 < n; ++i) r[i] = 3.0 * (p[i + 1] - p[i - 1]);
        m = solveTridiagonal(sub, diag, sup, r);
    } else {
        // Periodic: the same rows wrapping around. Cyclic system solved by Sherman-Morrison:
        // A = T + u v^T with u = (g, 0.., 1), v = (1, 0.., 1/g), g = -diag[0].
        std::vector<dvec3> r(n);
        for (std::size_t i = 0; i < n; ++i) r[i] = 3.0 * (p[(i + 1) % n] - p[(i + n - 1) % n]);
        const double g = -4.0;
        std::vector<double> sub(n, 1.0), diag(n, 4.0), sup(n, 1.0);
        diag[0] = 4.0 - g;
        diag[n - 1] = 4.0 - 1.0 / g;
        std::vector<dvec3> x = solveTridiagonal(sub, diag, sup, r);
        std::vector<dvec3> uvec(n, dvec3(0.0));
        uvec[0] = dvec3(g);
        uvec[n - 1] = dvec3(1.0);
        std::vector<dvec3> z = solveTridiagonal(sub, diag, sup, uvec);
        const dvec3 factor = (x[0] + x[n - 1] / g) / (dvec3(1.0) + z[0] + z[n - 1] / g);
        m.resize(n);
        for (std::size_t i = 0; i < n; ++i) m[i] = x[i] - factor * z[i];
    }
    return hermiteFrom("naturalCubic", points, opt.closed, [&](std::size_t i) { return m[i]; },
                       [&](std::size_t j, std::size_t) { return m[j]; });
}

}  // namespace inbetween
