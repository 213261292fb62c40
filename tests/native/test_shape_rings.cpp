// SPDX-License-Identifier: MIT
// Key shapes of several rings (shape_rings.hpp). Expected values: the assignment against a
// brute-force search over every permutation; roles from the fill rules' definitions on
// nested squares; growth from a point p checked in closed form (ring(t) = p + t (E - p) for
// two keys, so its signed area is t^2 area(E)); keys reproduced bit for bit at their times;
// holes staying holes (the in-between's own roles under the same rule); winding signs kept;
// area continuous in t.
#include "helpers.hpp"

#include "inbetween/shape_rings.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

using namespace inbetween;
using th::dvec2;
using Catch::Contains;

namespace {

Catch::Matchers::StdString::ContainsMatcher has(const std::string& s) { return Contains(s, Catch::CaseSensitive::No); }

constexpr double kPi = 3.14159265358979323846;

// Axis-aligned square of side `side` with its lower-left corner at `at`; counter-clockwise
// (positive area, y up) unless cw.
KeyShape square(dvec2 at, double side, bool cw = false) {
    std::vector<dvec2> p = {at, at + dvec2(side, 0), at + dvec2(side, side), at + dvec2(0, side)};
    if (cw) std::reverse(p.begin(), p.end());
    return {p, true};
}

KeyShape circle(dvec2 c, double r, int n, bool cw = false) {
    std::vector<dvec2> p;
    for (int i = 0; i < n; ++i) {
        const double a = (cw ? -2.0 : 2.0) * kPi * i / n;
        p.push_back(c + r * dvec2(std::cos(a), std::sin(a)));
    }
    return {p, true};
}

double area(const glm::dvec2* p, std::size_t n) {
    double twice = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const dvec2 a = p[i], b = p[(i + 1) % n];
        twice += a.x * b.y - a.y * b.x;
    }
    return 0.5 * twice;
}

double area(const std::vector<dvec2>& p) { return area(p.data(), p.size()); }

// The in-between's rings at t.
std::vector<KeyShape> ringsAt(const MultiShapeInterpolator& si, double t) {
    const std::vector<dvec2> all = si.at(t);
    std::vector<KeyShape> out;
    for (std::size_t j = 0; j < si.trackCount(); ++j)
        out.push_back({std::vector<dvec2>(all.begin() + static_cast<std::ptrdiff_t>(si.offsets()[j]),
                                          all.begin() + static_cast<std::ptrdiff_t>(si.offsets()[j + 1])),
                       si.tracks()[j].closed});
    return out;
}

double distToSegment(dvec2 q, dvec2 a, dvec2 b) {
    const dvec2 d = b - a;
    const double u = std::min(1.0, std::max(0.0, glm::dot(q - a, d) / glm::dot(d, d)));
    return glm::length(q - (a + u * d));
}

// Every key's rings come back at its time: original vertices bit for bit, inserted ones on
// the ring's edges, points where the track has no ring.
void checkKeysReproduced(const MultiShapeInterpolator& si, const std::vector<MultiKeyShape>& keys) {
    for (std::size_t k = 0; k < keys.size(); ++k) {
        const std::vector<dvec2> all = si.at(si.times()[k]);
        std::vector<int> seen(keys[k].size(), 0);
        for (std::size_t j = 0; j < si.trackCount(); ++j) {
            const RingTrack& t = si.tracks()[j];
            const dvec2* p = all.data() + si.offsets()[j];
            const std::size_t N = si.offsets()[j + 1] - si.offsets()[j];
            if (t.ring[k] < 0) {
                for (std::size_t i = 0; i < N; ++i) CHECK((p[i].x == t.point[k].x && p[i].y == t.point[k].y));
                continue;
            }
            ++seen[static_cast<std::size_t>(t.ring[k])];
            const KeyShape& ring = keys[k][static_cast<std::size_t>(t.ring[k])];
            const std::vector<int>& orig = t.association.original[k];
            std::vector<int> hits(ring.points.size(), 0);
            for (std::size_t i = 0; i < N; ++i) {
                if (orig[i] >= 0) {
                    ++hits[static_cast<std::size_t>(orig[i])];
                    const dvec2 q = ring.points[static_cast<std::size_t>(orig[i])];
                    CHECK((p[i].x == q.x && p[i].y == q.y));
                } else {
                    double d = HUGE_VAL;
                    const std::size_t n = ring.points.size(), edges = ring.closed ? n : n - 1;
                    for (std::size_t e = 0; e < edges; ++e)
                        d = std::min(d, distToSegment(p[i], ring.points[e], ring.points[(e + 1) % n]));
                    CHECK(d <= 1e-12);
                }
            }
            for (int h : hits) CHECK(h == 1);  // every original vertex exactly once
        }
        for (int s : seen) CHECK(s == 1);      // every ring on exactly one track
    }
}

}  // namespace

TEST_CASE("assignRows: the least total cost, as a search over every permutation finds it", "[shape_rings]") {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(0.0, 10.0);
    for (int trial = 0; trial < 40; ++trial) {
        const std::size_t n = 1 + trial % 5, m = n + trial % 3;
        std::vector<double> c(n * m);
        for (double& x : c) x = u(rng);
        const std::vector<int> col = assignRows(c, n, m);
        std::vector<int> used(m, 0);
        double got = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            REQUIRE(col[i] >= 0);
            REQUIRE(col[i] < static_cast<int>(m));
            ++used[static_cast<std::size_t>(col[i])];
            got += c[i * m + static_cast<std::size_t>(col[i])];
        }
        for (int x : used) CHECK(x <= 1);
        // Brute force: every ordering of the m columns, its first n taken by rows 0..n-1.
        std::vector<std::size_t> perm(m);
        std::iota(perm.begin(), perm.end(), std::size_t{0});
        double best = HUGE_VAL;
        do {
            double s = 0.0;
            for (std::size_t i = 0; i < n; ++i) s += c[i * m + perm[i]];
            best = std::min(best, s);
        } while (std::next_permutation(perm.begin(), perm.end()));
        CHECK(got == Approx(best).epsilon(1e-12));
    }
    CHECK_THROWS_WITH(assignRows({1, 2}, 2, 1), has("assignRows: n must be <= m"));
    CHECK_THROWS_WITH(assignRows({1, NAN}, 1, 2), has("assignRows: cost[1] must be finite"));
    CHECK_THROWS_WITH(assignRows({1, 2, 3}, 1, 2), has("cost must hold n * m = 2 values"));
}

TEST_CASE("ringRoles: holes by the fill rule's own definition", "[shape_rings]") {
    const KeyShape outer = square({0, 0}, 10), holeCw = square({2, 2}, 6, true), islandCcw = square({4, 4}, 2);
    using R = RingRole;
    CHECK(ringRoles({outer, holeCw}, FillRule::NonZero) == std::vector<R>{R::Outer, R::Hole});
    // Same winding inside: winding 2 inside it, still filled: not a hole under NonZero...
    CHECK(ringRoles({outer, square({2, 2}, 6)}, FillRule::NonZero) == std::vector<R>{R::Outer, R::Outer});
    // ...but a hole under EvenOdd (inside one other ring).
    CHECK(ringRoles({outer, square({2, 2}, 6)}, FillRule::EvenOdd) == std::vector<R>{R::Outer, R::Hole});
    // An island in a hole is filled again (winding 1 - 1 + 1; depth 2).
    CHECK(ringRoles({islandCcw, outer, holeCw}, FillRule::NonZero) == std::vector<R>{R::Outer, R::Outer, R::Hole});
    CHECK(ringRoles({islandCcw, outer, holeCw}, FillRule::EvenOdd) == std::vector<R>{R::Outer, R::Outer, R::Hole});
    // Clockwise outline with a counter-clockwise hole: the signs, not their values, matter.
    CHECK(ringRoles({square({0, 0}, 10, true), square({2, 2}, 6)}, FillRule::NonZero) == std::vector<R>{R::Outer, R::Hole});
    CHECK(ringRoles({outer, KeyShape{{{1, 1}, {3, 3}}, false}}, FillRule::NonZero) == std::vector<R>{R::Outer, R::Open});
    CHECK_THROWS_WITH(ringRoles({}, FillRule::NonZero), has("ringRoles: shape needs at least 1 ring"));
    CHECK_THROWS_WITH(ringRoles({outer, KeyShape{{{1, 1}, {3, 3}}, true}}, FillRule::NonZero),
                      has("ringRoles: shape[1] needs at least 3 points"));
}

TEST_CASE("MultiShapeInterpolator: equal counts paired by position and by size", "[shape_rings]") {
    SECTION("position: rings listed in the other order still pair with their neighbours") {
        const MultiKeyShape a = {square({0, 0}, 1), square({10, 0}, 3)};
        const MultiKeyShape b = {square({10.5, 0.5}, 3), square({0.2, 0.1}, 1)};
        const MultiShapeInterpolator si({a, b});
        REQUIRE(si.trackCount() == 2);
        CHECK(si.tracks()[0].ring == std::vector<int>{0, 1});
        CHECK(si.tracks()[1].ring == std::vector<int>{1, 0});
        checkKeysReproduced(si, {a, b});
    }
    SECTION("size: concentric rings pair small with small") {
        const MultiKeyShape a = {circle({0, 0}, 1, 24), circle({0, 0}, 3, 24)};
        const MultiKeyShape b = {circle({0.1, 0}, 3.2, 30), circle({0, 0.1}, 1.1, 17)};
        const MultiShapeInterpolator si({a, b});
        REQUIRE(si.trackCount() == 2);
        CHECK(si.tracks()[0].ring == std::vector<int>{0, 1});
        CHECK(si.tracks()[1].ring == std::vector<int>{1, 0});
        checkKeysReproduced(si, {a, b});
        // Concentric same-winding rings: both outer under NonZero (the inner adds to the fill).
        CHECK(si.tracks()[0].role == RingRole::Outer);
    }
}

TEST_CASE("MultiShapeInterpolator: coordinates near the limit pair as at unit scale", "[shape_rings]") {
    for (double scale : {1e-140, 1.0, 1e148}) {
        const MultiKeyShape a = {square(scale * dvec2(0, 0), scale), square(scale * dvec2(10, 0), 3 * scale)};
        const MultiKeyShape b = {square(scale * dvec2(10.5, 0.5), 3 * scale), square(scale * dvec2(0.2, 0.1), scale)};
        const MultiShapeInterpolator si({a, b});
        CHECK(si.tracks()[0].ring == std::vector<int>{0, 1});
        CHECK(si.tracks()[1].ring == std::vector<int>{1, 0});
        for (const dvec2& q : si.at(0.5)) CHECK((std::isfinite(q.x) && std::isfinite(q.y)));
    }
}

TEST_CASE("MultiShapeInterpolator: a ring without a partner grows from a point, area t^2 area(E)", "[shape_rings]") {
    const MultiKeyShape a = {square({0, 0}, 4)};
    const KeyShape extra = square({6, 1}, 2);  // centre (7, 2): outside a's square
    const MultiKeyShape b = {square({0, 0}, 4), extra};
    const MultiShapeInterpolator si({a, b}, MultiShapeOptions{{}, ShapeSpline::Linear, FillRule::NonZero, {}});
    REQUIRE(si.trackCount() == 2);
    const RingTrack& grown = si.tracks()[1];
    CHECK(grown.ring == std::vector<int>{-1, 1});
    // Partner: a's square (the only outer ring); the extra ring's outline centre (7, 2) is
    // outside it, so p is the square's nearest outline point, (4, 2).
    CHECK(grown.point[0].x == Approx(4.0).margin(1e-15));
    CHECK(grown.point[0].y == Approx(2.0).margin(1e-15));
    checkKeysReproduced(si, {a, b});
    const double full = area(extra.points);
    for (double t : {0.0, 0.1, 0.37, 0.5, 0.9, 1.0}) {
        const auto rings = ringsAt(si, t);
        CHECK(area(rings[1].points) == Approx(t * t * full).margin(1e-12));
        CHECK(area(rings[0].points) == Approx(16.0).epsilon(1e-12));  // the square stays itself
    }
    // The same pair the other way round: the extra ring shrinks to the point.
    const MultiShapeInterpolator back({b, a});
    CHECK(back.tracks()[1].ring == std::vector<int>{1, -1});
    CHECK(back.tracks()[1].point[1].x == Approx(4.0).margin(1e-15));
}

TEST_CASE("MultiShapeInterpolator: holes stay holes and keep their winding", "[shape_rings]") {
    // An O (outline + clockwise hole) to a filled disc, and to a square with a square hole.
    const MultiKeyShape o = {circle({0, 0}, 10, 40), circle({1, 0}, 5, 33, true)};
    const MultiKeyShape disc = {circle({0, 0}, 9, 50)};
    const MultiKeyShape framed = {square({-8, -8}, 16), square({-3, -3}, 6, true)};
    for (FillRule rule : {FillRule::NonZero, FillRule::EvenOdd}) {
        MultiShapeOptions opts;
        opts.fillRule = rule;
        const MultiShapeInterpolator si({o, disc, framed}, opts);
        REQUIRE(si.trackCount() == 2);
        const RingTrack& hole = si.tracks()[1];
        CHECK(hole.role == RingRole::Hole);
        CHECK(hole.parent == 0);
        CHECK(hole.ring == std::vector<int>{1, -1, 1});
        // Key 1 has no hole: the hole closes to the hole's outline centre (inside the disc).
        CHECK(glm::length(hole.point[1] - dvec2(1, 0)) < 1e-12);
        checkKeysReproduced(si, {o, disc, framed});
        for (int s = 0; s <= 200; ++s) {
            const double t = s / 200.0;
            const auto rings = ringsAt(si, t);
            CHECK(area(rings[0].points) > 0.0);                      // outline: counter-clockwise
            if (std::fabs(t - 0.5) > 1e-12) {                        // (a point at key 1's time)
                CHECK(area(rings[1].points) < 0.0);                  // hole: clockwise throughout
                CHECK(ringRoles(rings, rule) == std::vector<RingRole>{RingRole::Outer, RingRole::Hole});
            }
        }
    }
}

TEST_CASE("MultiShapeInterpolator: area continuous in t, winding signs kept", "[shape_rings]") {
    const MultiKeyShape a = {circle({0, 0}, 2, 20), circle({8, 0}, 1, 9), square({0, 6}, 2, true)};
    const MultiKeyShape b = {circle({1, 0}, 2.5, 31), square({7, 6}, 1.5, true)};
    const MultiKeyShape c = {circle({0, 1}, 2, 12), circle({9, 1}, 1.5, 16), circle({4, 7}, 1, 11, true),
                             circle({12, 7}, 0.5, 8)};
    MultiShapeOptions opts;
    opts.spline = ShapeSpline::Natural;
    const MultiShapeInterpolator si({a, b, c}, opts);
    checkKeysReproduced(si, {a, b, c});
    CHECK(si.trackCount() == 4);
    // Signed area of each track sampled densely: no jumps (each is a polynomial in t of degree
    // <= 6 per key interval: successive samples differ by O(dt)); signs kept where every key
    // of the track has a ring with one sign.
    const int S = 2000;
    std::vector<double> prev;
    double biggest = 0.0, jump = 0.0;
    for (int s = 0; s <= S; ++s) {
        const auto rings = ringsAt(si, static_cast<double>(s) / S);
        std::vector<double> now;
        for (const KeyShape& r : rings) now.push_back(area(r.points));
        for (std::size_t j = 0; j < now.size(); ++j) {
            biggest = std::max(biggest, std::fabs(now[j]));
            if (!prev.empty()) jump = std::max(jump, std::fabs(now[j] - prev[j]));
        }
        prev = now;
    }
    CHECK(jump < 0.01 * biggest);
    for (std::size_t j = 0; j < si.trackCount(); ++j) {
        const RingTrack& t = si.tracks()[j];
        for (std::size_t k = 0; k < 3; ++k) CHECK_FALSE(t.association.alignment[k].reversed);
    }
}

TEST_CASE("MultiShapeInterpolator: open polylines pair with open polylines", "[shape_rings]") {
    const KeyShape strokeA{{{0, 0}, {2, 1}, {4, 0}}, false};
    const KeyShape strokeB{{{0, 5}, {1, 6}, {3, 5}, {4, 6}}, false};
    const MultiKeyShape a = {square({10, 10}, 3), strokeA};
    const MultiKeyShape b = {strokeB, square({10, 11}, 3)};
    const MultiKeyShape c = {square({10, 10}, 3)};
    const MultiShapeInterpolator si({a, b, c});
    REQUIRE(si.trackCount() == 2);
    CHECK(si.tracks()[0].role == RingRole::Outer);
    CHECK(si.tracks()[1].role == RingRole::Open);
    CHECK_FALSE(si.tracks()[1].closed);
    CHECK(si.tracks()[1].ring == std::vector<int>{1, 0, -1});
    // Key 2 has no open polyline: the stroke shrinks to the square's outline point nearest the
    // stroke's outline centre in key 1 (outside the square).
    const dvec2 p = si.tracks()[1].point[2];
    CHECK(((p.x == Approx(10.0) && p.y >= 10.0 && p.y <= 13.0) || (p.y == Approx(10.0) && p.x >= 10.0)));
    checkKeysReproduced(si, {a, b, c});
}

TEST_CASE("MultiShapeInterpolator: index association and the checks", "[shape_rings]") {
    const MultiKeyShape a = {square({0, 0}, 1), square({5, 0}, 1)};
    const MultiKeyShape b = {square({0, 1}, 1), square({5, 1}, 2)};
    MultiShapeOptions idx;
    idx.association.mode = ShapeAssociationMode::Index;
    const MultiShapeInterpolator si({a, b}, idx);
    CHECK(si.vertexCount() == 8);
    CHECK(si.tracks()[0].association.byIndex);
    const std::string fn = "MultiShapeInterpolator: ";
    CHECK_THROWS_WITH(MultiShapeInterpolator({a}), has(fn + "shapes needs at least 2 key shapes (got 1)"));
    CHECK_THROWS_WITH(MultiShapeInterpolator({a, {}}), has(fn + "shapes[1] needs at least 1 ring"));
    CHECK_THROWS_WITH(MultiShapeInterpolator({a, {KeyShape{{{0, 0}, {1, 1}}, true}}}),
                      has(fn + "shapes[1][0] needs at least 3 points as a closed ring"));
    CHECK_THROWS_WITH(MultiShapeInterpolator({a, {KeyShape{{{0, 0}, {0, 0}}, false}}}),
                      has(fn + "shapes[1][0] has zero length"));
    CHECK_THROWS_WITH(MultiShapeInterpolator({a, {KeyShape{{{0, 0}, {NAN, 1}}, false}}}),
                      has(fn + "shapes[1][0].points[1] must have finite coordinates within +-1e150"));
    CHECK_THROWS_WITH(MultiShapeInterpolator({a, MultiKeyShape(257, square({0, 0}, 1))}),
                      has(fn + "shapes[1] has 257 rings; at most 256"));
    CHECK_THROWS_WITH(MultiShapeInterpolator({a, {square({0, 0}, 1), circle({5, 0}, 1, 7)}}, idx),
                      has(fn + "the Index association needs paired rings to have the same vertex count"));
    MultiShapeOptions times;
    times.times = {0, 0};
    CHECK_THROWS_WITH(MultiShapeInterpolator({a, b}, times), has(fn + "options.times must be strictly increasing"));
    MultiShapeOptions rule;
    rule.fillRule = static_cast<FillRule>(7);
    CHECK_THROWS_WITH(MultiShapeInterpolator({a, b}, rule), has(fn + "options.fillRule is not a known fill rule"));
    CHECK_THROWS_WITH(si.at(1.5), has("MultiShapeInterpolator.at: t must lie in [0, 1]"));
    CHECK_THROWS_WITH(si.at(NAN), has("MultiShapeInterpolator.at: t must be finite"));
}
