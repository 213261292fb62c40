// SPDX-License-Identifier: MIT
// Image morphing: feature lines (Figs. 110-113, EQ 73), two-pass mesh warping (Figs.
// 104-108), cross-dissolve, sequences (Fig. 109). Expected values come from closed forms:
// a "coordinate image" whose red and green channels are x and y (bilinear sampling and box
// averaging reproduce a linear ramp exactly, so a warped pixel's colour tells where it was
// sampled, to compare with the analytic map: translation, rotation, scaling); hand-computed
// bilinear taps and Fig. 107 pixel coverages; an independent double-precision
// Beier-Neely in this file; and properties (identity, t = 0 / 1 reproduce the inputs).
#include "helpers.hpp"

#include "inbetween/errors.hpp"
#include "inbetween/morph.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

using namespace inbetween;
using th::has;
using glm::dvec2;

namespace {

Image makeImage(int w, int h, const std::function<int(int, int, int)>& f) {
    Image im{w, h, std::vector<std::uint8_t>(4u * w * h)};
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 4; ++c) im.data[4u * (y * w + x) + c] = static_cast<std::uint8_t>(f(x, y, c));
    return im;
}

// R = x, G = y, B = a pattern, A = 255.
Image coordImage(int w, int h) {
    return makeImage(w, h, [](int x, int y, int c) { return c == 0 ? x : c == 1 ? y : c == 2 ? (x * 7 + y * 13) % 256 : 255; });
}

Image noiseImage(int w, int h, unsigned seed) {
    unsigned s = seed;
    return makeImage(w, h, [&](int, int, int c) {
        s = s * 1664525u + 1013904223u;
        return c == 3 ? 255 : static_cast<int>((s >> 24) & 255);
    });
}

// How many bytes differ (so a failure prints a count, not two images).
std::size_t differing(const Image& a, const Image& b) {
    if (a.data.size() != b.data.size()) return std::max(a.data.size(), b.data.size());
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.data.size(); ++i) n += a.data[i] != b.data[i];
    return n;
}

// The largest difference of two bytes.
int maxDiff(const Image& a, const Image& b) {
    int m = a.data.size() == b.data.size() ? 0 : 256;
    for (std::size_t i = 0; m < 256 && i < a.data.size(); ++i) m = std::max(m, std::abs(a.data[i] - b.data[i]));
    return m;
}

int px(const Image& im, int x, int y, int c) { return im.data[4u * (y * im.width + x) + c]; }

LinePair pair(dvec2 a1, dvec2 a2, dvec2 b1, dvec2 b2) { return {a1, a2, b1, b2}; }

dvec2 rotate(dvec2 p, dvec2 c, double th) {
    const dvec2 d = p - c;
    return c + dvec2(std::cos(th) * d.x - std::sin(th) * d.y, std::sin(th) * d.x + std::cos(th) * d.y);
}

// Independent Beier-Neely (double precision, written from the paper's formulas): the source
// point for destination pixel P given destination lines (p1, p2) and source lines (q1, q2).
dvec2 beierNeely(dvec2 P, const std::vector<Segment>& dst, const std::vector<Segment>& src, double a, double b,
                 double p, bool relative) {
    dvec2 sum(0.0);
    double wsum = 0.0;
    for (std::size_t k = 0; k < dst.size(); ++k) {
        const dvec2 V = dst[k].p2 - dst[k].p1, X = P - dst[k].p1;
        const double L = std::hypot(V.x, V.y);
        const double u = (X.x * V.x + X.y * V.y) / (L * L);   // along
        const double perp = (X.x * V.y - X.y * V.x) / L;      // signed distance, S side
        const dvec2 T = src[k].p2 - src[k].p1;
        const double LT = std::hypot(T.x, T.y);
        const dvec2 S(T.y, -T.x);
        const dvec2 Q = relative ? src[k].p1 + u * T + (perp / L) * S : src[k].p1 + u * T + (perp / LT) * S;
        double dist;
        if (u < 0) dist = std::hypot(X.x, X.y);
        else if (u > 1) dist = std::hypot(P.x - dst[k].p2.x, P.y - dst[k].p2.y);
        else dist = std::fabs(perp);
        const double w = std::pow(std::pow(L, p) / (a + dist), b);
        sum += w * Q;
        wsum += w;
    }
    return sum / wsum;
}

}  // namespace

TEST_CASE("crossDissolve: exact arithmetic, rounded half up", "[morph]") {
    const Image a = makeImage(3, 2, [](int x, int y, int c) { return c == 3 ? 255 : 10 + 40 * x + y; });
    const Image b = makeImage(3, 2, [](int x, int, int c) { return c == 3 ? 255 : 210 - 20 * x; });
    const Image q = crossDissolve(a, b, 0.25);
    // 0.75 * 10 + 0.25 * 210 = 60; 0.75 * 50 + 0.25 * 190 = 85; 0.75 * 91 + 0.25 * 170 = 110.75 -> 111.
    CHECK(px(q, 0, 0, 0) == 60);
    CHECK(px(q, 1, 0, 1) == 85);
    CHECK(px(q, 2, 1, 2) == 111);
    CHECK(px(q, 2, 1, 3) == 255);
    const Image black = makeImage(1, 1, [](int, int, int) { return 0; });
    const Image white = makeImage(1, 1, [](int, int, int) { return 255; });
    CHECK(px(crossDissolve(black, white, 0.5), 0, 0, 0) == 128);  // 127.5 rounds up
    CHECK(px(crossDissolve(black, white, 0.0), 0, 0, 0) == 0);
    CHECK(px(crossDissolve(black, white, 1.0), 0, 0, 0) == 255);
    CHECK(px(crossDissolve(black, white, 0.2), 0, 0, 0) == 51);
    CHECK(px(crossDissolve(black, white, 2.0), 0, 0, 0) == 255);  // extrapolation saturates
}

TEST_CASE("sampleBilinear: hand-computed taps, clamped to the image", "[morph]") {
    // 2 x 2 red values 10 20 / 30 60.
    const Image im = makeImage(2, 2, [](int x, int y, int c) {
        const int v[2][2] = {{10, 20}, {30, 60}};
        return c == 0 ? v[y][x] : 0;
    });
    CHECK(sampleBilinear(im, 0, 0).x == Approx(10));
    CHECK(sampleBilinear(im, 1, 1).x == Approx(60));
    // (0.25, 0.5): top 12.5, bottom 37.5, half way 25.
    CHECK(sampleBilinear(im, 0.25, 0.5).x == Approx(25));
    // (0.75, 0.25): top 17.5, bottom 52.5 -> 17.5 + 0.25 * 35 = 26.25.
    CHECK(sampleBilinear(im, 0.75, 0.25).x == Approx(26.25));
    // Clamped: outside is the nearest edge.
    CHECK(sampleBilinear(im, -5, 0.5).x == Approx(20));
    CHECK(sampleBilinear(im, 9, 9).x == Approx(60));
    CHECK(sampleBilinear(im, 0.5, -3).x == Approx(15));
    const Image one = makeImage(1, 1, [](int, int, int c) { return 7 * (c + 1); });
    CHECK(sampleBilinear(one, 0.3, 4.0).w == Approx(28));
    CHECK_THROWS_WITH(sampleBilinear(im, NAN, 0), has("sampleBilinear: x must be finite"));
}

TEST_CASE("featureMorph: identity lines give the identity image", "[morph]") {
    const Image a = noiseImage(37, 29, 7);
    std::vector<LinePair> lines = {pair({3, 4}, {30, 6}, {3, 4}, {30, 6}), pair({10, 25}, {12, 8}, {10, 25}, {12, 8})};
    for (LineMode mode : {LineMode::Absolute, LineMode::Relative}) {
        FeatureMorphOptions o;
        o.mode = mode;
        FeatureMorph m(a, a, lines, o);
        for (double t : {0.0, 0.37, 1.0}) {
            CHECK(differing(m.frame(t), a) == 0);
            CHECK(differing(m.warpA(t), a) == 0);
        }
    }
}

TEST_CASE("featureMorph: t = 0 and t = 1 give the inputs", "[morph]") {
    const Image a = noiseImage(40, 30, 1), b = noiseImage(40, 30, 2);
    std::vector<LinePair> lines = {pair({5, 5}, {30, 8}, {8, 12}, {35, 20}), pair({20, 25}, {22, 10}, {15, 28}, {25, 5})};
    for (auto interp : {LineInterpolation::Endpoints, LineInterpolation::CenterAngleLength}) {
        FeatureMorphOptions o;
        o.interpolation = interp;
        FeatureMorph m(a, b, lines, o);
        CHECK(differing(m.frame(0.0), a) == 0);
        CHECK(differing(m.frame(1.0), b) == 0);
        CHECK(differing(m.warpB(1.0), b) == 0);
        CHECK(differing(m.warpA(0.0), a) == 0);
        CHECK(differing(m.frame(0.5), a) > 0);
    }
}

TEST_CASE("featureMorph: one line pair translated translates the image", "[morph]") {
    const Image a = coordImage(64, 48);
    const dvec2 d(7, -4);
    FeatureMorph m(a, a, {pair({10, 20}, {40, 26}, dvec2(10, 20) + d, dvec2(40, 26) + d)});
    const Image w = m.warpA(1.0);  // A moved onto B's line: w(P) = A(P - d)
    int checked = 0;
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 64; ++x) {
            const int sx = x - 7, sy = y + 4;
            if (sx < 0 || sy >= 48) continue;  // away from the borders
            for (int c = 0; c < 4; ++c) REQUIRE(px(w, x, y, c) == px(a, sx, sy, c));
            ++checked;
        }
    CHECK(checked > 2000);
    // Half way: half the translation.
    const Image h = m.warpA(0.5);
    CHECK(px(h, 30, 20, 0) == Approx(30 - 3.5).margin(0.5));
    CHECK(px(h, 30, 20, 1) == Approx(20 + 2).margin(0.5));
}

TEST_CASE("featureMorph: a rotated line pair rotates the image", "[morph]") {
    const Image a = coordImage(64, 64);
    const dvec2 c(32, 32);
    const double th = 30.0 * 3.14159265358979323846 / 180.0;
    const dvec2 a1(18, 30), a2(46, 36);
    for (LineMode mode : {LineMode::Absolute, LineMode::Relative}) {
        FeatureMorphOptions o;
        o.mode = mode;
        FeatureMorph m(a, a, {pair(a1, a2, rotate(a1, c, th), rotate(a2, c, th))}, o);
        const Image w = m.warpA(1.0);
        int checked = 0;
        for (int y = 0; y < 64; ++y)
            for (int x = 0; x < 64; ++x) {
                const dvec2 s = rotate(dvec2(x, y), c, -th);  // where pixel (x, y) comes from
                if (s.x < 0 || s.y < 0 || s.x > 63 || s.y > 63) continue;
                REQUIRE(std::fabs(px(w, x, y, 0) - s.x) <= 0.51);
                REQUIRE(std::fabs(px(w, x, y, 1) - s.y) <= 0.51);
                ++checked;
            }
        CHECK(checked > 2500);
    }
    // A scaled line: Relative scales the distance from the line, Absolute keeps it.
    const dvec2 b1(22, 32), b2(42, 32), q1(12, 32), q2(52, 32);  // twice as long in the source
    for (LineMode mode : {LineMode::Absolute, LineMode::Relative}) {
        FeatureMorphOptions o;
        o.mode = mode;
        FeatureMorph m(a, a, {pair(q1, q2, b1, b2)}, o);
        const Image w = m.warpA(1.0);
        // Pixel (32, 40): 8 below the line's middle. Source: middle (32, 32) plus 8 (Absolute)
        // or 16 (Relative) below.
        CHECK(px(w, 32, 40, 0) == 32);
        CHECK(px(w, 32, 40, 1) == (mode == LineMode::Absolute ? 40 : 48));
    }
}

TEST_CASE("featureMorph: several lines match an independent Beier-Neely (EQ 73)", "[morph]") {
    const Image a = coordImage(80, 60);
    const std::vector<LinePair> lines = {pair({10, 10}, {60, 14}, {14, 16}, {64, 8}), pair({20, 50}, {30, 20}, {18, 52}, {34, 24}),
                                         pair({70, 30}, {72, 55}, {66, 28}, {74, 50})};
    struct Case { double a, b, p; LineMode mode; };
    for (const Case& k : {Case{1, 2, 0.5, LineMode::Absolute}, Case{0.5, 1.3, 0.0, LineMode::Relative},
                          Case{4, 1, 1, LineMode::Absolute}, Case{2, 0.0, 0.5, LineMode::Absolute}}) {
        FeatureMorphOptions o;
        o.a = k.a;
        o.b = k.b;
        o.p = k.p;
        o.mode = k.mode;
        FeatureMorph m(a, a, lines, o);
        const double t = 0.6;
        const Image w = m.warpA(t);
        std::vector<Segment> mid, src;
        for (const LinePair& l : lines) {
            mid.push_back({l.a1 + (l.b1 - l.a1) * t, l.a2 + (l.b2 - l.a2) * t});
            src.push_back({l.a1, l.a2});
        }
        for (int y = 0; y < 60; y += 3)
            for (int x = 0; x < 80; x += 3) {
                dvec2 s = beierNeely(dvec2(x, y), mid, src, k.a, k.b, k.p, k.mode == LineMode::Relative);
                s.x = std::min(std::max(s.x, 0.0), 79.0);
                s.y = std::min(std::max(s.y, 0.0), 59.0);
                INFO("a " << k.a << " b " << k.b << " pixel " << x << ", " << y);
                REQUIRE(std::fabs(px(w, x, y, 0) - s.x) <= 0.52);
                REQUIRE(std::fabs(px(w, x, y, 1) - s.y) <= 0.52);
            }
    }
}

// A smooth image: every channel changes by at most 12 per pixel.
Image smoothImage(int w, int h, double phase) {
    return makeImage(w, h, [&](int x, int y, int c) {
        if (c == 3) return 255;
        const double v = 128 + 100 * std::sin(x / 9.0 + phase + c) * std::cos(y / 13.0 - phase * c);
        return static_cast<int>(std::lround(v));
    });
}

// Bilinear tap in double, clamped to the pixel centres (the method's sampling).
double tapDouble(const Image& im, dvec2 q, int c) {
    const double x = std::min(std::max(q.x, 0.0), im.width - 1.0), y = std::min(std::max(q.y, 0.0), im.height - 1.0);
    const int x0 = std::min(static_cast<int>(x), im.width - 2), y0 = std::min(static_cast<int>(y), im.height - 2);
    const double fx = x - x0, fy = y - y0;
    const double top = px(im, x0, y0, c) + fx * (px(im, x0 + 1, y0, c) - px(im, x0, y0, c));
    const double bot = px(im, x0, y0 + 1, c) + fx * (px(im, x0 + 1, y0 + 1, c) - px(im, x0, y0 + 1, c));
    return top + fy * (bot - top);
}

TEST_CASE("featureMorph: frames match a double-precision per-pixel Beier-Neely within one byte", "[morph]") {
    // The kernel's fast forms (each line's terms affine along a row, the segment distance by
    // Pythagoras, base^b by squaring for integer and half-integer b) against the formulas as
    // the method states them (beierNeely above, pow, bilinear taps, in double). The images
    // change by at most 12 per pixel and the kernel's source points (float) are within ~1e-3
    // pixel of the double ones, so a channel differs by far less than 0.5 before rounding: a
    // byte may differ by 1 where the exact value lies next to a rounding boundary, never by 2,
    // and only for a small share of the bytes.
    const int W = 97, H = 71;
    const Image a = smoothImage(W, H, 0.3), b = smoothImage(W, H, 1.9);
    // Lines whose pixels lie beside, before and after them; one crossing the image.
    const std::vector<LinePair> lines = {pair({10, 10}, {60, 14}, {14, 16}, {64, 8}), pair({20, 50}, {30, 20}, {18, 52}, {34, 24}),
                                         pair({70, 30}, {72, 55}, {66, 28}, {74, 50}), pair({90, 5}, {5, 66}, {88, 9}, {9, 60})};
    struct Case { double a, b, p; LineMode mode; };
    for (const Case& k : {Case{1, 2, 0.5, LineMode::Absolute}, Case{0.5, 1.5, 0.0, LineMode::Relative},
                          Case{2, 3, 1, LineMode::Absolute}, Case{1, 0.5, 0.5, LineMode::Absolute},
                          Case{4, 1, 0.25, LineMode::Relative}, Case{1, 1.3, 0.5, LineMode::Absolute},
                          Case{3, 0.0, 0.5, LineMode::Absolute}, Case{1, 4, 2, LineMode::Absolute}}) {
        FeatureMorphOptions o;
        o.a = k.a;
        o.b = k.b;
        o.p = k.p;
        o.mode = k.mode;
        for (bool simd : {true, false}) {
            o.simd = simd;
            FeatureMorph m(a, b, lines, o);
            const double t = 0.4;
            const Image f = m.frame(t);
            std::vector<Segment> mid = m.linesAt(t), sa, sb;
            for (const LinePair& l : lines) {
                sa.push_back({l.a1, l.a2});
                sb.push_back({l.b1, l.b2});
            }
            int worst = 0;
            std::size_t off = 0;
            for (int y = 0; y < H; ++y)
                for (int x = 0; x < W; ++x) {
                    const dvec2 qa = beierNeely(dvec2(x, y), mid, sa, k.a, k.b, k.p, k.mode == LineMode::Relative);
                    const dvec2 qb = beierNeely(dvec2(x, y), mid, sb, k.a, k.b, k.p, k.mode == LineMode::Relative);
                    for (int c = 0; c < 4; ++c) {
                        const double v = (1 - t) * tapDouble(a, qa, c) + t * tapDouble(b, qb, c);
                        const int want = static_cast<int>(std::floor(std::min(std::max(v + 0.5, 0.0), 255.0)));
                        const int d = std::abs(px(f, x, y, c) - want);
                        worst = std::max(worst, d);
                        off += d != 0;
                    }
                }
            INFO("a " << k.a << " b " << k.b << " p " << k.p << " simd " << simd << ": " << off << " bytes of " << 4 * W * H << " differ");
            CHECK(worst <= 1);
            CHECK(off <= 4u * W * H / 1000);  // at most 0.1%
        }
    }
}

TEST_CASE("featureMorph: the SIMD and scalar kernels give the same bytes", "[morph]") {
    const Image a = noiseImage(61, 43, 5), b = noiseImage(61, 43, 6);  // width not a multiple of 4
    const std::vector<LinePair> lines = {pair({5, 5}, {50, 9}, {9, 12}, {55, 20}), pair({20, 38}, {24, 10}, {15, 40}, {30, 5}),
                                         pair({58, 2}, {40, 30}, {52, 8}, {44, 36})};
    for (double bexp : {2.0, 1.0, 0.0, 1.5, 3.0, 1.3}) {
        FeatureMorphOptions o;
        o.b = bexp;
        FeatureMorph fast(a, b, lines, o);
        o.simd = false;
        FeatureMorph plain(a, b, lines, o);
        for (double t : {0.3, 0.8}) {
            INFO("b " << bexp << " t " << t);
            CHECK(differing(fast.frame(t), plain.frame(t)) == 0);
            CHECK(differing(fast.warpB(t), plain.warpB(t)) == 0);
        }
    }
}

TEST_CASE("frameAndWarps: the three images of one frame at once", "[morph]") {
    const Image a = noiseImage(30, 23, 13), b = noiseImage(30, 23, 14);
    const std::size_t n = 4u * 30 * 23;
    std::vector<std::uint8_t> f(n), wa(n), wb(n);
    for (bool simd : {true, false}) {
        FeatureMorphOptions o;
        o.simd = simd;
        FeatureMorph m(a, b, {pair({3, 3}, {25, 6}, {5, 8}, {27, 2}), pair({10, 20}, {12, 4}, {8, 18}, {15, 6})}, o);
        m.frameAndWarps(0.4, f.data(), wa.data(), wb.data());
        CHECK(f == m.frame(0.4).data);
        CHECK(wa == m.warpA(0.4).data);
        CHECK(wb == m.warpB(0.4).data);
        MeshGrid g = regularGrid(30, 23, 3, 3), h = g;
        h.points[4] += dvec2(3, -2);
        MeshMorph mm(a, b, g, h, simd);
        mm.frameAndWarps(0.7, f.data(), wa.data(), wb.data());
        CHECK(f == mm.frame(0.7).data);
        CHECK(wa == mm.warpA(0.7).data);
        CHECK(wb == mm.warpB(0.7).data);
    }
}

TEST_CASE("featureMorph: frameRows bands make up the frame", "[morph]") {
    const Image a = noiseImage(30, 23, 11), b = noiseImage(30, 23, 12);
    FeatureMorph m(a, b, {pair({3, 3}, {25, 6}, {5, 8}, {27, 2}), pair({10, 20}, {12, 4}, {8, 18}, {15, 6})});
    const Image full = m.frame(0.35);
    std::vector<std::uint8_t> band(4u * 30 * 10);
    m.frameRows(0.35, 7, 17, band.data());
    CHECK(std::equal(band.begin(), band.end(), full.data.begin() + 4 * 30 * 7));
    CHECK_THROWS_WITH(m.frameRows(0.35, 5, 24, band.data()), has("FeatureMorph.frameRows: rows must satisfy 0 <= y0 < y1 <= height = 23 (got 5, 24)"));
}

TEST_CASE("featureWarp and interpolateLines", "[morph]") {
    const Image a = coordImage(50, 40);
    const Image w = featureWarp(a, {{{5, 5}, {40, 5}}}, {{{8, 7}, {43, 7}}});
    CHECK(px(w, 20, 20, 0) == 17);
    CHECK(px(w, 20, 20, 1) == 18);
    // Centre, angle, length: a line turning by 180 degrees keeps its length half way, while
    // endpoint interpolation collapses it (that frame leaves the line out, no NaN).
    const std::vector<LinePair> turn = {pair({10, 20}, {30, 20}, {30, 20}, {10, 20})};
    const auto e = interpolateLines(turn, 0.5, LineInterpolation::Endpoints);
    CHECK(glm::length(e[0].p2 - e[0].p1) == Approx(0).margin(1e-12));
    const auto r = interpolateLines(turn, 0.5, LineInterpolation::CenterAngleLength);
    CHECK(glm::length(r[0].p2 - r[0].p1) == Approx(20));
    CHECK(r[0].p1.x + r[0].p2.x == Approx(40));
    const std::vector<LinePair> grow = {pair({0, 0}, {10, 0}, {5, 5}, {5, 35})};
    const auto g = interpolateLines(grow, 0.5, LineInterpolation::CenterAngleLength);
    CHECK(glm::length(g[0].p2 - g[0].p1) == Approx(20));  // lengths 10 and 30
    CHECK(std::atan2(g[0].p2.y - g[0].p1.y, g[0].p2.x - g[0].p1.x) == Approx(3.14159265358979 / 4));
    FeatureMorph m(a, a, turn);
    const Image f = m.frame(0.5);  // the only line vanishes: the identity
    CHECK(differing(f, a) == 0);
}

TEST_CASE("featureMorph: bad input throws with messages", "[morph]") {
    const Image a = coordImage(20, 10), b = coordImage(21, 10);
    const std::vector<LinePair> ok = {pair({1, 1}, {10, 1}, {2, 2}, {12, 2})};
    CHECK_THROWS_AS(FeatureMorph(a, b, ok), InvalidArgument);
    CHECK_THROWS_WITH(FeatureMorph(a, b, ok), has("featureMorph: imageB is 21 x 10 but imageA is 20 x 10: the images must have the same size"));
    CHECK_THROWS_WITH(FeatureMorph(Image{}, a, ok), has("featureMorph: imageA must not be empty (got 0 x 0)"));
    Image bad = a;
    bad.data.pop_back();
    CHECK_THROWS_WITH(FeatureMorph(bad, a, ok), has("imageA.data must hold 4 * width * height = 800 bytes (got 799)"));
    CHECK_THROWS_WITH(FeatureMorph(a, a, {}), has("lines needs at least 1 line pair"));
    CHECK_THROWS_WITH(FeatureMorph(a, a, {ok[0], pair({1, 1}, {5, 5}, {3, 3}, {3, 3})}), has("lines[1].b has zero length"));
    CHECK_THROWS_WITH(FeatureMorph(a, a, {pair({1, NAN}, {5, 5}, {3, 3}, {4, 3})}), has("lines[0].a has a NaN"));
    FeatureMorphOptions o;
    o.a = 0;
    CHECK_THROWS_WITH(FeatureMorph(a, a, ok, o), has("options.a must be a finite number > 0 (got 0)"));
    o = {};
    o.b = -1;
    CHECK_THROWS_WITH(FeatureMorph(a, a, ok, o), has("options.b must be in [0, 8]"));
    FeatureMorph m(a, a, ok);
    CHECK_THROWS_WITH(m.frame(NAN), has("FeatureMorph.frame: t must be finite"));
    CHECK_THROWS_WITH(m.setLines({pair({1, 1}, {1, 1}, {2, 2}, {3, 3})}), has("FeatureMorph.setLines: lines[0].a has zero length"));
    CHECK_THROWS_WITH(featureWarp(a, {{{0, 0}, {1, 1}}}, {}), has("featureWarp: to needs at least 1 line"));
    CHECK_THROWS_WITH(crossDissolve(a, b, 0.5), has("crossDissolve: b is 21 x 10 but a is 20 x 10"));
}

TEST_CASE("meshMorph: identical grids give the identity; t = 0 and 1 the inputs", "[morph]") {
    const Image a = noiseImage(45, 33, 3), b = noiseImage(45, 33, 4);
    MeshGrid g = regularGrid(45, 33, 5, 4);
    g.points[6] += dvec2(3, -2);  // an irregular grid, the same in both
    g.points[9] += dvec2(-2, 3);
    MeshMorph same(a, a, g, g);
    CHECK(differing(same.frame(0.4), a) == 0);
    CHECK(differing(same.warpB(0.9), a) == 0);
    CHECK(differing(meshWarp(a, g, g), a) == 0);
    MeshGrid h = g;
    h.points[7] += dvec2(4, 4);
    h.points[12] += dvec2(-3, 1);
    MeshMorph m(a, b, g, h);
    CHECK(differing(m.frame(0.0), a) == 0);
    CHECK(differing(m.frame(1.0), b) == 0);
    CHECK(differing(m.frame(0.5), a) > 0);
    CHECK(m.gridAt(0.5).points[7].x == Approx(g.points[7].x + 2));
}

TEST_CASE("meshMorph: the SIMD and scalar kernels give the same bytes", "[morph]") {
    const Image a = noiseImage(47, 39, 21), b = noiseImage(47, 39, 22);
    const MeshGrid g = regularGrid(47, 39, 4, 5);
    MeshGrid h = g;
    h.points[5] += dvec2(4, -3);
    h.points[10] += dvec2(-5, 2);
    h.points[14].x = 30;  // magnify here, shrink there
    MeshMorph fast(a, b, g, h), plain(a, b, g, h, false);
    for (double t : {0.3, 0.9}) {
        CHECK(differing(fast.frame(t), plain.frame(t)) == 0);
        CHECK(differing(fast.warpA(t), plain.warpA(t)) == 0);
    }
}

TEST_CASE("meshMorph: a translated grid translates the image", "[morph]") {
    const Image a = coordImage(60, 50);
    const MeshGrid g = regularGrid(60, 50, 4, 4);
    MeshGrid s = g;
    for (auto& p : s.points) p += dvec2(6, 3);
    MeshMorph m(a, a, g, s);
    const Image w = m.warpA(1.0);
    for (int y = 3; y < 50; ++y)
        for (int x = 6; x < 60; ++x)
            for (int c = 0; c < 4; ++c) REQUIRE(px(w, x, y, c) == px(a, x - 6, y - 3, c));
}

TEST_CASE("meshWarp: Fig. 107 coverage when shrinking, interpolation when magnifying", "[morph]") {
    // One-channel ramp v = k^2 along x, 16 wide; rows alike.
    const Image a = makeImage(16, 6, [](int x, int, int c) { return c == 0 ? x * x : c == 3 ? 255 : 0; });
    const MeshGrid from = regularGrid(16, 6, 2, 2);
    MeshGrid half = from;
    half.points[1].x = half.points[3].x = 7.5;  // x -> x / 2: the map back is x -> 2x
    const Image s = meshWarp(a, from, half);
    // Pixel 5 covers [4.5, 5.5] -> source [9, 11]: half of pixel 9, all of 10, half of 11:
    // (0.5 * 81 + 100 + 0.5 * 121) / 2 = 100.5 -> 101.
    CHECK(px(s, 5, 2, 0) == 101);
    // Pixel 3: source [5, 7]: (0.5 * 25 + 36 + 0.5 * 49) / 2 = 36.5 -> 37.
    CHECK(px(s, 3, 0, 0) == 37);
    MeshGrid twice = from;
    twice.points[1].x = twice.points[3].x = 30;  // x -> 2x: the map back is x -> x / 2
    const Image g = meshWarp(a, from, twice);
    // Pixel 5 maps to [2.25, 2.75], widened to [2, 3]: linear interpolation at 2.5 = (4 + 9) / 2.
    CHECK(px(g, 5, 1, 0) == 7);  // 6.5 rounds up
    CHECK(px(g, 6, 1, 0) == 9);
    // The same in y (pass 2).
    const Image at = makeImage(6, 16, [](int, int y, int c) { return c == 1 ? y * y : c == 3 ? 255 : 0; });
    const MeshGrid fy = regularGrid(6, 16, 2, 2);
    MeshGrid hy = fy;
    hy.points[2].y = hy.points[3].y = 7.5;
    CHECK(px(meshWarp(at, fy, hy), 2, 5, 1) == 101);
}

TEST_CASE("meshWarp: a stretched grid matches the analytic map (coordinate image)", "[morph]") {
    const Image a = coordImage(64, 64);
    const MeshGrid g = regularGrid(64, 64, 3, 3);  // the centre point at (31.5, 31.5)
    MeshGrid d = g;
    d.points[4] = dvec2(40, 24);  // pull the centre right and up
    const Image w = meshWarp(a, g, d);
    // Grid points map exactly: the destination centre shows source (31.5, 31.5).
    CHECK(std::abs(px(w, 40, 24, 0) - 31.5) <= 0.51);
    CHECK(std::abs(px(w, 40, 24, 1) - 31.5) <= 0.51);
    // Borders stay: the grid's border points did not move.
    CHECK(px(w, 0, 10, 0) == 0);
    CHECK(px(w, 63, 50, 0) == 63);
    // Monotone: the warp does not fold, x increases along every row.
    for (int y = 0; y < 64; ++y)
        for (int x = 1; x < 64; ++x) REQUIRE(px(w, x, y, 0) >= px(w, x - 1, y, 0));
}

TEST_CASE("meshMorph: bad input throws with messages", "[morph]") {
    const Image a = coordImage(20, 10);
    const MeshGrid g = regularGrid(20, 10, 3, 3), h = regularGrid(20, 10, 4, 3);
    CHECK_THROWS_WITH(MeshMorph(a, a, g, h), has("meshMorph: gridB must have the topology of gridA (3 x 3 points), got 4 x 3"));
    CHECK_THROWS_WITH(MeshMorph(a, coordImage(20, 11), g, g), has("meshMorph: imageB is 20 x 11 but imageA is 20 x 10"));
    CHECK_THROWS_WITH(MeshMorph(Image{0, 4, {}}, a, g, g), has("imageA must not be empty (got 0 x 4)"));
    MeshGrid fold = g;
    fold.points[4].x = fold.points[3].x - 1;
    CHECK_THROWS_WITH(MeshMorph(a, a, fold, g), has("gridA row 1 must have strictly increasing x"));
    MeshGrid fy = g;
    fy.points[4].y = -20;
    CHECK_THROWS_WITH(MeshMorph(a, a, g, fy), has("gridB column 1 must have strictly increasing y"));
    MeshGrid few = g;
    few.points.pop_back();
    CHECK_THROWS_WITH(MeshMorph(a, a, few, g), has("gridA has 8 points, cols x rows = 3 x 3 needs 9"));
    CHECK_THROWS_WITH(regularGrid(10, 10, 1, 5), has("regularGrid: cols and rows must be >= 2"));
    MeshMorph m(a, a, g, g);
    CHECK_THROWS_WITH(m.setGrids(g, h), has("MeshMorph.setGrids: gridB must have the topology"));
    CHECK_THROWS_WITH(m.frame(INFINITY), has("MeshMorph.frame: t must be finite"));
}

TEST_CASE("sequenceMorph: frame i of A with frame i of B, lines key-framed (Fig. 109)", "[morph]") {
    std::vector<Image> fa, fb;
    for (int i = 0; i < 5; ++i) {
        fa.push_back(noiseImage(24, 20, 10 + i));
        fb.push_back(noiseImage(24, 20, 50 + i));
    }
    const LineKey k0{0, {pair({2, 2}, {20, 2}, {2, 4}, {20, 6})}};
    const LineKey k1{4, {pair({4, 10}, {20, 18}, {6, 12}, {18, 16})}};
    // linesAtFrame: linear between keys, held outside them.
    const auto mid = linesAtFrame({k0, k1}, 1.0);
    CHECK(mid[0].a1.x == Approx(2.5));
    CHECK(mid[0].a2.y == Approx(6));
    CHECK(mid[0].b2.y == Approx(8.5));
    CHECK(linesAtFrame({k0, k1}, -3)[0].a1.x == 2);
    CHECK(linesAtFrame({k0, k1}, 9)[0].b1.y == 12);
    SequenceMorph s(fa, fb, {k0, k1});
    CHECK(s.frames() == 5);
    CHECK(differing(s.frame(0), fa[0]) == 0);  // t = 0 at the first frame
    CHECK(differing(s.frame(4), fb[4]) == 0);  // t = 1 at the last
    CHECK(differing(s.frame(2), fa[2]) > 0);
    CHECK(s.linesAt(2)[0].a1.x == Approx(3));
    // Identity lines in every key: frame i is the plain dissolve of A_i and B_i at i / 4.
    const LineKey id0{0, {pair({2, 2}, {20, 2}, {2, 2}, {20, 2})}}, id1{4, {pair({5, 3}, {8, 15}, {5, 3}, {8, 15})}};
    SequenceMorph d(fa, fb, {id0, id1});
    // (The warps are the identity up to float rounding of the sample point, which can tip a
    // blend that lands on exactly .5 the other way: 1 at most.)
    CHECK(maxDiff(d.frame(1), crossDissolve(fa[1], fb[1], 0.25)) <= 1);
    CHECK(maxDiff(d.frame(3, 0.5), crossDissolve(fa[3], fb[3], 0.5)) <= 1);
    CHECK(differing(d.frame(3, 0.5), crossDissolve(fa[3], fb[3], 0.5)) < 400);
    // Bad input.
    CHECK_THROWS_WITH(SequenceMorph(fa, {fb[0]}, {k0}), has("sequenceMorph: framesB must have as many images as framesA (5), got 1"));
    CHECK_THROWS_WITH(SequenceMorph(fa, fb, {k1, k0}), has("keys[1].frame must be greater than keys[0].frame"));
    CHECK_THROWS_WITH(SequenceMorph(fa, fb, {}), has("keys needs at least 1 key"));
    CHECK_THROWS_WITH(SequenceMorph(fa, fb, {k0, LineKey{3, {}}}), has("keys[1].lines must have as many line pairs as keys[0].lines (1), got 0"));
    std::vector<Image> odd = fb;
    odd[2] = noiseImage(24, 21, 1);
    CHECK_THROWS_WITH(SequenceMorph(fa, odd, {k0}), has("framesB[2] is 24 x 21 but framesA[0] is 24 x 20"));
    CHECK_THROWS_WITH(s.frame(5), has("SequenceMorph.frame: i must be in [0, 4] (got 5)"));
    // frameRows: a band of rows is those rows of the frame (another frame index in between).
    const Image full = s.frame(2);
    std::vector<std::uint8_t> band(4u * 24 * 9);
    s.frameRows(3, 0.7, 0, 9, band.data());
    s.frameRows(2, 0.5, 6, 15, band.data());
    CHECK(std::equal(band.begin(), band.end(), full.data.begin() + 4 * 24 * 6));
    CHECK_THROWS_WITH(s.frameRows(2, 0.5, 6, 21, band.data()), has("SequenceMorph.frameRows: rows must satisfy 0 <= y0 < y1 <= height = 20 (got 6, 21)"));
    CHECK_THROWS_WITH(s.frameRows(5, 0.5, 0, 2, band.data()), has("SequenceMorph.frameRows: i must be in [0, 4] (got 5)"));
}
