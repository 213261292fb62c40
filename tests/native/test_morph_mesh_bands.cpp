// SPDX-License-Identifier: MIT
// The mesh morph over bands: of columns (MeshMorph::frameColumns), as workers split a frame,
// and of rows, then columns, on the library's threads (frame, warps, meshWarp): any bands and
// any thread count give the bytes of frame(t); and the warps and the frame match a
// straightforward per-pixel two-pass warp written here in double precision from the method
// (Figs. 106-108: Smythe's auxiliary grid, monotone cubic grid lines, box-filtered 1D
// resampling).
#include "helpers.hpp"

#include "inbetween/errors.hpp"
#include "inbetween/morph.hpp"
#include "inbetween/parallel.hpp"
#include "pool_helpers.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

using namespace inbetween;
using th::has;
using glm::dvec2;

namespace {

Image noise(int w, int h, unsigned seed) {
    Image im{w, h, std::vector<std::uint8_t>(4u * w * h)};
    unsigned s = seed;
    for (std::size_t i = 0; i < im.data.size(); ++i) {
        s = s * 1664525u + 1013904223u;
        im.data[i] = i % 4 == 3 ? 255 : static_cast<std::uint8_t>(s >> 24);
    }
    return im;
}

// A grid with its inner points moved (by up to a third of a cell) and its right column
// pulled in: magnified and shrunk regions, the map continued beyond the last grid column.
MeshGrid jittered(int w, int h, int cols, int rows, unsigned seed) {
    MeshGrid g = regularGrid(w, h, cols, rows);
    unsigned s = seed;
    auto next = [&] {
        s = s * 1664525u + 1013904223u;
        return static_cast<double>(s >> 8) / 16777216.0 - 0.5;  // [-0.5, 0.5)
    };
    const double cw = (w - 1.0) / (cols - 1), ch = (h - 1.0) / (rows - 1);
    for (int r = 1; r + 1 < rows; ++r)
        for (int c = 1; c + 1 < cols; ++c) g.points[r * cols + c] += dvec2(next() * cw * 0.6, next() * ch * 0.6);
    for (int r = 0; r < rows; ++r) g.points[r * cols + cols - 1].x -= 0.2 * cw;
    return g;
}

// ---- the reference: the two-pass warp, per pixel, in double precision -----------------------

// Monotone cubic Hermite through (x[i], y[i]) (Fritsch and Carlson 1980): interior slopes the
// weighted harmonic mean of the neighbouring secants (0 where they differ in sign), end
// slopes the end secants; beyond the ends, slope `outside`.
double pchip(const std::vector<double>& x, const std::vector<double>& y, double q, double outside) {
    const std::size_t n = x.size();
    if (n == 1 || q <= x[0]) return y[0] + outside * (q - x[0]);
    if (q >= x[n - 1]) return y[n - 1] + outside * (q - x[n - 1]);
    auto secant = [&](std::size_t i) { return (y[i + 1] - y[i]) / (x[i + 1] - x[i]); };
    auto slope = [&](std::size_t i) {
        if (i == 0) return secant(0);
        if (i == n - 1) return secant(n - 2);
        const double d0 = secant(i - 1), d1 = secant(i);
        if (d0 * d1 <= 0) return 0.0;
        const double h0 = x[i] - x[i - 1], h1 = x[i + 1] - x[i];
        const double w1 = 2 * h1 + h0, w2 = h1 + 2 * h0;
        return (w1 + w2) / (w1 / d0 + w2 / d1);
    };
    std::size_t k = 0;
    while (q >= x[k + 1]) ++k;
    const double hk = x[k + 1] - x[k], s = (q - x[k]) / hk;
    // Hermite basis on [x[k], x[k + 1]].
    const double h00 = (1 + 2 * s) * (1 - s) * (1 - s), h10 = s * (1 - s) * (1 - s), h01 = s * s * (3 - 2 * s),
                 h11 = s * s * (s - 1);
    return h00 * y[k] + h10 * hk * slope(k) + h01 * y[k + 1] + h11 * hk * slope(k + 1);
}

// Mean of channel values v(k), k < n (pixel k covers [k - 0.5, k + 0.5], the edge pixels
// continue outside), over [lo, hi], widened to one pixel about its centre when shorter.
template <class V>
double boxMean(V v, int n, double lo, double hi) {
    if (hi < lo) std::swap(lo, hi);
    if (hi - lo < 1) {
        const double mid = 0.5 * (lo + hi);
        lo = mid - 0.5;
        hi = mid + 0.5;
    }
    double sum = 0;
    for (int k = -1; k <= n; ++k) {  // k = -1 and n: everything left of pixel 0, right of n - 1
        const double a = k < 0 ? -1e300 : k - 0.5, b = k >= n ? 1e300 : k + 0.5;
        const double cover = std::min(hi, b) - std::max(lo, a);
        if (cover > 0) sum += cover * v(std::clamp(k, 0, n - 1));
    }
    return sum / (hi - lo);
}

// The 1D map of one pixel line: through (from[i], to[i]), points that would fold dropped,
// slope 1 beyond its ends.
double lineMap(const std::vector<double>& from, const std::vector<double>& to, double q) {
    std::vector<double> x, y;
    for (std::size_t i = 0; i < from.size(); ++i)
        if (x.empty() || from[i] > x.back() + 1e-9) {
            x.push_back(from[i]);
            y.push_back(to[i]);
        }
    return pchip(x, y, q, 1.0);
}

// Pass 1 (Figs. 106-107) of the warp of src (w x h RGBA as doubles) from grid f to grid g:
// the auxiliary image, whose grid has x of g and y of f.
std::vector<double> referenceFirstPass(const std::vector<double>& src, int w, int h, const MeshGrid& f,
                                       const MeshGrid& g) {
    std::vector<double> aux(src.size());
    for (int y = 0; y < h; ++y) {
        std::vector<double> auxX(f.cols), srcX(f.cols);
        for (int c = 0; c < f.cols; ++c) {
            std::vector<double> ys, fx, gx;
            for (int r = 0; r < f.rows; ++r) {
                ys.push_back(f.points[r * f.cols + c].y);
                fx.push_back(f.points[r * f.cols + c].x);
                gx.push_back(g.points[r * f.cols + c].x);
            }
            srcX[c] = pchip(ys, fx, y, 0.0);
            auxX[c] = pchip(ys, gx, y, 0.0);
        }
        for (int x = 0; x < w; ++x) {
            const double lo = lineMap(auxX, srcX, x - 0.5), hi = lineMap(auxX, srcX, x + 0.5);
            for (int ch = 0; ch < 4; ++ch)
                aux[4 * (y * w + x) + ch] = boxMean([&](int k) { return src[4 * (y * w + k) + ch]; }, w, lo, hi);
        }
    }
    return aux;
}

// Pass 2 (Fig. 108): the auxiliary image's columns resampled to grid g.
std::vector<double> referenceSecondPass(const std::vector<double>& aux, int w, int h, const MeshGrid& f,
                                        const MeshGrid& g) {
    std::vector<double> dst(aux.size());
    for (int x = 0; x < w; ++x) {
        std::vector<double> dstY(f.rows), auxY(f.rows);
        for (int r = 0; r < f.rows; ++r) {
            std::vector<double> xs, fy, gy;
            for (int c = 0; c < f.cols; ++c) {
                xs.push_back(g.points[r * f.cols + c].x);
                fy.push_back(f.points[r * f.cols + c].y);
                gy.push_back(g.points[r * f.cols + c].y);
            }
            dstY[r] = pchip(xs, gy, x, 0.0);
            auxY[r] = pchip(xs, fy, x, 0.0);
        }
        for (int y = 0; y < h; ++y) {
            const double lo = lineMap(dstY, auxY, y - 0.5), hi = lineMap(dstY, auxY, y + 0.5);
            for (int ch = 0; ch < 4; ++ch)
                dst[4 * (y * w + x) + ch] = boxMean([&](int k) { return aux[4 * (k * w + x) + ch]; }, h, lo, hi);
        }
    }
    return dst;
}

std::vector<double> toDoubles(const Image& im) { return std::vector<double>(im.data.begin(), im.data.end()); }

MeshGrid lerp(const MeshGrid& a, const MeshGrid& b, double t) {
    MeshGrid g = a;
    for (std::size_t i = 0; i < g.points.size(); ++i) g.points[i] = a.points[i] + t * (b.points[i] - a.points[i]);
    return g;
}

// frame(t) made band by band: frameColumns over [cuts[k], cuts[k + 1]), each band copied into
// its columns of the frame.
std::vector<std::uint8_t> frameInBands(MeshMorph& m, double t, const std::vector<int>& cuts) {
    const int w = m.width(), h = m.height();
    std::vector<std::uint8_t> frame(4u * w * h);
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
        const int x0 = cuts[k], n = cuts[k + 1] - x0;
        std::vector<std::uint8_t> band(4u * n * h);
        m.frameColumns(t, x0, x0 + n, band.data());
        for (int y = 0; y < h; ++y) std::copy_n(&band[4u * n * y], 4u * n, &frame[4u * (w * y + x0)]);
    }
    return frame;
}

// The largest difference of the bytes against round(v), v clamped to [0, 255], and how many
// bytes differ.
std::pair<int, std::size_t> offBy(const std::vector<std::uint8_t>& bytes, const std::vector<double>& v) {
    int worst = 0;
    std::size_t count = 0;
    for (std::size_t i = 0; i < bytes.size(); ++i) {
        const int d = std::abs(bytes[i] - static_cast<int>(std::floor(std::clamp(v[i], 0.0, 255.0) + 0.5)));
        worst = std::max(worst, d);
        count += d != 0;
    }
    return {worst, count};
}

}  // namespace

TEST_CASE("meshMorph bands: any bands of columns give frame(t)'s bytes", "[morph]") {
    const int w = 53, h = 41;
    const Image a = noise(w, h, 5), b = noise(w, h, 6);
    MeshMorph m(a, b, jittered(w, h, 5, 4, 11), jittered(w, h, 5, 4, 12));
    const std::vector<std::vector<int>> cuts = {{0, w}, {0, 26, w}, {0, 1, 9, 10, 52, w}};
    for (const double t : {0.0, 0.3, 1.0, 1.4}) {
        const Image frame = m.frame(t);
        for (const std::vector<int>& c : cuts) CHECK(frameInBands(m, t, c) == frame.data);
    }
    // One column, one row, one pixel.
    const Image thin = noise(1, 6, 9), flat = noise(7, 1, 10), dot = noise(1, 1, 11);
    for (const Image* im : {&thin, &flat, &dot}) {
        MeshMorph s(*im, *im, regularGrid(im->width, im->height, 2, 2), jittered(im->width, im->height, 2, 2, 3));
        CHECK(frameInBands(s, 0.5, {0, im->width}) == s.frame(0.5).data);
        if (im->width > 1) CHECK(frameInBands(s, 0.5, {0, 3, im->width}) == s.frame(0.5).data);
    }
}

TEST_CASE("meshMorph bands: the warps and the frame match a per-pixel two-pass warp", "[morph]") {
    const int w = 37, h = 29;
    const Image a = noise(w, h, 7), b = noise(w, h, 8);
    const MeshGrid ga = jittered(w, h, 4, 5, 21), gb = jittered(w, h, 4, 5, 22);
    MeshMorph m(a, b, ga, gb);
    const double t = 0.35;
    const MeshGrid mid = lerp(ga, gb, t);
    const std::vector<double> warpA = referenceSecondPass(referenceFirstPass(toDoubles(a), w, h, ga, mid), w, h, ga, mid);
    const std::vector<double> warpB = referenceSecondPass(referenceFirstPass(toDoubles(b), w, h, gb, mid), w, h, gb, mid);
    std::vector<double> dissolved(warpA.size());
    for (std::size_t i = 0; i < warpA.size(); ++i) dissolved[i] = (1 - t) * warpA[i] + t * warpB[i];
    // Float against double: a value within float error of a half may round the other way (one
    // byte off, and rarely: the pixel edges are floats, the values change by up to 255 per
    // pixel, so a mean moves by up to 2 * 255 * 2^-19 = 1e-3); anything else is a different warp.
    const std::size_t n = warpA.size();
    for (const auto& [bytes, expected] : {std::make_pair(m.warpA(t).data, warpA), std::make_pair(m.warpB(t).data, warpB),
                                          std::make_pair(m.frame(t).data, dissolved)}) {
        const auto [worst, count] = offBy(bytes, expected);
        CHECK(worst <= 1);
        CHECK(count < n / 100);
    }
}

TEST_CASE("meshMorph threads: the same bytes for 1, 2, 3 and 8 threads", "[morph][parallel]") {
    struct Restore {
        ~Restore() { set_thread_count(1); }
    } restore;
    const int w = 256, h = 200;  // bands of rows and of columns: several parts each
    const Image a = noise(w, h, 31), b = noise(w, h, 32);
    const MeshGrid ga = jittered(w, h, 6, 5, 41), gb = jittered(w, h, 6, 5, 42);
    struct Result {
        std::vector<std::uint8_t> frame, warpA, warpB, all, columns, warp;
        bool operator==(const Result& o) const {
            return frame == o.frame && warpA == o.warpA && warpB == o.warpB && all == o.all && columns == o.columns &&
                   warp == o.warp;
        }
    };
    auto run = [&] {
        MeshMorph m(a, b, ga, gb);
        Result r{m.frame(0.45).data, m.warpA(0.7).data, m.warpB(0.2).data, {}, std::vector<std::uint8_t>(4u * 101 * h),
                 meshWarp(a, ga, gb).data};
        r.all.resize(12u * w * h);
        m.frameAndWarps(0.6, r.all.data(), r.all.data() + 4u * w * h, r.all.data() + 8u * w * h);
        m.frameColumns(0.45, 100, 201, r.columns.data());
        return r;
    };
    set_thread_count(1);
    const Result one = run();
    MeshMorph banded(a, b, ga, gb);
    CHECK(frameInBands(banded, 0.45, {0, 100, 201, w}) == one.frame);
    for (const unsigned n : {2u, 3u, 8u}) {
        set_thread_count(n);
        // The new threads start on their own: wait (bounded) until one takes a part.
        REQUIRE(th::poolTakesParts());
        CHECK(run() == one);
    }
}

TEST_CASE("meshMorph bands: bad ranges throw with messages", "[morph]") {
    const Image a = noise(12, 9, 1);
    const MeshGrid g = regularGrid(12, 9, 3, 3);
    MeshMorph m(a, a, g, g);
    std::vector<std::uint8_t> out(4u * 12 * 9);
    CHECK_THROWS_WITH(m.frameColumns(0.5, 5, 13, out.data()),
                      has("MeshMorph.frameColumns: columns must satisfy 0 <= x0 < x1 <= width = 12 (got 5, 13)"));
    CHECK_THROWS_WITH(m.frameColumns(0.5, 3, 3, out.data()), has("(got 3, 3)"));
    CHECK_THROWS_WITH(m.frameColumns(0.5, -1, 4, out.data()), has("(got -1, 4)"));
    CHECK_THROWS_WITH(m.frameColumns(INFINITY, 0, 12, out.data()), has("MeshMorph.frameColumns: t must be finite"));
    CHECK_THROWS_AS(m.frameColumns(0.5, 4, 2, out.data()), InvalidArgument);
}
