// SPDX-License-Identifier: MIT
// Bad input throws inbetween::InvalidArgument whose message names the argument.
// Assumptions where the header is silent (see the report): every family needs at least 2
// points open; closed curves need at least 3 (hermite: 2, its tangents define the loop); bezier needs 3n+1 >= 4 points open and 3n >= 3
// closed (checked here only for counts that are not of that form).
#include "helpers.hpp"

#include <cmath>
#include <limits>
#include <vector>

using namespace inbetween;
using th::dvec2;
using th::dvec3;
using Catch::Contains;
using th::has;

namespace {
const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();
}  // namespace

TEST_CASE("InvalidArgument is a std::invalid_argument", "[errors]") {
    try {
        catmullRom(std::vector<dvec2>{{0, 0}});
        FAIL("no throw");
    } catch (const std::invalid_argument& e) {
        CHECK(dynamic_cast<const InvalidArgument*>(&e) != nullptr);
        CHECK(std::string(e.what()).find("points") != std::string::npos);
    }
}

TEST_CASE("PointList rejects dimensions other than 1, 2 and 3", "[errors]") {
    const double flat[] = {1, 2, 3, 4, 5, 6, 7, 8};
    REQUIRE_THROWS_AS(PointList(flat, 2, 4), InvalidArgument);
    REQUIRE_THROWS_WITH(PointList(flat, 2, 4), has("dim"));
    REQUIRE_NOTHROW(PointList(flat, 2, 1));  // 1D: fitted position-time functions
    CHECK(PointList(flat, 2, 1).points[1] == glm::dvec3(2, 0, 0));
    REQUIRE_THROWS_AS(PointList(flat, 2, 0), InvalidArgument);
    REQUIRE_THROWS_AS(PointList(flat, 2, -3), InvalidArgument);
    REQUIRE_NOTHROW(PointList(flat, 4, 2));
}

TEST_CASE("non-finite coordinates are rejected by every factory", "[errors]") {
    for (double bad : {kNaN, kInf, -kInf}) {
        for (int where : {0, 2, 4}) {
            INFO("bad " << bad << " at " << where);
            std::vector<dvec3> p = th::randomPoints3(7, 1000);
            p[where].y = bad;
            const std::vector<dvec3> good = th::randomPoints3(7, 1001);
            REQUIRE_THROWS_AS(catmullRom(p), InvalidArgument);
            REQUIRE_THROWS_WITH(catmullRom(p), has("points"));
            REQUIRE_THROWS_WITH(cardinal(p), has("points"));
            REQUIRE_THROWS_WITH(kochanekBartels(p), has("points"));
            REQUIRE_THROWS_WITH(naturalCubic(p), has("points"));
            REQUIRE_THROWS_WITH(naturalCubic(p, {true}), has("points"));
            REQUIRE_THROWS_WITH(bezier(p), has("points"));
            REQUIRE_THROWS_WITH(bspline(p), has("points"));
            REQUIRE_THROWS_AS(hermite(p, good), InvalidArgument);
            REQUIRE_THROWS_WITH(hermite(p, good), has("points"));
            REQUIRE_THROWS_WITH(hermite(good, p), has("tangents"));
        }
        std::vector<dvec2> q{{0, 0}, {1, 1}, {2, bad}};
        REQUIRE_THROWS_AS(catmullRom(q), InvalidArgument);
        const double flat[] = {0, 0, 1, bad, 2, 2};
        REQUIRE_THROWS_AS(catmullRom(PointList(flat, 3, 2)), InvalidArgument);
    }
}

TEST_CASE("too few points", "[errors]") {
    const std::vector<dvec2> none, one{{1, 2}}, two{{0, 0}, {1, 1}};
    for (const auto* p : {&none, &one}) {
        REQUIRE_THROWS_WITH(catmullRom(*p), has("points"));
        REQUIRE_THROWS_AS(catmullRom(*p), InvalidArgument);
        REQUIRE_THROWS_WITH(cardinal(*p), has("points"));
        REQUIRE_THROWS_WITH(kochanekBartels(*p), has("points"));
        REQUIRE_THROWS_WITH(naturalCubic(*p), has("points"));
        REQUIRE_THROWS_WITH(hermite(*p, *p), has("points"));
        REQUIRE_THROWS_WITH(bspline(*p), has("points"));
        REQUIRE_THROWS_WITH(bezier(*p), has("points"));
    }
    REQUIRE_THROWS_WITH(catmullRom(std::vector<dvec2>{{1, 2}}), Contains("at least 2"));
    // two points make an open curve in every interpolating family
    CHECK_NOTHROW(catmullRom(two));
    CHECK_NOTHROW(cardinal(two));
    CHECK_NOTHROW(kochanekBartels(two));
    CHECK_NOTHROW(naturalCubic(two));
    CHECK_NOTHROW(hermite(two, two));
    // closed curves need three
    REQUIRE_THROWS_WITH(catmullRom(two, {0.5, true}), has("points"));
    REQUIRE_THROWS_WITH(cardinal(two, {0.0, true}), has("points"));
    REQUIRE_THROWS_WITH(kochanekBartels(two, {0, 0, 0, true}), has("points"));
    REQUIRE_THROWS_WITH(naturalCubic(two, {true}), has("points"));
    // hermite carries its own tangents, so two points closed make a well-defined loop of two
    // segments (the implementation accepts it; the header does not say either way)
    Curve loop = hermite(two, std::vector<dvec2>{{1, -1}, {-1, 1}}, {true});
    CHECK(loop.segments() == 2);
    CHECK_VEC_NEAR(loop.point(loop.uMax()), loop.point(0.0), 1e-15);
}

TEST_CASE("bezier control point counts", "[errors][bezier]") {
    auto pts = [](int n) { return th::randomPoints2(n, 1100 + n); };
    for (int n : {2, 3, 5, 6, 8}) REQUIRE_THROWS_WITH(bezier(pts(n)), has("points"));
    for (int n : {4, 7, 10}) CHECK_NOTHROW(bezier(pts(n)));
    for (int n : {4, 5, 7, 8}) REQUIRE_THROWS_WITH(bezier(pts(n), {true}), has("points"));
    for (int n : {6, 9}) CHECK_NOTHROW(bezier(pts(n), {true}));
}

TEST_CASE("hermite needs one tangent per point", "[errors][hermite]") {
    const auto p = th::randomPoints2(4, 1200);
    REQUIRE_THROWS_AS(hermite(p, th::randomPoints2(3, 1201)), InvalidArgument);
    REQUIRE_THROWS_WITH(hermite(p, th::randomPoints2(3, 1201)), has("tangents"));
    REQUIRE_THROWS_WITH(hermite(p, th::randomPoints2(5, 1201)), has("tangents"));
}

TEST_CASE("bspline degree and knots", "[errors][bspline]") {
    const auto p = th::randomPoints2(5, 1300);
    BSplineOptions o;
    o.degree = 5;  // > count - 1
    REQUIRE_THROWS_AS(bspline(p, o), InvalidArgument);
    REQUIRE_THROWS_WITH(bspline(p, o), has("degree"));
    o.degree = 4;
    CHECK_NOTHROW(bspline(p, o));
    o.degree = 0;
    REQUIRE_THROWS_WITH(bspline(p, o), has("degree"));
    o.degree = -1;
    REQUIRE_THROWS_WITH(bspline(p, o), has("degree"));
    o.degree = 3;
    o.knots = {0, 0, 0, 0, 2, 1, 3, 3, 3};  // decreasing, right count (5 + 3 + 1)
    REQUIRE_THROWS_AS(bspline(p, o), InvalidArgument);
    REQUIRE_THROWS_WITH(bspline(p, o), has("knots"));
    o.knots = {0, 0, 0, 0, 1, 2, 2, 2};  // wrong count
    REQUIRE_THROWS_WITH(bspline(p, o), has("knots"));
    o.knots = {0, 0, 0, 0, 1, 2, 2, 2, 2, 2};  // wrong count (too many)
    REQUIRE_THROWS_WITH(bspline(p, o), has("knots"));
    o.knots = {0, 0, 0, 0, kNaN, 2, 2, 2, 2};
    REQUIRE_THROWS_WITH(bspline(p, o), has("knots"));
    o.knots = {0, 0, 0, 0, 1, 2, 2, 2, 2};
    CHECK_NOTHROW(bspline(p, o));
    o.closed = true;  // closed ignores clamped and needs empty knots
    REQUIRE_THROWS_WITH(bspline(p, o), has("knots"));
    BSplineOptions c;
    c.closed = true;
    c.degree = 5;
    REQUIRE_THROWS_WITH(bspline(p, c), has("degree"));
}

TEST_CASE("curve parameters out of range", "[errors][parameter]") {
    Curve c = catmullRom(th::randomPoints2(4, 1400));
    for (double u : {-0.1, 3.1, 100.0, -1e-9, 3.0 + 1e-9, kNaN, kInf, -kInf}) {
        INFO("u = " << u);
        REQUIRE_THROWS_AS(c.point(u), InvalidArgument);
        REQUIRE_THROWS_AS(c.derivative(u, 1), InvalidArgument);
        REQUIRE_THROWS_AS(c.curvature(u), InvalidArgument);
        REQUIRE_THROWS_AS(c.segmentAt(u), InvalidArgument);
        std::vector<double> us{0.5, u};
        std::vector<double> out(4);
        REQUIRE_THROWS_AS(c.points(us.data(), 2, out.data()), InvalidArgument);
        REQUIRE_THROWS_AS(c.derivatives(us.data(), 2, 1, out.data()), InvalidArgument);
    }
    REQUIRE_THROWS_WITH(c.point(kNaN), has("u"));
    REQUIRE_THROWS_AS(c.derivative(1.0, -1), InvalidArgument);
    REQUIRE_THROWS_WITH(c.derivative(1.0, -1), has("order"));
    REQUIRE_THROWS_AS(c.bezierControlPoints(3), InvalidArgument);
    REQUIRE_THROWS_AS(c.bezierControlPoints(-1), InvalidArgument);
    REQUIRE_THROWS_AS(c.powerCoefficients(3), InvalidArgument);
    REQUIRE_THROWS_WITH(arcLength(c, 0.0, 3.5), has("u"));
    REQUIRE_THROWS_AS(arcLength(c, kNaN, 1.0), InvalidArgument);
    REQUIRE_THROWS_AS(arcLength(c, -1.0, 1.0), InvalidArgument);
}

TEST_CASE("Curve constructor validates its shape", "[errors]") {
    std::vector<dvec3> co(4, dvec3(0.0));
    REQUIRE_THROWS_AS(Curve(2, 3, {0.0}, co, false), InvalidArgument);             // no segment
    REQUIRE_THROWS_AS(Curve(2, 3, {0.0, 1.0, 2.0}, co, false), InvalidArgument);   // too few coefficients
    REQUIRE_THROWS_AS(Curve(2, 3, {1.0, 1.0}, co, false), InvalidArgument);        // not increasing
    REQUIRE_THROWS_AS(Curve(4, 3, {0.0, 1.0}, co, false), InvalidArgument);        // dim
    REQUIRE_THROWS_AS(Curve(2, -1, {0.0, 1.0}, co, false), InvalidArgument);       // degree
    co[2].x = kNaN;
    REQUIRE_THROWS_AS(Curve(2, 3, {0.0, 1.0}, co, false), InvalidArgument);        // non-finite
}

TEST_CASE("arc length options", "[errors][arclength]") {
    Curve c = catmullRom(th::randomPoints2(4, 1500));
    for (double tol : {0.0, -1e-6, kNaN}) {
        IntegrationOptions o;
        o.tolerance = tol;
        REQUIRE_THROWS_AS(arcLength(c, 0, 1, o), InvalidArgument);
        REQUIRE_THROWS_WITH(arcLength(c, 0, 1, o), has("tolerance"));
        REQUIRE_THROWS_WITH(length(c, o), has("tolerance"));
        ArcLengthTableOptions t;
        t.tolerance = tol;
        REQUIRE_THROWS_AS(ArcLengthTable(c, t), InvalidArgument);
        REQUIRE_THROWS_WITH(ArcLengthTable(c, t), has("tolerance"));
    }
    ArcLengthTableOptions t;
    t.method = TableMethod::ForwardDifference;
    t.samples = 0;
    REQUIRE_THROWS_WITH(ArcLengthTable(c, t), has("samples"));
    t.samples = 1;
    CHECK_NOTHROW(ArcLengthTable(c, t));
}

TEST_CASE("arc length table arguments out of range", "[errors][table]") {
    Curve c = catmullRom(th::randomPoints2(4, 1600));
    ArcLengthTable t(c);
    const double L = t.length();
    for (double s : {-0.1, L * 1.01 + 0.1, kNaN, kInf}) {
        INFO("s = " << s);
        REQUIRE_THROWS_AS(t.parameter(s), InvalidArgument);
        REQUIRE_THROWS_WITH(t.parameter(s), has("s"));
        REQUIRE_THROWS_AS(t.pointAt(s), InvalidArgument);
    }
    // clamped within round-off
    CHECK(t.parameter(L * (1 + 1e-14)) == Approx(c.uMax()));
    CHECK(t.parameter(-1e-14 * L) == Approx(c.uMin()).margin(1e-12));
    for (double f : {-0.01, 1.01, kNaN}) {
        REQUIRE_THROWS_AS(t.parameterAtFraction(f), InvalidArgument);
        REQUIRE_THROWS_WITH(t.parameterAtFraction(f), has("fraction"));
        REQUIRE_THROWS_AS(t.pointAtFraction(f), InvalidArgument);
    }
    for (double u : {-0.5, 3.5, kNaN}) {
        REQUIRE_THROWS_AS(t.distance(u), InvalidArgument);
        REQUIRE_THROWS_AS(t.interpolate(u), InvalidArgument);
    }
    for (int n : {1, 0, -4}) {
        REQUIRE_THROWS_AS(t.spacedPoints(n), InvalidArgument);
        REQUIRE_THROWS_WITH(t.spacedPoints(n), has("n"));
        REQUIRE_THROWS_AS(t.spacedParameters(n), InvalidArgument);
    }
    std::vector<double> ss{0.0, -5.0}, out(2);
    REQUIRE_THROWS_AS(t.parameters(ss.data(), 2, out.data()), InvalidArgument);
}
