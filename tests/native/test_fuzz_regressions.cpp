// SPDX-License-Identifier: MIT
// Regression tests for what the libFuzzer targets (tests/fuzz) found: each case is the
// decoded input of a finding written out as a plain call, with the answer the library
// promises (a refusal with InvalidArgument, or a result that keeps the documented property).
#include <catch2/catch.hpp>

#include <algorithm>
#include <climits>
#include <limits>
#include <cmath>
#include <vector>

#include <glm/glm.hpp>

#include "inbetween/css.hpp"
#include "inbetween/curves.hpp"
#include "inbetween/deform.hpp"
#include "inbetween/easing.hpp"
#include "inbetween/ffd.hpp"
#include "inbetween/fit.hpp"
#include "inbetween/mesh.hpp"
#include "inbetween/morph.hpp"
#include "inbetween/quaternion.hpp"
#include "inbetween/shapes.hpp"
#include "inbetween/smoothing.hpp"
#include "inbetween/surface.hpp"

using namespace inbetween;

TEST_CASE("fuzz: uniformKnots with a degree near INT_MAX is refused, without overflow", "[fuzz][curves]") {
    // fuzz_curves: uniformKnots(17, INT_MAX, true) computed degree + 1 in int (UBSan).
    CHECK_THROWS_AS(uniformKnots(17, INT_MAX, true), InvalidArgument);
    CHECK_THROWS_AS(uniformKnots(INT_MIN, INT_MAX, false), InvalidArgument);
    CHECK_THROWS_AS(uniformKnots(INT_MAX, 3, true), InvalidArgument);  // above the count limit
    CHECK_THROWS_WITH(uniformKnots(17, INT_MAX, true), Catch::Contains("2147483648"));
    CHECK_THROWS_AS(uniformKnots(kMaxUniformKnotCount + 1, 3, true), InvalidArgument);
    // Valid counts still give count + degree + 1 knots, clamped: 0 0 0 0 1 2 2 2 2.
    const std::vector<double> k = uniformKnots(5, 3, true);
    CHECK(k == std::vector<double>{0, 0, 0, 0, 1, 2, 2, 2, 2});
}

TEST_CASE("fuzz: smoothing times one ulp apart are refused (a step of no width)", "[fuzz][smoothing]") {
    // fuzz_smoothing: times {-9.9375, next double above} made stepEdges return two equal edges.
    const double t0 = -9.9375, t1 = std::nextafter(t0, 0.0);
    ConvolutionSmoothing o;
    o.times = {t0, t1};
    CHECK_THROWS_WITH(stepEdges(2, o.times), Catch::Contains("too close"));
    CHECK_THROWS_AS(smoothConvolve(std::vector<double>{1.0, 2.0}, o), InvalidArgument);
    CubicSmoothing c;
    c.times = {0, 1, 2, 3, std::nextafter(3.0, 4.0)};
    CHECK_THROWS_AS(smoothCubic(std::vector<double>{0, 1, 2, 3, 4}, c), InvalidArgument);
    // Two ulps apart: the midpoint is a double between them, and the edges increase.
    const double t2 = std::nextafter(t1, 0.0);
    const std::vector<double> e = stepEdges(2, {t0, t2});
    REQUIRE(e.size() == 3);
    CHECK(e[0] < e[1]);
    CHECK(e[1] < e[2]);
}

TEST_CASE("fuzz: fitPositionTime with a degree near INT_MAX is refused, without overflow", "[fuzz][fit]") {
    // fuzz_curves: degree + 1 computed in int for degree = INT_MAX (UBSan).
    const std::vector<double> times{0.0, 1.0, 2.0};
    const PointList positions(std::vector<glm::dvec2>{{0, 0}, {1, 1}, {2, 0}});
    FitOptions o;
    o.degree = INT_MAX;
    o.controlPoints = 3;
    CHECK_THROWS_WITH(fitPositionTime(times, positions, o), Catch::Contains("2147483648"));
    o.controlPoints = 0;
    CHECK_THROWS_AS(fitPositionTime(times, positions, o), InvalidArgument);
}

TEST_CASE("fuzz: points far outside a small extrapolating lattice stay in its end spans", "[fuzz][ffd]") {
    // fuzz_ffd: a lattice with 1e-9 axes and a point ~1e10 lattice widths away converted a
    // local coordinate * spans beyond int's range to int (the span index came out as INT_MIN,
    // read out of bounds).
    for (int degree : {2, 3, 4}) {  // 2, 3: the per-cell power form; 4: the basis per point
        LatticeOptions o;
        o.s = {1e-9, 0, 0};
        o.t = {0, 1e-9, 0};
        o.u = {0, 0, 1e-9};
        o.divisions = {6, 6, 6};
        o.degree = {degree, degree, degree};
        o.outside = OutsidePoints::Extrapolate;
        const Lattice l(o);
        for (const glm::dvec3 x : {glm::dvec3(12, 12, 12), glm::dvec3(-12, 5, 12), glm::dvec3(4.05e7, 0, 0)}) {
            INFO("degree " << degree << " x " << x.x << " " << x.y << " " << x.z);
            const glm::dvec3 y = l.deform(x);
            CHECK(std::isfinite(y.x + y.y + y.z));
            double in[3] = {x.x, x.y, x.z}, out[3];
            l.deform(in, out, 1);
            CHECK(out[0] == y.x);
            CHECK(out[1] == y.y);
            CHECK(out[2] == y.z);
        }
        // Just outside, the extrapolated rest lattice is still the identity.
        const glm::dvec3 near(1.5e-9, -0.5e-9, 2e-9);
        const glm::dvec3 y = l.deform(near);
        CHECK(glm::length(y - near) <= 1e-20);
    }
}

TEST_CASE("fuzz: steps() is bounded, its jumps listed in bounded memory", "[fuzz][easing]") {
    // fuzz_easing: steps(INT_MAX).discontinuities() asked for 16 GB (bad_alloc); steps(2^30 + 1)
    // ran out of time listing its jumps.
    CHECK_THROWS_WITH(steps(INT_MAX), Catch::Contains("1000000"));
    CHECK_THROWS_AS(steps(kMaxSteps + 1, StepJump::Both), InvalidArgument);
    const Ease e = steps(kMaxSteps, StepJump::End);
    const std::vector<double> d = e->discontinuities();
    REQUIRE(d.size() == static_cast<std::size_t>(kMaxSteps) - 1);  // jumps in (0, 1): k / n
    CHECK(d.front() == Approx(1.0 / kMaxSteps));
}

TEST_CASE("fuzz: toCssLinear refuses tolerances below what the printed digits can keep", "[fuzz][css]") {
    // fuzz_easing: toCssLinear(easeSine(), 1e-9) ran past the 10 s limit.
    const Ease e = easeSine();
    CHECK_THROWS_WITH(toCssLinear(*e, 1e-9), Catch::Contains("tolerance must be in"));
    CHECK_THROWS_AS(toCssLinear(*e, 1e-300), InvalidArgument);
    CHECK_THROWS_AS(toCssLinear(*e, 0.75), InvalidArgument);
    const CssLinear r = toCssLinear(*e, kCssMinTolerance);
    CHECK(r.maxError <= kCssMinTolerance);
}

TEST_CASE("fuzz: a mesh morph far outside [0, 1] writes defined bytes", "[fuzz][morph]") {
    // fuzz_morph: a 2 x 17 image, 2 x 2 grids with a moved point, frame(1e6): the warp gave
    // NaN colours, converted to bytes (undefined; clang's UBSan flags it). NaN now maps to 0.
    Image a{2, 17, std::vector<std::uint8_t>(4 * 2 * 17, 200)}, b = a;
    MeshGrid ga = regularGrid(2, 17, 2, 2), gb = ga;
    gb.points[3] += glm::dvec2(-0.5, -4.0);
    MeshMorph m(a, b, ga, gb);
    std::vector<std::uint8_t> out(a.data.size()), again(a.data.size());
    m.frame(1e6, out.data());
    m.frame(1e6, again.data());
    CHECK(out == again);
    // Inside the range the same morph is untouched: at t = 0 it is image A.
    m.frame(0.0, out.data());
    CHECK(out == a.data);
}

TEST_CASE("fuzz: Curve with a degree near INT_MAX is refused, without overflow", "[fuzz][curves]") {
    // fuzz_quaternion (frames along a raw curve): degree + 1 computed in int for INT_MAX.
    CHECK_THROWS_AS(Curve(2, INT_MAX, {0.0, 1.0}, {glm::dvec3(0.0)}, false), InvalidArgument);
    CHECK(Curve(2, 0, {0.0, 1.0}, {glm::dvec3(1.0, 2.0, 0.0)}, false).point(0.5) == glm::dvec3(1.0, 2.0, 0.0));
}

TEST_CASE("fuzz: a cylinder lattice's Jacobian stays finite at a denormal distance from its axis", "[fuzz][ffd]") {
    // fuzz_ffd (full-range numbers): a cylinder (5, 5, 5 divisions, degree 3) at rest, x at
    // r = 5e-324 from the axis: grad theta = (...) / r^2 underflowed to Infinity times a zero
    // dD/dtheta, a NaN Jacobian for a point inside the lattice.
    LatticeOptions o;
    o.kind = LatticeKind::Cylinder;
    o.divisions = {5, 5, 5};
    const double tiny = std::numeric_limits<double>::denorm_min();
    Lattice l(o);
    const glm::dvec3 x(-tiny, 0.0, -tiny);
    REQUIRE(l.contains(x));
    CHECK(l.jacobian(x) == glm::dmat3(1.0));  // the undeformed cylinder is the identity

    // Rings off the axis moved: along one ray the Jacobian tends to a limit as r -> 0 (the
    // deformation is r times a function of theta near the axis), and at r = 1e-3 it matches
    // central differences of deform().
    l.setControlPoint(1, 2, 1, l.controlPoint(1, 2, 1) + glm::dvec3(0.1, 0.2, -0.1));
    l.setControlPoint(2, 4, 3, l.controlPoint(2, 4, 3) + glm::dvec3(-0.2, 0.1, 0.3));
    const glm::dvec3 ray = glm::normalize(glm::dvec3(0.6, 0.8, 0.0));
    const glm::dvec3 base(0.0, 0.0, 0.4);
    const glm::dmat3 jTiny = l.jacobian(base + tiny * 1e10 * ray), jSmall = l.jacobian(base + 1e-9 * ray);
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) {
            CHECK(std::isfinite(jTiny[c][r]));
            CHECK(std::fabs(jTiny[c][r] - jSmall[c][r]) <= 1e-6);
        }
    const glm::dvec3 p = base + 1e-3 * ray;
    const glm::dmat3 J = l.jacobian(p);
    const double h = 1e-7;
    for (int c = 0; c < 3; ++c) {
        glm::dvec3 e(0.0);
        e[c] = h;
        const glm::dvec3 fd = (l.deform(p + e) - l.deform(p - e)) / (2 * h);
        CHECK(glm::length(fd - J[c]) <= 1e-6);
    }

    // Ring 0 (on the axis) moved apart: the deformation tears there and its derivative grows
    // like 1 / r, beyond the double range at a denormal r: refused.
    l.setControlPoint(0, 0, 2, l.controlPoint(0, 0, 2) + glm::dvec3(0.3, 0.0, 0.0));
    CHECK_THROWS_WITH(l.jacobian(glm::dvec3(4 * tiny, 2 * tiny, 0.4)), Catch::Contains("Lattice.jacobian") && Catch::Contains("axis"));
}

TEST_CASE("fuzz: an undeformed box on a skewed frame is the identity to round-off of its size", "[fuzz][ffd]") {
    // fuzz_ffd (moderate numbers): nearly coplanar axes (condition ~1e10) at rest moved points
    // by ~1e-5 of the lattice's size, above linear precision's round-off: the explicit inverse
    // (EQ 67-69's cross products over the triple product) is forward stable only, so X - P0 was
    // reproduced with an error of condition x epsilon. Local coordinates from Q R of the frame
    // are backward stable: the error is round-off of the lattice's size at any condition.
    const glm::dvec3 origin(0.3, -0.7, 0.2), s(0.9, -0.2, 0.4), t(-0.3, 0.8, 0.5), w(0.1, 0.3, -0.9);
    for (const double skew : {1e-2, 1e-6, 1e-10}) {
        for (int degree : {1, 2, 3, 4}) {  // 1-3: the per-cell power form; 4: the basis per point
            LatticeOptions o;
            o.origin = origin;
            o.s = s;
            o.t = t;
            o.u = 0.5 * s + 0.3 * t + skew * w;
            o.divisions = {4, 4, 4};
            o.degree = {degree, degree, degree};
            const Lattice l(o);
            const double scale = glm::length(origin) + glm::length(o.s) + glm::length(o.t) + glm::length(o.u);
            double worst = 0.0;
            int inside = 0;
            for (int i = 0; i <= 6; ++i)
                for (int j = 0; j <= 6; ++j)
                    for (int k = 0; k <= 6; ++k) {
                        const glm::dvec3 p = origin + (i / 6.0) * o.s + (j / 6.0) * o.t + (k / 6.0) * o.u;
                        if (!l.contains(p)) continue;  // faces: round-off either way of the margin
                        ++inside;
                        worst = std::max(worst, glm::length(l.deform(p) - p));
                    }
            INFO("skew " << skew << " degree " << degree);
            CHECK(inside >= 125);  // at least the interior 5^3 grid points
            CHECK(worst <= 1e-14 * scale);
        }
    }
}

TEST_CASE("fuzz: closest points on sliver triangles are exact to round-off of the mesh size", "[fuzz][surface]") {
    // fuzz_surface (moderate numbers): path points on a sliver were reported off the mesh by
    // more than tolerance x size for tolerances near 1e-13. Ericson's Voronoi-region closest
    // point works with differences of products of dot products and lost digits in proportion
    // to the aspect ratio (1e-7 of the length on a 1e6:1 sliver); the plane-frame solve keeps
    // the error at round-off. Points built on the triangle are at distance 0 (up to the
    // rounding of their construction, ~1e-16 of the coordinates).
    for (const double width : {1e-3, 1e-6, 1e-9}) {
        Mesh m;
        m.positions = {{0, 0, 0}, {8, 0, 0}, {5.625, width, 0}, {0, 5, 1}};
        m.triangles = {{0, 1, 2}, {0, 3, 1}};
        const SurfaceMesh sm(m, "test");
        double worst = 0.0;
        for (int i = 0; i <= 20; ++i)
            for (int j = 0; i + j <= 20; ++j) {
                const double v = i / 20.0, w = j / 20.0;
                const glm::dvec3 p = m.positions[0] + v * (m.positions[1] - m.positions[0]) + w * (m.positions[2] - m.positions[0]);
                const SurfaceHit hit = sm.closestPoint(p);
                worst = std::max(worst, hit.distance);
                const Triangle& t = m.triangles[hit.triangle];
                const glm::dvec3 b = hit.barycentric;
                CHECK(glm::length(b.x * m.positions[t[0]] + b.y * m.positions[t[1]] + b.z * m.positions[t[2]] - hit.point) <= 1e-14 * sm.size());
            }
        INFO("width " << width);
        CHECK(worst <= 1e-15 * sm.size());
        // A path at a tight tolerance starts and ends on the sliver (it was "off the mesh").
        SurfacePathOptions o;
        o.tolerance = 1e-13;
        const glm::dvec3 from = 0.6 * m.positions[0] + 0.3 * m.positions[1] + 0.1 * m.positions[2];
        const glm::dvec3 to = 0.2 * m.positions[0] + 0.5 * m.positions[1] + 0.3 * m.positions[2];
        const SurfacePath path = surfacePath(sm, from, to, o);
        CHECK(path.end == PathEnd::Reached);
        for (const glm::dvec3& q : path.points) CHECK(sm.closestPoint(q).distance <= 2.0 * o.tolerance * sm.size());
    }
}

TEST_CASE("fuzz: a downhill walk that stops getting anywhere ends, without waiting for maxSteps", "[fuzz][surface]") {
    // fuzz_surface (moderate numbers, a timeout): a cylinder of radius 1e-12 and height 1.5
    // (faces thinner than 1e-12 of the mesh size) with one vertex collapsed onto another;
    // round-off passed the flow between faces without moving, until maxSteps = INT_MAX.
    Mesh m = cylinder(1e-12, 1.53125, 6, 4, false);
    m.positions[0] = m.positions[204 % m.positions.size()];
    const SurfaceMesh sm(m, "test");
    const Triangle& t = m.triangles[55 % m.triangles.size()];
    const glm::dvec3 from = m.positions[t[0]] + 0.5 * (m.positions[t[1]] - m.positions[t[0]]) +
                            0.005235602094240838 * (m.positions[t[2]] - m.positions[t[0]]);
    DownhillOptions o;
    o.gravity = {0, -1, 0};
    o.maxSteps = static_cast<std::size_t>(INT_MAX);
    const SurfacePath p = downhillPath(sm, from, o);
    CHECK(p.end == PathEnd::Minimum);
    // Bounded by the faces and vertices (one stalled move each in a row), not by maxSteps.
    CHECK(p.steps <= m.triangles.size() + m.positions.size() + 1);
    for (std::size_t i = 1; i < p.points.size(); ++i) CHECK(p.points[i].y <= p.points[i - 1].y + 1e-12 * sm.size());
}

TEST_CASE("fuzz: slerp far outside [0, 1] stays unit, on the same great circle", "[fuzz][quaternion]") {
    // fuzz_quaternion (full-range numbers, a checked-in seed): slerp(q, q, 1e300) gave
    // (1 - u) q + u q = 0, a NaN after normalizing.
    const Quat q = glm::normalize(Quat(0.5, 0.5, 0.5, 0.5));
    for (const double u : {1e300, -1e300, 1e20, 3.0}) {
        const Quat r = slerp(q, q, u);
        CHECK(r == q);  // the same quaternion for every u
    }
    // Distinct keys: the result is a rotation from q1 by u times the angle, the other side of
    // the switch to the far-extrapolation form included. Independent: the angle to q1 is
    // |u theta| reduced to [0, pi], and the result stays in the plane of q1 and q2.
    const Quat a = glm::normalize(Quat(0.9, 0.1, -0.3, 0.2)), b = glm::normalize(Quat(0.7, 0.4, -0.2, 0.5));
    const double theta = std::acos(glm::dot(a, b));
    for (const double u : {1.9999999, 2.0, 2.0000001, 7.5, -3.25, 1e6, 1e300}) {
        const Quat r = slerp(a, b, u);
        INFO("u " << u);
        CHECK(std::fabs(glm::length(r) - 1.0) <= 1e-14);
        const double reduced = std::fmod(std::fabs(u) * theta, 2 * 3.141592653589793);
        const double expected = reduced > 3.141592653589793 ? 2 * 3.141592653589793 - reduced : reduced;
        if (std::fabs(u) < 1e10)  // beyond, u theta itself carries the rounding of u
            CHECK(std::fabs(std::acos(std::clamp(glm::dot(a, r), -1.0, 1.0)) - expected) <= 1e-7);
        // In span{a, b}: the part of r across both is zero.
        const Quat e = glm::normalize(b - glm::dot(a, b) * a);
        const Quat rest = r - glm::dot(r, a) * a - glm::dot(r, e) * e;
        CHECK(glm::length(rest) <= 1e-12);
    }
    // Continuity at the switch (|u| = 2): the two forms agree.
    CHECK(glm::length(slerp(a, b, 2.0) - slerp(a, b, std::nextafter(2.0, 3.0))) <= 1e-14);
    CHECK(std::fabs(glm::length(nlerp(q, q, 1e300)) - 1.0) <= 1e-14);
}

TEST_CASE("fuzz: feature lines and t beyond the coordinate range are refused, not Infinity", "[fuzz][morph]") {
    // fuzz_morph (full-range numbers, a checked-in seed): a line endpoint at 1e308 gave
    // interpolated segments at Infinity.
    const LinePair ok{{1, 1}, {6, 1}, {1, 2}, {6, 2}};
    LinePair huge = ok;
    huge.b1 = {1e308, 2};
    CHECK_THROWS_WITH(interpolateLines({huge}, 0.5, LineInterpolation::Endpoints),
                      Catch::Contains("interpolateLines: lines[0].b must have coordinates within +-1e150"));
    CHECK_THROWS_WITH(interpolateLines({ok}, 1e300, LineInterpolation::CenterAngleLength),
                      Catch::Contains("interpolateLines: t must be finite and within +-1e150"));
    // At the limits the segments are finite: 1e150-sized lines extrapolated to t = 1e150.
    const LinePair big{{-1e150, 0}, {1e150, 0}, {0, -1e150}, {0, 1e150}};
    for (const auto how : {LineInterpolation::Endpoints, LineInterpolation::CenterAngleLength})
        for (const Segment& sg : interpolateLines({big}, 1e150, how))
            CHECK(std::isfinite(sg.p1.x + sg.p1.y + sg.p2.x + sg.p2.y));
}

TEST_CASE("fuzz: coordinates beyond +-1e150 in meshes and smoothing data are refused", "[fuzz][mesh][smoothing]") {
    // fuzz_mesh / fuzz_surface / fuzz_smoothing (full-range numbers): a vertex moved to
    // -1e308 / 8 gave an infinite area and mesh size; smoothing 1.8e308 values summed to Infinity.
    const std::vector<Triangle> tri{{0, 1, 2}};
    CHECK_THROWS_WITH(makeMesh({{0, 0, 0}, {1, 0, 0}, {0, -1.25e307, 0}}, tri),
                      Catch::Contains("positions[2] must have coordinates within +-1e150"));
    CHECK_NOTHROW(makeMesh({{0, 0, 0}, {1e150, 0, 0}, {0, -1e150, 0}}, tri));
    const double big = std::numeric_limits<double>::max();
    CHECK_THROWS_WITH(smoothLinear(std::vector<double>{1, big, 2, 3}),
                      Catch::Contains("points[1] must have coordinates within +-1e150"));
    CHECK_THROWS_AS(smoothConvolve(std::vector<double>{big, big, big}), InvalidArgument);
    // At the limit the smoothed values stay finite and within the data's range.
    for (const double v : smoothLinear(std::vector<double>{1e150, -1e150, 1e150, -1e150, 1e150}))
        CHECK(std::fabs(v) <= 1e150);
}

TEST_CASE("fuzz: an extrapolating lattice refuses points whose image leaves the double range", "[fuzz][ffd]") {
    // fuzz_ffd (full-range numbers): a box (divisions 1, 2, 6; degrees 1, 1, 4) extrapolating
    // a point 1e300 lattice widths out returned Infinity from deform and localCoordinates.
    LatticeOptions o;
    o.s = {-4.125, -12, -4.125};
    o.t = {-4.125, -4.5, -9.5};
    o.divisions = {1, 2, 6};
    o.degree = {1, 1, 4};
    o.outside = OutsidePoints::Extrapolate;
    const Lattice l(o);
    const glm::dvec3 far = 1e300 * o.s + 0.26 * o.t + 0.25 * o.u;
    CHECK_THROWS_WITH(l.deform(far), Catch::Contains("Lattice.deform: vertices[0]") && Catch::Contains("double range"));
    LatticeOptions small = o;  // 1e-20 wide: a point at 1e300 has local coordinates beyond 1e308
    small.s *= 1e-20;
    small.t *= 1e-20;
    small.u *= 1e-20;
    CHECK_THROWS_WITH(Lattice(small).localCoordinates(glm::dvec3(1e300, 0, 0)), Catch::Contains("Lattice.localCoordinates"));
    CHECK_FALSE(l.contains(far));
    // Near the lattice the extrapolated rest lattice is still the identity.
    const glm::dvec3 near = 1.5 * o.s + 0.25 * o.t - 0.5 * o.u;
    CHECK(glm::length(l.deform(near) - near) <= 1e-12 * glm::length(near));
}
