// Regression tests for what the libFuzzer targets (tests/fuzz) found: each case is the
// decoded input of a finding written out as a plain call, with the answer the library
// promises (a refusal with InvalidArgument, or a result that keeps the documented property).
#include <catch2/catch.hpp>

#include <climits>
#include <cmath>
#include <vector>

#include <glm/glm.hpp>

#include "inbetween/css.hpp"
#include "inbetween/curves.hpp"
#include "inbetween/easing.hpp"
#include "inbetween/ffd.hpp"
#include "inbetween/fit.hpp"
#include "inbetween/morph.hpp"
#include "inbetween/smoothing.hpp"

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
