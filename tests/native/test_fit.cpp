// SPDX-License-Identifier: MIT
// fitPositionTime (Figs. 48-49, EQ 48-52). References: knot vectors recomputed here from
// their formulas (de Boor averaging, Piegl & Tiller 9.68-9.69), the collocation matrix from
// bsplineBasis, the normal equations N^T (N B - P) = 0 checked directly, and nested spline
// spaces for the monotone decrease of the residual.
#include "helpers.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include "inbetween/fit.hpp"

using namespace inbetween;
using th::message;
using th::dvec3;

namespace {

// Clamped de Boor averaging knots for sorted distinct times (square case).
std::vector<double> averagingKnots(const std::vector<double>& t, int p) {
    const int n = static_cast<int>(t.size());
    std::vector<double> k;
    for (int i = 0; i <= p; ++i) k.push_back(t.front());
    for (int j = 1; j <= n - p - 1; ++j) {
        double s = 0.0;
        for (int i = j; i < j + p; ++i) s += t[i];
        k.push_back(s / p);
    }
    for (int i = 0; i <= p; ++i) k.push_back(t.back());
    return k;
}

// Piegl & Tiller 9.68-9.69 for D sorted distinct times and n control points.
std::vector<double> approximationKnots(const std::vector<double>& t, int n, int p) {
    const int D = static_cast<int>(t.size());
    std::vector<double> k;
    for (int i = 0; i <= p; ++i) k.push_back(t.front());
    const double d = static_cast<double>(D) / (n - p);
    for (int j = 1; j <= n - p - 1; ++j) {
        const int i = static_cast<int>(std::floor(j * d));
        const double a = j * d - i;
        k.push_back((1 - a) * t[i - 1] + a * t[i]);
    }
    for (int i = 0; i <= p; ++i) k.push_back(t.back());
    return k;
}

std::vector<double> sortedTimes(int n, std::uint64_t seed, double a, double b) {
    th::Rng r(seed);
    std::vector<double> t{a, b};
    while (static_cast<int>(t.size()) < n) t.push_back(r.uniform(a, b));
    std::sort(t.begin(), t.end());
    return t;
}

// sum_i B_i N_i(t) with the library's basis function (dims beyond `dim` zero).
dvec3 splineAt(const std::vector<double>& knots, int p, const std::vector<dvec3>& B, double t) {
    dvec3 r(0.0);
    for (std::size_t i = 0; i < B.size(); ++i) r += bsplineBasis(knots, p, static_cast<int>(i), t) * B[i];
    return r;
}

std::vector<dvec3> randomControls(int n, int dim, std::uint64_t seed) {
    auto B = th::randomPoints3(n, seed, 5.0);
    for (auto& b : B) {
        if (dim < 3) b.z = 0.0;
        if (dim < 2) b.y = 0.0;
    }
    return B;
}

PointList asList(const std::vector<dvec3>& p, int dim) {
    PointList l(p);
    l.dim = dim;
    return l;
}

}  // namespace

TEST_CASE("fitPositionTime reproduces a B-spline of its own space exactly (square, 1D/2D/3D)") {
    for (int dim = 1; dim <= 3; ++dim)
        for (int p : {1, 2, 3, 4}) {
            const int n = 9;
            const auto t = sortedTimes(n, 100 + 10 * dim + p, -1.5, 2.0);
            const auto knots = averagingKnots(t, p);
            const auto B = randomControls(n, dim, 7 * dim + p);
            // The data: the spline itself at times that satisfy Schoenberg-Whitney for these
            // knots (de Boor averaging guarantees knots[i] < t_i < knots[i + p + 1] inside).
            std::vector<dvec3> P;
            for (double ti : t) P.push_back(splineAt(knots, p, B, ti));
            FitOptions opt;
            opt.degree = p;
            const FitResult r = fitPositionTime(t, asList(P, dim), opt);
            INFO("dim " << dim << " degree " << p);
            CHECK(r.exact);
            REQUIRE(r.knots.size() == knots.size());
            for (std::size_t k = 0; k < knots.size(); ++k) CHECK(r.knots[k] == Approx(knots[k]).margin(1e-15));
            REQUIRE(r.controlPoints.size() == B.size());
            for (std::size_t i = 0; i < B.size(); ++i) CHECK_VEC_NEAR(r.controlPoints[i], B[i], 1e-9);
            CHECK(r.curve.dim() == dim);
            CHECK(r.curve.degree() == p);
            CHECK(r.curve.uMin() == t.front());
            CHECK(r.curve.uMax() == t.back());
            for (int k = 0; k <= 50; ++k) {
                const double u = t.front() + (t.back() - t.front()) * k / 50;
                CHECK_VEC_NEAR(r.curve.point(u), splineAt(knots, p, B, u), 1e-9);
            }
            CHECK(r.rms <= 1e-10);
            for (double e : r.residuals) CHECK(e <= 1e-10);
        }
}

TEST_CASE("fitPositionTime least squares reproduces a spline of its space and meets the normal equations") {
    const int p = 3, n = 8, m = 40;
    const auto t = sortedTimes(m, 42, 0.0, 3.0);
    const auto knots = approximationKnots(t, n, p);

    SECTION("data from a spline with the approximation knots: recovered exactly") {
        for (int dim = 1; dim <= 3; ++dim) {
            const auto B = randomControls(n, dim, 300 + dim);
            std::vector<dvec3> P;
            for (double ti : t) P.push_back(splineAt(knots, p, B, ti));
            FitOptions opt;
            opt.controlPoints = n;
            const FitResult r = fitPositionTime(t, asList(P, dim), opt);
            CHECK_FALSE(r.exact);
            REQUIRE(r.knots.size() == knots.size());
            for (std::size_t k = 0; k < knots.size(); ++k) CHECK(r.knots[k] == Approx(knots[k]).margin(1e-14));
            for (int i = 0; i < n; ++i) CHECK_VEC_NEAR(r.controlPoints[i], B[i], 1e-9);
            CHECK(r.rms <= 1e-10);
        }
    }

    SECTION("noisy 3D data: residuals recomputed and N^T (N B - P) = 0") {
        th::Rng rng(9);
        std::vector<dvec3> P;
        for (double ti : t)
            P.emplace_back(std::sin(ti) + rng.uniform(-0.1, 0.1), std::cos(2 * ti) + rng.uniform(-0.1, 0.1),
                           ti * ti / 4 + rng.uniform(-0.1, 0.1));
        FitOptions opt;
        opt.controlPoints = n;
        const FitResult r = fitPositionTime(t, PointList(P), opt);
        // The test's own collocation matrix from bsplineBasis.
        std::vector<std::vector<double>> N(m, std::vector<double>(n));
        for (int j = 0; j < m; ++j)
            for (int i = 0; i < n; ++i) N[j][i] = bsplineBasis(r.knots, p, i, t[j]);
        std::vector<dvec3> res(m, dvec3(0.0));
        double sum = 0.0;
        for (int j = 0; j < m; ++j) {
            for (int i = 0; i < n; ++i) res[j] += N[j][i] * r.controlPoints[i];
            res[j] -= P[j];
            CHECK(r.residuals[j] == Approx(th::norm(res[j])).margin(1e-12));
            CHECK(r.residuals[j] == Approx(th::dist(r.curve.point(t[j]), P[j])).margin(1e-12));
            sum += th::norm(res[j]) * th::norm(res[j]);
        }
        CHECK(r.rms == Approx(std::sqrt(sum / m)).epsilon(1e-12));
        CHECK(r.rms > 0.01);  // the noise cannot be fitted by 8 control points
        // Normal equations: each column of N is orthogonal to the residual. Scale: |N_i| |P|.
        double pn = 0.0;
        for (auto& q : P) pn += th::norm(q) * th::norm(q);
        pn = std::sqrt(pn);
        for (int i = 0; i < n; ++i) {
            dvec3 g(0.0);
            double cn = 0.0;
            for (int j = 0; j < m; ++j) {
                g += N[j][i] * res[j];
                cn += N[j][i] * N[j][i];
            }
            CHECK(th::norm(g) <= 1e-12 * std::sqrt(cn) * pn);
        }
        // Any perturbation of the control points increases the sum of squares (a minimum).
        for (int i = 0; i < n; ++i) {
            auto B2 = r.controlPoints;
            B2[i] += dvec3(1e-3, -1e-3, 1e-3);
            double s2 = 0.0;
            for (int j = 0; j < m; ++j) s2 += std::pow(th::dist(splineAt(r.knots, p, B2, t[j]), P[j]), 2);
            CHECK(s2 > sum);
        }
    }
}

TEST_CASE("fitPositionTime: the rms never grows over nested spline spaces") {
    // Uniform times t_i = i / (D - 1): the approximation knots are (j D / (n - p) - 1) / (D - 1),
    // so doubling n - p keeps every old knot; the spaces are nested, and a least-squares
    // residual over a larger space cannot be larger.
    const int D = 161, p = 3;
    std::vector<double> t;
    std::vector<dvec3> P;
    th::Rng rng(5);
    for (int i = 0; i < D; ++i) {
        t.push_back(static_cast<double>(i) / (D - 1));
        const double x = t.back();
        P.emplace_back(std::sin(6 * x) + rng.uniform(-0.05, 0.05), std::exp(x) * std::cos(9 * x) + rng.uniform(-0.05, 0.05), 0.0);
    }
    double prev = 1e300;
    for (int segs : {1, 2, 4, 8, 16, 32}) {
        FitOptions opt;
        opt.degree = p;
        opt.controlPoints = segs + p;
        const FitResult r = fitPositionTime(t, asList(P, 2), opt);
        INFO("control points " << segs + p << " rms " << r.rms);
        CHECK(r.rms <= prev * (1 + 1e-12));
        prev = r.rms;
    }
    CHECK(prev < 0.05);  // 35 control points reach the noise level (uniform noise, sd 0.029)
}

TEST_CASE("fitPositionTime: unsorted input, residuals in input order, inputs unchanged") {
    const int m = 30, n = 7;
    auto t = sortedTimes(m, 77, 1.0, 5.0);
    th::Rng rng(3);
    std::vector<dvec3> P;
    for (double ti : t) P.emplace_back(ti + rng.uniform(-0.2, 0.2), std::sin(ti) + rng.uniform(-0.2, 0.2), 0.0);
    FitOptions opt;
    opt.controlPoints = n;
    const FitResult sorted = fitPositionTime(t, asList(P, 2), opt);
    // A fixed permutation (reverse, then interleave).
    std::vector<int> perm(m);
    for (int i = 0; i < m; ++i) perm[i] = (i * 7) % m;  // 7 and 30 coprime
    std::vector<double> ts;
    std::vector<dvec3> Ps;
    for (int i : perm) {
        ts.push_back(t[i]);
        Ps.push_back(P[i]);
    }
    const auto tsCopy = ts;
    const PointList list = asList(Ps, 2);
    const FitResult r = fitPositionTime(ts, list, opt);
    CHECK(ts == tsCopy);
    CHECK(list.points == Ps);
    CHECK(r.curve.uMin() == 1.0);
    CHECK(r.curve.uMax() == 5.0);
    for (int i = 0; i < n; ++i) CHECK_VEC_NEAR(r.controlPoints[i], sorted.controlPoints[i], 1e-10);
    for (int k = 0; k < m; ++k) {
        CHECK(r.residuals[k] == Approx(sorted.residuals[perm[k]]).margin(1e-10));
        CHECK(r.residuals[k] == Approx(th::dist(r.curve.point(ts[k]), Ps[k])).margin(1e-12));
    }
    CHECK(r.rms == Approx(sorted.rms).epsilon(1e-10));
}

TEST_CASE("fitPositionTime: repeated times are fine in least squares") {
    // Two constraints at t = 0.5 with positions a, b: |P - a|^2 + |P - b|^2 = 2 |P - (a+b)/2|^2
    // + const, and with as many control points as distinct times the fit interpolates the
    // other constraints and passes through the average at 0.5.
    const std::vector<double> t{0.0, 0.25, 0.5, 0.5, 0.75, 1.0};
    const std::vector<dvec3> P{{0, 0, 0}, {1, 2, 0}, {2, 0, 0}, {2, 2, 0}, {3, 1, 0}, {4, 0, 0}};
    FitOptions opt;
    opt.controlPoints = 5;
    const FitResult r = fitPositionTime(t, asList(P, 2), opt);
    CHECK_FALSE(r.exact);
    CHECK_VEC_NEAR(r.curve.point(0.5), dvec3(2, 1, 0), 1e-10);
    CHECK(r.residuals[2] == Approx(1.0).margin(1e-10));
    CHECK(r.residuals[3] == Approx(1.0).margin(1e-10));
    for (int j : {0, 1, 4, 5}) CHECK(r.residuals[j] <= 1e-10);
    CHECK(r.rms == Approx(std::sqrt(2.0 / 6.0)).epsilon(1e-10));
    // The same data as a square system is singular (two equal rows).
    FitOptions sq;
    sq.degree = 3;
    const auto msg = message([&] { fitPositionTime(t, asList(P, 2), sq); });
    CHECK(msg.find("fitPositionTime: the system is singular") == 0);
    CHECK(msg.find("share times") != std::string::npos);
}

TEST_CASE("fitPositionTime: the default is one control point per constraint, degree 3") {
    const std::vector<double> t{0, 1, 2, 3, 4};
    const double flat[] = {0, 1, 4, 9, 16};
    const FitResult r = fitPositionTime(t, PointList(flat, 5, 1));
    CHECK(r.exact);
    CHECK(r.controlPoints.size() == 5);
    CHECK(r.curve.degree() == 3);
    CHECK(r.curve.dim() == 1);
    // t^2 lies in the cubic spline space: reproduced everywhere, not only at the data.
    for (int k = 0; k <= 40; ++k) {
        const double u = 0.1 * k;
        CHECK(r.curve.point(u).x == Approx(u * u).margin(1e-10));
    }
}

TEST_CASE("fitPositionTime: bad input") {
    const std::vector<double> t{0, 1, 2, 3, 4};
    const std::vector<dvec3> P{{0, 0, 0}, {1, 1, 0}, {2, 0, 0}, {3, 1, 0}, {4, 0, 0}};
    const PointList L = asList(P, 2);
    auto starts = [](const std::string& m, const std::string& prefix) {
        INFO(m);
        return m.rfind(prefix, 0) == 0;
    };
    {
        auto tn = t;
        tn[2] = std::nan("");
        CHECK(starts(message([&] { fitPositionTime(tn, L); }), "fitPositionTime: times[2] must be finite"));
        auto Pn = P;
        Pn[1].y = INFINITY;
        CHECK(starts(message([&] { fitPositionTime(t, asList(Pn, 2)); }), "fitPositionTime: positions[1]"));
    }
    CHECK(starts(message([&] { fitPositionTime({0, 1, 2}, L); }), "fitPositionTime: times and positions must have the same size"));
    CHECK(starts(message([&] { fitPositionTime({0}, asList({P[0]}, 2)); }), "fitPositionTime: times needs at least 2"));
    {
        FitOptions o;
        o.controlPoints = 6;  // 5 distinct times
        CHECK(starts(message([&] { fitPositionTime(t, L, o); }), "fitPositionTime: controlPoints must be <= the number of distinct times = 5"));
        o.controlPoints = 3;  // < degree + 1
        CHECK(starts(message([&] { fitPositionTime(t, L, o); }), "fitPositionTime: controlPoints must be >= degree + 1 = 4"));
        o.controlPoints = -1;
        CHECK(starts(message([&] { fitPositionTime(t, L, o); }), "fitPositionTime: controlPoints must be 0"));
    }
    CHECK(starts(message([&] { fitPositionTime({2, 2, 2, 2, 2}, L); }), "fitPositionTime: the system is singular: all times are equal"));
    {
        FitOptions o;
        o.controlPoints = 4;
        CHECK(starts(message([&] { fitPositionTime({2, 2, 2, 2, 2}, L, o); }), "fitPositionTime: the system is singular: all times are equal"));
    }
    CHECK(starts(message([&] { fitPositionTime({0, 1, 1, 3, 4}, L); }), "fitPositionTime: the system is singular: constraints share times"));
    {
        FitOptions o;
        o.degree = 0;
        CHECK(starts(message([&] { fitPositionTime(t, L, o); }), "fitPositionTime: degree must be >= 1"));
        o.degree = 5;  // 5 constraints cannot carry degree 5
        CHECK(starts(message([&] { fitPositionTime(t, L, o); }), "fitPositionTime: controlPoints must be >= degree + 1 = 6"));
    }
    {
        PointList bad = L;
        bad.dim = 4;
        CHECK(starts(message([&] { fitPositionTime(t, bad); }), "fitPositionTime: positions must be 1D, 2D or 3D"));
    }
}
