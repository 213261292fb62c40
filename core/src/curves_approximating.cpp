// SPDX-License-Identifier: MIT
// The approximating spline families: piecewise cubic Bezier and B-splines of any degree
// (uniform or given knots), with the B-spline basis itself. See curves.hpp.
#include "inbetween/curves.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "check.hpp"
#include "curves_internal.hpp"

namespace inbetween {

using glm::dvec3;
using detail::checkPointList;
using detail::fail;
using detail::unitBreakpoints;

// ---- Approximating families --------------------------------------------------------

Curve bezier(const PointList& cp, const BezierOptions& opt) {
    const char* fn = "bezier";
    if (opt.closed) {
        checkPointList(cp, fn, "controlPoints", 3);
        if (cp.size() % 3 != 0)
            fail(fn, ": controlPoints of a closed curve must number 3n (got ", cp.size(), ")");
    } else {
        checkPointList(cp, fn, "controlPoints", 4);
        if ((cp.size() - 1) % 3 != 0)
            fail(fn, ": controlPoints must number 3n + 1 (got ", cp.size(), ")");
    }
    const auto& p = cp.points;
    const std::size_t n = p.size();
    const std::size_t segs = opt.closed ? n / 3 : (n - 1) / 3;
    std::vector<dvec3> c;
    c.reserve(segs * 4);
    for (std::size_t s = 0; s < segs; ++s) {
        const dvec3 &p0 = p[3 * s], &p1 = p[3 * s + 1], &p2 = p[3 * s + 2], &p3 = p[(3 * s + 3) % n];
        c.push_back(p0);
        c.push_back(3.0 * (p1 - p0));
        c.push_back(3.0 * (p2 - 2.0 * p1 + p0));
        c.push_back(p3 - 3.0 * p2 + 3.0 * p1 - p0);
    }
    return Curve(cp.dim, 3, unitBreakpoints(segs), std::move(c), opt.closed);
}

std::vector<double> uniformKnots(int count, int degree, bool clamped) {
    if (degree < 1) fail("uniformKnots: degree must be >= 1 (got ", degree, ")");
    // count <= degree rather than count < degree + 1: no overflow for a degree near INT_MAX.
    if (count <= degree)
        fail("uniformKnots: count must be >= degree + 1 = ", static_cast<long long>(degree) + 1, " (got ", count, ")");
    if (count > kMaxUniformKnotCount)
        fail("uniformKnots: count must be <= ", kMaxUniformKnotCount, " (got ", count, ")");
    std::vector<double> k(static_cast<std::size_t>(count + degree + 1));
    for (int i = 0; i < count + degree + 1; ++i)
        k[i] = clamped ? std::min(std::max(i - degree, 0), count - degree) : i - degree;
    return k;
}

namespace {

// The highest degree bspline() keeps in the power basis: a cubic's conversion loses at most a
// few ulps; beyond that the Bezier basis is kept.
constexpr int kMaxPowerDegree = 3;

void checkKnots(const std::vector<double>& knots, int degree, const char* fn) {
    for (std::size_t i = 0; i < knots.size(); ++i) {
        detail::requireFinite(knots[i], fn, "knots");
        if (i > 0 && knots[i] < knots[i - 1])
            fail(fn, ": knots must be non-decreasing (knots[", i, "] = ", knots[i], " < knots[", i - 1,
                 "] = ", knots[i - 1], ")");
    }
    const std::size_t m = knots.size();
    for (std::size_t i = 0; i + degree + 1 < m; ++i)
        if (knots[i] == knots[i + degree + 1])
            fail(fn, ": knots must not repeat more than degree + 1 = ", degree + 1, " times (knots[", i,
                 "] to knots[", i + degree + 1, "] are equal)");
}

// Polynomial helpers on ascending coefficient vectors.
using Poly = std::vector<double>;
Poly mulLinear(const Poly& p, double c0, double c1) {  // p * (c0 + c1 t)
    Poly r(p.size() + 1, 0.0);
    for (std::size_t i = 0; i < p.size(); ++i) {
        r[i] += c0 * p[i];
        r[i + 1] += c1 * p[i];
    }
    return r;
}
void addTo(Poly& a, const Poly& b) {
    if (a.size() < b.size()) a.resize(b.size(), 0.0);
    for (std::size_t i = 0; i < b.size(); ++i) a[i] += b[i];
}

}  // namespace

Curve bspline(const PointList& cp, const BSplineOptions& opt) {
    const char* fn = "bspline";
    checkPointList(cp, fn, "controlPoints", 2);
    const int p = opt.degree;
    const int count = static_cast<int>(cp.size());
    if (p < 1) fail(fn, ": degree must be >= 1 (got ", p, ")");
    if (p > count - 1)
        fail(fn, ": degree must be <= controlPoints - 1 = ", count - 1, " (got ", p, ")");
    if (p > kMaxBSplineDegree) fail(fn, ": degree must be <= ", kMaxBSplineDegree, " (got ", p, ")");
    std::vector<dvec3> pts = cp.points;
    std::vector<double> knots;
    if (opt.closed) {
        if (!opt.knots.empty()) fail(fn, ": knots must be empty for a closed (periodic) B-spline");
        for (int i = 0; i < p; ++i) pts.push_back(cp.points[static_cast<std::size_t>(i)]);
        knots = uniformKnots(static_cast<int>(pts.size()), p, false);
    } else if (opt.knots.empty()) {
        knots = uniformKnots(count, p, opt.clamped);
    } else {
        knots = opt.knots;
        if (knots.size() != static_cast<std::size_t>(count + p + 1))
            fail(fn, ": knots must number controlPoints + degree + 1 = ", count + p + 1, " (got ",
                 knots.size(), ")");
        checkKnots(knots, p, fn);
        if (!(knots[static_cast<std::size_t>(p)] < knots[static_cast<std::size_t>(count)]))
            fail(fn, ": knots must leave a non-empty domain [knots[degree], knots[controlPoints]]");
    }
    const int n = static_cast<int>(pts.size());
    std::vector<double> breaks;
    std::vector<dvec3> coeffs;
    if (p > kMaxPowerDegree) {
        // Each non-empty span [t_j, t_j+1) becomes one segment held by its Bezier control
        // points: b_k is the blossom of the span's p + 1 control points at (t_j x (p - k),
        // t_j+1 x k), by de Boor's algorithm. Every step is a convex combination (the blossom's
        // arguments lie in the span), so no precision is lost at any degree.
        std::vector<dvec3> d(static_cast<std::size_t>(p + 1));
        for (int j = p; j < n; ++j) {
            const double tj = knots[j], tj1 = knots[j + 1];
            if (!(tj1 > tj)) continue;
            for (int k = 0; k <= p; ++k) {
                for (int r = 0; r <= p; ++r) d[r] = pts[j - p + r];
                for (int level = 1; level <= p; ++level) {
                    const double u = level <= p - k ? tj : tj1;  // the level-th blossom argument
                    for (int r = p; r >= level; --r) {
                        const int i = j - p + r;
                        const double lo = knots[i], hi = knots[i + p + 1 - level];
                        const double alpha = (u - lo) / (hi - lo);
                        d[r] = (1.0 - alpha) * d[r - 1] + alpha * d[r];
                    }
                }
                coeffs.push_back(d[p]);
            }
            breaks.push_back(tj);
        }
        breaks.push_back(knots[static_cast<std::size_t>(n)]);
        return Curve(cp.dim, p, std::move(breaks), std::move(coeffs), opt.closed, Curve::Basis::Bezier);
    }
    // Each non-empty span [t_j, t_j+1) of the domain becomes one segment. On it the p + 1
    // basis functions N_{j-p..j, p} are polynomials in the local t: build them with the
    // Cox-de Boor recursion (EQ 48) on coefficient vectors, where t = t_j + h * local.
    for (int j = p; j < n; ++j) {
        const double tj = knots[j], h = knots[j + 1] - tj;
        if (!(h > 0.0)) continue;
        std::vector<Poly> N{Poly{1.0}};  // N[r] = N_{j-k+r, k}
        for (int k = 1; k <= p; ++k) {
            std::vector<Poly> next(static_cast<std::size_t>(k + 1), Poly(static_cast<std::size_t>(k + 1), 0.0));
            for (int r = 0; r <= k; ++r) {
                const int i = j - k + r;
                // (t - t_i) / (t_{i+k} - t_i) * N_{i,k-1}: N_{i,k-1} is N[r-1] (absent for r = 0)
                if (r >= 1) {
                    const double den = knots[i + k] - knots[i];
                    if (den > 0.0) addTo(next[r], mulLinear(N[r - 1], (tj - knots[i]) / den, h / den));
                }
                // (t_{i+k+1} - t) / (t_{i+k+1} - t_{i+1}) * N_{i+1,k-1}: that is N[r] (absent for r = k)
                if (r < k) {
                    const double den = knots[i + k + 1] - knots[i + 1];
                    if (den > 0.0) addTo(next[r], mulLinear(N[r], (knots[i + k + 1] - tj) / den, -h / den));
                }
            }
            N = std::move(next);
        }
        for (int k = 0; k <= p; ++k) {
            dvec3 c(0.0);
            for (int r = 0; r <= p; ++r) c += N[r][k] * pts[j - p + r];
            coeffs.push_back(c);
        }
        breaks.push_back(tj);
    }
    breaks.push_back(knots[static_cast<std::size_t>(n)]);
    return Curve(cp.dim, p, std::move(breaks), std::move(coeffs), opt.closed);
}

double bsplineBasis(const std::vector<double>& knots, int degree, int i, double t) {
    const char* fn = "bsplineBasis";
    if (degree < 0) fail(fn, ": degree must be >= 0 (got ", degree, ")");
    if (knots.size() < static_cast<std::size_t>(degree + 2))
        fail(fn, ": knots must number at least degree + 2 = ", degree + 2, " (got ", knots.size(), ")");
    for (std::size_t k = 0; k < knots.size(); ++k) {
        detail::requireFinite(knots[k], fn, "knots");
        if (k > 0 && knots[k] < knots[k - 1]) fail(fn, ": knots must be non-decreasing (at knots[", k, "])");
    }
    const int count = static_cast<int>(knots.size()) - degree - 1;  // number of basis functions
    if (i < 0 || i >= count) fail(fn, ": i must lie in [0, ", count - 1, "] (got ", i, ")");
    detail::requireFinite(t, fn, "t");
    if (t < knots.front() || t > knots.back()) return 0.0;
    // The basis does not change when knots and t are scaled together: near the double range
    // (a difference of knots could overflow) evaluate them scaled by 1/4, which is exact
    // (only knots below 1e-307 lose bits) and leaves every difference finite.
    if (std::max(std::fabs(knots.front()), std::fabs(knots.back())) > 0.25 * std::numeric_limits<double>::max()) {
        std::vector<double> scaled(knots);
        for (double& k : scaled) k *= 0.25;
        return bsplineBasis(scaled, degree, i, t * 0.25);
    }
    const int m = static_cast<int>(knots.size()) - 1;
    // The span holding t: half-open [t_s, t_s+1), except that the end of the domain
    // (t_count) and the last knot belong to the last non-empty span before them.
    const double end = knots[static_cast<std::size_t>(count)];
    int s = -1;
    if (t == end || t == knots.back()) {
        const int limit = t == end ? count : m;
        for (int j = limit - 1; j >= 0; --j)
            if (knots[j] < knots[j + 1]) { s = j; break; }
    } else {
        s = static_cast<int>(std::upper_bound(knots.begin(), knots.end(), t) - knots.begin()) - 1;
    }
    if (s < 0) return 0.0;
    // Triangle of N_{r,k} for r = i..i+degree-k, from the degree-0 indicators upward.
    std::vector<double> N(static_cast<std::size_t>(degree + 1));
    for (int r = 0; r <= degree; ++r) N[r] = (i + r == s) ? 1.0 : 0.0;
    for (int k = 1; k <= degree; ++k)
        for (int r = 0; r + k <= degree; ++r) {
            const int a = i + r;
            double v = 0.0;
            const double d0 = knots[a + k] - knots[a], d1 = knots[a + k + 1] - knots[a + 1];
            // Only where the lower basis function is non-zero: t lies in its support there, so
            // the ratio is in [0, 1] (elsewhere it can overflow, and Infinity * 0 is NaN).
            if (d0 > 0.0 && N[r] != 0.0) v += (t - knots[a]) / d0 * N[r];
            if (d1 > 0.0 && N[r + 1] != 0.0) v += (knots[a + k + 1] - t) / d1 * N[r + 1];
            N[r] = v;
        }
    return N[0];
}

}  // namespace inbetween
