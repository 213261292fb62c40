// SPDX-License-Identifier: MIT
// Eases through keys (easing.hpp: distanceTimeFromKeys, distanceTimeFromVelocity). Expected
// values come from the keys themselves (interpolation, holds outside), from exact quadrature
// of the velocity pieces (trapezoid for linear, Simpson for cubic) and from properties
// (monotonicity, continuity at the keys, one-sided derivative limits).
#include "helpers.hpp"

#include <cmath>
#include <vector>

#include "inbetween/easing.hpp"

using namespace inbetween;

namespace {

double before(double t) { return std::nextafter(t, -1.0); }

}  // namespace

// ---- keys ---------------------------------------------------------------------------

TEST_CASE("distanceTimeFromKeys: interpolates, monotone never overshoots, holds outside", "[easing]") {
    const std::vector<DistanceKey> keys{{0.1, 0.0}, {0.2, 0.05}, {0.3, 0.6}, {0.35, 0.6}, {0.5, 0.62}, {0.55, 0.95}, {0.9, 1.0}};
    for (bool monotone : {true, false}) {
        const auto e = distanceTimeFromKeys(keys, {monotone});
        INFO(e->name());
        for (const auto& k : keys) CHECK(std::fabs(e->at(k.t) - k.s) <= 1e-15);
        // C1 at the keys (one-sided limits)
        for (std::size_t i = 1; i + 1 < keys.size(); ++i) {
            CHECK(std::fabs(e->at(before(keys[i].t)) - keys[i].s) <= 1e-12);
            CHECK(std::fabs(e->velocity(before(keys[i].t)) - e->velocity(keys[i].t)) <= 1e-9);
        }
        // hold before the first and after the last key
        for (double t : {0.0, 0.05, 0.0999}) {
            CHECK(e->at(t) == keys.front().s);
            CHECK(e->velocity(t) == 0.0);
        }
        for (double t : {0.9001, 0.95, 1.0}) {
            CHECK(e->at(t) == keys.back().s);
            CHECK(e->velocity(t) == 0.0);
        }
    }
    // Monotone: dense check that s stays between the neighbouring keys and never decreases;
    // the flat interval [0.3, 0.35] stays flat.
    const auto m = distanceTimeFromKeys(keys);
    double prev = -1;
    for (std::size_t i = 0; i + 1 < keys.size(); ++i)
        for (int j = 0; j <= 500; ++j) {
            const double t = keys[i].t + (keys[i + 1].t - keys[i].t) * j / 500.0;
            const double s = m->at(t);
            INFO("t = " << t);
            CHECK(s >= keys[i].s - 1e-15);
            CHECK(s <= keys[i + 1].s + 1e-15);
            CHECK(s >= prev - 1e-15);
            prev = s;
            if (keys[i].s == keys[i + 1].s) CHECK(s == keys[i].s);
        }
    // Catmull-Rom (non-monotone mode) overshoots these keys (the data jump 0.05 -> 0.6), and
    // its interior tangents are the three-point formula.
    const auto cr = distanceTimeFromKeys(keys, {false});
    bool overshoot = false;
    for (int j = 0; j <= 500; ++j) overshoot = overshoot || cr->at(0.3 + 0.05 * j / 500.0) > 0.6 + 1e-6;
    CHECK(overshoot);
    for (std::size_t i = 1; i + 1 < keys.size(); ++i) {
        const double h0 = keys[i].t - keys[i - 1].t, h1 = keys[i + 1].t - keys[i].t;
        const double d0 = (keys[i].s - keys[i - 1].s) / h0, d1 = (keys[i + 1].s - keys[i].s) / h1;
        CHECK(std::fabs(cr->velocity(keys[i].t) - (h1 * d0 + h0 * d1) / (h0 + h1)) <= 1e-12);
    }
    // Non-monotone keys back up (Fig. 47b).
    const auto back = distanceTimeFromKeys({{0, 0}, {0.4, 0.8}, {0.7, 0.5}, {1, 1}}, {false});
    CHECK(back->velocity(0.55) < 0);
    CHECK(back->at(0.7) < back->at(0.4));
}

// ---- velocity-time curves -----------------------------------------------------------

TEST_CASE("distanceTimeFromVelocity: linear keys integrate to the trapezoid sums", "[easing]") {
    const std::vector<VelocityKey> keys{{0, 0.5}, {0.2, 2.0}, {0.5, 1.0}, {0.9, 1.5}, {1, 0}};
    auto trapezoid = [&](double t) {  // exact integral of the piecewise-linear v up to t
        double s = 0;
        for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
            const double a = keys[i].t, b = keys[i + 1].t;
            if (t <= a) break;
            const double e = std::min(t, b);
            const double ve = keys[i].v + (keys[i + 1].v - keys[i].v) * (e - a) / (b - a);
            s += (keys[i].v + ve) / 2 * (e - a);
        }
        return s;
    };
    const double total = trapezoid(1.0);
    const auto none = distanceTimeFromVelocity(keys, {VelocityInterpolation::Linear, Normalize::None});
    CHECK(std::fabs(none.report.originalDistance - total) <= 1e-15);
    CHECK(none.report.factor == 1.0);
    for (int i = 0; i <= 100; ++i) {
        const double t = i / 100.0;
        CHECK(std::fabs(none.ease->at(t) - trapezoid(t)) <= 1e-14);
    }
    for (std::size_t i = 0; i < keys.size(); ++i) CHECK(std::fabs(none.ease->velocity(keys[i].t) - keys[i].v) <= 1e-14);

    const auto sc = distanceTimeFromVelocity(keys);  // default: Linear, Scale
    CHECK(std::fabs(sc.ease->at(1.0) - 1.0) <= 1e-14);
    CHECK(std::fabs(sc.report.originalDistance - total) <= 1e-15);
    CHECK(std::fabs(sc.report.factor - 1.0 / total) <= 1e-15);
    CHECK(sc.report.firstAdjusted == 0);
    REQUIRE(sc.report.velocities.size() == keys.size());
    for (std::size_t i = 0; i < keys.size(); ++i) {
        CHECK(std::fabs(sc.report.velocities[i] - keys[i].v * sc.report.factor) <= 1e-15);
        CHECK(std::fabs(sc.ease->velocity(keys[i].t) - sc.report.velocities[i]) <= 1e-14);
    }
    for (int i = 0; i <= 100; ++i) CHECK(std::fabs(sc.ease->at(i / 100.0) - trapezoid(i / 100.0) / total) <= 1e-14);

    // AdjustEnd: keys up to the last fixed one keep their velocities; the rest are scaled so
    // that s(1) = 1.
    for (auto interp : {VelocityInterpolation::Linear, VelocityInterpolation::Spline}) {
        std::vector<VelocityKey> k2 = keys;
        k2[1].fixed = true;
        k2[2].fixed = true;
        const auto ad = distanceTimeFromVelocity(k2, {interp, Normalize::AdjustEnd});
        CHECK(std::fabs(ad.ease->at(1.0) - 1.0) <= 1e-14);
        CHECK(ad.report.firstAdjusted == 3);
        CHECK(ad.report.factor > 0);
        REQUIRE(ad.report.velocities.size() == k2.size());
        for (std::size_t i = 0; i < k2.size(); ++i) {
            const double want = i < 3 ? k2[i].v : k2[i].v * ad.report.factor;
            CHECK(std::fabs(ad.report.velocities[i] - want) <= 1e-15);
            CHECK(std::fabs(ad.ease->velocity(k2[i].t) - want) <= 1e-13);
        }
        const auto raw = distanceTimeFromVelocity(k2, {interp, Normalize::None});
        CHECK(std::fabs(ad.report.originalDistance - raw.ease->at(1.0)) <= 1e-15);
    }
}

TEST_CASE("distanceTimeFromVelocity: natural spline integrated exactly", "[easing]") {
    const std::vector<VelocityKey> keys{{0, 0}, {0.15, 1.5}, {0.4, 2.5}, {0.6, -0.5}, {0.85, 1.0}, {1, 0.2}};
    const std::size_t n = keys.size();
    // Independent natural spline: second derivatives M from the dense (n x n) system with
    // M_0 = M_{n-1} = 0, solved by Gaussian elimination; evaluated in the A/B form.
    std::vector<std::vector<double>> A(n, std::vector<double>(n + 1, 0.0));
    A[0][0] = 1;
    A[n - 1][n - 1] = 1;
    for (std::size_t i = 1; i + 1 < n; ++i) {
        const double h0 = keys[i].t - keys[i - 1].t, h1 = keys[i + 1].t - keys[i].t;
        A[i][i - 1] = h0 / 6;
        A[i][i] = (h0 + h1) / 3;
        A[i][i + 1] = h1 / 6;
        A[i][n] = (keys[i + 1].v - keys[i].v) / h1 - (keys[i].v - keys[i - 1].v) / h0;
    }
    for (std::size_t c = 0; c < n; ++c)
        for (std::size_t r = c + 1; r < n; ++r) {
            const double f = A[r][c] / A[c][c];
            for (std::size_t k = c; k <= n; ++k) A[r][k] -= f * A[c][k];
        }
    std::vector<double> M(n);
    for (std::size_t r = n; r-- > 0;) {
        double s = A[r][n];
        for (std::size_t k = r + 1; k < n; ++k) s -= A[r][k] * M[k];
        M[r] = s / A[r][r];
    }
    auto spline = [&](double t) {
        std::size_t i = 0;
        while (i + 2 < n && t > keys[i + 1].t) ++i;
        const double h = keys[i + 1].t - keys[i].t, a = (keys[i + 1].t - t) / h, b = 1 - a;
        return a * keys[i].v + b * keys[i + 1].v + ((a * a * a - a) * M[i] + (b * b * b - b) * M[i + 1]) * h * h / 6;
    };
    // Simpson's rule is exact for cubics: integrate piece by piece.
    auto simpson = [&](double a, double b) { return (b - a) / 6 * (spline(a) + 4 * spline(0.5 * (a + b)) + spline(b)); };
    auto integral = [&](double t) {
        double s = 0;
        for (std::size_t i = 0; i + 1 < n && keys[i].t < t; ++i) s += simpson(keys[i].t, std::min(t, keys[i + 1].t));
        return s;
    };
    const auto r = distanceTimeFromVelocity(keys, {VelocityInterpolation::Spline, Normalize::None});
    CHECK(std::fabs(r.report.originalDistance - integral(1.0)) <= 1e-14);
    for (int i = 0; i <= 200; ++i) {
        const double t = i / 200.0;
        INFO("t = " << t);
        CHECK(std::fabs(r.ease->at(t) - integral(t)) <= 1e-14);
        CHECK(std::fabs(r.ease->velocity(t) - spline(t)) <= 1e-13);
    }
    // and against the graded Gauss reference of helpers.hpp
    CHECK(std::fabs(th::referenceIntegral(spline, 0, 0.7, {0.15, 0.4, 0.6}, 2) - r.ease->at(0.7)) <= 1e-13);
    // natural ends: v'' = 0, i.e. the acceleration is stationary at t = 0 and 1. The
    // acceleration is quadratic on each piece, so the one-sided 3-point difference
    // (-3 a(0) + 4 a(h) - a(2h)) / (2h) is exact up to rounding ~ 1e-16 |a| / h ~ 1e-11.
    const double h = 1e-4;
    auto acc = [&](double t) { return r.ease->acceleration(t); };
    CHECK(std::fabs((-3 * acc(0) + 4 * acc(h) - acc(2 * h)) / (2 * h)) <= 1e-8);
    CHECK(std::fabs((3 * acc(1) - 4 * acc(1 - h) + acc(1 - 2 * h)) / (2 * h)) <= 1e-8);
    for (std::size_t i = 1; i + 1 < n; ++i)
        CHECK(std::fabs(r.ease->acceleration(before(keys[i].t)) - r.ease->acceleration(keys[i].t)) <= 1e-9);
    // Scale makes s(1) = 1
    const auto s = distanceTimeFromVelocity(keys, {VelocityInterpolation::Spline, Normalize::Scale});
    CHECK(std::fabs(s.ease->at(1.0) - 1.0) <= 1e-14);
    CHECK(std::fabs(s.report.factor * r.report.originalDistance - 1.0) <= 1e-14);
    // two keys: the spline is the line
    const auto two = distanceTimeFromVelocity({{0, 1}, {1, 3}}, {VelocityInterpolation::Spline, Normalize::None});
    CHECK(std::fabs(two.ease->at(0.5) - (0.5 + 0.25)) <= 1e-15);  // int_0^0.5 (1 + 2t) dt
}
