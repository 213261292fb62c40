// SPDX-License-Identifier: MIT
// The mesh morph's two passes over bands (MeshMorph::firstPassRows, frameColumns), as
// threads and workers split a frame: any bands give the bytes of frame(t), and both the
// first pass and the frame match a straightforward per-pixel two-pass warp written here in
// double precision from the method (Figs. 106-108: Smythe's auxiliary grid, monotone cubic
// grid lines, box-filtered 1D resampling).
#include "helpers.hpp"

#include "inbetween/errors.hpp"
#include "inbetween/morph.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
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

// Bands [cuts[k], cuts[k + 1]) of n lines.
std::vector<int> cutsOf(int n, std::vector<int> inner) {
    std::vector<int> c{0};
    for (int v : inner)
        if (v > c.back() && v < n) c.push_back(v);
    c.push_back(n);
    return c;
}

// frame(t) made band by band: firstPassRows over the row cuts into one first pass, then
// frameColumns over the column cuts, each band reading its columns of the first pass.
std::vector<std::uint8_t> frameInBands(MeshMorph& m, double t, const std::vector<int>& rowCuts,
                                       const std::vector<int>& colCuts, std::vector<float>& firstPass) {
    const int w = m.width(), h = m.height();
    firstPass.assign(8u * w * h, -1.0f);
    for (std::size_t k = 0; k + 1 < rowCuts.size(); ++k)
        m.firstPassRows(t, rowCuts[k], rowCuts[k + 1], firstPass.data() + 8u * w * rowCuts[k]);
    std::vector<std::uint8_t> frame(4u * w * h);
    for (std::size_t k = 0; k + 1 < colCuts.size(); ++k) {
        const int x0 = colCuts[k], n = colCuts[k + 1] - x0;
        std::vector<float> columns(8u * n * h);
        for (int y = 0; y < h; ++y)
            for (int half = 0; half < 2; ++half)  // A's part of the row, then B's
                std::copy_n(&firstPass[8u * w * y + 4u * w * half + 4u * x0], 4u * n, &columns[8u * n * y + 4u * n * half]);
        std::vector<std::uint8_t> band(4u * n * h);
        m.frameColumns(t, columns.data(), x0, x0 + n, band.data());
        for (int y = 0; y < h; ++y) std::copy_n(&band[4u * n * y], 4u * n, &frame[4u * (w * y + x0)]);
    }
    return frame;
}

}  // namespace

TEST_CASE("meshMorph bands: any bands of rows and columns give frame(t)'s bytes", "[morph]") {
    const int w = 53, h = 41;
    const Image a = noise(w, h, 5), b = noise(w, h, 6);
    MeshMorph m(a, b, jittered(w, h, 5, 4, 11), jittered(w, h, 5, 4, 12));
    const std::vector<std::vector<int>> rowCuts = {cutsOf(h, {}), cutsOf(h, {20}), cutsOf(h, {1, 2, 17, 40})};
    const std::vector<std::vector<int>> colCuts = {cutsOf(w, {}), cutsOf(w, {26}), cutsOf(w, {1, 9, 10, 52})};
    std::vector<float> whole(8u * w * h), firstPass;
    for (const double t : {0.0, 0.3, 1.0, 1.4}) {
        const Image frame = m.frame(t);
        m.firstPassRows(t, 0, h, whole.data());
        for (std::size_t i = 0; i < rowCuts.size(); ++i) {
            const std::vector<std::uint8_t> banded = frameInBands(m, t, rowCuts[i], colCuts[i], firstPass);
            CHECK(firstPass == whole);  // every band wrote its rows, the same floats
            CHECK(banded == frame.data);
        }
        // The whole first pass as it is, for all columns at once.
        std::vector<std::uint8_t> all(4u * w * h);
        m.frameColumns(t, whole.data(), 0, w, all.data());
        CHECK(all == frame.data);
    }
}

TEST_CASE("meshMorph bands: the first pass and the frame match a per-pixel two-pass warp", "[morph]") {
    const int w = 37, h = 29;
    const Image a = noise(w, h, 7), b = noise(w, h, 8);
    const MeshGrid ga = jittered(w, h, 4, 5, 21), gb = jittered(w, h, 4, 5, 22);
    MeshMorph m(a, b, ga, gb);
    const double t = 0.35;
    const MeshGrid mid = lerp(ga, gb, t);
    const std::vector<double> auxA = referenceFirstPass(toDoubles(a), w, h, ga, mid);
    const std::vector<double> auxB = referenceFirstPass(toDoubles(b), w, h, gb, mid);
    std::vector<float> firstPass(8u * w * h);
    m.firstPassRows(t, 0, h, firstPass.data());
    double worst = 0;
    for (int y = 0; y < h; ++y)
        for (int i = 0; i < 4 * w; ++i) {
            worst = std::max(worst, std::fabs(firstPass[8u * w * y + i] - auxA[4u * w * y + i]));
            worst = std::max(worst, std::fabs(firstPass[8u * w * y + 4u * w + i] - auxB[4u * w * y + i]));
        }
    // Float against double: the pixel edges are floats (half an ulp below 64: 2^-19 px each)
    // and the values change by up to 255 per pixel, so a mean of at least one pixel moves by
    // up to 2 * 255 * 2^-19 = 1e-3, plus the float sums' own rounding.
    CHECK(worst < 2e-3);
    const std::vector<double> warpA = referenceSecondPass(auxA, w, h, ga, mid);
    const std::vector<double> warpB = referenceSecondPass(auxB, w, h, gb, mid);
    const Image frame = m.frame(t);
    int off = 0;
    for (std::size_t i = 0; i < frame.data.size(); ++i) {
        const double v = std::clamp((1 - t) * warpA[i] + t * warpB[i], 0.0, 255.0);
        off = std::max(off, static_cast<int>(std::fabs(frame.data[i] - std::floor(v + 0.5))));
    }
    CHECK(off <= 1);  // rounding of values within float error of a half
}

TEST_CASE("meshMorph bands: bad ranges throw with messages", "[morph]") {
    const Image a = noise(12, 9, 1);
    const MeshGrid g = regularGrid(12, 9, 3, 3);
    MeshMorph m(a, a, g, g);
    std::vector<float> f(8u * 12 * 9);
    std::vector<std::uint8_t> out(4u * 12 * 9);
    CHECK_THROWS_WITH(m.firstPassRows(0.5, 3, 3, f.data()),
                      has("MeshMorph.firstPassRows: rows must satisfy 0 <= y0 < y1 <= height = 9 (got 3, 3)"));
    CHECK_THROWS_WITH(m.firstPassRows(0.5, -1, 4, f.data()), has("(got -1, 4)"));
    CHECK_THROWS_WITH(m.firstPassRows(0.5, 0, 10, f.data()), has("(got 0, 10)"));
    CHECK_THROWS_WITH(m.firstPassRows(NAN, 0, 9, f.data()), has("MeshMorph.firstPassRows: t must be finite"));
    CHECK_THROWS_WITH(m.frameColumns(0.5, f.data(), 5, 13, out.data()),
                      has("MeshMorph.frameColumns: columns must satisfy 0 <= x0 < x1 <= width = 12 (got 5, 13)"));
    CHECK_THROWS_WITH(m.frameColumns(INFINITY, f.data(), 0, 12, out.data()),
                      has("MeshMorph.frameColumns: t must be finite"));
    CHECK_THROWS_AS(m.frameColumns(0.5, f.data(), 4, 2, out.data()), InvalidArgument);
}
