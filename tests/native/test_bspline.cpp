// SPDX-License-Identifier: MIT
// B-spline basis and curves, Bezier curves, and the Bezier <-> power basis conversions.
// References: closed-form uniform B-spline pieces, de Boor's algorithm and de Casteljau's
// algorithm written here, binomial conversion formulas.
#include "helpers.hpp"

#include <cmath>
#include <vector>

using namespace inbetween;
using th::dvec2;
using th::dvec3;

namespace {

int basisCount(const std::vector<double>& knots, int degree) {
    return static_cast<int>(knots.size()) - degree - 1;
}

std::vector<double> sampleRange(double a, double b, int n) {
    std::vector<double> t;
    for (int k = 0; k <= n; ++k) t.push_back(a + (b - a) * k / n);
    return t;
}

// de Boor's algorithm for the point at t (independent of Cox-de Boor).
dvec3 deBoor(const std::vector<double>& K, int k, const std::vector<dvec3>& P, double t) {
    const int n = static_cast<int>(P.size());
    int j = k;
    while (j + 1 < n && t >= K[j + 1]) ++j;  // span [K[j], K[j+1]) with j in [k, n-1]
    std::vector<dvec3> d(k + 1);
    for (int r = 0; r <= k; ++r) d[r] = P[j - k + r];
    for (int r = 1; r <= k; ++r)
        for (int q = k; q >= r; --q) {
            const int i = j - k + q;
            const double a = (t - K[i]) / (K[i + k + 1 - r] - K[i]);
            d[q] = (1.0 - a) * d[q - 1] + a * d[q];
        }
    return d[k];
}

// Closed-form uniform B-splines on knots i, i+1, ...: s = t - i.
double uniform1(double s) {
    if (s < 0 || s > 2) return 0;
    return s <= 1 ? s : 2 - s;
}
double uniform2(double s) {
    if (s < 0 || s > 3) return 0;
    if (s < 1) return s * s / 2;
    if (s < 2) return (-2 * s * s + 6 * s - 3) / 2;
    return (3 - s) * (3 - s) / 2;
}
double uniform3(double s) {
    if (s < 0 || s > 4) return 0;
    if (s < 1) return s * s * s / 6;
    if (s < 2) return (-3 * s * s * s + 12 * s * s - 12 * s + 4) / 6;
    if (s < 3) return (3 * s * s * s - 24 * s * s + 60 * s - 44) / 6;
    return (4 - s) * (4 - s) * (4 - s) / 6;
}

struct KnotCase {
    const char* name;
    std::vector<double> knots;
    int degree;
};

std::vector<KnotCase> knotCases() {
    return {
        {"uniform deg 1", {0, 1, 2, 3, 4, 5, 6}, 1},
        {"uniform deg 2", {0, 1, 2, 3, 4, 5, 6, 7}, 2},
        {"uniform deg 3", {0, 1, 2, 3, 4, 5, 6, 7, 8, 9}, 3},
        {"clamped deg 3", {0, 0, 0, 0, 1, 2, 3, 3, 3, 3}, 3},
        {"clamped deg 2", {0, 0, 0, 0.5, 2, 2, 2}, 2},
        {"non-uniform, repeated interior knot", {0, 0.3, 0.5, 0.9, 1.4, 1.4, 2.0, 2.6, 3.0, 3.5, 4.2}, 3},
        {"clamped, triple interior knot", {0, 0, 0, 0, 1, 1, 1, 2.5, 3, 3, 3, 3}, 3},
        {"degree 5", {0, 0, 0, 0, 0, 0, 0.4, 1.1, 2, 2, 2, 2, 2, 2}, 5},
    };
}

}  // namespace

TEST_CASE("bsplineBasis: partition of unity, non-negativity, local support", "[bspline][basis]") {
    for (const auto& kc : knotCases()) {
        SECTION(kc.name) {
            const auto& K = kc.knots;
            const int k = kc.degree, n = basisCount(K, k);
            const double a = K[k], b = K[n];
            for (double t : sampleRange(a, b, 400)) {
                double sum = 0.0;
                for (int i = 0; i < n; ++i) {
                    const double v = bsplineBasis(K, k, i, t);
                    CHECK(v >= 0.0);
                    CHECK(v <= 1.0 + 1e-15);
                    sum += v;
                }
                INFO("t = " << t);
                CHECK(sum == Approx(1.0).margin(1e-14));
            }
            // the domain end belongs to the last non-empty span
            double sumEnd = 0.0;
            for (int i = 0; i < n; ++i) sumEnd += bsplineBasis(K, k, i, b);
            CHECK(sumEnd == Approx(1.0).margin(1e-14));
            // local support: zero outside [t_i, t_{i+k+1}] (over the whole knot range)
            for (int i = 0; i < n; ++i)
                for (double t : sampleRange(K.front() - 1.0, K.back() + 1.0, 500)) {
                    if (t < K[i] || t > K[i + k + 1]) {
                        INFO("i " << i << " t " << t);
                        CHECK(bsplineBasis(K, k, i, t) == 0.0);
                    }
                }
        }
    }
}

TEST_CASE("bsplineBasis: uniform closed forms for degrees 1, 2, 3", "[bspline][basis]") {
    const std::vector<double> K{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
    double (*forms[4])(double) = {nullptr, uniform1, uniform2, uniform3};
    for (int k = 1; k <= 3; ++k) {
        const int n = basisCount(K, k);
        for (int i = 0; i < n; ++i)
            for (double t : sampleRange(0.0, 10.0, 200)) {
                if (t == K[i + k + 1]) continue;  // half-open: the right end belongs to the next span
                INFO("degree " << k << " i " << i << " t " << t);
                CHECK(bsplineBasis(K, k, i, t) == Approx(forms[k](t - i)).margin(1e-14));
            }
    }
}

TEST_CASE("uniformKnots shapes", "[bspline][knots]") {
    for (int degree = 1; degree <= 4; ++degree)
        for (int count = degree + 1; count <= degree + 6; ++count) {
            INFO("degree " << degree << " count " << count);
            const int segs = count - degree;
            auto c = uniformKnots(count, degree, true);
            REQUIRE(static_cast<int>(c.size()) == count + degree + 1);
            for (int i = 0; i <= degree; ++i) {
                CHECK(c[i] == 0.0);
                CHECK(c[c.size() - 1 - i] == Approx(segs));
            }
            for (int i = degree; i <= count; ++i) CHECK(c[i] == Approx(i - degree));
            auto u = uniformKnots(count, degree, false);
            REQUIRE(static_cast<int>(u.size()) == count + degree + 1);
            CHECK(u[degree] == Approx(0.0).margin(1e-15));
            CHECK(u[count] == Approx(segs));
            for (std::size_t i = 1; i < u.size(); ++i) CHECK(u[i] - u[i - 1] == Approx(1.0));
        }
}

TEST_CASE("bspline curve equals sum P_i N_i(t) and de Boor", "[bspline][curve]") {
    SECTION("generated knots") {
        for (int degree : {1, 2, 3, 4}) {
            for (bool clamped : {true, false}) {
                for (int dim : {2, 3}) {
                    INFO("degree " << degree << " clamped " << clamped << " dim " << dim);
                    const auto P = dim == 3 ? th::randomPoints3(8, 200 + degree) : th::lift(th::randomPoints2(8, 300 + degree));
                    BSplineOptions o;
                    o.degree = degree;
                    o.clamped = clamped;
                    Curve c = dim == 3 ? bspline(P, o) : bspline(th::randomPoints2(8, 300 + degree), o);
                    CHECK(c.dim() == dim);
                    CHECK(c.degree() == degree);
                    const auto K = uniformKnots(8, degree, clamped);
                    CHECK(c.segments() == 8 - degree);
                    CHECK(c.uMin() == 0.0);
                    CHECK(c.uMax() == Approx(8 - degree));
                    for (double u : sampleRange(c.uMin(), c.uMax(), 97)) {
                        dvec3 s(0.0);
                        for (int i = 0; i < 8; ++i) s += bsplineBasis(K, degree, i, u) * P[i];
                        CHECK_VEC_NEAR(c.point(u), s, 1e-11);
                        CHECK_VEC_NEAR(c.point(u), deBoor(K, degree, P, u), 1e-11);
                    }
                    if (clamped) {
                        CHECK_VEC_NEAR(c.point(c.uMin()), P.front(), 1e-12);
                        CHECK_VEC_NEAR(c.point(c.uMax()), P.back(), 1e-12);
                    }
                }
            }
        }
    }
    SECTION("user knots keep their values as the parameter") {
        for (const auto& kc : knotCases()) {
            INFO(kc.name);
            const auto& K = kc.knots;
            const int k = kc.degree, n = basisCount(K, k);
            const auto P = th::randomPoints3(n, 400 + n);
            BSplineOptions o;
            o.degree = k;
            o.knots = K;
            Curve c = bspline(P, o);
            CHECK(c.uMin() == K[k]);
            CHECK(c.uMax() == K[n]);
            // breakpoints: the distinct knot values inside the domain
            std::vector<double> expect;
            for (int i = k; i <= n; ++i)
                if (expect.empty() || K[i] > expect.back()) expect.push_back(K[i]);
            CHECK(c.breakpoints() == expect);
            for (double u : sampleRange(c.uMin(), c.uMax(), 113)) {
                dvec3 s(0.0);
                for (int i = 0; i < n; ++i) s += bsplineBasis(K, k, i, u) * P[i];
                CHECK_VEC_NEAR(c.point(u), s, 1e-11);
                CHECK_VEC_NEAR(c.point(u), deBoor(K, k, P, u), 1e-11);
            }
        }
    }
}

TEST_CASE("degree 1 B-spline is the polyline", "[bspline][curve]") {
    const auto P = th::randomPoints3(6, 501);
    BSplineOptions o;
    o.degree = 1;
    Curve c = bspline(P, o);
    REQUIRE(c.segments() == 5);
    for (int i = 0; i < 5; ++i)
        for (double t : {0.0, 0.2, 0.5, 0.9, 1.0}) CHECK_VEC_NEAR(c.point(i + t), (1 - t) * P[i] + t * P[i + 1], 1e-12);
}

TEST_CASE("clamped cubic B-spline with 4 control points is the Bezier curve", "[bspline][bezier]") {
    const auto P = th::randomPoints3(4, 502);
    Curve b = bspline(P);
    Curve z = bezier(P);
    REQUIRE(b.segments() == 1);
    REQUIRE(z.segments() == 1);
    for (double u : sampleRange(0, 1, 50)) {
        CHECK_VEC_NEAR(b.point(u), th::deCasteljau(P, u), 1e-12);
        CHECK_VEC_NEAR(b.point(u), z.point(u), 1e-12);
    }
}

TEST_CASE("closed B-spline is periodic", "[bspline][closed]") {
    for (int degree : {2, 3}) {
        DYNAMIC_SECTION("degree " << degree) {
            const auto P = th::randomPoints3(7, 600 + degree);
            BSplineOptions o;
            o.degree = degree;
            o.closed = true;
            Curve c = bspline(P, o);
            CHECK(c.closed());
            REQUIRE(c.segments() == 7);
            CHECK(c.uMin() == 0.0);
            CHECK(c.uMax() == Approx(7.0));
            for (int order = 0; order < degree; ++order)
                CHECK_VEC_NEAR(c.derivative(c.uMax(), order), c.derivative(c.uMin(), order), 1e-10);
            auto k = c.continuity();
            REQUIRE(k.size() == 7);
            CHECK(k.back().u == Approx(7.0));
            for (auto q : k) CHECK(q.continuity == (degree == 3 ? Continuity::C2 : Continuity::C1));
            // Every segment is a uniform B-spline segment of degree+1 cyclically consecutive
            // control points; the header leaves the index offset open, so find it on segment 0
            // and require the same offset for all segments.
            const int n = 7;
            auto seg = [&](int first, double t) {
                dvec3 s(0.0);
                for (int r = 0; r <= degree; ++r) {
                    const double v = degree == 3 ? uniform3(t + 3 - r) : uniform2(t + 2 - r);
                    s += v * P[(first + r) % n];
                }
                return s;
            };
            int offset = -1;
            for (int f = 0; f < n; ++f) {
                bool ok = true;
                for (double t : {0.0, 0.3, 0.7, 1.0}) ok = ok && th::dist(seg(f, t), c.point(t)) < 1e-10;
                if (ok) offset = f;
            }
            REQUIRE(offset >= 0);
            for (int i = 0; i < n; ++i)
                for (double t : {0.0, 0.25, 0.5, 0.8, 1.0}) CHECK_VEC_NEAR(c.point(i + t), seg(offset + i, t), 1e-10);
        }
    }
}

TEST_CASE("bezier: segments are de Casteljau of consecutive control points", "[bezier]") {
    for (int dim : {2, 3}) {
        for (bool closed : {false, true}) {
            DYNAMIC_SECTION("dim " << dim << " closed " << closed) {
                const int count = closed ? 9 : 10;
                const auto P = dim == 3 ? th::randomPoints3(count, 700) : th::lift(th::randomPoints2(count, 701));
                Curve c = dim == 3 ? bezier(P, {closed}) : bezier(th::randomPoints2(count, 701), {closed});
                CHECK(c.dim() == dim);
                REQUIRE(c.segments() == 3);
                CHECK(c.closed() == closed);
                for (int i = 0; i < 3; ++i) {
                    std::vector<dvec3> B{P[3 * i], P[3 * i + 1], P[3 * i + 2], P[(3 * i + 3) % count]};
                    const auto got = c.bezierControlPoints(i);
                    REQUIRE(got.size() == 4);
                    for (int j = 0; j < 4; ++j) CHECK_VEC_NEAR(got[j], B[j], 1e-12);
                    for (double t : {0.0, 0.1, 0.33, 0.5, 0.77, 1.0}) CHECK_VEC_NEAR(c.point(i + t), th::deCasteljau(B, t), 1e-12);
                    // end tangents of a Bezier segment: 3 (B1 - B0) and 3 (B3 - B2)
                    CHECK_VEC_NEAR(th::segmentDerivative(c, i, 0.0, 1), 3.0 * (B[1] - B[0]), 1e-11);
                    CHECK_VEC_NEAR(th::segmentDerivative(c, i, 1.0, 1), 3.0 * (B[3] - B[2]), 1e-11);
                }
                CHECK_VEC_NEAR(c.point(c.uMin()), P.front(), 1e-12);
                CHECK_VEC_NEAR(c.point(c.uMax()), closed ? P.front() : P.back(), 1e-12);
            }
        }
    }
}

TEST_CASE("bezierControlPoints and powerCoefficients round trip and reproduce point(u)", "[bezier][power]") {
    const auto P = th::randomPoints3(7, 800);
    BSplineOptions quintic;
    quintic.degree = 5;
    BSplineOptions userKnots;
    userKnots.knots = {0, 0, 0, 0, 0.5, 2.0, 2.5, 2.5, 2.5, 2.5};
    BSplineOptions quad;
    quad.degree = 2;
    std::vector<std::pair<const char*, Curve>> curves{
        {"catmullRom", catmullRom(P)},
        {"natural closed", naturalCubic(P, {true})},
        {"bezier", bezier(P)},
        {"bspline cubic", bspline(P)},
        {"bspline quintic", bspline(P, quintic)},
        {"bspline quadratic", bspline(P, quad)},
        {"bspline user knots (non-unit spans)", bspline(std::vector<dvec3>(P.begin(), P.begin() + 6), userKnots)},
    };
    for (auto& nc : curves) {
        SECTION(nc.first) {
            const Curve& c = nc.second;
            const auto& br = c.breakpoints();
            for (int i = 0; i < c.segments(); ++i) {
                const auto B = c.bezierControlPoints(i);
                const auto A = c.powerCoefficients(i);
                REQUIRE(static_cast<int>(B.size()) == c.degree() + 1);
                REQUIRE(static_cast<int>(A.size()) == c.degree() + 1);
                const auto A2 = th::bezierToPower(B);
                const auto B2 = th::powerToBezier(A);
                for (int j = 0; j <= c.degree(); ++j) {
                    CHECK_VEC_NEAR(A2[j], A[j], 1e-9);
                    CHECK_VEC_NEAR(B2[j], B[j], 1e-10);
                }
                for (double t : {0.0, 0.2, 0.5, 0.8, 1.0}) {
                    const double u = br[i] + (br[i + 1] - br[i]) * t;
                    CHECK_VEC_NEAR(c.point(u), th::deCasteljau(B, t), 1e-10);
                    CHECK_VEC_NEAR(c.point(u), th::evalPower(A, t), 1e-10);
                    CHECK(c.segmentAt(u) == (t == 1.0 && i + 1 < c.segments() ? i + 1 : i));
                    CHECK(c.localParameter(u, i) == Approx(t).margin(1e-12));
                }
            }
        }
    }
    SECTION("Curve built from power coefficients gives them back") {
        std::vector<dvec3> co{{1, 2, 3}, {0.5, -1, 2}, {3, 0, -1}, {-2, 1, 0.5}};
        Curve c(3, 3, {0.0, 2.0}, co, false);
        auto A = c.powerCoefficients(0);
        for (int j = 0; j < 4; ++j) CHECK_VEC_NEAR(A[j], co[j], 1e-14);
        for (double u : {0.0, 0.4, 1.0, 1.7, 2.0}) CHECK_VEC_NEAR(c.point(u), th::evalPower(co, u / 2.0), 1e-13);
        // derivative per unit u on a span of width 2: d/du = (1/2) d/dt
        CHECK_VEC_NEAR(c.derivative(0.6, 1), th::evalPower(co, 0.3, 1) / 2.0, 1e-13);
        CHECK_VEC_NEAR(c.derivative(0.6, 2), th::evalPower(co, 0.3, 2) / 4.0, 1e-13);
    }
}

TEST_CASE("high degrees: de Boor blossoms agree with the Cox-de Boor sum and stay in the hull") {
    // 120 points in [0, 119] x [0, 12]; degrees above 3 are held in the Bezier basis (found by
    // de Boor's algorithm, convex combinations), up to the limit kMaxBSplineDegree.
    std::vector<dvec2> pts;
    for (int i = 0; i < 120; ++i) pts.push_back({double(i), double((i * 7919) % 13)});
    for (int degree : {4, 10, 30, kMaxBSplineDegree}) {
        INFO("degree " << degree);
        BSplineOptions o;
        o.degree = degree;
        const Curve c = bspline(pts, o);
        CHECK(c.basis() == Curve::Basis::Bezier);
        const std::vector<double> knots = uniformKnots(120, degree, true);
        for (int k = 0; k <= 400; ++k) {
            const double u = c.uMax() * k / 400.0;
            const dvec3 p = c.point(u);
            double x = 0.0, y = 0.0;
            for (int i = 0; i < 120; ++i) {
                const double N = bsplineBasis(knots, degree, i, u);
                x += N * pts[i].x;
                y += N * pts[i].y;
            }
            CHECK(std::hypot(p.x - x, p.y - y) <= 1e-10);
            CHECK(p.x >= -1e-12);
            CHECK(p.x <= 119.0 + 1e-12);
            CHECK(p.y >= -1e-12);
            CHECK(p.y <= 12.0 + 1e-12);
        }
        // The first derivative against a central difference of the points.
        const double u = 0.37 * c.uMax(), h = 1e-5 * c.uMax();
        const dvec3 d = c.derivative(u, 1), fd = (c.point(u + h) - c.point(u - h)) / (2.0 * h);
        CHECK(std::hypot(d.x - fd.x, d.y - fd.y) <= 1e-5 * (1.0 + std::hypot(d.x, d.y)));
    }
    BSplineOptions o;
    o.degree = kMaxBSplineDegree + 1;
    CHECK_THROWS_WITH(bspline(pts, o), "bspline: degree must be <= 64 (got 65)");
}
