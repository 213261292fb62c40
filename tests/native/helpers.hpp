// SPDX-License-Identifier: MIT
// Shared helpers for the native suite. Everything here is written independently of the
// library: its own quadrature, de Casteljau, binomials, finite differences, so that the
// tests compare the library with a second computation rather than with itself.
#pragma once

#include <catch2/catch.hpp>
#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "inbetween/arclength.hpp"
#include "inbetween/errors.hpp"
#include "inbetween/curves.hpp"

namespace th {

using glm::dvec2;
using glm::dvec3;

inline double norm(const dvec3& v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }
inline double dist(const dvec3& a, const dvec3& b) { return norm(a - b); }

inline std::string str(const dvec3& v) {
    std::ostringstream os;
    os.precision(17);
    os << "(" << v.x << ", " << v.y << ", " << v.z << ")";
    return os.str();
}

// |a - b| <= tol, reported with both vectors on failure.
#define CHECK_VEC_NEAR(a, b, tol)                                                   \
    do {                                                                             \
        const ::glm::dvec3 va_ = (a), vb_ = (b);                                     \
        INFO("lhs " << ::th::str(va_) << "  rhs " << ::th::str(vb_)                  \
                    << "  |diff| " << ::th::dist(va_, vb_) << "  tol " << (tol));    \
        CHECK(::th::dist(va_, vb_) <= (tol));                                        \
    } while (0)

// Case-insensitive "message contains s", for CHECK_THROWS_WITH(expr, th::has("...")).
inline Catch::Matchers::StdString::ContainsMatcher has(const std::string& s) {
    return Catch::Contains(s, Catch::CaseSensitive::No);
}

// The message of the InvalidArgument that f throws, "(no throw)" if it throws none.
inline std::string message(const std::function<void()>& f) {
    try {
        f();
    } catch (const inbetween::InvalidArgument& e) {
        return e.what();
    }
    return "(no throw)";
}

// Deterministic pseudo-random numbers (portable, unlike std distributions).
struct Rng {
    std::uint64_t s;
    explicit Rng(std::uint64_t seed) : s(seed * 6364136223846793005ULL + 1442695040888963407ULL) {}
    double uniform(double lo = 0.0, double hi = 1.0) {
        s = s * 6364136223846793005ULL + 1442695040888963407ULL;
        const double r = static_cast<double>(s >> 11) * (1.0 / 9007199254740992.0);
        return lo + (hi - lo) * r;
    }
};

inline std::vector<dvec2> randomPoints2(int n, std::uint64_t seed, double scale = 10.0) {
    Rng r(seed);
    std::vector<dvec2> p;
    for (int i = 0; i < n; ++i) p.emplace_back(r.uniform(-scale, scale), r.uniform(-scale, scale));
    return p;
}
inline std::vector<dvec3> randomPoints3(int n, std::uint64_t seed, double scale = 10.0) {
    Rng r(seed);
    std::vector<dvec3> p;
    for (int i = 0; i < n; ++i)
        p.emplace_back(r.uniform(-scale, scale), r.uniform(-scale, scale), r.uniform(-scale, scale));
    return p;
}
inline std::vector<dvec3> lift(const std::vector<dvec2>& p) {
    std::vector<dvec3> q;
    for (auto& v : p) q.emplace_back(v.x, v.y, 0.0);
    return q;
}

inline double binom(int n, int k) {
    double r = 1.0;
    for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
    return r;
}

// De Casteljau evaluation of a Bezier curve of any degree.
inline dvec3 deCasteljau(std::vector<dvec3> b, double t) {
    for (std::size_t r = 1; r < b.size(); ++r)
        for (std::size_t i = 0; i + r < b.size(); ++i) b[i] = (1.0 - t) * b[i] + t * b[i + 1];
    return b.front();
}

// Power-basis evaluation sum c[k] t^k (ascending), and its derivative of the given order.
inline dvec3 evalPower(const std::vector<dvec3>& c, double t, int order = 0) {
    dvec3 r(0.0);
    for (int k = static_cast<int>(c.size()) - 1; k >= order; --k) {
        double f = 1.0;
        for (int j = 0; j < order; ++j) f *= (k - j);
        r = r * t + f * c[k];
    }
    return r;
}

// Bezier control points -> power coefficients: a_k = C(n,k) sum_j (-1)^(k-j) C(k,j) B_j.
inline std::vector<dvec3> bezierToPower(const std::vector<dvec3>& b) {
    const int n = static_cast<int>(b.size()) - 1;
    std::vector<dvec3> a(b.size(), dvec3(0.0));
    for (int k = 0; k <= n; ++k)
        for (int j = 0; j <= k; ++j)
            a[k] += binom(n, k) * (((k - j) % 2) ? -1.0 : 1.0) * binom(k, j) * b[j];
    return a;
}
// Power coefficients -> Bezier control points: B_j = sum_{k<=j} C(j,k)/C(n,k) a_k.
inline std::vector<dvec3> powerToBezier(const std::vector<dvec3>& a) {
    const int n = static_cast<int>(a.size()) - 1;
    std::vector<dvec3> b(a.size(), dvec3(0.0));
    for (int j = 0; j <= n; ++j)
        for (int k = 0; k <= j; ++k) b[j] += binom(j, k) / binom(n, k) * a[k];
    return b;
}

// Cubic Hermite basis (closed form).
inline double h00(double t) { return 2 * t * t * t - 3 * t * t + 1; }
inline double h10(double t) { return t * t * t - 2 * t * t + t; }
inline double h01(double t) { return -2 * t * t * t + 3 * t * t; }
inline double h11(double t) { return t * t * t - t * t; }
inline dvec3 hermiteEval(dvec3 p0, dvec3 m0, dvec3 p1, dvec3 m1, double t) {
    return h00(t) * p0 + h10(t) * m0 + h01(t) * p1 + h11(t) * m1;
}

// n-point Gauss-Legendre nodes/weights on [-1, 1] by Newton on P_n (independent of the
// library's tabulated constants).
struct GaussRule {
    std::vector<double> x, w;
    explicit GaussRule(int n) {
        for (int i = 1; i <= n; ++i) {
            double z = std::cos(M_PI * (i - 0.25) / (n + 0.5)), dp = 0.0;
            for (int it = 0; it < 100; ++it) {
                double p0 = 1.0, p1 = z;
                for (int k = 2; k <= n; ++k) {
                    const double p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
                    p0 = p1;
                    p1 = p2;
                }
                dp = n * (z * p1 - p0) / (z * z - 1.0);
                const double dz = p1 / dp;
                z -= dz;
                if (std::fabs(dz) < 1e-16) break;
            }
            x.push_back(z);
            w.push_back(2.0 / ((1.0 - z * z) * dp * dp));
        }
    }
    double integrate(const std::function<double(double)>& f, double a, double b) const {
        const double h = 0.5 * (b - a), m = 0.5 * (a + b);
        double s = 0.0;
        for (std::size_t i = 0; i < x.size(); ++i) s += w[i] * f(m + h * x[i]);
        return s * h;
    }
};

// Reference integral of f over [a, b] split at `breaks` (sorted, inside (a, b)): each piece is
// integrated by composite 8-point Gauss on a mesh graded geometrically towards both of its
// ends (40 halvings, `m` panels per level), so integrands with a kink or a narrow feature at
// a break point are resolved to round-off. Each piece uses 2 * 40 * m panels.
inline double referenceIntegral(const std::function<double(double)>& f, double a, double b,
                                std::vector<double> breaks = {}, int m = 16) {
    static const GaussRule g(8);
    std::vector<double> pts{a};
    for (double x : breaks)
        if (x > a && x < b) pts.push_back(x);
    pts.push_back(b);
    double total = 0.0;
    for (std::size_t p = 0; p + 1 < pts.size(); ++p) {
        const double l = pts[p], r = pts[p + 1], mid = 0.5 * (l + r);
        // towards r: [mid, r - d/2], [r - d/2, r - d/4], ... with d = r - mid
        for (int side = 0; side < 2; ++side) {
            const double end = side ? l : r;
            const double d = mid - end;  // signed: from end to mid
            double outer = 1.0;          // fraction of d from end
            for (int lev = 0; lev < 40; ++lev) {
                const double inner = outer * 0.5;
                const double x0 = end + d * inner, x1 = end + d * outer;
                for (int k = 0; k < m; ++k) {
                    const double s0 = x0 + (x1 - x0) * k / m, s1 = x0 + (x1 - x0) * (k + 1) / m;
                    const double v = g.integrate(f, std::min(s0, s1), std::max(s0, s1));
                    total += v;
                }
                outer = inner;
            }
            // the innermost sliver [end, end + d 2^-40]
            const double x0 = end, x1 = end + d * outer;
            total += g.integrate(f, std::min(x0, x1), std::max(x0, x1));
        }
    }
    return total;
}

// Reference arc length of a library curve between u1 < u2 from its own derivative(u, 1),
// split at the breakpoints and any extra points.
inline double referenceLength(const inbetween::Curve& c, double u1, double u2,
                              std::vector<double> extra = {}) {
    std::vector<double> br;
    for (double b : c.breakpoints()) br.push_back(b);
    for (double e : extra) br.push_back(e);
    std::sort(br.begin(), br.end());
    return referenceIntegral([&](double u) { return norm(c.derivative(u, 1)); }, u1, u2, br);
}

// Minimum of a unimodal function on [a, b] by golden-section search.
inline double argminGolden(const std::function<double(double)>& f, double a, double b) {
    const double gr = (std::sqrt(5.0) - 1.0) / 2.0;
    double c = b - gr * (b - a), d = a + gr * (b - a);
    for (int i = 0; i < 200 && (b - a) > 1e-15; ++i) {
        if (f(c) < f(d)) b = d; else a = c;
        c = b - gr * (b - a);
        d = a + gr * (b - a);
    }
    return 0.5 * (a + b);
}

// Sample parameters strictly inside each segment (local t in [0.05, 0.95]).
inline std::vector<double> interiorSamples(const inbetween::Curve& c, int perSegment = 7) {
    std::vector<double> us;
    const auto& b = c.breakpoints();
    for (std::size_t i = 0; i + 1 < b.size(); ++i)
        for (int k = 0; k < perSegment; ++k) {
            const double t = 0.05 + 0.9 * k / (perSegment - 1);
            us.push_back(b[i] + (b[i + 1] - b[i]) * t);
        }
    return us;
}

// One-sided derivatives at the ends of segment i from its power coefficients:
// value of d^order/dt^order at local t (0 or 1), per unit of local t.
inline dvec3 segmentDerivative(const inbetween::Curve& c, int seg, double t, int order) {
    return evalPower(c.powerCoefficients(seg), t, order);
}

}  // namespace th
