// SPDX-License-Identifier: MIT
// SVG path data (svgpath.hpp). Expected values are worked out by hand from the SVG grammar
// (reflections, relative coordinates, implicit repeats), numbers are compared with strtod,
// arcs are checked against circles and ellipses found independently here (a circumcircle
// through three of the points after undoing the ellipse's scale and rotation), curves and
// eases against lengths and cubic-bezier() solved by the easing module.
#include "helpers.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "inbetween/arclength.hpp"
#include "inbetween/easing.hpp"
#include "inbetween/svgpath.hpp"

using namespace inbetween;
using Catch::Contains;
using glm::dvec2;

namespace {

const double kPi = 3.14159265358979323846;

// Every point of subpath sp's segments, evaluated densely (de Casteljau written here).
std::vector<dvec2> densePoints(const SvgSubpath& sp, int perSegment) {
    std::vector<dvec2> out;
    std::size_t p = 0;
    for (unsigned char deg : sp.degrees) {
        for (int j = 0; j <= perSegment; ++j) {
            const double u = static_cast<double>(j) / perSegment;
            dvec2 q[4];
            for (int k = 0; k <= deg; ++k) q[k] = sp.points[p + k];
            for (int r = deg; r > 0; --r)
                for (int k = 0; k < r; ++k) q[k] = (1 - u) * q[k] + u * q[k + 1];
            out.push_back(q[0]);
        }
        p += deg;
    }
    return out;
}

dvec2 circumcentre(dvec2 a, dvec2 b, dvec2 c) {
    const double d = 2 * (a.x * (b.y - c.y) + b.x * (c.y - a.y) + c.x * (a.y - b.y));
    const double a2 = glm::dot(a, a), b2 = glm::dot(b, b), c2 = glm::dot(c, c);
    return {(a2 * (b.y - c.y) + b2 * (c.y - a.y) + c2 * (a.y - b.y)) / d,
            (a2 * (c.x - b.x) + b2 * (a.x - c.x) + c2 * (b.x - a.x)) / d};
}

std::string messageOf(const std::string& d) {
    try {
        parseSvgPath(d);
    } catch (const InvalidArgument& e) {
        return e.what();
    }
    return "(no error)";
}

}  // namespace

TEST_CASE("parseSvgPath: commands, relative forms, implicit repeats, numbers", "[svgpath]") {
    {
        const auto r = parseSvgPath("M10,20L30 40");
        REQUIRE(r.size() == 1);
        CHECK(r[0].points == std::vector<dvec2>{{10, 20}, {30, 40}});
        CHECK(r[0].degrees == std::vector<unsigned char>{1});
        CHECK_FALSE(r[0].closed);
    }
    {
        const auto r = parseSvgPath("M.5.5L-.5-.5l1e-3,2E+2");
        CHECK(r[0].points == std::vector<dvec2>{{0.5, 0.5}, {-0.5, -0.5}, {-0.5 + 1e-3, -0.5 + 200}});
    }
    {
        const auto r = parseSvgPath("m1 1 2 2 3 3M0 0 4 4");  // pairs after m are relative l
        REQUIRE(r.size() == 2);
        CHECK(r[0].points == std::vector<dvec2>{{1, 1}, {3, 3}, {6, 6}});
        CHECK(r[1].points == std::vector<dvec2>{{0, 0}, {4, 4}});
    }
    {
        const auto r = parseSvgPath("M1 2H5h1V7v-2 3");
        CHECK(r[0].points == std::vector<dvec2>{{1, 2}, {5, 2}, {6, 2}, {6, 7}, {6, 5}, {6, 8}});
    }
    {
        // S reflects the previous cubic's second control point; with no cubic before, its
        // first control point is the current point.
        const auto r = parseSvgPath("M0 0C1 2 3 4 5 6S9 10 11 12s1 1 2 2M0 0S1 1 2 2");
        REQUIRE(r.size() == 2);
        CHECK(r[0].points == std::vector<dvec2>{{0, 0}, {1, 2}, {3, 4}, {5, 6}, {7, 8}, {9, 10}, {11, 12},
                                                  {13, 14}, {12, 13}, {13, 14}});
        CHECK(r[1].points == std::vector<dvec2>{{0, 0}, {0, 0}, {1, 1}, {2, 2}});
        CHECK(r[0].degrees == std::vector<unsigned char>{3, 3, 3});
    }
    {
        const auto r = parseSvgPath("M0 0Q1 1 2 0T4 0t2 0L9 9T10 10");
        CHECK(r[0].points == std::vector<dvec2>{{0, 0}, {1, 1}, {2, 0}, {3, -1}, {4, 0}, {5, 1}, {6, 0},
                                                  {9, 9}, {9, 9}, {10, 10}});
        CHECK(r[0].degrees == std::vector<unsigned char>{2, 2, 2, 1, 2});
    }
    {
        // Z adds the closing line only when needed; after Z, relative commands start from the
        // subpath's start and a drawing command opens a new subpath there.
        const auto r = parseSvgPath("M1 1L3 1L3 3ZM0 0L1 0L0 0zl5 5");
        REQUIRE(r.size() == 3);
        CHECK(r[0].closed);
        CHECK(r[0].points == std::vector<dvec2>{{1, 1}, {3, 1}, {3, 3}, {1, 1}});
        CHECK(r[1].closed);
        CHECK(r[1].points == std::vector<dvec2>{{0, 0}, {1, 0}, {0, 0}});
        CHECK(r[2].points == std::vector<dvec2>{{0, 0}, {5, 5}});
        CHECK_FALSE(r[2].closed);
    }
    CHECK(parseSvgPath("").empty());
    CHECK(parseSvgPath(" \t\n\r\f").empty());
    CHECK(parseSvgPath("M1 1").at(0).degrees.empty());
    CHECK(parseSvgPath("  M 1 , 2 L 3 , 4 , 5 , 6 ").at(0).points.size() == 3);
}

TEST_CASE("parseSvgPath: numbers read exactly as strtod reads them", "[svgpath]") {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> mant(-1000, 1000);
    std::uniform_int_distribution<int> ex(-30, 30), digits(1, 17);
    std::string d = "M0 0L";
    std::vector<double> want;
    for (int i = 0; i < 4000; ++i) {
        char buf[64];
        const char* fmt = i % 3 == 0 ? "%.*g" : (i % 3 == 1 ? "%.*e" : "%.*f");
        std::snprintf(buf, sizeof buf, fmt, digits(rng), mant(rng) * std::pow(10.0, ex(rng) / 3));
        d += buf;
        d += ' ';
        want.push_back(std::strtod(buf, nullptr));
    }
    if (want.size() % 2) {
        d += "0";
        want.push_back(0);
    }
    const auto r = parseSvgPath(d);
    REQUIRE(r[0].points.size() == 1 + want.size() / 2);
    bool same = true;
    for (std::size_t i = 0; i < want.size(); ++i) {
        const double got = r[0].points[1 + i / 2][static_cast<int>(i % 2)];
        if (got != want[i]) {
            same = false;
            INFO("number " << i << ": " << got << " vs " << want[i]);
            CHECK(got == want[i]);
        }
    }
    CHECK(same);
    CHECK(parseSvgPath("M123456789012345678901234567890 1e-320").at(0).points[0] ==
          dvec2(std::strtod("123456789012345678901234567890", nullptr), std::strtod("1e-320", nullptr)));
}

TEST_CASE("parseSvgPath: arcs", "[svgpath]") {
    SECTION("a half circle, each sweep direction, end points exact, within tolerance") {
        for (int sweep : {0, 1}) {
            const auto r = parseSvgPath(std::string("M0 0A1 1 0 0 ") + std::to_string(sweep) + " 2 0");
            const SvgSubpath& sp = r.at(0);
            CHECK(sp.points.front() == dvec2(0, 0));
            CHECK(sp.points.back() == dvec2(2, 0));
            double worst = 0, ySide = 0;
            for (const dvec2& q : densePoints(sp, 200)) {
                worst = std::max(worst, std::fabs(glm::length(q - dvec2(1, 0)) - 1));
                ySide += q.y;
            }
            CHECK(worst <= 1e-9 * 2);  // size: the bounding box's larger side, 2
            // sweep 1 = positive angles (clockwise on screen, y down): through y = -1.
            CHECK((sweep == 1 ? ySide < 0 : ySide > 0));
        }
    }
    SECTION("large arc flag, radii scaled up when too small, zero radius is a line") {
        const auto big = parseSvgPath("M0 0A2 2 0 1 1 2 0").at(0);
        const auto small = parseSvgPath("M0 0A2 2 0 0 1 2 0").at(0);
        auto turned = [](const SvgSubpath& sp, dvec2 c) {  // total angle swept about c
            double total = 0;
            const auto pts = densePoints(sp, 50);
            for (std::size_t i = 1; i < pts.size(); ++i) {
                const dvec2 a = pts[i - 1] - c, b = pts[i] - c;
                total += std::atan2(a.x * b.y - a.y * b.x, glm::dot(a, b));
            }
            return total;
        };
        // Centres (1, +-sqrt 3): the chord of length 2 on a radius-2 circle spans 60 degrees.
        // large == sweep picks the centre on the chord's negative side (SVG B.2.4: sign -).
        CHECK(std::fabs(turned(big, {1, -std::sqrt(3.0)})) == Approx(2 * kPi - kPi / 3).epsilon(1e-9));
        CHECK(std::fabs(turned(small, {1, std::sqrt(3.0)})) == Approx(kPi / 3).epsilon(1e-9));
        const auto scaled = parseSvgPath("M0 0A0.5 0.5 0 0 1 4 0").at(0);
        double worst = 0;
        for (const dvec2& q : densePoints(scaled, 100)) worst = std::max(worst, std::fabs(glm::length(q - dvec2(2, 0)) - 2));
        CHECK(worst <= 4e-9);
        CHECK(parseSvgPath("M0 0A0 5 0 0 1 4 0").at(0).degrees == std::vector<unsigned char>{1});
        CHECK(parseSvgPath("M0 0A1 1 0 0 1 0 0").at(0).degrees.empty());  // same end points: omitted
        CHECK(parseSvgPath("M0 0a1 1 0 00.5.5").at(0).points.back() == dvec2(0.5, 0.5));  // packed flags
    }
    SECTION("a rotated ellipse: the points lie on it") {
        const double rx = 3, ry = 1, phiDeg = 30, phi = phiDeg * kPi / 180;
        const auto sp = parseSvgPath("M0 0A3 1 30 1 0 4 2").at(0);
        std::vector<dvec2> pts = densePoints(sp, 100);
        // Undo the rotation and the scale: the points must lie on a unit circle.
        for (dvec2& q : pts) {
            const dvec2 r(std::cos(phi) * q.x + std::sin(phi) * q.y, -std::sin(phi) * q.x + std::cos(phi) * q.y);
            q = dvec2(r.x / rx, r.y / ry);
        }
        const dvec2 c = circumcentre(pts.front(), pts[pts.size() / 3], pts.back());
        double worst = 0;
        for (const dvec2& q : pts) worst = std::max(worst, std::fabs(glm::length(q - c) - 1));
        CHECK(worst * rx <= 1e-9 * 4);
    }
    SECTION("the tolerance sets the number of cubics") {
        const std::string circle = "M-1 0A1 1 0 1 0 1 0A1 1 0 1 0 -1 0Z";
        SvgPathOptions coarse;
        coarse.arcTolerance = 1e-4;
        const auto fine = parseSvgPath(circle).at(0), rough = parseSvgPath(circle, coarse).at(0);
        CHECK(rough.segmentCount() < fine.segmentCount());
        CHECK(fine.segmentCount() <= 2 * 40);
        for (const auto* sp : {&fine, &rough}) {
            const double tol = (sp == &fine ? 1e-9 : 1e-4) * 2;
            double worst = 0;
            for (const dvec2& q : densePoints(*sp, 400)) worst = std::max(worst, std::fabs(glm::length(q) - 1));
            CHECK(worst <= tol);
            CHECK(worst > tol / 200);  // it uses the budget rather than far more pieces than needed
        }
    }
}

TEST_CASE("parseSvgPath: bad data names the offset", "[svgpath]") {
    CHECK_THAT(messageOf("L1 1"), Contains("offset 0") && Contains("moveto"));
    CHECK_THAT(messageOf("M1 2 L3"), Contains("the end at offset 7"));
    CHECK_THAT(messageOf("M1 2 X3"), Contains("'X' at offset 5"));
    CHECK_THAT(messageOf("M 1,,2"), Contains("',' at offset 4"));
    CHECK_THAT(messageOf("M1 2 A1 1 0 2 1 3 3"), Contains("'2' at offset 12") && Contains("flag"));
    CHECK_THAT(messageOf("M1e400 0"), Contains("offset 1") && Contains("double range"));
    CHECK_THAT(messageOf("M1 2 Z 3"), Contains("'3' at offset 7"));
    CHECK_THAT(messageOf("M1 2 L3 4,"), Contains("the end at offset 10"));
    CHECK_THAT(messageOf("M1 2 L3 \xc3\xa9"), Contains("byte 0xc3 at offset 8"));
    CHECK_THAT(messageOf("M1 2 L3 ."), Contains("'.' at offset 8"));
    CHECK_THAT(messageOf("M1 2 L3 1e"), Contains("'e' at offset 9"));
    SvgPathOptions o;
    o.arcTolerance = 0;
    CHECK_THROWS_WITH(parseSvgPath("M0 0", o), Contains("arcTolerance"));
}

TEST_CASE("fromSvgPath: a Curve with the segments' exact geometry", "[svgpath]") {
    const Curve square = fromSvgPath("M0 0H10V10H0Z");
    CHECK(square.degree() == 1);
    CHECK(square.closed());
    CHECK(square.segments() == 4);
    CHECK(ArcLengthTable(square).length() == Approx(40).epsilon(1e-12));
    CHECK_VEC_NEAR(square.point(2.5), glm::dvec3(5, 10, 0), 1e-15);

    const Curve mixed = fromSvgPath("M0 0L3 0Q6 0 6 3C6 6 3 6 0 6");
    CHECK(mixed.degree() == 3);
    CHECK_VEC_NEAR(mixed.point(0.5), glm::dvec3(1.5, 0, 0), 1e-15);          // the line, still linear
    CHECK_VEC_NEAR(mixed.point(1.5), glm::dvec3(5.25, 0.75, 0), 1e-15);      // quadratic at 1/2
    CHECK_VEC_NEAR(mixed.point(2.5), glm::dvec3(33 / 8.0, 45 / 8.0, 0), 1e-15);  // (P0 + 3 P1 + 3 P2 + P3) / 8

    const Curve circle = fromSvgPath("M-1 0A1 1 0 1 0 1 0A1 1 0 1 0 -1 0Z");
    CHECK(ArcLengthTable(circle).length() == Approx(2 * kPi).epsilon(1e-9));
    CHECK_THROWS_WITH(fromSvgPath("M0 0L1 1M2 2L3 3"), Contains("exactly one subpath"));
    CHECK_VEC_NEAR(fromSvgPath("M0 0L1 1M2 2L3 3", 1).point(0), glm::dvec3(2, 2, 0), 0);
    CHECK_THROWS_WITH(fromSvgPath("M0 0L1 1", 3), Contains("subpath 3"));
    CHECK_THROWS_WITH(fromSvgPath("M0 0"), Contains("exactly one"));
    CHECK_THROWS_WITH(fromSvgPath("M0 0 L"), Contains("fromSvgPath: d has the end at offset 6"));
}

TEST_CASE("easeFromSvgPath: x is time", "[svgpath]") {
    const Ease fromPath = easeFromSvgPath("M0 0C0.42 0 0.58 1 1 1");
    const Ease scaled = easeFromSvgPath("M0 0C42 0 58 100 100 100");
    const Ease css = cubicBezierEase(0.42, 0, 0.58, 1);
    for (int i = 0; i <= 100; ++i) {
        const double t = i / 100.0;
        CHECK(fromPath->at(t) == Approx(css->at(t)).margin(1e-12));
        CHECK(scaled->at(t) == Approx(css->at(t)).margin(1e-12));
        if (i > 0 && i < 100) {
            CHECK(fromPath->velocity(t) == Approx(css->velocity(t)).epsilon(1e-9));
            CHECK(fromPath->acceleration(t) == Approx(css->acceleration(t)).epsilon(1e-6).margin(1e-9));
        }
    }
    const Ease jump = easeFromSvgPath("M0 0L0.5 0V1L1 1");
    CHECK(jump->discontinuities() == std::vector<double>{0.5});
    CHECK(jump->at(0.25) == 0.0);
    CHECK(jump->at(0.75) == 1.0);
    const Ease twoPieces = easeFromSvgPath("M0 0 Q0.25 0.5 0.5 0.5 T1 1");
    CHECK(twoPieces->at(0.5) == Approx(0.5).margin(1e-15));
    CHECK_THROWS_WITH(easeFromSvgPath("M0 0C1 0 -0.5 1 1 1"), Contains("never decrease"));
    CHECK_THROWS_WITH(easeFromSvgPath("M1 0L0 1"), Contains("must increase"));
}

TEST_CASE("svgPathData: printed paths parse back to the same segments", "[svgpath]") {
    const std::string d = "M1 2C3 4 5 6 7 8Q9 10 11 12L13 14ZM0.1 0.2 L0.3 0.4";
    const auto a = parseSvgPath(d);
    const auto b = parseSvgPath(svgPathData(a, 17));
    REQUIRE(a.size() == b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        CHECK(a[i].points == b[i].points);
        CHECK(a[i].degrees == b[i].degrees);
        CHECK(a[i].closed == b[i].closed);
    }
    CHECK(svgPathData(parseSvgPath("M0 0L1 0L0 0Z"), 8) == "M 0 0 L 1 0 Z");
    CHECK_THROWS_WITH(svgPathData(a, 0), Contains("digits"));
}

TEST_CASE("flattenSvgSubpath: chords within the tolerance, lines kept", "[svgpath]") {
    const auto sp = parseSvgPath("M0 0L10 0Q20 0 20 10C20 20 0 20 0 10Z").at(0);
    for (double tol : {1e-1, 1e-3}) {
        const auto poly = flattenSvgSubpath(sp, tol);
        CHECK(poly[0] == dvec2(0, 0));
        CHECK(poly[1] == dvec2(10, 0));  // the line is one step
        CHECK(poly.back() != poly.front());  // closed: the start is not repeated
        // Every dense point of the path lies within tol of the polygon (closed ring).
        double worst = 0;
        for (const dvec2& q : densePoints(sp, 300)) {
            double best = HUGE_VAL;
            for (std::size_t i = 0; i < poly.size(); ++i) {
                const dvec2 a = poly[i], b = poly[(i + 1) % poly.size()];
                const double h = std::clamp(glm::dot(q - a, b - a) / glm::dot(b - a, b - a), 0.0, 1.0);
                best = std::min(best, glm::length(q - (a + h * (b - a))));
            }
            worst = std::max(worst, best);
        }
        CHECK(worst <= tol);
        CHECK(worst > tol / 20);
    }
    CHECK_THROWS_WITH(flattenSvgSubpath(sp, 0), Contains("tolerance"));
}
