// SPDX-License-Identifier: MIT
// Regression tests for what the libFuzzer targets found with full-range numbers
// (INBETWEEN_FUZZ_NUMBERS=full, tests/fuzz/README.md): each case is the decoded input of a
// finding written out as a plain call, with the answer the library promises (a refusal with
// InvalidArgument naming the range, or a result that keeps the documented property).
#include <catch2/catch.hpp>

#include <algorithm>
#include <climits>
#include <limits>
#include <cmath>
#include <vector>

#include <glm/glm.hpp>

#include "inbetween/arclength.hpp"
#include "inbetween/css.hpp"
#include "inbetween/curves.hpp"
#include "inbetween/deform.hpp"
#include "inbetween/easing.hpp"
#include "inbetween/ffd.hpp"
#include "inbetween/fit.hpp"
#include "inbetween/mesh.hpp"
#include "inbetween/motion.hpp"
#include "inbetween/morph.hpp"
#include "inbetween/quaternion.hpp"
#include "inbetween/shapes.hpp"
#include "inbetween/smoothing.hpp"
#include "inbetween/surface.hpp"

using namespace inbetween;

TEST_CASE("fuzz: a Curve's control points stay within +-1e152, so its size scale is finite", "[fuzz][curves]") {
    // fuzz_curves (full-range numbers): Curve's own constructor given a power coefficient of
    // -1e308 (segment 0, t^1, y) reported sizeScale() = Infinity: the Bezier control points
    // b_k = sum_j C(k, j) / C(n, j) c_j of that segment reach 1e308 and their box overflows.
    std::vector<glm::dvec3> c(6, glm::dvec3(0.375, 1.5, 0.0));
    c[1] = glm::dvec3(-0.375, -1e308, 0.0);
    CHECK_THROWS_WITH(Curve(2, 5, {2.25, 3.765625}, c, false),
                      Catch::Contains("Curve: coefficients must give Bezier control points within +-1e152"));
    // Control points up to the limit: a finite diagonal. The box of (-1e152, -1e152, -1e152)
    // .. (1e152, 1e152, 1e152) has the diagonal 2 sqrt(3) 1e152 (squares would overflow).
    const Curve big(3, 1, {0.0, 1.0}, {glm::dvec3(-1e152), glm::dvec3(2e152)}, false);
    CHECK(big.sizeScale() == Approx(2.0 * std::sqrt(3.0) * 1e152).epsilon(1e-15));
    // A factory whose options scale the tangents beyond the range names itself.
    const std::vector<double> flat{-1e150, 0, 1e150, 1e150, 1e150, -1e150};
    CHECK_THROWS_WITH(cardinal(PointList(flat.data(), 3, 2), CardinalOptions{-1e3, false}),
                      Catch::StartsWith("cardinal: the tangent at points["));
    CHECK_NOTHROW(cardinal(PointList(flat.data(), 3, 2), CardinalOptions{0.0, false}));
}

TEST_CASE("fuzz: derivatives and curvature beyond the double range throw; curvature is scale-covariant", "[fuzz][curves]") {
    // A segment 1e-300 wide in u: P'(u) = (P(1) - P(0)) / 1e-300 = 1e300, P'' ~ 1e600.
    const Curve c(2, 2, {0.0, 1e-300}, {glm::dvec3(0.0), glm::dvec3(1.0, 0.0, 0.0), glm::dvec3(0.0, 1.0, 0.0)}, false);
    CHECK(std::isfinite(c.derivative(0.5e-300, 1).x));
    CHECK_THROWS_WITH(c.derivative(0.5e-300, 2), Catch::Contains("Curve: the order-2 derivative"));
    std::vector<double> us{0.0}, out(2);
    CHECK_THROWS_AS(c.derivatives(us.data(), 1, 2, out.data()), InvalidArgument);
    // The parabola (t, t^2) has curvature 2 at t = 0; scaled by s in space its curvature is
    // 2 / s, at s = 1e-140 and 1e140 too (|P' x P''| / |P'|^3 as written under- / overflows there).
    for (double s : {1e-140, 1.0, 1e140}) {
        const Curve p(2, 2, {0.0, 1.0}, {glm::dvec3(0.0), glm::dvec3(s, 0.0, 0.0), glm::dvec3(0.0, s, 0.0)}, false);
        CHECK(p.curvature(0.0) == Approx(2.0 / s).epsilon(1e-14));
    }
}

TEST_CASE("fuzz: the B-spline basis with knots near the double range stays in [0, 1]", "[fuzz][curves]") {
    // fuzz_curves (full-range numbers): knots ending at DBL_MAX and t = DBL_MAX gave NaN for
    // N_{0,1}: (t - knots[0]) / (knots[1] - knots[0]) overflowed, times the zero indicator.
    const double mx = std::numeric_limits<double>::max();
    const std::vector<double> k{-3.703125, -2.90625, -2.9062499989999999, 0.015625001000000083,
                                2.2031250010000001, 4.3906250010000001, mx};
    for (int degree = 0; degree <= 5; ++degree) {
        double sum = 0.0;
        for (int i = 0; i + degree + 1 < static_cast<int>(k.size()); ++i) {
            const double n = bsplineBasis(k, degree, i, mx);
            CHECK(n >= 0.0);
            CHECK(n <= 1.0);
            sum += n;
        }
        // At the last knot only the last basis function is non-zero (the end of the domain
        // belongs to the last non-empty span): N is 1 there for degree 0.
        if (degree == 0) CHECK(sum == 1.0);
    }
    // Knots spanning -DBL_MAX .. DBL_MAX (differences overflow): the same basis as the knots
    // scaled by 1/4, the partition of unity holds.
    const std::vector<double> wide{-mx, -0.5 * mx, 0.0, 0.5 * mx, mx};
    CHECK(bsplineBasis(wide, 1, 1, 0.25 * mx) == Approx(0.5));
    CHECK(bsplineBasis(wide, 1, 2, 0.25 * mx) == Approx(0.5));
}

TEST_CASE("fuzz: deformers refuse coordinates beyond +-1e150 and stay exact far from a polyline", "[fuzz][deform]") {
    // fuzz_deform (full-range numbers): a polyline deformer given a point at (3.125, 1e308)
    // did not reproduce it (squared lengths overflowed); Barr's twist at 1e300 lost the
    // distance to its axis. Coordinates are limited like every topic's.
    const PolylineDeformer d({{-12.0, -11.0}, {0.0, 1.75}});
    CHECK_THROWS_WITH(d.locate(glm::dvec2(1e308, 3.125)),
                      Catch::Contains("PolylineDeformer.locate: points[0] must have coordinates within +-1e150"));
    Twist w;
    w.rate = 0.5;
    CHECK_THROWS_WITH(twist({glm::dvec3(1e300, 0, 0)}, w), Catch::Contains("twist: vertices[0][0] must lie within +-1e150"));
    // A taper profile can scale valid coordinates past the double range: refused, not Infinity.
    Taper t;
    t.profile = {{0.0, 1e300}};
    CHECK_THROWS_WITH(taper({glm::dvec3(1e150, 0, 0)}, t), Catch::Contains("exceed the double range"));
    // fuzz_deform: a point 2.5e24 from a 8578-long segment was rebuilt 3e8 off: its chord was
    // the difference of two boundary-line points 2.5e24 out. The rest polyline rebuilds every
    // point to round-off of its own size.
    const PolylineDeformer far({{-8577.5058663786713, -12.0}, {0.99999999999999989, 4.9406564584124654e-324}});
    const std::vector<glm::dvec2> pts{{-5824.7529411764699, 2.5422818455355938e+24}, {3.25, -12.0}, {-1e150, 1e150}};
    const std::vector<glm::dvec2> back = far.remap(far.locate(pts), {{-8577.5058663786713, -12.0}, {0.99999999999999989, 4.9406564584124654e-324}});
    for (std::size_t i = 0; i < pts.size(); ++i) CHECK(glm::length(back[i] - pts[i]) <= 1e-12 * (glm::length(pts[i]) + 1.0));
}

TEST_CASE("fuzz: a grid deformer refuses extrapolated images beyond the double range", "[fuzz][deform]") {
    // fuzz_deform (full-range numbers): a 2 x 2 grid 2.2e-308 wide, extrapolating, mapped
    // (1.75, -1.625) to NaN: the point lies 1.6e308 cell widths out.
    const double tiny = 2.2250738585072014e-308;
    GridDeformer g({tiny, tiny}, {tiny, tiny}, 2, 2, GridOutside::Extrapolate);
    CHECK_THROWS_WITH(g.deform({{1.75, -1.625}}), Catch::Contains("GridDeformer.deform: points[0] lies so many cell widths"));
    CHECK_THROWS_AS(g.map({1.75, -1.625}), InvalidArgument);
    g.embed({{1.75, -1.625}});
    CHECK_THROWS_AS(g.deformed(), InvalidArgument);
    // Inside it is still the identity at rest, at that scale too (bilinear in the cell).
    const glm::dvec2 in{1.5 * tiny, 1.25 * tiny};
    CHECK(g.map(in) == in);
    // Polyline coordinates given by hand that map beyond the double range are refused.
    const PolylineDeformer d({{0.0, 0.0}, {1.0, 0.0}});
    PolylineCoord c;
    c.offset = 1e308;
    c.along = 1e308;
    CHECK_THROWS_WITH(d.remap({c}, {{0.0, 0.0}, {1e150, 0.0}}), Catch::Contains("maps beyond the double range"));
}

TEST_CASE("fuzz: lattice control points lie within +-1e150 (a join's continuity report stays finite)", "[fuzz][ffd]") {
    // fuzz_ffd (full-range numbers): a control point set to (-5.75, -6, 1e300) before
    // joinLattices made the report's positionGap / derivativeJump non-finite (their squares
    // overflow). Control points are positions: within +-1e150 like every topic's.
    LatticeOptions o;
    o.origin = {2.25, -12, -12};
    Lattice a(o);
    CHECK_THROWS_WITH(a.setControlPoint(0, 1, 1, glm::dvec3(-5.75, -6, 1e300)),
                      Catch::Contains("Lattice.setControlPoint: p must have finite coordinates within +-1e150"));
    std::vector<glm::dvec3> pts = a.controlPoints();
    pts[3].z = -1e151;
    CHECK_THROWS_WITH(a.setControlPoints(pts), Catch::Contains("Lattice.setControlPoints: points[3][2] must lie within +-1e150"));
    // A transform that carries valid control points beyond the range names itself.
    glm::dmat4 m(1.0);
    m[3] = glm::dvec4(0.0, 0.0, 1e151, 1.0);  // translate by 1e151 in z
    CHECK_THROWS_WITH(a.transformed(m), Catch::StartsWith("Lattice.transformed: the transformed origin"));
    // At the limit the join's report is finite.
    a.setControlPoint(0, 1, 1, glm::dvec3(-5.75, -6, 1e150));
    LatticeOptions ob = o;
    ob.origin = o.origin + o.s;
    Lattice b(ob);
    const ContinuityReport r = joinLattices(a, b, JoinOptions{});
    CHECK(std::isfinite(r.positionGap));
    CHECK(std::isfinite(r.derivativeJump));
}

TEST_CASE("fuzz: moving point constraints are met exactly, whatever the shapes' scale", "[fuzz][shapes]") {
    // fuzz_shapes (full-range numbers): two open keys, one with a vertex at y = 8.1e22 and
    // repeated vertices; pins on common vertices 2 and 3. Pin 3 missed its target by 1e6 and
    // pin 2 (target y = -9.125) by 9.1: the displacements W^-1 d carry the round-off of the
    // largest one (1e22) into every pinned vertex.
    std::vector<KeyShape> shapes(2);
    shapes[0].points = {{-5.5, -5.5}, {-5.5, -5.375}, {-5.5, -5.5}, {-4.5, -5.75}};
    shapes[1].points = {{3.25, -5.5}, {-5.5, -5.5}, {-5.5, -5.5}, {-4.375, 8.1249999999999995e+22}};
    ShapeInterpolatorOptions o;
    o.times = {-47.123046875, -45.154296875};
    o.spline = ShapeSpline::CatmullRom;
    o.association.mode = ShapeAssociationMode::ArcLength;
    o.association.rotate = true;
    o.association.reverse = true;
    o.pinRadius = 0.27225130890052357;
    REQUIRE(static_cast<int>(ShapeSpline::CatmullRom) == 1);
    REQUIRE(static_cast<int>(ShapeAssociationMode::ArcLength) == 1);
    ShapeInterpolator si(shapes, o);
    REQUIRE(si.vertexCount() == 6);
    std::vector<MovingPoint> pins(2);
    pins[0].index = 2;
    pins[0].times = {-47.091796875, -47.060546875, -46.701171875};
    pins[0].positions = {{-9.125, -9.125}, {-9.125, 1e-15}, {-5.75, 1e-15}};
    pins[1].index = 3;
    pins[1].times = {-46.763671875, -46.404296875, -46.044921875, -45.685546875};
    pins[1].positions = std::vector<glm::dvec2>(4, glm::dvec2(-9.125, -9.125));
    si.setPins(pins);
    for (const MovingPoint& p : pins)
        for (std::size_t j = 0; j < p.times.size(); ++j) {
            const glm::dvec2 got = si.at(p.times[j])[p.index];
            INFO("pin on vertex " << p.index << " at t = " << p.times[j]);
            CHECK(glm::length(got - p.positions[j]) <= 1e-12 * glm::length(p.positions[j]));
        }
    // Between path keys the pinned vertex follows its path, the others stay finite.
    for (const glm::dvec2& q : si.at(-46.5)) CHECK((std::isfinite(q.x) && std::isfinite(q.y)));
}

TEST_CASE("fuzz: Jacobians far outside an extrapolating lattice keep their precision", "[fuzz][ffd]") {
    // fuzz_ffd (full-range numbers): 1e9 lattice widths out, the Jacobian summed the basis
    // derivatives (~1e18, alternating signs) over the absolute control points: entries of the
    // rest lattice's Jacobian, exactly I, came out off by orders of magnitude. It is summed
    // over the offsets from the rest lattice (F = x + D, the rest lattice reproduces x).
    LatticeOptions o;
    o.origin = {3.0, -2.0, 5.0};
    o.s = {2.0, 0.0, 0.0};
    o.t = {0.0, 2.0, 0.0};
    o.u = {0.0, 0.0, 2.0};
    o.divisions = {3, 3, 3};
    o.degree = {3, 3, 3};  // one Bernstein cubic per axis
    o.outside = OutsidePoints::Extrapolate;
    Lattice l(o);
    const glm::dvec3 far = o.origin + 1e9 * o.s + 0.5 * o.t + 0.25 * o.u;
    CHECK(l.jacobian(far) == glm::dmat3(1.0));
    // One control point, (0, 0, 0), moved by delta: D(x) = delta B0(s) B0(t) B0(u) with
    // B0(x) = (1 - x)^3 in local coordinates (x - origin) / 2, so
    // J = I + delta (grad of B0 B0 B0), grad = (B0'(s) B0(t) B0(u), B0(s) B0'(t) B0(u), ...) / 2.
    const glm::dvec3 delta(1e-3, -2e-3, 0.5e-3);
    l.setControlPoint(0, 0, 0, l.controlPoint(0, 0, 0) + delta);
    auto b0 = [](double x) { return (1 - x) * (1 - x) * (1 - x); };
    auto d0 = [](double x) { return -3 * (1 - x) * (1 - x); };
    const double s = 1e9, t = 0.5, u = 0.25;
    const glm::dvec3 grad(d0(s) * b0(t) * b0(u) / 2, b0(s) * d0(t) * b0(u) / 2, b0(s) * b0(t) * d0(u) / 2);
    const glm::dmat3 want = glm::dmat3(1.0) + glm::outerProduct(delta, grad);
    const glm::dmat3 got = l.jacobian(far);
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) CHECK(std::fabs(got[c][r] - want[c][r]) <= 1e-9 * std::fabs(want[c][r]) + 1e-9);
}

TEST_CASE("fuzz: shape key times a few denormals apart, and pins beyond +-1e150", "[fuzz][shapes]") {
    // fuzz_shapes (full-range numbers): 4 keys at times 2, 3, 4, 5 x 4.9e-324 missed their own
    // keys at their key times (natural spline: h^2 underflowed to 0 against 1 / h^2 = Infinity).
    // The weights are the same for times scaled together: such spans are evaluated scaled by a
    // power of 2 (exact), so the in-between at each key time is that key, as for times 2..5.
    const double d = std::numeric_limits<double>::denorm_min();
    std::vector<KeyShape> shapes(4);
    for (int k = 0; k < 4; ++k) shapes[k].points = {{0.0, 0.0}, {1.0 + k, 0.0}, {1.0, 2.0 + k}, {-1.0, 1e15}};
    for (ShapeSpline spline : {ShapeSpline::Natural, ShapeSpline::CatmullRom, ShapeSpline::Linear}) {
        ShapeInterpolatorOptions tiny, unit;
        tiny.spline = unit.spline = spline;
        tiny.times = {2 * d, 3 * d, 4 * d, 5 * d};
        unit.times = {2, 3, 4, 5};
        const ShapeInterpolator a(shapes, tiny), b(shapes, unit);
        for (int k = 0; k < 4; ++k) {
            const std::vector<glm::dvec2> p = a.at(tiny.times[k]), q = b.at(unit.times[k]);
            for (std::size_t i = 0; i < p.size(); ++i) {
                CHECK(p[i] == q[i]);  // the same weights exactly
                CHECK(p[i] == a.association().keys[k][i]);
            }
        }
        // Between keys too (times are whole multiples of d there): 2.5 d is not a double, but
        // with keys at 2, 3, 4, 5 x (2 d), time 5 d is time 2.5 of the unit keys.
        ShapeInterpolatorOptions even = tiny;
        even.times = {4 * d, 6 * d, 8 * d, 10 * d};
        const ShapeInterpolator c(shapes, even);
        const std::vector<glm::dvec2> p = c.at(5 * d), q = b.at(2.5);
        for (std::size_t i = 0; i < p.size(); ++i) CHECK(p[i] == q[i]);
    }
    // fuzz_shapes (full-range numbers): key times 2 d, 3 d, pi (d the smallest denormal): the
    // natural spline's weights scale as span^2 / step^2 and came out NaN at the first key.
    // Steps below 1e-100 of the span are refused.
    ShapeInterpolatorOptions mixed;
    mixed.spline = ShapeSpline::Natural;
    mixed.times = {2 * d, 3 * d, 3.1415926535897931, 4.0};
    CHECK_THROWS_WITH(ShapeInterpolator(shapes, mixed), Catch::Contains("options.times[1]") && Catch::Contains("than 1e-100 of the times' span"));
    mixed.times = {0.0, 1e-90, 3.1415926535897931, 4.0};  // 2.5e-91 of the span: kept, finite
    const ShapeInterpolator kept(shapes, mixed);
    for (int k = 0; k < 4; ++k)
        for (const glm::dvec2& q : kept.at(mixed.times[k])) CHECK((std::isfinite(q.x) && std::isfinite(q.y)));
    // fuzz_shapes: a pin position of -1e308 made every in-between NaN; pin positions and key
    // points are positions, within +-1e150.
    ShapeInterpolator si(shapes, {});
    MovingPoint pin;
    pin.index = 0;
    pin.times = {0.0};
    pin.positions = {{-1e308, -12.0}};
    CHECK_THROWS_WITH(si.setPins({pin}), Catch::Contains("pins[0].positions[0] must have coordinates within +-1e150"));
    std::vector<KeyShape> huge = shapes;
    huge[1].points[2].y = 1e151;
    CHECK_THROWS_WITH(ShapeInterpolator(huge, {}), Catch::Contains("shapes[1].points[2] must have coordinates within +-1e150"));
}

TEST_CASE("fuzz: cubic-bezier control values beyond +-1e300 are refused, at the limit s(t) is finite", "[fuzz][easing]") {
    // fuzz_easing (full-range numbers): cubicBezierEase(0.2513, -6.875, 0.6021, -1e308) gave
    // s(t) = -Infinity: the power coefficient 3 (y2 - y1) - 3 y1 overflows.
    CHECK_THROWS_WITH(cubicBezierEase(0.2513089005235602, -6.875, 0.60209424083769636, -1e308),
                      Catch::Contains("cubicBezierEase: y2 must lie within +-1e300"));
    CHECK_THROWS_AS(cubicBezierEase(0.25, 1e301, 0.75, 1.0), InvalidArgument);
    // At +-1e300: y(u) = 3 (1 - u)^2 u y1 + 3 (1 - u) u^2 y2 + u^3, at most 4/9 (|y1| + |y2|).
    const Ease e = cubicBezierEase(0.25, -1e300, 0.75, 1e300);
    for (int i = 0; i <= 16; ++i) {
        const double t = i / 16.0;
        CHECK(std::isfinite(e->at(t)));
        CHECK(std::fabs(e->at(t)) <= 8.0 / 9.0 * 1e300);
        CHECK(std::isfinite(e->velocity(t)));
    }
}

TEST_CASE("fuzz: slerp far beyond [0, 1] between antipodal keys stays unit", "[fuzz][quaternion]") {
    // fuzz_quaternion (full-range numbers): antipodal keys and u = DBL_MAX gave NaN: the
    // antipodal branch went through slerp(p, q2, 2 u - 1) and 2 u overflowed. On that circle
    // q1 -> p -> q2 the angle is pi u, reduced by the period 2 (fmod(DBL_MAX, 2) = 0: q1).
    const Quat q1(1, 0, 0, 0), q2(-1, 0, 0, 0);
    for (double u : {std::numeric_limits<double>::max(), -std::numeric_limits<double>::max(), 1e300, 2.5, -3.5}) {
        const Quat r = slerp(q1, q2, u, false);
        CHECK(std::fabs(dot(r, r) - 1.0) <= 1e-12);
        // The angle from q1 is pi u modulo 2 pi: cos of it is dot(q1, r).
        CHECK(dot(q1, r) == Approx(std::cos(3.141592653589793 * std::fmod(u, 2.0))).margin(1e-12));
    }
}

TEST_CASE("fuzz: a feature morph with a huge options.a gives a finite warp, the same bytes in both kernels", "[fuzz][morph]") {
    // fuzz_morph (full-range numbers): options.a = 2.65e198 is Infinity as a float, every
    // line weight 0 and the warp 0 / 0 (an int cast of NaN, UBSan). Weights are floored so
    // base^b stays a normal float: with a huge a all lines weigh alike.
    Image img;
    img.width = img.height = 8;
    img.data.assign(4 * 64, 0);
    for (std::size_t i = 0; i < img.data.size(); ++i) img.data[i] = static_cast<std::uint8_t>(i * 37 % 251);
    const std::vector<Segment> from{{{1.0, 1.0}, {6.0, 2.0}}, {{2.0, 6.0}, {6.0, 6.0}}};
    const std::vector<Segment> to{{{1.5, 1.0}, {6.0, 2.5}}, {{2.0, 5.5}, {6.5, 6.0}}};
    FeatureMorphOptions o;
    o.a = 2.6536637425291415e+198;
    o.b = 8.0;
    const Image simd = featureWarp(img, from, to, o);
    o.simd = false;
    const Image scalar = featureWarp(img, from, to, o);
    CHECK(simd.data == scalar.data);
    // Every weight is floored alike, so the warp is the plain mean of the lines' mappings:
    // the warp with b = 0 (every weight base^0 = 1), to the rounding of a byte.
    FeatureMorphOptions equal;
    equal.b = 0.0;
    const Image mean = featureWarp(img, from, to, equal);
    REQUIRE(mean.data.size() == simd.data.size());
    int worst = 0;
    for (std::size_t i = 0; i < mean.data.size(); ++i) worst = std::max(worst, std::abs(int(simd.data[i]) - int(mean.data[i])));
    CHECK(worst <= 1);
    // (The default weights, near lines counting more, give another warp of these lines.)
    CHECK(featureWarp(img, from, to, FeatureMorphOptions{}).data != mean.data);
}

TEST_CASE("fuzz: smoothing times and periods within +-1e100", "[fuzz][smoothing]") {
    // fuzz_smoothing (full-range numbers): closed smoothing with times 10.625, 11.5625,
    // 14.390625, DBL_MAX returned non-finite values: the default period span * n / (n - 1)
    // overflowed, and so did the wrapped times. Times are limited like coordinates.
    CubicSmoothing o;
    o.closed = true;
    o.times = {10.625, 11.5625, 14.390625, 20.0, std::numeric_limits<double>::max()};
    const std::vector<double> data{-12, 1.025e24, 8.25e23, -1.1375e14, 2.5};
    CHECK_THROWS_WITH(smoothCubic(data, o), Catch::Contains("times[4] must lie within +-1e100"));
    // Within the range but 1e100 next to 10: the closed stencils extrapolate the data by
    // weights ~1e300, which is refused rather than returned as Infinity.
    o.times.back() = 1e100;
    CHECK_THROWS_WITH(smoothCubic(data, o), Catch::Contains("exceed the double range"));
    o.times.back() = 1e6;
    for (double v : smoothCubic(data, o)) CHECK(std::isfinite(v));
    o.period = 1e101;
    CHECK_THROWS_WITH(smoothCubic(data, o), Catch::Contains("period must lie within +-1e100"));
    ConvolutionSmoothing c;
    c.closed = true;
    c.times = o.times;
    for (double v : smoothConvolve(data, c)) CHECK(std::isfinite(v));
}

TEST_CASE("fuzz: triangle areas of meshes near the coordinate limit are finite", "[fuzz][mesh]") {
    // fuzz_mesh (full-range numbers): uvSphere(2.2e130, 3, 2) had triangleArea = Infinity:
    // the cross product of its edges is ~1e260 per component and its squared length overflows.
    const Mesh m = uvSphere(2.2181357552966519e+130, 3, 2);
    double total = 0.0;
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
        const double a = triangleArea(m, t);
        CHECK(std::isfinite(a));
        CHECK(a >= 0.0);
        total += a;
    }
    // Scale-covariant: the same mesh at radius 1 has the areas divided by r^2.
    const Mesh unit = uvSphere(1.0, 3, 2);
    double unitTotal = 0.0;
    for (std::size_t t = 0; t < unit.triangles.size(); ++t) unitTotal += triangleArea(unit, t);
    const double r = 2.2181357552966519e+130;
    CHECK(total / r / r == Approx(unitTotal).epsilon(1e-12));
}

TEST_CASE("fuzz: mesh-morph grid points lie within +-1e150", "[fuzz][morph]") {
    // fuzz_morph (full-range numbers): a regular grid with one point moved to y = -1e308 gave
    // non-finite interpolateGrid points (1e308 times (1 - t) + ... overflows for |t| > 1).
    MeshGrid a = regularGrid(8, 8, 3, 3), b = a;
    b.points[4].y = -1e308;
    CHECK_THROWS_WITH(interpolateGrid(a, b, -2.0), Catch::Contains("interpolateGrid: b.points[4] must have coordinates within +-1e150"));
    b.points[4].y = 3.5;  // moved within the grid's order: fine, and at t = 0.5 half-way
    const MeshGrid mid = interpolateGrid(a, b, 0.5);
    CHECK(mid.points[4].y == Approx(0.5 * (a.points[4].y + 3.5)));
}

TEST_CASE("fuzz: convolution with a kernel far wider than the steps gives finite weights", "[fuzz][smoothing]") {
    // fuzz_smoothing (full-range numbers): three uniform samples, a box of width 1.025e24,
    // shrink edges returned NaN: every step's weight was G(e_j+1) - G(e_j) of the kernel's
    // integral, and G(0.5) and G(-0.5) round to the same double when the width is 1e24
    // (0 / 0 after the shrink renormalization). The weights are each step's own mass.
    const std::vector<double> data{-11.875, -7.125, 1.025e24};
    const double mean = (data[0] + data[1] + data[2]) / 3.0;
    for (SmoothingKernel kernel : {SmoothingKernel::Box, SmoothingKernel::Tent, SmoothingKernel::Gaussian}) {
        ConvolutionSmoothing o;
        o.kernel = kernel;
        o.width = 1.025e24;
        o.edges = SmoothingEdges::Shrink;
        // Shrink keeps the part of the kernel over the data: the three unit steps sit within
        // 2.5 of its centre, where every kernel is flat to ~1e-24, so each weight is 1 / 3
        // and every output is the data's mean.
        const std::vector<double> out = smoothConvolve(data, o);
        for (double v : out) CHECK(v == Approx(mean).epsilon(1e-12));
        for (std::size_t i = 0; i < 3; ++i) {
            const StepWeights w = convolutionWeights(3, i, o);
            REQUIRE(w.weights.size() == 3);
            for (double x : w.weights) CHECK(x == Approx(1.0 / 3.0).epsilon(1e-12));
        }
        // Clamp: the two clamped tails hold all but ~1e-24 of the mass, half on each side,
        // so every output is the average of the end samples.
        o.edges = SmoothingEdges::Clamp;
        for (double v : smoothConvolve(data, o)) CHECK(v == Approx(0.5 * (data[0] + data[2])).epsilon(1e-12));
    }
}

TEST_CASE("fuzz: a plane path on a mesh of denormal size keeps a unit plane normal", "[fuzz][surface]") {
    // fuzz_surface (full-range numbers): a 6 x 2 grid 2.2e-308 across with two vertices moved,
    // one to (-0.797, -3, -3), so the mesh's size is 4.3. from and to, 1.3e-308 apart, both
    // locate at vertex 0 (closest points are exact to ~1e-12 of the mesh's size), and the
    // path is that one point; its planeNormal was (0, 0, 0).
    const double a = 1.1125369292536007e-308, b = 7.4169128616906746e-309, c = 3.7084564308453373e-309;
    std::vector<glm::dvec3> pos;
    for (double z : {-a, 0.0, a})
        for (double x : {-a, -b, -c, 0.0, c, b, a}) pos.emplace_back(x, 0.0, z);
    pos[16] = glm::dvec3(-0.796875, -3.0, -3.0);
    pos[18] = glm::dvec3(-a, 0.0, -a);
    std::vector<Triangle> tris;
    for (std::uint32_t r = 0; r < 2; ++r)
        for (std::uint32_t k = 0; k < 6; ++k) {
            const std::uint32_t v = r * 7 + k;
            tris.push_back({v, v + 7, v + 1});
            tris.push_back({v + 1, v + 7, v + 8});
        }
    const SurfaceMesh sm(makeMesh(pos, tris));
    const glm::dvec3 from(1.6989001973767897e-309, 0.0, 5.4461886327335961e-309);
    const glm::dvec3 to(-1.110595329028027e-308, 0.0, -1.1125369292536007e-308);
    SurfacePathOptions o;
    o.tolerance = 0.004712041884816754;
    const SurfacePath p = surfacePath(sm, from, to, o);
    REQUIRE(p.points.size() == 1);
    CHECK(glm::length(p.points[0] - from) <= 1e-12 * sm.size());
    // One point: any plane through it holds the path; the normal must still be unit, and it
    // holds the face normal there (here the grid's +-y), so the plane cuts the surface.
    CHECK(glm::length(p.planeNormal) == Approx(1.0).epsilon(1e-12));
    CHECK(std::fabs(p.planeNormal.y) <= 1e-12);
}

TEST_CASE("fuzz: an arc-length table is scale-covariant up to coordinates near the control limit", "[fuzz][arclength]") {
    // fuzz_arclength (full-range numbers): a closed Kochanek-Bartels curve with one key at
    // y = -1.5e82 ran its adaptive table to the evaluation budget (2^21 entries, seconds): the
    // boundary-layer estimate formed |P'|^2 |P''|^2 ~ 1e330, which overflowed to NaN, and a
    // NaN layer never lets a panel be accepted. Scaling every point by a power of 2 is exact,
    // so the table must have the same entries with lengths scaled by that power.
    const double scale = std::ldexp(1.0, 272);  // 2^272 ~ 7.6e81
    auto keys = [](double f) {
        std::vector<glm::dvec3> p(23, glm::dvec3(-12.0 * f));
        p[0] = glm::dvec3(-4.75 * f, -1.5177e82 / std::ldexp(1.0, 272) * f, -12.0 * f);
        return PointList(p);
    };
    KochanekBartelsOptions o;
    o.tension = o.continuity = o.bias = -1.5;
    o.closed = true;
    const ArcLengthTable small(kochanekBartels(keys(1.0), o), ArcLengthTableOptions{TableMethod::Adaptive, 256, 1e-3});
    const ArcLengthTable huge(kochanekBartels(keys(scale), o), ArcLengthTableOptions{TableMethod::Adaptive, 256, 1e-3});
    REQUIRE(small.entries().size() < 1000);
    REQUIRE(huge.entries().size() == small.entries().size());
    CHECK(huge.length() / scale == Approx(small.length()).epsilon(1e-12));
    for (std::size_t i = 0; i < small.entries().size(); ++i) {
        CHECK(huge.entries()[i].u == Approx(small.entries()[i].u).epsilon(1e-12));
        CHECK(huge.entries()[i].s / scale == Approx(small.entries()[i].s).epsilon(1e-12).margin(1e-12 * small.length()));
    }
}

TEST_CASE("fuzz: a motion under an ease with a vertical tangent has no NaN velocity", "[fuzz][arclength]") {
    // fuzz_arclength (full-range numbers): cubic-bezier(0, -12, 0, -12) has x'(0) = 0, so its
    // velocity at t = 0 is -Infinity; the motion's velocity was T * v and 0 * Infinity made the
    // axes a straight path does not move along NaN. Along the x axis they must stay exactly 0.
    const Curve line = bezier(std::vector<glm::dvec3>{glm::dvec3(0.0), glm::dvec3(1.0, 0.0, 0.0), glm::dvec3(2.0, 0.0, 0.0),
                                                         glm::dvec3(3.0, 0.0, 0.0)});
    const Ease ease = cubicBezierEase(0.0, -12.0, 0.0, -12.0);
    const Motion m(line, *ease);
    for (double t : {0.0, 1e-300, 0.5}) {
        const glm::dvec3 v = m.velocity(t), a = m.acceleration(t);
        CHECK_FALSE(std::isnan(v.x));
        CHECK_FALSE(std::isnan(a.x));
        CHECK(v.y == 0.0);
        CHECK(v.z == 0.0);
        CHECK(a.y == 0.0);
        CHECK(a.z == 0.0);
    }
    CHECK(std::isinf(m.velocity(0.0).x));
}
