// SPDX-License-Identifier: MIT
// Interpolating families, evaluation, derivatives, curvature and continuity classes.
// Expected values come from closed forms (Hermite basis, Barry-Goldman pyramid, KB tangent
// formulas), from properties that characterise a construction (natural cubic = interpolation +
// C2 + end conditions), or from finite differences whose stencils are exact for cubics.
#include "helpers.hpp"

#include <cmath>
#include <vector>

using namespace inbetween;
using th::dvec2;
using th::dvec3;

namespace {

constexpr double kTol = 1e-11;  // evaluation of cubics with |coordinates| <= 10: round-off

// Tangents of a cardinal spline by the header's formula (reflection at open ends).
std::vector<dvec3> cardinalTangents(const std::vector<dvec3>& p, double tension, bool closed) {
    const int n = static_cast<int>(p.size());
    std::vector<dvec3> t(n);
    for (int i = 0; i < n; ++i) {
        dvec3 prev, next;
        if (closed) {
            prev = p[(i - 1 + n) % n];
            next = p[(i + 1) % n];
        } else {
            prev = i > 0 ? p[i - 1] : 2.0 * p[0] - p[1];
            next = i < n - 1 ? p[i + 1] : 2.0 * p[n - 1] - p[n - 2];
        }
        t[i] = (1.0 - tension) / 2.0 * (next - prev);
    }
    return t;
}

// Barry-Goldman pyramid for the segment P1 -> P2 with knot spacing |dP|^alpha, evaluated at
// local s in [0, 1] (mapped linearly to [t1, t2]).
dvec3 barryGoldman(dvec3 p0, dvec3 p1, dvec3 p2, dvec3 p3, double alpha, double s) {
    const double t0 = 0.0;
    const double t1 = t0 + std::pow(th::dist(p0, p1), alpha);
    const double t2 = t1 + std::pow(th::dist(p1, p2), alpha);
    const double t3 = t2 + std::pow(th::dist(p2, p3), alpha);
    const double t = t1 + (t2 - t1) * s;
    const dvec3 a1 = (t1 - t) / (t1 - t0) * p0 + (t - t0) / (t1 - t0) * p1;
    const dvec3 a2 = (t2 - t) / (t2 - t1) * p1 + (t - t1) / (t2 - t1) * p2;
    const dvec3 a3 = (t3 - t) / (t3 - t2) * p2 + (t - t2) / (t3 - t2) * p3;
    const dvec3 b1 = (t2 - t) / (t2 - t0) * a1 + (t - t0) / (t2 - t0) * a2;
    const dvec3 b2 = (t3 - t) / (t3 - t1) * a2 + (t - t1) / (t3 - t1) * a3;
    return (t2 - t) / (t2 - t1) * b1 + (t - t1) / (t2 - t1) * b2;
}

void checkInterpolates(const Curve& c, const std::vector<dvec3>& p, bool closed) {
    const int n = static_cast<int>(p.size());
    REQUIRE(c.closed() == closed);
    REQUIRE(c.segments() == (closed ? n : n - 1));
    REQUIRE(c.uMin() == 0.0);
    REQUIRE(c.uMax() == Approx(static_cast<double>(c.segments())).margin(0));
    for (int i = 0; i < n; ++i) CHECK_VEC_NEAR(c.point(static_cast<double>(i)), p[i], kTol);
    if (closed) CHECK_VEC_NEAR(c.point(c.uMax()), c.point(0.0), kTol);
    else CHECK_VEC_NEAR(c.point(c.uMax()), p.back(), kTol);
}

std::vector<double> sampleTs() { return {0.0, 0.1, 0.25, 0.5, 0.6, 0.75, 0.9, 1.0}; }

// Central differences whose stencils are exact for polynomials of degree <= 3 (order 1 is
// exact to degree 4), so for cubic segments only round-off remains: about
// eps * |P| * (stencil weight sum) / h^order.
dvec3 fd(const Curve& c, double u, int order) {
    if (order == 1) {
        const double h = 1e-3;
        return (-c.point(u + 2 * h) + 8.0 * c.point(u + h) - 8.0 * c.point(u - h) + c.point(u - 2 * h)) /
               (12.0 * h);
    }
    if (order == 2) {
        const double h = 1e-2;
        return (c.point(u + h) - 2.0 * c.point(u) + c.point(u - h)) / (h * h);
    }
    const double h = 1e-2;
    return (c.point(u + 2 * h) - 2.0 * c.point(u + h) + 2.0 * c.point(u - h) - c.point(u - 2 * h)) /
           (2.0 * h * h * h);
}

void checkDerivativesFD(const Curve& c) {
    REQUIRE(c.degree() == 3);
    // |P| <= ~30 for the curves used here. Round-off bounds: order 1: 18 eps 30 / (12e-3) ~ 5e-12;
    // order 2: 4 eps 30 / 1e-4 ~ 1.3e-10; order 3: 6 eps 30 / 2e-6 ~ 1e-8. Tolerances have ~10x slack.
    const double tol[4] = {0, 1e-10, 2e-9, 2e-7};
    for (double u : th::interiorSamples(c, 5)) {
        for (int order = 1; order <= 3; ++order) {
            INFO("u = " << u << " order " << order);
            CHECK_VEC_NEAR(c.derivative(u, order), fd(c, u, order), tol[order] * std::max(1.0, c.sizeScale() / 10));
        }
        CHECK_VEC_NEAR(c.derivative(u, 0), c.point(u), 0.0);
        CHECK(c.derivative(u, 4) == dvec3(0.0));
        CHECK(c.derivative(u, 7) == dvec3(0.0));
    }
}

// Left and right first/second derivatives (per unit u) at joint between segments l and r.
struct Sides {
    dvec3 p0, p1, d0, d1, s0, s1;
};
Sides sides(const Curve& c, int l, int r) {
    const auto& b = c.breakpoints();
    const double wl = b[l + 1] - b[l], wr = b[r + 1] - b[r];
    Sides s;
    s.p0 = th::segmentDerivative(c, l, 1.0, 0);
    s.p1 = th::segmentDerivative(c, r, 0.0, 0);
    s.d0 = th::segmentDerivative(c, l, 1.0, 1) / wl;
    s.d1 = th::segmentDerivative(c, r, 0.0, 1) / wr;
    s.s0 = th::segmentDerivative(c, l, 1.0, 2) / (wl * wl);
    s.s1 = th::segmentDerivative(c, r, 0.0, 2) / (wr * wr);
    return s;
}

std::vector<Continuity> classes(const Curve& c) {
    std::vector<Continuity> r;
    for (auto& k : c.continuity()) r.push_back(k.continuity);
    return r;
}

}  // namespace

TEST_CASE("PointList shapes", "[curves][pointlist]") {
    PointList a(std::vector<dvec2>{{1, 2}, {3, 4}});
    CHECK(a.dim == 2);
    CHECK(a.size() == 2);
    CHECK(a.points[1] == dvec3(3, 4, 0));
    PointList b{dvec3(1, 2, 3)};
    CHECK(b.dim == 3);
    const double flat2[] = {1, 2, 3, 4, 5, 6};
    PointList c(flat2, 3, 2);
    CHECK(c.dim == 2);
    REQUIRE(c.size() == 3);
    CHECK(c.points[2] == dvec3(5, 6, 0));
    PointList d(flat2, 2, 3);
    CHECK(d.dim == 3);
    REQUIRE(d.size() == 2);
    CHECK(d.points[1] == dvec3(4, 5, 6));
}

TEST_CASE("toString names every continuity class", "[curves]") {
    for (Continuity c : {Continuity::None, Continuity::C0, Continuity::G1, Continuity::C1, Continuity::C2}) {
        REQUIRE(toString(c) != nullptr);
        CHECK(std::string(toString(c)).size() > 0);
    }
    CHECK(std::string(toString(Continuity::C2)) != std::string(toString(Continuity::C1)));
}

TEST_CASE("hermite equals the closed-form Hermite basis", "[curves][hermite]") {
    for (bool closed : {false, true}) {
        for (int dim : {2, 3}) {
            DYNAMIC_SECTION("closed " << closed << " dim " << dim) {
                std::vector<dvec3> p, m;
                Curve c = [&] {
                    if (dim == 2) {
                        auto p2 = th::randomPoints2(6, 11), m2 = th::randomPoints2(6, 12, 5.0);
                        p = th::lift(p2);
                        m = th::lift(m2);
                        return hermite(p2, m2, {closed});
                    }
                    p = th::randomPoints3(6, 13);
                    m = th::randomPoints3(6, 14, 5.0);
                    return hermite(p, m, {closed});
                }();
                CHECK(c.dim() == dim);
                CHECK(c.degree() == 3);
                checkInterpolates(c, p, closed);
                const int n = static_cast<int>(p.size());
                for (int i = 0; i < c.segments(); ++i) {
                    const int j = (i + 1) % n;
                    for (double t : sampleTs()) {
                        CHECK_VEC_NEAR(c.point(i + t), th::hermiteEval(p[i], m[i], p[j], m[j], t), kTol);
                    }
                    // tangents at knots, one-sided from each segment
                    CHECK_VEC_NEAR(th::segmentDerivative(c, i, 0.0, 1), m[i], kTol);
                    CHECK_VEC_NEAR(th::segmentDerivative(c, i, 1.0, 1), m[j], kTol);
                }
                for (int i = 0; i < n; ++i) CHECK_VEC_NEAR(c.derivative(static_cast<double>(i), 1), m[i], kTol);
                if (dim == 2)
                    for (double u : th::interiorSamples(c)) CHECK(c.point(u).z == 0.0);
                // Hermite tangents are shared at the knots: C1 (random data: not C2).
                auto k = c.continuity();
                REQUIRE(static_cast<int>(k.size()) == (closed ? n : n - 2));
                for (std::size_t q = 0; q < k.size(); ++q) {
                    CHECK(k[q].u == Approx(q + 1.0).margin(1e-12));
                    CHECK(k[q].continuity == Continuity::C1);
                }
            }
        }
    }
}

TEST_CASE("cardinal splines use tangents (1 - t)/2 (P[i+1] - P[i-1])", "[curves][cardinal]") {
    const auto p = th::randomPoints3(7, 21);
    for (bool closed : {false, true}) {
        for (double tension : {-0.5, 0.0, 0.3, 0.8, 1.0}) {
            DYNAMIC_SECTION("closed " << closed << " tension " << tension) {
                Curve c = cardinal(p, {tension, closed});
                checkInterpolates(c, p, closed);
                const auto m = cardinalTangents(p, tension, closed);
                Curve h = hermite(p, m, {closed});
                REQUIRE(h.segments() == c.segments());
                for (double u : th::interiorSamples(c)) CHECK_VEC_NEAR(c.point(u), h.point(u), kTol);
                // the tangent formula at interior knots, directly
                for (int i = 1; i + 1 < static_cast<int>(p.size()); ++i)
                    CHECK_VEC_NEAR(c.derivative(i, 1), (1.0 - tension) / 2.0 * (p[i + 1] - p[i - 1]), kTol);
            }
        }
    }
    SECTION("2D") {
        const auto q = th::randomPoints2(5, 22);
        Curve c = cardinal(q, {0.25});
        CHECK(c.dim() == 2);
        checkInterpolates(c, th::lift(q), false);
    }
}

TEST_CASE("catmullRom interpolates and matches the Barry-Goldman pyramid", "[curves][catmullrom]") {
    const auto p = th::randomPoints3(7, 31);
    const int n = static_cast<int>(p.size());
    for (double alpha : {0.0, 0.5, 1.0}) {
        for (bool closed : {false, true}) {
            DYNAMIC_SECTION("alpha " << alpha << " closed " << closed) {
                Curve c = catmullRom(p, {alpha, closed});
                checkInterpolates(c, p, closed);
                // every segment with two real neighbours (all of them when closed)
                for (int i = 0; i < c.segments(); ++i) {
                    if (!closed && (i == 0 || i == n - 2)) continue;
                    const dvec3 a = p[(i - 1 + n) % n], b = p[i], d = p[(i + 1) % n], e = p[(i + 2) % n];
                    for (double t : sampleTs()) {
                        INFO("segment " << i << " t " << t);
                        CHECK_VEC_NEAR(c.point(i + t), barryGoldman(a, b, d, e, alpha, t), 1e-10);
                    }
                }
            }
        }
    }
    SECTION("2D, open") {
        const auto q = th::randomPoints2(4, 32);
        Curve c = catmullRom(q);
        CHECK(c.dim() == 2);
        checkInterpolates(c, th::lift(q), false);
    }
    SECTION("two points make one segment") {
        std::vector<dvec2> q{{0, 0}, {3, 4}};
        Curve c = catmullRom(q);
        checkInterpolates(c, th::lift(q), false);
    }
}

TEST_CASE("cardinal tension 0 equals uniform Catmull-Rom", "[curves][cardinal][catmullrom]") {
    const auto p = th::randomPoints3(6, 41);
    SECTION("closed: the whole curve") {
        Curve a = cardinal(p, {0.0, true});
        Curve b = catmullRom(p, {0.0, true});
        REQUIRE(a.segments() == b.segments());
        for (double u : th::interiorSamples(a)) CHECK_VEC_NEAR(a.point(u), b.point(u), kTol);
    }
    SECTION("open: interior segments (the header leaves Catmull-Rom end conditions open)") {
        Curve a = cardinal(p, {0.0, false});
        Curve b = catmullRom(p, {0.0, false});
        REQUIRE(a.segments() == b.segments());
        for (double u : th::interiorSamples(a))
            if (u > 1.0 && u < a.uMax() - 1.0) CHECK_VEC_NEAR(a.point(u), b.point(u), kTol);
    }
}

TEST_CASE("Kochanek-Bartels tangents", "[curves][kb]") {
    const auto p = th::randomPoints3(6, 51);
    const int n = static_cast<int>(p.size());
    SECTION("T = C = B = 0 is uniform Catmull-Rom") {
        for (bool closed : {false, true}) {
            Curve a = kochanekBartels(p, {0, 0, 0, closed});
            Curve b = catmullRom(p, {0.0, closed});
            checkInterpolates(a, p, closed);
            for (double u : th::interiorSamples(a))
                if (closed || (u > 1.0 && u < a.uMax() - 1.0)) CHECK_VEC_NEAR(a.point(u), b.point(u), kTol);
        }
    }
    SECTION("one-sided tangents follow Kochanek & Bartels (1984)") {
        struct TCB { double t, c, b; };
        for (TCB o : {TCB{0.4, 0.0, 0.0}, TCB{-0.3, 0.0, 0.0}, TCB{0.0, 0.0, 0.6}, TCB{0.0, 0.0, -0.4},
                      TCB{0.2, 0.5, -0.3}, TCB{-0.1, -0.7, 0.2}}) {
            for (bool closed : {false, true}) {
                INFO("T " << o.t << " C " << o.c << " B " << o.b << " closed " << closed);
                Curve c = kochanekBartels(p, {o.t, o.c, o.b, closed});
                checkInterpolates(c, p, closed);
                // Incoming (end of segment i-1) and outgoing (start of segment i) tangents at key i:
                //  out = (1-T)(1+B)(1+C)/2 (P_i - P_i-1) + (1-T)(1-B)(1-C)/2 (P_i+1 - P_i)
                //  in  = (1-T)(1+B)(1-C)/2 (P_i - P_i-1) + (1-T)(1-B)(1+C)/2 (P_i+1 - P_i)
                // Published sources differ on the sign of C (it swaps in and out); the header does
                // not fix it, so either convention is accepted, but consistently over all keys.
                int conventionA = 0, conventionB = 0, keys = 0;
                for (int i = 0; i < n; ++i) {
                    if (!closed && (i == 0 || i == n - 1)) continue;
                    const dvec3 din = p[i] - p[(i - 1 + n) % n], dout = p[(i + 1) % n] - p[i];
                    const double T = o.t, C = o.c, B = o.b;
                    const dvec3 outA = (1 - T) * (1 + B) * (1 + C) / 2 * din + (1 - T) * (1 - B) * (1 - C) / 2 * dout;
                    const dvec3 inA = (1 - T) * (1 + B) * (1 - C) / 2 * din + (1 - T) * (1 - B) * (1 + C) / 2 * dout;
                    const dvec3 gotOut = th::segmentDerivative(c, i % c.segments(), 0.0, 1);
                    const dvec3 gotIn = th::segmentDerivative(c, (i - 1 + c.segments()) % c.segments(), 1.0, 1);
                    ++keys;
                    if (th::dist(gotOut, outA) < 1e-10 && th::dist(gotIn, inA) < 1e-10) ++conventionA;
                    if (th::dist(gotOut, inA) < 1e-10 && th::dist(gotIn, outA) < 1e-10) ++conventionB;
                }
                CHECK((conventionA == keys || conventionB == keys));
                if (o.c == 0.0) CHECK(conventionA == keys);  // with C = 0 there is no ambiguity
            }
        }
    }
    SECTION("continuity != 0 gives C0 at interior keys; C = 0 gives C1") {
        Curve c = kochanekBartels(p, {0.0, 0.5, 0.0, false});
        for (auto k : c.continuity()) CHECK(k.continuity == Continuity::C0);
        Curve d = kochanekBartels(p, {0.3, 0.0, 0.2, true});
        auto kd = c.continuity();
        CHECK(kd.size() == static_cast<std::size_t>(n - 2));
        for (auto k : d.continuity()) CHECK(k.continuity == Continuity::C1);
        CHECK(d.continuity().size() == static_cast<std::size_t>(n));
    }
}

TEST_CASE("natural cubic spline", "[curves][natural]") {
    for (int dim : {2, 3}) {
        DYNAMIC_SECTION("open, dim " << dim) {
            auto p = dim == 3 ? th::randomPoints3(7, 61) : th::lift(th::randomPoints2(7, 62));
            Curve c = dim == 3 ? naturalCubic(p) : naturalCubic(th::randomPoints2(7, 62));
            CHECK(c.dim() == dim);
            checkInterpolates(c, p, false);
            // Interpolation + C2 joints + P'' = 0 at both ends characterise the natural spline.
            const double scale = 1e-10;
            CHECK_VEC_NEAR(th::segmentDerivative(c, 0, 0.0, 2), dvec3(0.0), scale);
            CHECK_VEC_NEAR(th::segmentDerivative(c, c.segments() - 1, 1.0, 2), dvec3(0.0), scale);
            CHECK_VEC_NEAR(c.derivative(c.uMin(), 2), dvec3(0.0), scale);
            CHECK_VEC_NEAR(c.derivative(c.uMax(), 2), dvec3(0.0), scale);
            for (int i = 0; i + 1 < c.segments(); ++i) {
                Sides s = sides(c, i, i + 1);
                CHECK_VEC_NEAR(s.p0, s.p1, kTol);
                CHECK_VEC_NEAR(s.d0, s.d1, 1e-10);
                CHECK_VEC_NEAR(s.s0, s.s1, 1e-10);
            }
            for (auto k : c.continuity()) CHECK(k.continuity == Continuity::C2);
        }
    }
    SECTION("closed: periodic C2, closing joint reported") {
        const auto p = th::randomPoints3(6, 63);
        Curve c = naturalCubic(p, {true});
        checkInterpolates(c, p, true);
        for (int i = 0; i < c.segments(); ++i) {
            Sides s = sides(c, i, (i + 1) % c.segments());
            CHECK_VEC_NEAR(s.p0, s.p1, kTol);
            CHECK_VEC_NEAR(s.d0, s.d1, 1e-10);
            CHECK_VEC_NEAR(s.s0, s.s1, 1e-10);
        }
        auto k = c.continuity();
        REQUIRE(k.size() == p.size());
        CHECK(k.back().u == Approx(c.uMax()));
        for (auto q : k) CHECK(q.continuity == Continuity::C2);
    }
    SECTION("closed through points on a circle stays close to the circle") {
        // Spline interpolation error bound (Hall & Meyer): |f - s| <= 5/384 h^4 |f''''| per
        // component; with u spacing h = 1 and f(u) = R (cos, sin)(2 pi u / N),
        // |f''''| = R (2 pi / N)^4. Second derivative: |f'' - s''| <= 3/8 h^2 |f''''|.
        const double R = 2.0;
        const int N = 32;
        std::vector<dvec2> pts;
        for (int i = 0; i < N; ++i) pts.emplace_back(R * std::cos(2 * M_PI * i / N), R * std::sin(2 * M_PI * i / N));
        Curve c = naturalCubic(pts, {true});
        const double w = 2 * M_PI / N;
        const double posBound = std::sqrt(2.0) * 5.0 / 384.0 * R * std::pow(w, 4);
        // curvature = |P' x P''| / |P'|^3: relative error <= rel(P'') + 3 rel(P') (first order);
        // rel(P'') <= sqrt2 * 3/8 w^2, rel(P') <= sqrt2 * 1/24 w^3 (same family of bounds).
        const double curvRel = std::sqrt(2.0) * (3.0 / 8.0 * w * w + 3.0 / 24.0 * w * w * w) * 1.1;
        for (int k = 0; k <= 320; ++k) {
            const double u = c.uMax() * k / 320.0;
            CHECK(std::fabs(th::norm(c.point(u)) - R) <= posBound);
            CHECK(c.curvature(u) == Approx(1.0 / R).epsilon(curvRel));
        }
    }
}

TEST_CASE("derivatives agree with exact-for-cubic central differences", "[curves][derivatives]") {
    const auto p3 = th::randomPoints3(6, 71);
    const auto p2 = th::randomPoints2(6, 72);
    SECTION("catmullRom 3D centripetal") { checkDerivativesFD(catmullRom(p3)); }
    SECTION("catmullRom 2D chordal closed") { checkDerivativesFD(catmullRom(p2, {1.0, true})); }
    SECTION("natural cubic 3D") { checkDerivativesFD(naturalCubic(p3)); }
    SECTION("kochanekBartels 2D") { checkDerivativesFD(kochanekBartels(p2, {0.2, -0.3, 0.4})); }
    SECTION("hermite 3D") { checkDerivativesFD(hermite(p3, th::randomPoints3(6, 73))); }
    SECTION("bezier 3D") { checkDerivativesFD(bezier(th::randomPoints3(7, 74))); }
    SECTION("bspline 3D clamped") { checkDerivativesFD(bspline(p3)); }
    SECTION("bspline 2D user knots") {
        BSplineOptions o;
        o.knots = {0, 0, 0, 0, 0.7, 1.5, 3, 3, 3, 3};
        checkDerivativesFD(bspline(p2, o));
    }
    SECTION("degree 1: second derivative vanishes") {
        BSplineOptions o;
        o.degree = 1;
        Curve c = bspline(p3, o);
        for (double u : th::interiorSamples(c)) {
            CHECK(c.derivative(u, 2) == dvec3(0.0));
            CHECK(c.derivative(u, 3) == dvec3(0.0));
        }
    }
}

TEST_CASE("batch evaluation equals one-off calls", "[curves][batch]") {
    for (int dim : {2, 3}) {
        DYNAMIC_SECTION("dim " << dim) {
            Curve c = dim == 2 ? catmullRom(th::randomPoints2(5, 81)) : catmullRom(th::randomPoints3(5, 82));
            std::vector<double> us;
            for (int k = 0; k <= 40; ++k) us.push_back(c.uMax() * k / 40.0);
            std::vector<double> out(us.size() * dim, -999.0);
            c.points(us.data(), us.size(), out.data());
            for (std::size_t i = 0; i < us.size(); ++i) {
                const dvec3 q = c.point(us[i]);
                for (int d = 0; d < dim; ++d) CHECK(out[i * dim + d] == Approx(q[d]).margin(1e-13));
            }
            for (int order = 0; order <= 4; ++order) {
                std::vector<double> dout(us.size() * dim, -999.0);
                c.derivatives(us.data(), us.size(), order, dout.data());
                for (std::size_t i = 0; i < us.size(); ++i) {
                    const dvec3 q = c.derivative(us[i], order);
                    for (int d = 0; d < dim; ++d) CHECK(dout[i * dim + d] == Approx(q[d]).margin(1e-12));
                }
            }
        }
    }
}

TEST_CASE("curvature matches |P' x P''| / |P'|^3", "[curves][curvature]") {
    for (const Curve& c : {catmullRom(th::randomPoints3(6, 91)), naturalCubic(th::randomPoints2(5, 92)),
                           bezier(th::randomPoints3(4, 93))}) {
        for (double u : th::interiorSamples(c)) {
            const dvec3 d1 = c.derivative(u, 1), d2 = c.derivative(u, 2);
            const double expect = th::norm(glm::cross(d1, d2)) / std::pow(th::norm(d1), 3);
            CHECK(c.curvature(u) == Approx(expect).epsilon(1e-9));
        }
    }
    SECTION("0 where P' vanishes, not NaN") {
        std::vector<dvec2> same{{1, 2}, {1, 2}, {1, 2}, {1, 2}};
        Curve c = catmullRom(same);
        for (double u : {0.0, 0.5, 1.0, 2.5, 3.0}) CHECK(c.curvature(u) == 0.0);
        Curve b = bezier(same);
        CHECK(b.curvature(0.5) == 0.0);
    }
    SECTION("straight lines have zero curvature") {
        std::vector<dvec2> line{{0, 0}, {1, 0}, {3, 0}, {4, 0}};
        Curve c = naturalCubic(line);
        for (double u : th::interiorSamples(c)) CHECK(c.curvature(u) == 0.0);
    }
}

TEST_CASE("parameter handling: segmentAt, localParameter, clamping", "[curves][parameter]") {
    Curve c = catmullRom(th::randomPoints2(5, 101));
    REQUIRE(c.segments() == 4);
    CHECK(c.segmentAt(0.0) == 0);
    CHECK(c.segmentAt(0.5) == 0);
    CHECK(c.segmentAt(1.5) == 1);
    CHECK(c.segmentAt(3.999) == 3);
    CHECK(c.segmentAt(4.0) == 3);  // uMax belongs to the last segment
    CHECK(c.localParameter(2.25, 2) == Approx(0.25));
    CHECK(c.localParameter(4.0, 3) == Approx(1.0));
    // within 1e-12 of the width: clamped
    const double eps = 1e-13 * 4;
    CHECK_VEC_NEAR(c.point(4.0 + eps), c.point(4.0), 0.0);
    CHECK_VEC_NEAR(c.point(-eps), c.point(0.0), 0.0);
    // u = i / n * segments round-off
    for (int k = 0; k <= 30; ++k) CHECK_NOTHROW(c.point(k / 30.0 * c.segments()));
}

TEST_CASE("continuity classes of known constructions", "[curves][continuity]") {
    SECTION("uniform Catmull-Rom is C1 at joints, closed reports the closing joint") {
        const auto p = th::randomPoints3(6, 111);
        auto k = catmullRom(p, {0.0, false}).continuity();
        REQUIRE(k.size() == 4);
        for (std::size_t i = 0; i < k.size(); ++i) {
            CHECK(k[i].u == Approx(i + 1.0));
            CHECK(k[i].continuity == Continuity::C1);
        }
        auto kc = catmullRom(p, {0.0, true}).continuity();
        REQUIRE(kc.size() == 6);
        CHECK(kc.back().u == Approx(6.0));
        for (auto q : kc) CHECK(q.continuity == Continuity::C1);
    }
    SECTION("centripetal Catmull-Rom on unevenly spaced points is G1") {
        // chord lengths 1, 4, 9, 2, 6: consecutive knot intervals differ at every joint
        std::vector<dvec2> p{{0, 0}, {1, 0}, {1, 4}, {10, 4}, {10, 6}, {4, 6}};
        Curve c = catmullRom(p, {0.5, false});
        auto k = c.continuity();
        REQUIRE(k.size() == 4);
        for (auto q : k) CHECK(q.continuity == Continuity::G1);
        for (int i = 0; i + 1 < c.segments(); ++i) {
            Sides s = sides(c, i, i + 1);
            CHECK(th::norm(glm::cross(s.d0, s.d1)) <= 1e-9 * th::norm(s.d0) * th::norm(s.d1));
            CHECK(glm::dot(s.d0, s.d1) > 0.0);
        }
    }
    SECTION("Bezier joints: equal handles C1, collinear unequal G1, kink C0") {
        std::vector<dvec2> p{{0, 0}, {1, 2}, {2, 2}, {3, 1}, {4, 0}, {6, 1}, {7, 3}};  // P3-P2 = P4-P3
        CHECK(classes(bezier(p)) == std::vector<Continuity>{Continuity::C1});
        p[4] = {5, -1};  // P4 - P3 = 2 (P3 - P2): collinear, unequal
        CHECK(classes(bezier(p)) == std::vector<Continuity>{Continuity::G1});
        p[4] = {4, 3};  // kink
        CHECK(classes(bezier(p)) == std::vector<Continuity>{Continuity::C0});
    }
    SECTION("uniform cubic B-spline is C2") {
        for (bool clamped : {true, false}) {
            BSplineOptions o;
            o.clamped = clamped;
            auto k = bspline(th::randomPoints3(8, 112), o).continuity();
            REQUIRE(k.size() == (clamped ? 4u : 4u));
            for (auto q : k) CHECK(q.continuity == Continuity::C2);
        }
        BSplineOptions o;
        o.closed = true;
        auto k = bspline(th::randomPoints3(7, 113), o).continuity();
        REQUIRE(k.size() == 7);
        for (auto q : k) CHECK(q.continuity == Continuity::C2);
    }
    SECTION("B-spline with a double interior knot is C1 there, a triple knot C0") {
        BSplineOptions o;
        o.knots = {0, 0, 0, 0, 1, 2, 2, 3, 4, 4, 4, 4};
        Curve c = bspline(th::randomPoints2(8, 114), o);
        CHECK(c.uMin() == 0.0);
        CHECK(c.uMax() == 4.0);
        CHECK(c.breakpoints() == std::vector<double>{0, 1, 2, 3, 4});
        auto k = c.continuity();
        REQUIRE(k.size() == 3);
        CHECK(k[0].continuity == Continuity::C2);
        CHECK(k[1].u == Approx(2.0));
        CHECK(k[1].continuity == Continuity::C1);
        CHECK(k[2].continuity == Continuity::C2);
        o.knots = {0, 0, 0, 0, 1, 2, 2, 2, 3, 4, 4, 4, 4};
        const auto q = th::randomPoints2(9, 115);
        Curve d = bspline(q, o);
        auto kd = d.continuity();
        REQUIRE(kd.size() == 3);
        CHECK(kd[0].continuity == Continuity::C2);
        CHECK(kd[1].continuity == Continuity::C0);
        CHECK(kd[2].continuity == Continuity::C2);
        // a knot of multiplicity = degree is interpolated: N_4 (knots 1,2,2,2,3) is 1 at t = 2
        CHECK_VEC_NEAR(d.point(2.0), dvec3(q[4], 0.0), 1e-12);
    }
    SECTION("a curve built with a gap reports None") {
        // two linear segments that do not meet: P0(t) = (t, 0), P1(t) = (5 + t, 1)
        std::vector<dvec3> co{{0, 0, 0}, {1, 0, 0}, {0, 0, 0}, {0, 0, 0},
                              {5, 1, 0}, {1, 0, 0}, {0, 0, 0}, {0, 0, 0}};
        Curve c(2, 3, {0, 1, 2}, co, false);
        REQUIRE(c.continuity().size() == 1);
        CHECK(c.continuity()[0].continuity == Continuity::None);
    }
}
