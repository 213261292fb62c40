// SPDX-License-Identifier: MIT
// Key-frame shape interpolation (Figs. 76-80, 124). Expected values come from the figures
// (Fig. 124's breakpoint union), from constructions whose answer is known (a ring re-sampled
// from a shifted / reversed start, a regular polygon rotated by whole vertices), from an
// independent brute-force O(M^2) search over every offset on the test's own arc-length
// resampling, and from properties (original vertices kept exactly, inserted vertices on the
// key's edges, symmetry under swapping the inputs, reproduction of the keys at their times,
// reproduction of motion that is linear in time, C1 / C2 joints, pins met exactly).
#include "helpers.hpp"

#include "inbetween/shapes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <tuple>
#include <vector>

using namespace inbetween;
using th::dvec2;
using Catch::Contains;

namespace {

Catch::Matchers::StdString::ContainsMatcher has(const std::string& s) { return Contains(s, Catch::CaseSensitive::No); }

constexpr double kPi = 3.14159265358979323846;

// A wobbly closed curve r(theta) = 1 + 0.3 cos(3 theta) + 0.15 sin(5 theta) sampled at n
// angles starting at theta0 (counter-clockwise, or clockwise when cw).
std::vector<dvec2> blob(int n, double theta0 = 0.0, bool cw = false, dvec2 centre = dvec2(0.0)) {
    std::vector<dvec2> p;
    for (int i = 0; i < n; ++i) {
        const double th = theta0 + (cw ? -1.0 : 1.0) * 2.0 * kPi * i / n;
        const double r = 1.0 + 0.3 * std::cos(3 * th) + 0.15 * std::sin(5 * th);
        p.push_back(centre + r * dvec2(std::cos(th), std::sin(th)));
    }
    return p;
}

KeyShape ring(std::vector<dvec2> p) { return KeyShape{std::move(p), true}; }
KeyShape line(std::vector<dvec2> p) { return KeyShape{std::move(p), false}; }

double distToSegment(dvec2 p, dvec2 a, dvec2 b) {
    const dvec2 ab = b - a;
    const double l2 = glm::dot(ab, ab);
    const double t = l2 > 0 ? std::min(1.0, std::max(0.0, glm::dot(p - a, ab) / l2)) : 0.0;
    return glm::length(p - (a + t * ab));
}
double distToShape(dvec2 p, const KeyShape& s) {
    double d = std::numeric_limits<double>::infinity();
    const std::size_t n = s.points.size();
    for (std::size_t i = 0; i + 1 < n; ++i) d = std::min(d, distToSegment(p, s.points[i], s.points[i + 1]));
    if (s.closed) d = std::min(d, distToSegment(p, s.points[n - 1], s.points[0]));
    return d;
}

// Independent arc-length resampling at M uniform positions (closed: m / M).
std::vector<dvec2> uniformSamples(const KeyShape& s, int M) {
    std::vector<dvec2> p = s.points;
    if (s.closed) p.push_back(p.front());
    std::vector<double> cum{0.0};
    for (std::size_t i = 1; i < p.size(); ++i) cum.push_back(cum.back() + glm::length(p[i] - p[i - 1]));
    std::vector<dvec2> out;
    std::size_t e = 0;
    for (int m = 0; m < M; ++m) {
        const double d = cum.back() * (s.closed ? double(m) / M : double(m) / (M - 1));
        while (e + 2 < p.size() && cum[e + 1] < d) ++e;
        const double h = cum[e + 1] - cum[e];
        const double w = h > 0 ? std::min(1.0, (d - cum[e]) / h) : 0.0;
        out.push_back(p[e] + w * (p[e + 1] - p[e]));
    }
    return out;
}

// Every original vertex of every key appears exactly once, in place, in the shape's own
// cyclic order; every inserted vertex lies on the key's boundary.
void checkKeepsOriginals(const ShapeAssociation& a, const std::vector<KeyShape>& shapes) {
    REQUIRE(a.keys.size() == shapes.size());
    for (std::size_t k = 0; k < shapes.size(); ++k) {
        INFO("key " << k);
        REQUIRE(a.keys[k].size() == a.size());
        REQUIRE(a.original[k].size() == a.size());
        std::vector<int> seen;
        for (std::size_t i = 0; i < a.size(); ++i) {
            const int j = a.original[k][i];
            if (j >= 0) {
                CHECK(a.keys[k][i] == shapes[k].points[std::size_t(j)]);  // exact, not interpolated
                seen.push_back(j);
            } else {
                CHECK(distToShape(a.keys[k][i], shapes[k]) <= 1e-12);
            }
        }
        const int n = int(shapes[k].points.size());
        REQUIRE(int(seen.size()) == n);
        // Consecutive originals step by +1 (or -1 when reversed) mod n: the order is kept.
        const int step = a.alignment[k].reversed ? -1 : 1;
        for (int i = 0; i + 1 < n; ++i) CHECK(((seen[i + 1] - seen[i]) % n + n) % n == (step + n) % n);
    }
}

}  // namespace

TEST_CASE("Fig. 124: open boundaries are associated over the union of normalized arc lengths", "[shapes]") {
    // Fig. 124's normalized distances: 0 .2 .25 .4 .7 (1) and 0 .3 .55 .7 (1), on two lines.
    const std::vector<double> sa{0, 0.2, 0.25, 0.4, 0.7, 1}, sb{0, 0.3, 0.55, 0.7, 1};
    std::vector<dvec2> pa, pb;
    for (double s : sa) pa.emplace_back(4 * s, 0);
    for (double s : sb) pb.emplace_back(2 * s, 3);
    const std::vector<KeyShape> shapes{line(pa), line(pb)};
    const ShapeAssociation a = associateShapes(shapes);
    CHECK_FALSE(a.byIndex);
    const std::vector<double> expected{0, 0.2, 0.25, 0.3, 0.4, 0.55, 0.7, 1};
    REQUIRE(a.size() == expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) {
        CHECK(a.parameter[i] == Approx(expected[i]).margin(1e-12));
        CHECK(a.keys[0][i].x == Approx(4 * expected[i]).margin(1e-12));
        CHECK(a.keys[1][i].x == Approx(2 * expected[i]).margin(1e-12));
        CHECK(a.keys[1][i].y == 3.0);
    }
    // .7 is a vertex of both: one common vertex holding both originals.
    CHECK(a.original[0][6] == 4);
    CHECK(a.original[1][6] == 3);
    CHECK(a.original[1][1] == -1);  // 0.2 inserted into B
    checkKeepsOriginals(a, shapes);
}

TEST_CASE("Closed rings with a fixed start: the union of breakpoints (Fig. 124, closed)", "[shapes]") {
    // A unit square (perimeter 4) with extra vertices; B the same square with others.
    const std::vector<KeyShape> shapes{ring({{0, 0}, {0.8, 0}, {1, 0}, {1, 1}, {0, 1}}),
                                       ring({{0, 0}, {1, 0}, {1, 0.2}, {1, 1}, {0, 1}, {0, 0.5}})};
    AssociationOptions o;
    o.rotate = false;
    o.reverse = false;
    const ShapeAssociation a = associateShapes(shapes, o);
    // Normalized: A 0 .2 .25 .5 .75; B 0 .25 .3 .5 .75 .875 -> union of 8.
    const std::vector<double> expected{0, 0.2, 0.25, 0.3, 0.5, 0.75, 0.875};
    REQUIRE(a.size() == expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) CHECK(a.parameter[i] == Approx(expected[i]).margin(1e-12));
    checkKeepsOriginals(a, shapes);
    CHECK(a.keys[1][1].x == Approx(0.8));  // inserted into B at s = .2
    CHECK(a.keys[0][6].y == Approx(0.5));  // inserted into A at s = .875 (on the left edge)
}

TEST_CASE("Closed rings: the start offset and direction that move the least are found", "[shapes]") {
    const std::vector<dvec2> a = blob(37, 0.0);
    SECTION("shifted start") {
        const std::vector<KeyShape> shapes{ring(a), ring(blob(50, 1.1))};
        const ShapeAssociation r = associateShapes(shapes);
        CHECK_FALSE(r.byIndex);
        CHECK_FALSE(r.alignment[1].reversed);
        // Common vertex 0 is A's vertex 0 at theta = 0: B must be matched near its own
        // theta = 0 point, i.e. within a few degrees of its original vertex at theta = 0.
        const dvec2 matched = r.keys[1][0];
        CHECK(glm::length(matched - a[0]) < 0.03);
        checkKeepsOriginals(r, shapes);
    }
    SECTION("reversed direction") {
        const std::vector<KeyShape> shapes{ring(a), ring(blob(45, -0.7, true))};
        const ShapeAssociation r = associateShapes(shapes);
        CHECK(r.alignment[1].reversed);
        for (std::size_t i = 0; i < r.size(); i += 7) CHECK(glm::length(r.keys[1][i] - r.keys[0][i]) < 0.05);
        checkKeepsOriginals(r, shapes);
    }
    SECTION("the FFT search finds the brute-force minimum over every offset") {
        th::Rng rng(7);
        for (int trial = 0; trial < 4; ++trial) {
            std::vector<dvec2> pa = blob(20 + trial * 9, rng.uniform(0, 6)), pb = th::randomPoints2(13 + trial, 11 + trial, 1.0);
            // pb: a random star-shaped ring (sorted by angle) so it is simple.
            std::sort(pb.begin(), pb.end(), [](dvec2 p, dvec2 q) { return std::atan2(p.y, p.x) < std::atan2(q.y, q.x); });
            const std::vector<KeyShape> shapes{ring(pa), ring(pb)};
            AssociationOptions o;
            o.samples = 64;
            const ShapeAssociation r = associateShapes(shapes, o);
            const auto A = uniformSamples(shapes[0], 64), B = uniformSamples(shapes[1], 64);
            dvec2 ca(0.0), cb(0.0);
            for (int i = 0; i < 64; ++i) { ca += A[i] / 64.0; cb += B[i] / 64.0; }
            double best = std::numeric_limits<double>::infinity();
            for (int dir : {1, -1})
                for (int k = 0; k < 64; ++k) {
                    double c = 0;
                    for (int i = 0; i < 64; ++i) {
                        const int j = ((dir * i + k) % 64 + 64) % 64;
                        const dvec2 d = (A[i] - ca) - (B[j] - cb);
                        c += glm::dot(d, d);
                    }
                    best = std::min(best, c / 64.0);
                }
            INFO("trial " << trial);
            CHECK(r.cost[0] == Approx(best).epsilon(1e-9).margin(1e-12));
            checkKeepsOriginals(r, shapes);
        }
    }
    SECTION("translation does not change the alignment") {
        const std::vector<KeyShape> near{ring(a), ring(blob(50, 1.1))};
        const std::vector<KeyShape> far{ring(a), ring(blob(50, 1.1, false, dvec2(40, -25)))};
        const ShapeAssociation r1 = associateShapes(near), r2 = associateShapes(far);
        CHECK(r2.alignment[1].offset == Approx(r1.alignment[1].offset).margin(1e-9));
        CHECK(r2.cost[0] == Approx(r1.cost[0]).epsilon(1e-6));
    }
}

TEST_CASE("Association is symmetric in its inputs: swapping gives the same pairs swapped", "[shapes]") {
    auto pairsOf = [](const ShapeAssociation& r, bool swapped) {
        std::vector<std::tuple<double, double, double, double>> v;
        for (std::size_t i = 0; i < r.size(); ++i) {
            dvec2 p = r.keys[0][i], q = r.keys[1][i];
            if (swapped) std::swap(p, q);
            v.emplace_back(p.x, p.y, q.x, q.y);
        }
        std::sort(v.begin(), v.end());
        return v;
    };
    const std::vector<std::pair<KeyShape, KeyShape>> cases{
        {ring(blob(37)), ring(blob(50, 1.1))},
        {ring(blob(30)), ring(blob(41, -0.4, true, dvec2(3, 1)))},
        {ring({{0, 0}, {2, 0}, {2, 2}, {0, 2}}), ring(blob(24, 0.3))},  // square vs blob: near ties
        {line({{0, 0}, {1, 0.5}, {3, 0}}), line({{3, 1}, {2, 2}, {1, 1.5}, {0, 2}})},
    };
    for (std::size_t c = 0; c < cases.size(); ++c) {
        INFO("case " << c);
        const auto ab = associateShapes({cases[c].first, cases[c].second});
        const auto ba = associateShapes({cases[c].second, cases[c].first});
        REQUIRE(ab.size() == ba.size());
        const auto p1 = pairsOf(ab, false), p2 = pairsOf(ba, true);
        for (std::size_t i = 0; i < p1.size(); ++i) {
            CHECK(std::get<0>(p1[i]) == Approx(std::get<0>(p2[i])).margin(1e-9));
            CHECK(std::get<1>(p1[i]) == Approx(std::get<1>(p2[i])).margin(1e-9));
            CHECK(std::get<2>(p1[i]) == Approx(std::get<2>(p2[i])).margin(1e-9));
            CHECK(std::get<3>(p1[i]) == Approx(std::get<3>(p2[i])).margin(1e-9));
        }
        CHECK(ab.cost[0] == Approx(ba.cost[0]).epsilon(1e-12));
    }
}

TEST_CASE("Equal vertex counts pair vertices one to one (Fig. 77), with the best cyclic shift", "[shapes]") {
    std::vector<dvec2> hexA, hexB;
    for (int i = 0; i < 6; ++i) {
        hexA.emplace_back(std::cos(2 * kPi * i / 6), std::sin(2 * kPi * i / 6) * 0.6);
        // B: A's vertices shifted by 2 places and moved: vertex 0 of A matches vertex 4 of B.
        const int j = (i + 2) % 6;
        hexB.emplace_back(std::cos(2 * kPi * j / 6) * 1.2 + 5, std::sin(2 * kPi * j / 6) * 0.72 + 1);
    }
    SECTION("closed, shifted") {
        const std::vector<KeyShape> shapes{ring(hexA), ring(hexB)};
        const ShapeAssociation r = associateShapes(shapes);
        CHECK(r.byIndex);
        REQUIRE(r.size() == 6);
        CHECK(r.alignment[1].shift == 4);
        for (int i = 0; i < 6; ++i) CHECK(r.original[1][std::size_t(i)] == (i + 4) % 6);
        checkKeepsOriginals(r, shapes);
    }
    SECTION("closed, reversed") {
        std::vector<dvec2> rev(hexB.rbegin(), hexB.rend());
        const ShapeAssociation r = associateShapes({ring(hexA), ring(rev)});
        CHECK(r.alignment[1].reversed);
        for (int i = 0; i < 6; ++i) CHECK(r.keys[1][std::size_t(i)] == hexB[std::size_t((i + 4) % 6)]);
    }
    SECTION("open, reversed end to end") {
        const ShapeAssociation r = associateShapes({line({{0, 0}, {1, 0}, {2, 0}}), line({{2, 1}, {1, 1}, {0, 1}})});
        CHECK(r.alignment[1].reversed);
        CHECK(r.original[1] == std::vector<int>{2, 1, 0});
        AssociationOptions keep;
        keep.reverse = false;
        CHECK(associateShapes({line({{0, 0}, {1, 0}, {2, 0}}), line({{2, 1}, {1, 1}, {0, 1}})}, keep).original[1] ==
              std::vector<int>{0, 1, 2});
    }
    SECTION("ArcLength mode can be forced") {
        AssociationOptions o;
        o.mode = ShapeAssociationMode::ArcLength;
        const ShapeAssociation r = associateShapes({ring(hexA), ring(hexB)}, o);
        CHECK_FALSE(r.byIndex);
        CHECK(r.size() == 6);  // similar hexagons: every vertex meets one (offset snapped)
    }
}

TEST_CASE("More than two keys share one correspondence", "[shapes]") {
    const std::vector<KeyShape> shapes{ring(blob(20)), ring(blob(31, 2.0)), ring(blob(17, -1.0, true)),
                                       ring({{-1, -1}, {1, -1}, {1, 1}, {-1, 1}})};
    const ShapeAssociation r = associateShapes(shapes);
    REQUIRE(r.keys.size() == 4);
    REQUIRE(r.cost.size() == 3);
    CHECK(r.size() <= 20 + 31 + 17 + 4);
    checkKeepsOriginals(r, shapes);
    // The blobs are one curve: matched points of keys 0-2 are close to each other.
    for (std::size_t i = 0; i < r.size(); ++i) {
        CHECK(glm::length(r.keys[1][i] - r.keys[0][i]) < 0.12);
        CHECK(glm::length(r.keys[2][i] - r.keys[0][i]) < 0.12);
    }
}

TEST_CASE("ShapeInterpolator reproduces the keys and interpolates over time", "[shapes]") {
    SECTION("two keys: every spline is linear") {
        for (ShapeSpline sp : {ShapeSpline::Linear, ShapeSpline::CatmullRom, ShapeSpline::Natural}) {
            ShapeInterpolatorOptions o;
            o.spline = sp;
            const ShapeInterpolator si({ring(blob(20)), ring(blob(33, 0.5, false, dvec2(3, 0)))}, o);
            const auto& k = si.association().keys;
            const auto mid = si.at(0.5), a0 = si.at(0.0), a1 = si.at(1.0);
            for (std::size_t i = 0; i < si.vertexCount(); ++i) {
                CHECK_VEC_NEAR(glm::dvec3(a0[i], 0), glm::dvec3(k[0][i], 0), 1e-15);
                CHECK_VEC_NEAR(glm::dvec3(a1[i], 0), glm::dvec3(k[1][i], 0), 1e-15);
                CHECK_VEC_NEAR(glm::dvec3(mid[i], 0), glm::dvec3(0.5 * (k[0][i] + k[1][i]), 0), 1e-14);
            }
        }
    }
    // Keys moving linearly in time (uneven times): P(t) = base + t v is reproduced by all.
    const std::vector<double> times{0.0, 0.3, 1.1, 1.5, 3.0};
    std::vector<KeyShape> keys;
    const dvec2 v(2.0, -1.0);
    for (double t : times) {
        std::vector<dvec2> p = blob(24);
        for (auto& q : p) q = q * (1.0 + 0.1 * t) + t * v;  // scaling too: still linear in t
        keys.push_back(ring(p));
    }
    for (ShapeSpline sp : {ShapeSpline::Linear, ShapeSpline::CatmullRom, ShapeSpline::Natural}) {
        ShapeInterpolatorOptions o;
        o.spline = sp;
        o.times = times;
        const ShapeInterpolator si(keys, o);
        REQUIRE(si.vertexCount() == 24);
        for (double t : {0.0, 0.1, 0.3, 0.77, 1.3, 2.9, 3.0}) {
            const auto p = si.at(t);
            const auto base = blob(24);
            for (std::size_t i = 0; i < 24; ++i) {
                const dvec2 e = base[i] * (1.0 + 0.1 * t) + t * v;
                CHECK(glm::length(p[i] - e) <= 1e-12);
            }
        }
        for (std::size_t k = 0; k < times.size(); ++k) {
            const auto p = si.at(times[k]);
            for (std::size_t i = 0; i < 24; ++i) CHECK(glm::length(p[i] - keys[k].points[i]) <= 1e-12);
        }
    }
}

TEST_CASE("Spline modes: Catmull-Rom is C1, natural is C2 with zero end curvature", "[shapes]") {
    const std::vector<double> times{0.0, 1.0, 1.5, 3.0};
    std::vector<KeyShape> keys;
    const double ys[] = {0.0, 2.0, -1.0, 0.5};
    for (int k = 0; k < 4; ++k) keys.push_back(line({{0, ys[k]}, {1, ys[k] * 0.5}}));
    auto y = [&](const ShapeInterpolator& si, double t) { return si.at(t)[0].y; };
    const double h = 1e-4;
    for (ShapeSpline sp : {ShapeSpline::CatmullRom, ShapeSpline::Natural}) {
        ShapeInterpolatorOptions o;
        o.spline = sp;
        o.times = times;
        const ShapeInterpolator si(keys, o);
        for (double tk : {1.0, 1.5}) {
            // Second-order one-sided differences from each side of the key.
            const double left = (3 * y(si, tk) - 4 * y(si, tk - h) + y(si, tk - 2 * h)) / (2 * h);
            const double right = (-3 * y(si, tk) + 4 * y(si, tk + h) - y(si, tk + 2 * h)) / (2 * h);
            CHECK(left == Approx(right).margin(1e-6));  // C1
            if (sp == ShapeSpline::CatmullRom) {
                // The tangent is the finite difference (y_{k+1} - y_{k-1}) / (t_{k+1} - t_{k-1}).
                const double expect = tk == 1.0 ? (-1.0 - 0.0) / 1.5 : (0.5 - 2.0) / 2.0;
                CHECK(0.5 * (left + right) == Approx(expect).margin(1e-6));
            } else {
                const double l2 = (y(si, tk) - 2 * y(si, tk - h) + y(si, tk - 2 * h)) / (h * h);
                const double r2 = (y(si, tk + 2 * h) - 2 * y(si, tk + h) + y(si, tk)) / (h * h);
                CHECK(l2 == Approx(r2).margin(2e-3 * (std::fabs(l2) + 1)));  // C2
            }
        }
        if (sp == ShapeSpline::Natural) {
            const double e0 = (y(si, 2 * h) - 2 * y(si, h) + y(si, 0)) / (h * h);
            const double e1 = (y(si, 3.0) - 2 * y(si, 3.0 - h) + y(si, 3.0 - 2 * h)) / (h * h);
            CHECK(std::fabs(e0) < 1e-2);
            CHECK(std::fabs(e1) < 1e-2);
        }
    }
}

TEST_CASE("Moving point constraints (Fig. 80): pinned vertices follow their paths", "[shapes]") {
    const ShapeInterpolator plain({ring(blob(40)), ring(blob(40, 0.2, false, dvec2(2, 0)))});
    ShapeInterpolatorOptions o;
    o.pinRadius = 0.1;
    ShapeInterpolator si({ring(blob(40)), ring(blob(40, 0.2, false, dvec2(2, 0)))}, o);
    MovingPoint p1{5, {0.0, 0.5, 1.0}, {{1, 1}, {2, 3}, {3, 1}}};
    MovingPoint p2{25, {0.2}, {{-1, -2}}};  // one key: held all the time
    si.setPins({p1, p2});
    for (double t : {0.0, 0.1, 0.25, 0.5, 0.8, 1.0}) {
        const auto p = si.at(t), q = plain.at(t);
        // Catmull-Rom through the path keys, here symmetric: x = 1 + 2 t; y(.5) = 3.
        CHECK(p[5].x == Approx(1 + 2 * t).margin(1e-12));
        if (t == 0.5) CHECK(p[5].y == Approx(3.0).margin(1e-12));
        CHECK(glm::length(p[25] - dvec2(-1, -2)) <= 1e-12);
        // Far from both pins (beyond pinRadius in arc length) nothing moves.
        CHECK(glm::length(p[15] - q[15]) == 0.0);
        CHECK(glm::length(p[35] - q[35]) == 0.0);
        // Neighbours move part of the way: continuous fall-off.
        const double d5 = glm::length(p[5] - q[5]), d6 = glm::length(p[6] - q[6]), d8 = glm::length(p[8] - q[8]);
        if (d5 > 1e-6) {
            CHECK(d6 < d5);
            CHECK(d8 < d6);
        }
    }
    si.setPins({});
    CHECK(si.at(0.3)[5] == plain.at(0.3)[5]);
}

TEST_CASE("commonIndex finds the common vertex of an original vertex", "[shapes]") {
    const ShapeInterpolator si({ring(blob(10)), ring(blob(13, 1.0))});
    for (std::size_t j = 0; j < 13; ++j) {
        const std::size_t i = si.commonIndex(1, j);
        CHECK(si.association().original[1][i] == int(j));
    }
    CHECK_THROWS_WITH(si.commonIndex(2, 0), has("shape must be < 2"));
    CHECK_THROWS_WITH(si.commonIndex(1, 13), has("vertex must be a vertex of shapes[1]"));
}

TEST_CASE("Shape interpolation rejects bad input with messages", "[shapes]") {
    const KeyShape a = ring(blob(10)), b = ring(blob(12));
    CHECK_THROWS_AS(associateShapes({a}), InvalidArgument);
    CHECK_THROWS_WITH(associateShapes({a}), has("associateShapes: shapes needs at least 2 key shapes (got 1)"));
    CHECK_THROWS_WITH(associateShapes({a, line(blob(5))}), has("shapes[1] is open but shapes[0] is closed"));
    CHECK_THROWS_WITH(associateShapes({a, ring({{0, 0}, {1, 1}})}), has("shapes[1] needs at least 3 points as a closed shape (got 2)"));
    CHECK_THROWS_WITH(associateShapes({line({{0, 0}}), line({{0, 0}, {1, 1}})}), has("shapes[0] needs at least 2 points as an open shape (got 1)"));
    auto nan = blob(10);
    nan[3].y = std::numeric_limits<double>::quiet_NaN();
    CHECK_THROWS_WITH(associateShapes({a, ring(nan)}), has("shapes[1].points[3] has a NaN or infinite coordinate"));
    CHECK_THROWS_WITH(associateShapes({a, ring({{1, 1}, {1, 1}, {1, 1}})}), has("shapes[1] has zero length"));
    AssociationOptions idx;
    idx.mode = ShapeAssociationMode::Index;
    CHECK_THROWS_WITH(associateShapes({a, b}, idx), has("needs every key to have the same vertex count (shapes[0] has 10, shapes[1] has 12)"));
    AssociationOptions bad;
    bad.samples = 12;
    CHECK_THROWS_WITH(associateShapes({a, b}, bad), has("options.samples must be 0 (automatic) or a power of two"));

    ShapeInterpolatorOptions o;
    o.times = {0.0, 1.0, 2.0};
    CHECK_THROWS_WITH(ShapeInterpolator({a, b}, o), has("shapeInterpolator: options.times needs one time per key (2 keys, got 3)"));
    o.times = {1.0, 1.0};
    CHECK_THROWS_WITH(ShapeInterpolator({a, b}, o), has("options.times must be strictly increasing"));
    o.times = {};
    o.pinRadius = 0.0;
    CHECK_THROWS_WITH(ShapeInterpolator({a, b}, o), has("options.pinRadius must be in (0, 1] (got 0)"));

    ShapeInterpolator si({a, b});
    CHECK_THROWS_WITH(si.at(1.5), has("ShapeInterpolator.at: t must lie in [0, 1] (got 1.5)"));
    CHECK_THROWS_WITH(si.at(std::nan("")), has("t must be finite (got NaN)"));
    CHECK_NOTHROW(si.at(1.0 + 1e-14));
    const std::size_t N = si.vertexCount();
    CHECK_THROWS_WITH(si.setPins({MovingPoint{N, {0.0}, {{0, 0}}}}), has("pins[0].index must be <"));
    CHECK_THROWS_WITH(si.setPins({MovingPoint{1, {0.0}, {{0, 0}}}, MovingPoint{1, {0.0}, {{1, 0}}}}),
                      has("pins[1].index pins the same vertex as pins[0]"));
    CHECK_THROWS_WITH(si.setPins({MovingPoint{1, {}, {}}}), has("pins[0] needs at least 1 path key"));
    CHECK_THROWS_WITH(si.setPins({MovingPoint{1, {0.0, 0.0}, {{0, 0}, {1, 1}}}}), has("pins[0].times must be strictly increasing"));
    CHECK_THROWS_WITH(si.setPins({MovingPoint{1, {0.0}, {{0, std::nan("")}}}}), has("pins[0].positions[0] has a NaN"));
    // A failed setPins leaves the previous pins in place.
    si.setPins({MovingPoint{2, {0.0}, {{7, 7}}}});
    CHECK_THROWS(si.setPins({MovingPoint{N + 3, {0.0}, {{0, 0}}}}));
    CHECK(si.at(0.5)[2] == dvec2(7, 7));
}
