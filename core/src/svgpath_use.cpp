// SPDX-License-Identifier: MIT
// SVG path data used (see svgpath.hpp): a subpath as a Curve (fromSvgPath), a path whose x is
// time as an Ease (easeFromSvgPath), a subpath as a polygon (flattenSvgSubpath), subpaths
// back to d text (svgPathData). Parsing is svgpath.cpp's.
#include "inbetween/svgpath.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <memory>

#include "check.hpp"
#include "svgpath_internal.hpp"

namespace inbetween {

using detail::fail;
using glm::dvec2;

namespace {

// Power-basis coefficients (t^0 .. t^degree) of a Bezier segment of degree 1..3.
void powerBasis(int degree, const dvec2* p, dvec2* c) {
    switch (degree) {
        case 1:
            c[0] = p[0];
            c[1] = p[1] - p[0];
            break;
        case 2:
            c[0] = p[0];
            c[1] = 2.0 * (p[1] - p[0]);
            c[2] = p[0] - 2.0 * p[1] + p[2];
            break;
        default:
            c[0] = p[0];
            c[1] = 3.0 * (p[1] - p[0]);
            c[2] = 3.0 * (p[2] - 2.0 * p[1] + p[0]);
            c[3] = p[3] - 3.0 * p[2] + 3.0 * p[1] - p[0];
    }
}

const SvgSubpath& pickSubpath(const std::vector<SvgSubpath>& all, int index, const char* fn) {
    if (index >= 0) {
        if (static_cast<std::size_t>(index) >= all.size())
            fail(fn, ": subpath ", index, " does not exist (d has ", all.size(), " subpaths)");
        if (all[index].degrees.empty()) fail(fn, ": subpath ", index, " has no segments");
        return all[index];
    }
    const SvgSubpath* found = nullptr;
    std::size_t drawn = 0;
    for (const SvgSubpath& sp : all)
        if (!sp.degrees.empty()) {
            ++drawn;
            if (!found) found = &sp;
        }
    if (drawn != 1)
        fail(fn, ": d must hold exactly one subpath with segments (got ", drawn, "); pick one with subpath");
    return *found;
}

}  // namespace

Curve fromSvgPath(const std::string& d, int index, const SvgPathOptions& options) {
    const char* fn = "fromSvgPath";
    const std::vector<SvgSubpath> all = detail::parseSvgPathAs(d, options, fn);
    const SvgSubpath& sp = pickSubpath(all, index, fn);
    int degree = 1;
    for (unsigned char g : sp.degrees) degree = std::max(degree, static_cast<int>(g));
    const std::size_t segs = sp.degrees.size();
    std::vector<double> breaks(segs + 1);
    for (std::size_t i = 0; i <= segs; ++i) breaks[i] = static_cast<double>(i);
    std::vector<glm::dvec3> coeffs;
    coeffs.reserve(segs * static_cast<std::size_t>(degree + 1));
    std::size_t p = 0;
    for (std::size_t g = 0; g < segs; ++g) {
        dvec2 c[4] = {dvec2(0.0), dvec2(0.0), dvec2(0.0), dvec2(0.0)};
        powerBasis(sp.degrees[g], &sp.points[p], c);
        for (int k = 0; k <= degree; ++k) coeffs.emplace_back(c[k], 0.0);
        p += sp.degrees[g];
    }
    for (const auto& q : sp.points)
        if (!(std::fabs(q.x) <= kMaxCoordinate && std::fabs(q.y) <= kMaxCoordinate))
            fail(fn, ": d has a coordinate beyond +-", kMaxCoordinateText, " (got (", q.x, ", ", q.y, "))");
    return Curve(2, degree, std::move(breaks), std::move(coeffs), sp.closed);
}

// ---- easeFromSvgPath ----------------------------------------------------------------------

namespace {

class SvgPathEase final : public DistanceTime {
public:
    struct Piece {
        double xa, xb;     // the piece's x range (xa == xb: a vertical jump)
        dvec2 c[4];        // power basis, already normalized to (t, s)
        int degree;
    };
    SvgPathEase(std::vector<Piece> pieces) : pieces_(std::move(pieces)) {}

    std::vector<double> discontinuities() const override {
        std::vector<double> out;
        for (const Piece& p : pieces_)
            if (p.xa == p.xb && p.xa > 0.0 && p.xa < 1.0 && (out.empty() || out.back() != p.xa)) out.push_back(p.xa);
        return out;
    }
    std::string name() const override { return "easeFromSvgPath(" + std::to_string(pieces_.size()) + " segments)"; }
    std::unique_ptr<DistanceTime> clone() const override { return std::make_unique<SvgPathEase>(*this); }

protected:
    double value(double t) const override {
        const Piece& p = find(t);
        return eval(p, p.xa == p.xb ? 1.0 : solve(p, t), 0);
    }
    double slope(double t) const override {
        const Piece& p = find(t);
        if (p.xa == p.xb) return 0.0;
        const double u = solve(p, t), dx = eval(p, u, 1, 0), dy = eval(p, u, 1);
        if (dx == 0.0) return dy == 0.0 ? 0.0 : std::copysign(HUGE_VAL, dy);
        return dy / dx;
    }
    double curvature(double t) const override {
        const Piece& p = find(t);
        if (p.xa == p.xb) return 0.0;
        const double u = solve(p, t), dx = eval(p, u, 1, 0), dy = eval(p, u, 1);
        const double ddx = eval(p, u, 2, 0), ddy = eval(p, u, 2);
        if (dx == 0.0) return 0.0;
        return (ddy * dx - dy * ddx) / (dx * dx * dx);
    }

private:
    // The last piece starting at or before t (after a jump at t: the value after it).
    const Piece& find(double t) const {
        std::size_t lo = 0, hi = pieces_.size();
        while (hi - lo > 1) {
            const std::size_t mid = (lo + hi) / 2;
            if (pieces_[mid].xa <= t) lo = mid;
            else hi = mid;
        }
        return pieces_[lo];
    }
    // d^order/du^order of coordinate `axis` (0 t, 1 s).
    static double eval(const Piece& p, double u, int order, int axis = 1) {
        double c[4] = {p.c[0][axis], p.c[1][axis], p.c[2][axis], p.c[3][axis]};
        for (int o = 0; o < order; ++o)
            for (int k = 0; k < 3; ++k) c[k] = c[k + 1] * (k + 1);
        for (int o = 0; o < order; ++o) c[3 - o] = 0.0;
        return ((c[3] * u + c[2]) * u + c[1]) * u + c[0];
    }
    // u in [0, 1] with x(u) = t: x is non-decreasing, so bisection keeps a bracket and
    // Newton steps inside it speed it up.
    static double solve(const Piece& p, double t) {
        if (t <= p.xa) return 0.0;
        if (t >= p.xb) return 1.0;
        double lo = 0.0, hi = 1.0, u = (t - p.xa) / (p.xb - p.xa);
        for (int i = 0; i < 100; ++i) {
            const double f = eval(p, u, 0, 0) - t;
            if (f == 0.0) return u;
            if (f < 0.0) lo = u;
            else hi = u;
            const double df = eval(p, u, 1, 0);
            double next = df > 0.0 ? u - f / df : 0.5 * (lo + hi);
            if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
            if (next == u || hi - lo <= 1e-16) return next;
            u = next;
        }
        return u;
    }

    std::vector<Piece> pieces_;
};

}  // namespace

Ease easeFromSvgPath(const std::string& d, const SvgPathOptions& options) {
    const char* fn = "easeFromSvgPath";
    const std::vector<SvgSubpath> all = detail::parseSvgPathAs(d, options, fn);
    const SvgSubpath& sp = pickSubpath(all, -1, fn);
    const dvec2 first = sp.points.front(), last = sp.points.back();
    const double xspan = last.x - first.x, yspan = last.y - first.y;
    if (!(xspan > 0.0) || !std::isfinite(xspan))
        fail(fn, ": the path's x (time) must increase from its start to its end (got ", first.x, " to ", last.x, ")");
    const double yscale = yspan != 0.0 && std::isfinite(yspan) ? 1.0 / yspan : 1.0;
    std::vector<SvgPathEase::Piece> pieces;
    std::size_t p = 0;
    for (std::size_t g = 0; g < sp.degrees.size(); ++g) {
        const int deg = sp.degrees[g];
        dvec2 q[4];
        for (int k = 0; k <= deg; ++k)
            q[k] = dvec2((sp.points[p + k].x - first.x) / xspan, (sp.points[p + k].y - first.y) * yscale);
        // x non-decreasing along the segment: x'(u) >= 0 on [0, 1] (a Bernstein form whose
        // coefficients are >= 0 is enough; otherwise check the derivative's minimum).
        dvec2 c[4] = {dvec2(0.0), dvec2(0.0), dvec2(0.0), dvec2(0.0)};
        powerBasis(deg, q, c);
        const double slack = -1e-12;
        auto dx = [&](double u) { return (3.0 * c[3].x * u + 2.0 * c[2].x) * u + c[1].x; };
        double minDx = std::min(dx(0.0), dx(1.0));
        if (c[3].x != 0.0) {
            const double v = -c[2].x / (3.0 * c[3].x);
            if (v > 0.0 && v < 1.0) minDx = std::min(minDx, dx(v));
        }
        if (minDx < slack || q[deg].x < q[0].x)
            fail(fn, ": the path's x (time) must never decrease; segment ", g, " goes back in x");
        SvgPathEase::Piece piece;
        piece.xa = q[0].x;
        piece.xb = std::max(q[0].x, q[deg].x);
        piece.degree = deg;
        for (int k = 0; k < 4; ++k) piece.c[k] = c[k];
        if (piece.xb - piece.xa <= 1e-15) piece.xb = piece.xa;  // vertical: a jump
        pieces.push_back(piece);
        p += deg;
    }
    return std::make_unique<SvgPathEase>(std::move(pieces));
}

// ---- polygons -------------------------------------------------------------------------------

std::vector<dvec2> flattenSvgSubpath(const SvgSubpath& sp, double tolerance) {
    const char* fn = "flattenSvgSubpath";
    detail::requirePositive(tolerance, fn, "tolerance");
    std::vector<dvec2> out;
    if (sp.points.empty()) return out;
    out.push_back(sp.points[0]);
    std::size_t p = 0;
    for (unsigned char deg : sp.degrees) {
        const dvec2* q = &sp.points[p];
        if (deg >= 2) {
            // |B''(u)| <= deg (deg - 1) max |second difference|; a chord over a step h of the
            // parameter stays within h^2 max|B''| / 8 of the curve.
            double m = glm::length(q[0] - 2.0 * q[1] + q[2]);
            if (deg == 3) m = std::max(m, glm::length(q[1] - 2.0 * q[2] + q[3]));
            m *= deg * (deg - 1);
            const double steps = std::ceil(std::sqrt(m / (8.0 * tolerance)));
            if (!(steps <= 1e6)) fail(fn, ": a segment would need more than 10^6 points at tolerance ", tolerance);
            const int n = std::max(1, static_cast<int>(steps));
            for (int j = 1; j < n; ++j) {
                const double u = static_cast<double>(j) / n, v = 1.0 - u;
                out.push_back(deg == 2 ? v * v * q[0] + 2.0 * u * v * q[1] + u * u * q[2]
                                       : v * v * v * q[0] + 3.0 * u * v * v * q[1] + 3.0 * u * u * v * q[2] + u * u * u * q[3]);
            }
        }
        out.push_back(q[deg]);
        p += deg;
    }
    if (sp.closed && out.size() > 1 && out.back() == out.front()) out.pop_back();
    return out;
}

// ---- output ---------------------------------------------------------------------------------

namespace {

void appendNumber(std::string& out, double v, int digits) {
    char buf[40];
    if (v == 0.0) v = 0.0;  // no "-0"
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    out += buf;
}

}  // namespace

std::string svgPathData(const std::vector<SvgSubpath>& subpaths, int digits) {
    if (digits < 1 || digits > 17) fail("svgPathData: digits must be in 1..17 (got ", digits, ")");
    std::string out;
    auto put = [&](const dvec2& q) {
        out += ' ';
        appendNumber(out, q.x, digits);
        out += ' ';
        appendNumber(out, q.y, digits);
    };
    for (const SvgSubpath& sp : subpaths) {
        if (sp.points.empty()) continue;
        if (!out.empty()) out += ' ';
        out += 'M';
        put(sp.points[0]);
        std::size_t p = 1;
        std::size_t segs = sp.degrees.size();
        // Z draws the closing line itself.
        if (sp.closed && segs > 0 && sp.degrees.back() == 1 && sp.points.back() == sp.points.front()) --segs;
        for (std::size_t g = 0; g < segs; ++g) {
            const int deg = sp.degrees[g];
            out += deg == 1 ? " L" : deg == 2 ? " Q" : " C";
            for (int k = 0; k < deg; ++k) put(sp.points[p++]);
        }
        if (sp.closed) out += " Z";
    }
    return out;
}

}  // namespace inbetween
