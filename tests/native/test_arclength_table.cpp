// SPDX-License-Identifier: MIT
// The ArcLengthTable (arclength.hpp): entries, distance <-> parameter both ways and spaced
// points, checked against an independent graded composite Gauss rule (helpers.hpp) on curves
// with cusps, near-cusps and repeated points, at tolerances down to and below round-off.
#include "helpers.hpp"

#include <cmath>
#include <vector>

using namespace inbetween;
using th::dvec2;
using th::dvec3;

namespace {

struct Named {
    const char* name;
    Curve curve;
    std::vector<double> extra;  // where the reference rule must split (speed minima)
};

double speedMin(const Curve& c, double a, double b) {
    return th::argminGolden([&](double u) { return th::norm(c.derivative(u, 1)); }, a, b);
}

std::vector<Named> tableCurves() {
    std::vector<Named> v;
    v.push_back({"catmullRom 2D", catmullRom(th::randomPoints2(6, 921)), {}});
    Curve nc = bezier(std::vector<dvec2>{{0, 0}, {1, 1}, {0, 1}, {1, 1e-4}});
    const double tmin = speedMin(nc, 0.3, 0.7);
    v.push_back({"near-cusp Bezier", nc, {tmin}});
    v.push_back({"exact-cusp Bezier", bezier(std::vector<dvec2>{{0, 0}, {1, 1}, {0, 1}, {1, 0}}), {0.5}});
    // repeated consecutive points: segments 1 and 4 degenerate to a point
    v.push_back({"centripetal with repeated points",
                 catmullRom(std::vector<dvec2>{{0, 0}, {1, 0}, {1, 0}, {2, 1}, {3, 0}, {3, 0}, {4, 2}}), {}});
    v.push_back({"helix-like 3D natural cubic",
                 naturalCubic(std::vector<dvec3>{{1, 0, 0}, {0, 1, 0.3}, {-1, 0, 0.6}, {0, -1, 0.9}, {1, 0, 1.2}}), {}});
    return v;
}

ArcLengthTable tableWith(const Curve& c, TableMethod method, int samples) {
    return ArcLengthTable(c, ArcLengthTableOptions{method, samples});
}

}  // namespace

TEST_CASE("ArcLengthTable entries", "[arclength][table]") {
    for (auto& nc : tableCurves()) {
        for (TableMethod m : {TableMethod::Adaptive, TableMethod::ForwardDifference}) {
            DYNAMIC_SECTION(nc.name << (m == TableMethod::Adaptive ? " adaptive" : " forward")) {
                const Curve& c = nc.curve;
                const ArcLengthTable t = tableWith(c, m, 64);
                CHECK(t.method() == m);
                CHECK(t.curve().segments() == c.segments());
                const double ref = th::referenceLength(c, c.uMin(), c.uMax(), nc.extra);
                CHECK(t.length() == Approx(ref).epsilon(1e-10));
                // absolute tolerance = 1e-10 relative to the length; the implementation scales by
                // a first estimate of the length, so allow a factor of 2 either way
                CHECK(t.tolerance() >= 0.5e-10 * t.length());
                CHECK(t.tolerance() <= 2e-10 * t.length());
                CHECK(t.errorEstimate() >= 0.0);
                const auto& E = t.entries();
                REQUIRE(E.size() >= 2);
                CHECK(E.front().u == c.uMin());
                CHECK(E.front().s == 0.0);
                CHECK(E.back().u == c.uMax());
                for (std::size_t i = 1; i < E.size(); ++i) {
                    CHECK(E[i].u > E[i - 1].u);
                    CHECK(E[i].s >= E[i - 1].s);
                }
                if (m == TableMethod::ForwardDifference) {
                    REQUIRE(E.size() == 65u);
                    double s = 0.0;
                    for (std::size_t i = 0; i < E.size(); ++i) {
                        const double u = c.uMin() + (c.uMax() - c.uMin()) * i / 64.0;
                        CHECK(E[i].u == Approx(u).margin(1e-12));
                        if (i > 0) s += th::dist(c.point(E[i].u), c.point(E[i - 1].u));
                        CHECK(E[i].s == Approx(s).margin(1e-12 * ref));
                    }
                    // chords are never longer than the arcs they span
                    CHECK(E.back().s <= t.length() * (1 + 1e-12));
                } else {
                    CHECK(E.back().s == Approx(t.length()).margin(t.tolerance()));
                    for (auto& e : E) {
                        const double exact = arcLength(c, c.uMin(), e.u).length;
                        CHECK(std::fabs(e.s - exact) <= 2 * t.tolerance());
                    }
                    // entries include the breakpoints (panels start there)
                    for (double b : c.breakpoints()) {
                        bool found = false;
                        for (auto& e : E) found = found || e.u == b;
                        CHECK(found);
                    }
                }
                // EQ 36-38: linear interpolation between the bracketing entries
                for (int k = 0; k <= 50; ++k) {
                    const double u = c.uMin() + (c.uMax() - c.uMin()) * k / 50.0;
                    std::size_t i = 0;
                    while (i + 2 < E.size() && E[i + 1].u <= u) ++i;
                    const double s = E[i].s + (u - E[i].u) / (E[i + 1].u - E[i].u) * (E[i + 1].s - E[i].s);
                    CHECK(t.interpolate(u) == Approx(s).margin(1e-12 * ref));
                }
                for (auto& e : E) CHECK(t.interpolate(e.u) == Approx(e.s).margin(1e-12 * ref));
            }
        }
    }
}

TEST_CASE("ArcLengthTable distance and parameter", "[arclength][table]") {
    for (auto& nc : tableCurves()) {
        for (TableMethod m : {TableMethod::Adaptive, TableMethod::ForwardDifference}) {
            DYNAMIC_SECTION(nc.name << (m == TableMethod::Adaptive ? " adaptive" : " forward")) {
                const Curve& c = nc.curve;
                const ArcLengthTable t = tableWith(c, m, 16);
                const double tol = t.tolerance();
                const double L = t.length();
                // distance(u) against the integral
                for (int k = 0; k <= 40; ++k) {
                    const double u = c.uMin() + (c.uMax() - c.uMin()) * k / 40.0;
                    const double d = t.distance(u);
                    CHECK(std::fabs(d - arcLength(c, c.uMin(), u).length) <= 2 * tol);
                    if (k % 8 == 3) CHECK(std::fabs(d - th::referenceLength(c, c.uMin(), u, nc.extra)) <= 2 * tol + 1e-13 * L);
                }
                CHECK(t.distance(c.uMin()) == Approx(0.0).margin(tol));
                CHECK(t.distance(c.uMax()) == Approx(L).margin(tol));
                // u(s) round trips in s, including both ends
                double prevU = c.uMin();
                for (int k = 0; k <= 60; ++k) {
                    const double s = L * k / 60.0;
                    const double u = t.parameter(s);
                    INFO("s " << s << " u " << u);
                    REQUIRE(std::isfinite(u));
                    CHECK(u >= c.uMin());
                    CHECK(u <= c.uMax());
                    CHECK(u >= prevU - 1e-9);  // monotone
                    prevU = u;
                    CHECK(std::fabs(t.distance(u) - s) <= tol * (1 + 1e-9));
                }
                CHECK(t.parameter(0.0) == Approx(c.uMin()).margin(1e-9));
                CHECK(t.parameter(L) == Approx(c.uMax()).margin(1e-9));
                // parameter(distance(u)) ~ u where the curve moves (error <= tol / speed)
                for (int k = 0; k <= 40; ++k) {
                    const double u = c.uMin() + (c.uMax() - c.uMin()) * k / 40.0;
                    const double v = t.parameter(t.distance(u));
                    CHECK(std::fabs(t.distance(v) - t.distance(u)) <= 2 * tol);
                    // unique only where the curve moves at u and just before it (a stationary
                    // stretch ending at u maps its whole range to one s)
                    const double sp = std::min(th::norm(c.derivative(u, 1)),
                                               th::norm(c.derivative(std::max(c.uMin(), u - 0.01), 1)));
                    if (sp > 1e-3 * L) CHECK(std::fabs(v - u) <= 1e-6);
                }
                // batch, fractions, points
                std::vector<double> ss{0.0, 0.1 * L, 0.5 * L, 0.77 * L, L}, us(ss.size());
                t.parameters(ss.data(), ss.size(), us.data());
                for (std::size_t i = 0; i < ss.size(); ++i) {
                    CHECK(us[i] == t.parameter(ss[i]));  // the batch gives the same bits
                    CHECK(t.parameterAtFraction(ss[i] / L) == Approx(us[i]).margin(1e-9));
                    CHECK_VEC_NEAR(t.pointAt(ss[i]), c.point(us[i]), 1e-9 * L);
                    CHECK_VEC_NEAR(t.pointAtFraction(ss[i] / L), c.point(us[i]), 1e-9 * L);
                }
            }
        }
    }
}

TEST_CASE("ArcLengthTable spaced points are equally spaced in arc length", "[arclength][table]") {
    for (auto& nc : tableCurves()) {
        SECTION(nc.name) {
            const Curve& c = nc.curve;
            ArcLengthTable t(c);
            for (int n : {2, 3, 17}) {
                const auto us = t.spacedParameters(n);
                const auto ps = t.spacedPoints(n);
                REQUIRE(static_cast<int>(us.size()) == n);
                REQUIRE(static_cast<int>(ps.size()) == n);
                CHECK(us.front() == Approx(c.uMin()).margin(1e-12));
                CHECK(us.back() == Approx(c.uMax()).margin(1e-12));
                CHECK_VEC_NEAR(ps.front(), c.point(c.uMin()), 1e-12 * t.length());
                CHECK_VEC_NEAR(ps.back(), c.point(c.uMax()), 1e-12 * t.length());
                const double step = t.length() / (n - 1);
                for (int i = 0; i < n; ++i) CHECK_VEC_NEAR(ps[i], c.point(us[i]), 1e-12 * t.length());
                for (int i = 1; i < n; ++i) {
                    const double d = arcLength(c, us[i - 1], us[i]).length;
                    CHECK(std::fabs(d - step) <= 3 * t.tolerance() + 1e-12 * t.length());
                }
            }
        }
    }
}

// parameter(s) mostly answers from pieces of equal length, each a degree-7 polynomial
// certified at build time (a Lebesgue-constant bound, arclength.cpp) to within half the
// tolerance; the rest takes the node search + Newton, which stops at half the tolerance too.
// Checked densely, across every piece boundary a grid of 2^17 + 1 points can see, against the
// table's own distance(u) and, at a subset, against the independent composite Gauss rule.
TEST_CASE("ArcLengthTable parameter(s) is within half the tolerance everywhere", "[arclength][table][pieces]") {
    auto curves = tableCurves();
    curves.push_back({"bench cubic", bezier(std::vector<dvec2>{{0, 0}, {2, 20}, {40, 25}, {50, 0}}), {}});
    curves.push_back({"uniform Catmull-Rom, 30 points (C1 joins: u'' jumps)",
                      catmullRom(th::randomPoints2(30, 4471), {0.0, false}), {}});
    curves.push_back({"C0 corners, speed x40 across them",
                      bezier(std::vector<dvec2>{{0, 0}, {1, 0}, {2, 0}, {3, 0}, {3, 40}, {3, 80}, {3, 120}, {2, 120}, {1, 120}, {0, 120}}), {}});
    curves.push_back({"closed centripetal Catmull-Rom", catmullRom(th::randomPoints2(9, 2718), {0.5, true}), {}});
    curves.push_back({"quintic B-spline 3D", bspline(std::vector<dvec3>{{0, 0, 0}, {1, 3, 1}, {2, -1, 0}, {3, 2, 2}, {5, 0, 1}, {6, 1, 0}, {7, 3, 1}}, {5}), {}});
    for (auto& nc : curves) {
        for (double rel : {1e-3, 1e-6, 1e-10, 1e-13}) {
            DYNAMIC_SECTION(nc.name << " tolerance " << rel) {
                const Curve& c = nc.curve;
                ArcLengthTableOptions o;
                o.tolerance = rel;
                const ArcLengthTable t(c, o);
                // the pieces are in use (near round-off, at 1e-13, doubling stops where it no
                // longer halves the failures: 27-71% certified on these curves)
                if (rel >= 1e-10) CHECK(t.certifiedShare() >= 0.9);
                else CHECK(t.certifiedShare() > 0.1);
                const double L = t.length(), tol = t.tolerance();
                const double slack = 8 * std::numeric_limits<double>::epsilon() * L;  // this test's own sums
                const int n = (1 << 17) + 1;
                std::vector<double> ss(n), us(n);
                for (int i = 0; i < n; ++i) ss[i] = L * i / (n - 1);
                t.parameters(ss.data(), ss.size(), us.data());
                double worst = 0.0, prevU = c.uMin(), drop = 0.0;
                int outside = 0;  // not finite or outside the domain
                for (int i = 0; i < n; ++i) {
                    if (!(us[i] >= c.uMin() && us[i] <= c.uMax())) {
                        ++outside;
                        continue;
                    }
                    worst = std::max(worst, std::fabs(t.distance(us[i]) - ss[i]));
                    drop = std::max(drop, prevU - us[i]);
                    prevU = us[i];
                }
                INFO("worst |distance(u) - s| / tolerance " << worst / tol);
                REQUIRE(outside == 0);
                CHECK(worst <= 0.5 * tol + slack);
                // pieces meet at their ends (Lobatto points): no visible step back
                CHECK(drop <= 1e-12 * (c.uMax() - c.uMin()));
                for (int i = 0; i < n; i += 4099)
                    CHECK(std::fabs(th::referenceLength(c, c.uMin(), us[i], nc.extra) - ss[i]) <= 0.5 * tol + 1e-13 * L);
                // random queries, batch = one by one (same bits), and in place
                th::Rng rng(77);
                std::vector<double> rs(5000), ru(rs.size());
                for (double& r : rs) r = rng.uniform(0.0, L);
                t.parameters(rs.data(), rs.size(), ru.data());
                std::vector<double> inPlace = rs;
                t.parameters(inPlace.data(), inPlace.size(), inPlace.data());
                int far = 0, differ = 0;
                for (std::size_t i = 0; i < rs.size(); ++i) {
                    far += !(std::fabs(t.distance(ru[i]) - rs[i]) <= 0.5 * tol + slack);
                    differ += !(ru[i] == t.parameter(rs[i]) && inPlace[i] == ru[i]);
                }
                CHECK(far == 0);
                CHECK(differ == 0);
            }
        }
    }
}

// Below 64 ulps of the length a tolerance acts as 64 ulps: the build stays quick (it used
// to split node intervals over round-off without end) and the answers honest.
TEST_CASE("ArcLengthTable at tolerances below round-off", "[arclength][table][pieces]") {
    for (auto& nc : tableCurves()) {
        for (double rel : {1e-14, 1e-15, 1e-20, 1e-300}) {
            DYNAMIC_SECTION(nc.name << " tolerance " << rel) {
                ArcLengthTableOptions o;
                o.tolerance = rel;
                const ArcLengthTable t(nc.curve, o);
                const double L = t.length();
                CHECK(t.tolerance() >= 64 * std::numeric_limits<double>::epsilon() * L * (1 - 1e-12));
                CHECK(t.tolerance() <= std::max(rel, 64 * std::numeric_limits<double>::epsilon()) * L * 1.01);
                CHECK(std::fabs(L - th::referenceLength(nc.curve, nc.curve.uMin(), nc.curve.uMax(), nc.extra)) <= 1e-13 * L);
                CHECK(t.entries().size() < 2000);
                for (int k = 0; k <= 200; ++k) {
                    const double s = L * k / 200.0;
                    CHECK(std::fabs(t.distance(t.parameter(s)) - s) <= t.tolerance() * (1 + 1e-9));
                }
            }
        }
    }
}
