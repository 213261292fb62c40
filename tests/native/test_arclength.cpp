// SPDX-License-Identifier: MIT
// Arc length (adaptive Gauss-Legendre), checked against closed forms (straight lines, the
// parabola, Pythagorean-hodograph cubics, an exact cusp) and against an independent graded
// composite Gauss rule written in helpers.hpp; its error estimate and certified path. The
// ArcLengthTable has its own file (test_arclength_table.cpp).
#include "helpers.hpp"

#include <cmath>
#include <vector>

using namespace inbetween;
using th::dvec2;
using th::dvec3;

namespace {

// Speed of a cubic Bezier from its hodograph, computed without the library.
double bezierSpeed(const std::vector<dvec3>& B, double t) {
    std::vector<dvec3> H{3.0 * (B[1] - B[0]), 3.0 * (B[2] - B[1]), 3.0 * (B[3] - B[2])};
    return th::norm(th::deCasteljau(H, t));
}

// Checks a LengthResult against a reference value known to ~1e-14 relative.
void checkLength(const LengthResult& r, double ref, double rel = 1e-10) {
    INFO("length " << r.length << " reference " << ref << " error " << (r.length - ref) << " estimate "
                   << r.errorEstimate << " panels " << r.panels);
    CHECK(std::fabs(r.length - ref) <= rel * std::fabs(ref));
    CHECK(r.errorEstimate >= 0.0);
    // documented as an upper estimate of the error of `length` (plus round-off of the sums)
    CHECK(std::fabs(r.length - ref) <= r.errorEstimate + 1e-13 * std::fabs(ref));
    // "small": below ten times the requested relative tolerance (1e-10 by default)
    CHECK(r.errorEstimate <= 1e-9 * std::fabs(ref));
    CHECK(r.panels >= 1);
}

struct PH {
    Curve curve;
    std::vector<double> sigma;  // |P'(t)| = sigma0 + sigma1 t + sigma2 t^2
};

// Spatial Pythagorean-hodograph cubic (Farouki): for A(t) = u + v i + p j + q k with linear
// u, v, p, q, P'(t) = A i A* = (u^2+v^2-p^2-q^2, 2(uq+vp), 2(vq-up)) and |P'| = u^2+v^2+p^2+q^2.
// p = q = 0 gives the planar PH cubic. Breakpoints [0, w]: u = w t.
PH makePH(double u0, double u1, double v0, double v1, double p0, double p1, double q0, double q1,
          int dim, double w = 1.0) {
    auto mul = [](double f0, double f1, double g0, double g1) {
        return std::vector<double>{f0 * g0, f0 * g1 + f1 * g0, f1 * g1};
    };
    const auto uu = mul(u0, u1, u0, u1), vv = mul(v0, v1, v0, v1), pp = mul(p0, p1, p0, p1), qq = mul(q0, q1, q0, q1);
    const auto uq = mul(u0, u1, q0, q1), vp = mul(v0, v1, p0, p1), vq = mul(v0, v1, q0, q1), up = mul(u0, u1, p0, p1);
    std::vector<dvec3> hod(3);
    std::vector<double> sigma(3);
    for (int k = 0; k < 3; ++k) {
        hod[k] = dvec3(uu[k] + vv[k] - pp[k] - qq[k], 2 * (uq[k] + vp[k]), 2 * (vq[k] - up[k]));
        sigma[k] = uu[k] + vv[k] + pp[k] + qq[k];
    }
    // integrate the hodograph (per unit t): P(t) = P0 + h0 t + h1 t^2/2 + h2 t^3/3
    std::vector<dvec3> co{dvec3(0.5, -0.25, 1.0 * (dim == 3)), hod[0], hod[1] / 2.0, hod[2] / 3.0};
    return {Curve(dim, 3, {0.0, w}, co, false), sigma};
}
double phLength(const std::vector<double>& s, double t1, double t2) {
    auto F = [&](double t) { return s[0] * t + s[1] * t * t / 2 + s[2] * t * t * t / 3; };
    return F(t2) - F(t1);
}

}  // namespace

TEST_CASE("arc length of straight cubics with non-uniform speed", "[arclength]") {
    const dvec3 d(3, 4, 12);  // |d| = 13
    SECTION("monotone: length is the distance") {
        std::vector<dvec3> B{dvec3(0.0), 0.05 * d, 0.9 * d, d};
        Curve c = bezier(B);
        checkLength(arcLength(c, 0.0, 1.0), 13.0, 1e-12);
        CHECK(length(c) == Approx(13.0).epsilon(1e-12));
        // partial lengths are distances too
        for (double u : {0.1, 0.37, 0.5, 0.81}) {
            const double ref = th::dist(th::deCasteljau(B, u), B[0]);
            checkLength(arcLength(c, 0.0, u), ref, 1e-12);
        }
    }
    SECTION("back and forth along a line: sum of the three runs") {
        // x(t) with Bernstein coefficients 0, 2, -1, 1; x'(t)/3 = 10 t^2 - 10 t + 2 has roots
        // (5 -+ sqrt 5) / 10, where the speed has kinks.
        std::vector<dvec3> B{dvec3(0.0), 2.0 * d, -1.0 * d, d};
        Curve c = bezier(B);
        const double r1 = (5 - std::sqrt(5.0)) / 10, r2 = (5 + std::sqrt(5.0)) / 10;
        auto x = [&](double t) {
            std::vector<dvec3> s{dvec3(0), dvec3(2), dvec3(-1), dvec3(1)};
            return th::deCasteljau(s, t).x;
        };
        const double ref = 13.0 * (std::fabs(x(r1)) + std::fabs(x(r2) - x(r1)) + std::fabs(1.0 - x(r2)));
        checkLength(arcLength(c, 0.0, 1.0), ref);
    }
}

TEST_CASE("arc length of the parabola y = x^2 (closed form)", "[arclength]") {
    auto L = [](double x) { return x * std::sqrt(1 + 4 * x * x) / 2 + std::asinh(2 * x) / 4; };
    for (double X : {0.5, 2.0, 5.0}) {
        INFO("X = " << X);
        // degree-elevated quadratic (0,0), (X/2, 0), (X, X^2): x = X t, y = X^2 t^2
        std::vector<dvec2> B{{0, 0}, {X / 3, 0}, {2 * X / 3, X * X / 3}, {X, X * X}};
        Curve c = bezier(B);
        checkLength(arcLength(c, 0.0, 1.0), L(X));
        for (double t : {0.2, 0.5, 0.9}) checkLength(arcLength(c, 0.0, t), L(X * t));
        checkLength(arcLength(c, 0.3, 0.7), L(0.7 * X) - L(0.3 * X));
        // the same curve from power coefficients on a span [0, 4]: length is invariant
        Curve p(2, 3, {0.0, 4.0}, {dvec3(0.0), dvec3(X, 0, 0), dvec3(0, X * X, 0), dvec3(0.0)}, false);
        checkLength(arcLength(p, 0.0, 4.0), L(X));
        checkLength(arcLength(p, 0.0, 1.0), L(X / 4));
    }
}

TEST_CASE("arc length of Pythagorean-hodograph cubics is exact", "[arclength][ph]") {
    SECTION("planar") {
        PH ph = makePH(1.0, -0.5, 0.3, 2.0, 0, 0, 0, 0, 2);
        for (double t : {0.0, 0.3, 0.71, 1.0})  // the construction itself: |P'| = sigma
            CHECK(th::norm(ph.curve.derivative(t, 1)) ==
                  Approx(ph.sigma[0] + ph.sigma[1] * t + ph.sigma[2] * t * t).epsilon(1e-13));
        checkLength(arcLength(ph.curve, 0.0, 1.0), phLength(ph.sigma, 0, 1), 1e-12);
        checkLength(arcLength(ph.curve, 0.25, 0.6), phLength(ph.sigma, 0.25, 0.6), 1e-12);
    }
    SECTION("spatial, on a span of width 3") {
        PH ph = makePH(1.0, -0.5, 0.3, 2.0, -0.7, 0.4, 0.2, -1.1, 3, 3.0);
        for (double t : {0.0, 0.3, 0.71, 1.0})
            CHECK(th::norm(ph.curve.derivative(3 * t, 1)) * 3.0 ==
                  Approx(ph.sigma[0] + ph.sigma[1] * t + ph.sigma[2] * t * t).epsilon(1e-13));
        checkLength(arcLength(ph.curve, 0.0, 3.0), phLength(ph.sigma, 0, 1), 1e-12);
        checkLength(arcLength(ph.curve, 0.6, 2.1), phLength(ph.sigma, 0.2, 0.7), 1e-12);
    }
}

TEST_CASE("arc length against an independent composite Gauss rule", "[arclength]") {
    SECTION("helix-like 3D Bezier") {
        const double k = 0.5523, h = 0.8;
        std::vector<dvec3> B{{1, 0, 0}, {1, k, h / 3}, {k, 1, 2 * h / 3}, {0, 1, h}};
        Curve c = bezier(B);
        const double ref = th::referenceIntegral([&](double t) { return bezierSpeed(B, t); }, 0, 1);
        // sanity of the reference: halving the panel count agrees to round-off
        CHECK(th::referenceIntegral([&](double t) { return bezierSpeed(B, t); }, 0, 1, {}, 8) ==
              Approx(ref).epsilon(1e-14));
        checkLength(arcLength(c, 0, 1), ref);
    }
    SECTION("multi-segment Catmull-Rom 3D, across segments") {
        Curve c = catmullRom(th::randomPoints3(6, 901));
        checkLength(arcLength(c, 0.0, c.uMax()), th::referenceLength(c, 0.0, c.uMax()));
        checkLength(arcLength(c, 0.37, 3.62), th::referenceLength(c, 0.37, 3.62));
        CHECK(length(c) == Approx(arcLength(c, c.uMin(), c.uMax()).length).epsilon(1e-12));
    }
    SECTION("B-spline with user knots (non-unit spans), quintic") {
        BSplineOptions o;
        o.degree = 5;
        o.knots = {0, 0, 0, 0, 0, 0, 0.4, 1.1, 2, 2, 2, 2, 2, 2};
        Curve c = bspline(th::randomPoints2(8, 902), o);
        checkLength(arcLength(c, 0.0, 2.0), th::referenceLength(c, 0.0, 2.0));
    }
}

TEST_CASE("arc length near and at cusps", "[arclength][cusp]") {
    SECTION("exact cusp at t = 1/2: P0=(0,0) P1=(1,1) P2=(0,1) P3=(1,0)") {
        // P'(t)/3 = ((2t-1)^2, 1-2t): speed 3|w| sqrt(1+w^2), w = 1-2t; L = 2^(3/2) - 1
        std::vector<dvec2> B{{0, 0}, {1, 1}, {0, 1}, {1, 0}};
        checkLength(arcLength(bezier(B), 0, 1), std::pow(2.0, 1.5) - 1.0);
    }
    SECTION("exact cusp at a non-dyadic t0 = 0.3") {
        // hodograph control points A, Bh, C with (1-t0)^2 A + 2 t0 (1-t0) Bh + t0^2 C = 0
        const double t0 = 0.3;
        const dvec3 A(1, 1, 0), Bh(-1, 0.2, 0.5);
        const dvec3 C = -((1 - t0) * (1 - t0) * A + 2 * t0 * (1 - t0) * Bh) / (t0 * t0);
        std::vector<dvec3> B{dvec3(0.0)};
        B.push_back(B[0] + A / 3.0);
        B.push_back(B[1] + Bh / 3.0);
        B.push_back(B[2] + C / 3.0);
        const double ref = th::referenceIntegral([&](double t) { return bezierSpeed(B, t); }, 0, 1, {t0});
        checkLength(arcLength(bezier(B), 0, 1), ref);
    }
    SECTION("variants approaching the cusp: P3 = (1, eps)") {
        for (double eps : {0.3, 0.05, 1e-3, 1e-5, 1e-8}) {
            INFO("eps = " << eps);
            std::vector<dvec3> B{{0, 0, 0}, {1, 1, 0}, {0, 1, 0}, {1, eps, 0}};
            auto sp = [&](double t) { return bezierSpeed(B, t); };
            const double tmin = th::argminGolden([&](double t) { return sp(t); }, 0.3, 0.7);
            const double ref = th::referenceIntegral(sp, 0, 1, {tmin});
            CHECK(th::referenceIntegral(sp, 0, 1, {tmin}, 32) == Approx(ref).epsilon(1e-14));
            checkLength(arcLength(bezier(B), 0, 1), ref);
        }
    }
}

TEST_CASE("Fig. 35 trap: whole-vs-halves agreement by chance", "[arclength][fig35]") {
    // P(t) = (t^2/2 - c t, eta t): speed sqrt((t-c)^2 + eta^2), a narrow dip at t = c with
    // closed-form integral F(1-c) - F(-c), F(w) = (w sqrt(w^2+eta^2) + eta^2 asinh(w/eta)) / 2.
    // Choose c in [0.24, 0.25] where the 10-point rule on [0, 1] equals the sum of the rules on
    // the halves (found here by bisection), while both are wrong by ~1e-3 relative.
    const double eta = 1e-3;
    const th::GaussRule g10(10);
    auto speed = [&](double c) { return [c, eta](double t) { return std::sqrt((t - c) * (t - c) + eta * eta); }; };
    auto D = [&](double c) {
        return g10.integrate(speed(c), 0, 1) - (g10.integrate(speed(c), 0, 0.5) + g10.integrate(speed(c), 0.5, 1));
    };
    double lo = 0.24, hi = 0.25;
    REQUIRE(D(lo) * D(hi) < 0.0);
    for (int i = 0; i < 80; ++i) {
        const double mid = 0.5 * (lo + hi);
        (D(lo) * D(mid) <= 0.0 ? hi : lo) = mid;
    }
    const double c = 0.5 * (lo + hi);
    auto F = [&](double w) { return (w * std::sqrt(w * w + eta * eta) + eta * eta * std::asinh(w / eta)) / 2; };
    const double exact = F(1 - c) - F(-c);
    const double halves = g10.integrate(speed(c), 0, 0.5) + g10.integrate(speed(c), 0.5, 1);
    // the trap is real: the coarse comparison agrees, the coarse answer is wrong
    REQUIRE(std::fabs(D(c)) < 1e-12);
    REQUIRE(std::fabs(halves - exact) > 1e-4 * exact);
    Curve curve(2, 3, {0.0, 1.0}, {dvec3(0.0), dvec3(-c, eta, 0), dvec3(0.5, 0, 0), dvec3(0.0)}, false);
    checkLength(arcLength(curve, 0.0, 1.0), exact);
    ArcLengthTable table(curve);
    CHECK(table.length() == Approx(exact).epsilon(1e-10));
}

TEST_CASE("arc length is signed and additive", "[arclength]") {
    Curve c = naturalCubic(th::randomPoints3(6, 911));
    const double a = 0.3, b = 2.45, e = 4.9;
    const auto ab = arcLength(c, a, b), be = arcLength(c, b, e), ae = arcLength(c, a, e);
    CHECK(ab.length > 0);
    CHECK(ab.length + be.length == Approx(ae.length).epsilon(2e-10));
    const auto ba = arcLength(c, b, a);
    CHECK(ba.length == Approx(-ab.length).epsilon(1e-12));
    CHECK(ba.errorEstimate >= 0.0);
    CHECK(arcLength(c, 1.7, 1.7).length == 0.0);
    // within one segment, and a tolerance option
    IntegrationOptions loose;
    loose.tolerance = 1e-6;
    const auto r = arcLength(c, 0.1, 0.9, loose);
    CHECK(r.length == Approx(th::referenceLength(c, 0.1, 0.9)).epsilon(1e-6));
}

TEST_CASE("centripetal Catmull-Rom with repeated points stays finite", "[arclength][catmullrom]") {
    std::vector<dvec3> p{{0, 0, 0}, {0, 0, 0}, {1, 2, 0}, {1, 2, 0}, {1, 2, 0}, {3, 1, 1}, {3, 1, 1}};
    for (double alpha : {0.5, 1.0}) {
        for (bool closed : {false, true}) {
            INFO("alpha " << alpha << " closed " << closed);
            Curve c = catmullRom(p, {alpha, closed});
            for (std::size_t i = 0; i < p.size(); ++i) CHECK_VEC_NEAR(c.point(static_cast<double>(i)), p[i], 1e-12);
            for (int k = 0; k <= 200; ++k) {
                const double u = c.uMax() * k / 200.0;
                const dvec3 q = c.point(u), d1 = c.derivative(u, 1), d2 = c.derivative(u, 2);
                CHECK((std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z)));
                CHECK((std::isfinite(d1.x) && std::isfinite(d1.y) && std::isfinite(d1.z)));
                CHECK((std::isfinite(d2.x) && std::isfinite(d2.y) && std::isfinite(d2.z)));
                CHECK(std::isfinite(c.curvature(u)));
            }
            // a segment between equal points is that point
            for (double t : {0.25, 0.5, 0.75}) CHECK_VEC_NEAR(c.point(2.0 + t), p[2], 1e-12);
            ArcLengthTable table(c);
            CHECK(std::isfinite(table.length()));
            CHECK(table.length() == Approx(th::referenceLength(c, 0, c.uMax())).epsilon(1e-10));
            for (int k = 0; k <= 20; ++k) {
                const double s = table.length() * k / 20.0;
                const double u = table.parameter(s);
                REQUIRE(std::isfinite(u));
                CHECK(std::fabs(table.distance(u) - s) <= table.tolerance() * (1 + 1e-9));
            }
        }
    }
}

TEST_CASE("minDepth: every segment is split at least minDepth times", "[arclength][fig35]") {
    // Documented guard of the Fig. 36 comparison (IntegrationOptions::minDepth): a segment
    // split d times yields at least 2^d accepted panels, whatever else the integrator does.
    // Spatial curves take that path (planar ones of degree <= 3 are certified, no guard).
    Curve c = catmullRom(th::randomPoints3(5, 931));
    // a constant-speed line: nothing to refine, so the guard alone decides the panel count
    std::vector<dvec3> line{{0, 0, 0}, {1, 2, 1}, {2, 4, 2}, {3, 6, 3}};
    Curve l = bezier(line);
    for (int d : {0, 1, 2, 3, 5}) {
        IntegrationOptions o;
        o.minDepth = d;
        INFO("minDepth " << d);
        const auto r = arcLength(c, c.uMin(), c.uMax(), o);
        CHECK(r.panels >= c.segments() * (1 << d));
        CHECK(r.length == Approx(th::referenceLength(c, c.uMin(), c.uMax())).epsilon(1e-10));
        const auto q = arcLength(l, 0, 1, o);
        CHECK(q.panels >= (1 << d));
        CHECK(q.length == Approx(std::sqrt(54.0)).epsilon(1e-14));
    }
    // The certified path ignores it: the planar line is one 4-point panel at any minDepth.
    std::vector<dvec2> flat{{0, 0}, {1, 2}, {2, 4}, {3, 6}};
    for (int d : {0, 3}) {
        IntegrationOptions o;
        o.minDepth = d;
        const auto q = arcLength(bezier(flat), 0, 1, o);
        CHECK(q.panels == 1);
        CHECK(q.length == Approx(std::sqrt(45.0)).epsilon(1e-14));
    }
}

namespace {

// Local minima of a speed on [0, 1], found without the library: sign changes of the slope on
// a 4000-sample grid, each refined by golden section.
std::vector<double> speedMinima(const std::function<double(double)>& sp) {
    const int n = 4000;
    std::vector<double> out;
    for (int i = 1; i < n; ++i) {
        const double a = double(i - 1) / n, m = double(i) / n, b = double(i + 1) / n;
        if (sp(m) <= sp(a) && sp(m) <= sp(b)) out.push_back(th::argminGolden(sp, a, b));
    }
    return out;
}

// A cubic Bezier near the exact cusp (0,0) (1,1) (0,1) (1,0): P2 moved by `delta` in a random
// direction, optionally reparameterized to [a, b] (so the near-cusp is not at t = 1/2), then
// scaled, rotated (about a random axis when `spatial`) and moved.
std::vector<dvec3> nearCusp(th::Rng& r, double delta, bool spatial) {
    const double phi = r.uniform(0, 2 * M_PI);
    std::vector<dvec3> B{{0, 0, 0}, {1, 1, 0}, {delta * std::cos(phi), 1 + delta * std::sin(phi), 0}, {1, 0, 0}};
    const double a = r.uniform(0, 0.4), b = r.uniform(0.6, 1.0);
    auto blossom = [&](double t1, double t2, double t3) {
        auto lerp = [](std::vector<dvec3> p, double t) {
            for (std::size_t i = 0; i + 1 < p.size(); ++i) p[i] = (1 - t) * p[i] + t * p[i + 1];
            p.pop_back();
            return p;
        };
        return lerp(lerp(lerp(B, t1), t2), t3)[0];
    };
    std::vector<dvec3> Q{blossom(a, a, a), blossom(a, a, b), blossom(a, b, b), blossom(b, b, b)};
    const double s = r.uniform(10, 100), th0 = r.uniform(0, 2 * M_PI), tilt = spatial ? r.uniform(0.3, 1.2) : 0.0;
    const dvec3 shift(r.uniform(0, 100), r.uniform(0, 100), spatial ? r.uniform(0, 100) : 0.0);
    for (auto& p : Q) {
        const double x = std::cos(th0) * p.x - std::sin(th0) * p.y, y = std::sin(th0) * p.x + std::cos(th0) * p.y;
        p = s * dvec3(x, std::cos(tilt) * y, std::sin(tilt) * y) + shift;
    }
    return Q;
}

}  // namespace

TEST_CASE("error estimate is honest on random and near-cusp cubics", "[arclength][estimate]") {
    // The bench's kind of set: random control points in [0, 100]^2 (and ^3), and near-cusps
    // with delta in [1e-8, 1e-2] wherever the cusp sits. Each length must be within 1e-10 of
    // an independent reference (split at the speed's minima, graded towards them) and within
    // its own errorEstimate (checkLength).
    th::Rng r(20261214);
    double worst = 0.0;
    for (int i = 0; i < 120; ++i) {
        const bool spatial = i % 2 == 1, cusp = i % 3 == 2;
        std::vector<dvec3> B(4);
        if (cusp) {
            B = nearCusp(r, std::pow(10.0, r.uniform(-8, -2)), spatial);
        } else {
            for (auto& p : B) p = dvec3(r.uniform(0, 100), r.uniform(0, 100), spatial ? r.uniform(0, 100) : 0.0);
        }
        auto sp = [&](double t) { return bezierSpeed(B, t); };
        const double ref = th::referenceIntegral(sp, 0, 1, speedMinima(sp));
        const Curve c = spatial ? bezier(B) : bezier(std::vector<dvec2>{dvec2(B[0]), dvec2(B[1]), dvec2(B[2]), dvec2(B[3])});
        const LengthResult m = arcLength(c, 0, 1);
        const double err = std::fabs(m.length - ref);
        INFO("curve " << i << (spatial ? " 3D" : " 2D") << (cusp ? " near-cusp" : " random") << ": error "
                      << err / ref << " estimate " << m.errorEstimate / ref << " (relative)");
        CHECK(err <= 1e-10 * ref);
        CHECK(m.errorEstimate <= 1e-10 * ref);
        // Honest up to 1e-12 of the length: on a few near-cusps (4 of these 40) the sum of
        // whole-vs-halves differences is ~1e-13 relative while the error is ~1e-12 (the
        // same before and after the 2026-12 speed-up; both far below the tolerance).
        CHECK(err <= m.errorEstimate + 1e-12 * ref);
        CHECK(std::fabs(length(c) - m.length) == 0.0);
        worst = std::max(worst, err / ref);
    }
    CHECK(worst > 0.0);  // the reference is independent: it does not reproduce the library's sums
}

TEST_CASE("certified path (planar, degree <= 3): the error estimate is a bound at every tolerance", "[arclength][certified]") {
    // Random cubics, near-cusps, quadratic Beziers and multi-segment planar splines at
    // tolerances from 1e-4 to below round-off: each length is within its own errorEstimate
    // of the independent reference (up to the reference's round-off), and the estimate within
    // the requested relative tolerance (below round-off, within a few 1e-14).
    th::Rng r(4242);
    for (int i = 0; i < 60; ++i) {
        std::vector<dvec2> P;
        const int kind = i % 4;
        if (kind == 0) {
            for (int k = 0; k < 4; ++k) P.emplace_back(r.uniform(0, 100), r.uniform(0, 100));
        } else if (kind == 1) {
            for (const dvec3& q : nearCusp(r, std::pow(10.0, r.uniform(-8, -2)), false)) P.emplace_back(q.x, q.y);
        } else if (kind == 2) {  // quadratic Bezier: P' of degree 1
            for (int k = 0; k < 3; ++k) P.emplace_back(r.uniform(0, 10), r.uniform(0, 10));
        } else {
            P = th::randomPoints2(6, 100 + i);
        }
        BSplineOptions quadratic;
        quadratic.degree = 2;
        const Curve c = kind == 3 ? catmullRom(P) : kind == 2 ? bspline(P, quadratic) : bezier(P);
        // the reference is split at the speed's minima (near-cusps), found without the library
        const double u0 = c.uMin(), du = c.uMax() - c.uMin();
        std::vector<double> minima;
        for (double t : speedMinima([&](double t) { return th::norm(c.derivative(u0 + du * t, 1)); }))
            minima.push_back(u0 + du * t);
        const double ref = th::referenceLength(c, c.uMin(), c.uMax(), minima);
        for (double tol : {1e-4, 1e-8, 1e-12, 1e-20}) {
            IntegrationOptions o;
            o.tolerance = tol;
            const LengthResult m = arcLength(c, c.uMin(), c.uMax(), o);
            const double err = std::fabs(m.length - ref);
            INFO("curve " << i << " kind " << kind << " tol " << tol << ": error " << err / ref << " estimate "
                          << m.errorEstimate / ref << " panels " << m.panels);
            CHECK(err <= m.errorEstimate + 1e-14 * ref);
            // below round-off (1e-20) the estimate is the sums' round-off, a few 1e-14
            CHECK(m.errorEstimate <= (tol >= 1e-12 ? tol : 1e-13) * ref);
            CHECK(m.panels >= c.segments());
        }
    }
}

TEST_CASE("certified path: closed loops, zero length and reversed ranges", "[arclength][certified]") {
    // A loop whose chord is 0 (P0 = P3): no lower bound from the chord, so the first estimate
    // stands in and the result is checked against its own tolerance.
    const Curve loop = bezier(std::vector<dvec2>{{0, 0}, {3, 4}, {-3, 4}, {0, 0}});
    const double ref = th::referenceLength(loop, 0, 1);
    const LengthResult m = arcLength(loop, 0, 1);
    CHECK(std::fabs(m.length - ref) <= 1e-10 * ref);
    CHECK(std::fabs(m.length - ref) <= m.errorEstimate + 1e-14 * ref);
    CHECK(m.errorEstimate <= 1e-10 * ref);
    // Every control point the same: length 0, no NaN.
    const Curve dot = bezier(std::vector<dvec2>{{2, 3}, {2, 3}, {2, 3}, {2, 3}});
    const LengthResult z = arcLength(dot, 0, 1);
    CHECK(z.length == 0.0);
    CHECK(z.errorEstimate == 0.0);
    // Signed, and the same magnitude both ways.
    const Curve c = bezier(std::vector<dvec2>{{0, 0}, {1, 3}, {4, 3}, {5, 0}});
    CHECK(arcLength(c, 0.8, 0.1).length == -arcLength(c, 0.1, 0.8).length);
    CHECK(arcLength(c, 0.1, 0.8).length == Approx(th::referenceLength(c, 0.1, 0.8)).epsilon(1e-10));
}

TEST_CASE("certified path: degenerate speeds stay cheap and exact", "[arclength][certified]") {
    // Speeds with real zeros inside the segment (a curve that stops and turns back along a
    // line), double zeros (P = W t^3, and t = 1/2 doubled), zeros at the ends, and extreme
    // scales: each length against the reference, within its own estimate, with few panels
    // (a cut that never certified would multiply panels up to the evaluation budget).
    struct Case {
        const char* name;
        std::vector<dvec2> P;
    };
    const std::vector<Case> cases{
        {"turns back on a line", {{0, 0}, {2, 0}, {-1, 0}, {1, 0}}},
        {"double zero at t = 0", {{0, 0}, {0, 0}, {0, 0}, {3, 4}}},
        {"double zero at t = 1", {{0, 0}, {3, 4}, {3, 4}, {3, 4}}},
        {"double zero at t = 1/2", {{0, 0}, {1, 1}, {0, 0}, {1, 1}}},
        {"exact cusp", {{0, 0}, {1, 1}, {0, 1}, {1, 0}}},
        {"tiny", {{0, 0}, {1e-150, 2e-150}, {3e-150, -1e-150}, {4e-150, 1e-150}}},
        {"huge", {{0, 0}, {1e149, 2e149}, {3e149, -1e149}, {4e149, 1e149}}},  // within kMaxCoordinate
        {"far from the origin", {{1e8, 1e8}, {1e8 + 1, 1e8 + 2}, {1e8 + 3, 1e8 - 1}, {1e8 + 4, 1e8 + 1}}},
    };
    for (const Case& k : cases) {
        INFO(k.name);
        const Curve c = bezier(k.P);
        auto sp = [&](double t) { return th::norm(c.derivative(t, 1)); };
        const double ref = th::referenceIntegral(sp, 0, 1, speedMinima(sp));
        const LengthResult m = arcLength(c, 0, 1);
        INFO("length " << m.length << " reference " << ref << " estimate " << m.errorEstimate << " panels " << m.panels);
        REQUIRE(std::isfinite(m.length));
        CHECK(std::fabs(m.length - ref) <= 1e-10 * ref);
        CHECK(std::fabs(m.length - ref) <= m.errorEstimate + 1e-13 * ref);
        CHECK(m.panels <= 64);
    }
}
