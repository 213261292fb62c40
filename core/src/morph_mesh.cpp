// SPDX-License-Identifier: MIT
// Two-pass mesh warping (inbetween/morph.hpp; Figs. 104-108): grids, their interpolation,
// and the mesh morph, with the same float RGBA kernels and buffers as the feature morph.
#include "inbetween/morph.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <utility>

#include "morph_internal.hpp"

namespace inbetween {

using namespace morphing;  // the shared checks and pixel helpers

// ---- mesh warping --------------------------------------------------------------------------

namespace {

// Monotone piecewise-cubic Hermite interpolation (Fritsch and Carlson 1980) through
// (x[i], y[i]), x strictly increasing: it never overshoots the data, so a monotone scanline
// map stays monotone (one-to-one) and grid lines do not wiggle between their points.
struct Pchip {
    std::vector<double> x, y, m;

    void fit() {
        const std::size_t n = x.size();
        m.assign(n, 0.0);
        if (n < 2) return;
        if (n == 2) {
            m[0] = m[1] = (y[1] - y[0]) / (x[1] - x[0]);
            return;
        }
        for (std::size_t i = 1; i + 1 < n; ++i) {
            const double h0 = x[i] - x[i - 1], h1 = x[i + 1] - x[i];
            const double d0 = (y[i] - y[i - 1]) / h0, d1 = (y[i + 1] - y[i]) / h1;
            if (d0 * d1 <= 0.0) {
                m[i] = 0.0;
            } else {
                const double w1 = 2 * h1 + h0, w2 = h1 + 2 * h0;
                m[i] = (w1 + w2) / (w1 / d0 + w2 / d1);  // weighted harmonic mean
            }
        }
        // Ends: the secant slope (within Fritsch-Carlson's |m| <= 3 |secant|: monotone stays monotone).
        m[0] = (y[1] - y[0]) / (x[1] - x[0]);
        m[n - 1] = (y[n - 1] - y[n - 2]) / (x[n - 1] - x[n - 2]);
    }

    // Power-basis coefficients per interval: v = c0 + d (c1 + d (c2 + d c3)), d = q - x[k].
    std::vector<double> c2, c3;
    void coefficients() {
        const std::size_t n = x.size();
        c2.assign(n, 0.0);
        c3.assign(n, 0.0);
        for (std::size_t k = 0; k + 1 < n; ++k) {
            const double h = x[k + 1] - x[k], d = (y[k + 1] - y[k]) / h;
            c2[k] = (3 * d - 2 * m[k] - m[k + 1]) / h;
            c3[k] = (m[k] + m[k + 1] - 2 * d) / (h * h);
        }
    }

    // Evaluate at the increasing queries q0 + dq i, i < count, into out(i, v); beyond the ends
    // the function continues with slope `outside` (1 for scanline maps, 0 for grid lines).
    template <class Out>
    void evalIncreasing(double q0, double dq, int count, double outside, Out&& out) {
        coefficients();
        const std::size_t n = x.size();
        int i = 0;
        // Before the first knot (all of it when there is one knot).
        for (; i < count; ++i) {
            const double q = q0 + dq * i;
            if (n > 1 && q > x[0]) break;
            out(i, y[0] + outside * (q - x[0]));
        }
        // Interval by interval: a tight loop per interval, no search per query.
        for (std::size_t k = 0; n > 1 && k + 1 < n && i < count; ++k) {
            const double xk = x[k], xe = x[k + 1], yk = y[k], mk = m[k], a2 = c2[k], a3 = c3[k];
            for (; i < count; ++i) {
                const double d = q0 + dq * i - xk;
                if (d + xk >= xe) break;
                out(i, yk + d * (mk + d * (a2 + d * a3)));
            }
        }
        // After the last knot.
        for (; i < count; ++i) {
            const double q = q0 + dq * i;
            out(i, y[n - 1] + outside * (q - x[n - 1]));
        }
    }
};

// Average of a row of pixels (float RGBA, `stride` floats apart, n of them; pixel k covers
// [k - 0.5, k + 0.5], clamped to the edge pixels outside) over [lo, hi] (Fig. 107), the range
// widened to one pixel about its centre when shorter.
template <bool Simd>
inline void boxAverage(const float* p, std::ptrdiff_t stride, int n, float lo, float hi, float* out) {
    if (hi < lo) std::swap(lo, hi);
    float u = lo + 0.5f, w = hi + 0.5f;  // pixel k covers [k, k + 1] here
    if (w - u < 1.0f) {
        const float mid = 0.5f * (u + w);
        u = mid - 0.5f;
        w = mid + 0.5f;
    }
    const float inv = 1.0f / (w - u);
#if INBETWEEN_F4
    F4 acc4 = f4splat(0.0f);
#endif
    float acc[4] = {0, 0, 0, 0};
    auto add = [&](int k, float cover) {
        const float* q = p + stride * k;
#if INBETWEEN_F4
        if (Simd) {
            acc4 = f4add(acc4, f4mul(f4splat(cover), f4load(q)));
            return;
        }
#endif
        for (int j = 0; j < 4; ++j) acc[j] += cover * q[j];
    };
    if (u < 0.0f) {  // left of the row: the first pixel
        add(0, std::min(w, 0.0f) - u);
        u = 0.0f;
    }
    const float nf = static_cast<float>(n);
    if (w > nf) {  // right of the row: the last pixel
        add(n - 1, w - std::max(u, nf));
        w = nf;
    }
    if (w > u) {
        const int k0 = static_cast<int>(u), k1 = std::min(static_cast<int>(w), n - 1);
        if (k0 >= k1) {
            add(k0, w - u);
        } else {
            add(k0, static_cast<float>(k0 + 1) - u);
            for (int k = k0 + 1; k < k1; ++k) add(k, 1.0f);
            add(k1, w - static_cast<float>(k1));
        }
    }
#if INBETWEEN_F4
    if (Simd) {
        f4store(out, f4mul(acc4, f4splat(inv)));
        return;
    }
#endif
    for (int j = 0; j < 4; ++j) out[j] = acc[j] * inv;
}

}  // namespace

MeshGrid regularGrid(int width, int height, int cols, int rows) {
    const char* fn = "regularGrid";
    if (width < 1 || height < 1) fail(fn, ": width and height must be >= 1 (got ", width, " x ", height, ")");
    if (cols < 2 || rows < 2) fail(fn, ": cols and rows must be >= 2 (got ", cols, " x ", rows, ")");
    if (cols > kMaxGridSide || rows > kMaxGridSide)
        fail(fn, ": cols and rows must be <= ", kMaxGridSide, " (got ", cols, " x ", rows, ")");
    MeshGrid g{cols, rows, {}};
    g.points.reserve(static_cast<std::size_t>(cols) * rows);
    // A 1-pixel-wide image still gets a strictly increasing grid (span at least 1).
    const double sx = std::max(width - 1, 1), sy = std::max(height - 1, 1);
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) g.points.emplace_back(sx * c / (cols - 1), sy * r / (rows - 1));
    return g;
}

void checkGrid(const MeshGrid& g, const char* fn, const char* arg) {
    if (g.cols < 2 || g.rows < 2) fail(fn, ": ", arg, " must have at least 2 x 2 points (got ", g.cols, " x ", g.rows, ")");
    if (g.cols > kMaxGridSide || g.rows > kMaxGridSide)
        fail(fn, ": ", arg, " must have at most ", kMaxGridSide, " columns and rows (got ", g.cols, " x ", g.rows,
             ")");
    const std::size_t n = static_cast<std::size_t>(g.cols) * g.rows;
    if (g.points.size() != n)
        fail(fn, ": ", arg, " has ", g.points.size(), " points, cols x rows = ", g.cols, " x ", g.rows, " needs ", n);
    for (std::size_t i = 0; i < n; ++i) {
        if (!finite2(g.points[i])) fail(fn, ": ", arg, ".points[", i, "] has a NaN or infinite coordinate");
        if (!(std::fabs(g.points[i].x) <= kMaxCoordinate && std::fabs(g.points[i].y) <= kMaxCoordinate))
            fail(fn, ": ", arg, ".points[", i, "] must have coordinates within +-", kMaxCoordinateText, " (got (",
                 g.points[i].x, ", ", g.points[i].y, "))");
    }
    for (int r = 0; r < g.rows; ++r)
        for (int c = 1; c < g.cols; ++c)
            if (!(g.points[r * g.cols + c].x > g.points[r * g.cols + c - 1].x))
                fail(fn, ": ", arg, " row ", r, " must have strictly increasing x (point ", c, " at x = ",
                     g.points[r * g.cols + c].x, " is not right of point ", c - 1, " at x = ",
                     g.points[r * g.cols + c - 1].x, "): the grid folds");
    for (int c = 0; c < g.cols; ++c)
        for (int r = 1; r < g.rows; ++r)
            if (!(g.points[r * g.cols + c].y > g.points[(r - 1) * g.cols + c].y))
                fail(fn, ": ", arg, " column ", c, " must have strictly increasing y (point of row ", r, " at y = ",
                     g.points[r * g.cols + c].y, " is not below row ", r - 1, " at y = ",
                     g.points[(r - 1) * g.cols + c].y, "): the grid folds");
}

namespace {
void checkTopology(const MeshGrid& a, const MeshGrid& b, const char* fn, const char* an, const char* bn) {
    if (a.cols != b.cols || a.rows != b.rows)
        fail(fn, ": ", bn, " must have the topology of ", an, " (", a.cols, " x ", a.rows, " points), got ", b.cols,
             " x ", b.rows);
}
MeshGrid lerpGrid(const MeshGrid& a, const MeshGrid& b, double t) {
    MeshGrid g{a.cols, a.rows, std::vector<glm::dvec2>(a.points.size())};
    for (std::size_t i = 0; i < a.points.size(); ++i) g.points[i] = a.points[i] + (b.points[i] - a.points[i]) * t;
    return g;
}
}  // namespace

MeshGrid interpolateGrid(const MeshGrid& a, const MeshGrid& b, double t) {
    const char* fn = "interpolateGrid";
    checkGrid(a, fn, "a");
    checkGrid(b, fn, "b");
    checkTopology(a, b, fn, "a", "b");
    requireT(t, fn);
    return lerpGrid(a, b, t);
}

namespace detail {

struct MeshKernel {
    int w = 0, h = 0;
    std::vector<float> a, b;
    MeshGrid ga, gb;
    bool simd = true;
    std::uint8_t* warpOut[2] = {nullptr, nullptr};  // frameAndWarps: where the two warps go
    // Reused per warp.
    std::vector<float> aux, wa, rowBuf;  // float RGBA: auxiliary image, A's warp, one row
    std::vector<float> edges;         // pass 2: per column, its h + 1 source-y edges
    std::vector<double> colSrc, colAux, rowAux, rowDst;
    std::vector<float> lineBuf;
    Pchip sp;

    void init(int width, int height) {
        w = width;
        h = height;
        const std::size_t n = 4u * static_cast<std::size_t>(w) * h;
        aux.resize(n);
        wa.resize(n);
        rowBuf.resize(4u * static_cast<std::size_t>(w));
        edges.resize(static_cast<std::size_t>(w) * (h + 1));
        lineBuf.resize(static_cast<std::size_t>(std::max(w, h)) + 1);
    }

    // A 1D map through (from[i], to[i]), dropping points that would fold (from not
    // increasing), into sp.
    void fitMap(const double* from, const double* to, int n, std::ptrdiff_t stride) {
        sp.x.clear();
        sp.y.clear();
        for (int i = 0; i < n; ++i) {
            const double f = from[i * stride], v = to[i * stride];
            if (!sp.x.empty() && !(f > sp.x.back() + 1e-9)) continue;
            sp.x.push_back(f);
            sp.y.push_back(v);
        }
        sp.fit();
    }

    // Grid line k of `lines` as a curve value(k, i) over along(k, i), i over its `knots`
    // grid points, sampled at the integer positions 0 .. samples - 1: sample s of line k goes
    // to out[s * lines + k] (one row of crossings per pixel line).
    template <class Along, class Value>
    void sampleLines(int lines, int knots, int samples, Along along, Value value, std::vector<double>& out) {
        out.resize(static_cast<std::size_t>(lines) * samples);
        double* o = out.data();
        for (int k = 0; k < lines; ++k) {
            sp.x.resize(knots);
            sp.y.resize(knots);
            for (int i = 0; i < knots; ++i) {
                sp.x[i] = along(k, i);
                sp.y[i] = value(k, i);
            }
            sp.fit();
            sp.evalIncreasing(0.0, 1.0, samples, 0.0,
                              [&](int s, double v) { o[static_cast<std::size_t>(s) * lines + k] = v; });
        }
    }

    // The two-pass warp of src (float RGBA) from grid `from` to grid `to` into dst.
    // Each destination row is made in rowBuf and handed to sink(y, row) (so a frame can
    // dissolve it at once instead of storing the second warp).
    template <class Sink>
    void warp(const float* src, const MeshGrid& from, const MeshGrid& to, Sink&& sink) {
        const int cols = from.cols, rows = from.rows;
        auto P = [&](const MeshGrid& g, int r, int c) { return g.points[static_cast<std::size_t>(r) * cols + c]; };
        // Pass 1 (Figs. 106-107). Grid column c as curves x(y) over the source rows' y: in the
        // source (x of `from`) and in the auxiliary grid (x of `to`, y of `from`).
        sampleLines(cols, rows, h, [&](int c, int r) { return P(from, r, c).y; },
                    [&](int c, int r) { return P(from, r, c).x; }, colSrc);
        sampleLines(cols, rows, h, [&](int c, int r) { return P(from, r, c).y; },
                    [&](int c, int r) { return P(to, r, c).x; }, colAux);
        for (int y = 0; y < h; ++y) {
            // Scanline y: auxiliary x -> source x through the columns' crossings.
            fitMap(&colAux[static_cast<std::size_t>(y) * cols], &colSrc[static_cast<std::size_t>(y) * cols], cols, 1);
            float* e = lineBuf.data();
            sp.evalIncreasing(-0.5, 1.0, w + 1, 1.0, [&](int i, double v) { e[i] = static_cast<float>(v); });
            const float* srow = src + 4 * static_cast<std::size_t>(y) * w;
            float* arow = aux.data() + 4 * static_cast<std::size_t>(y) * w;
            if (simd)
                for (int x = 0; x < w; ++x) boxAverage<true>(srow, 4, w, e[x], e[x + 1], arow + 4 * x);
            else
                for (int x = 0; x < w; ++x) boxAverage<false>(srow, 4, w, e[x], e[x + 1], arow + 4 * x);
        }
        // Pass 2 (Fig. 108). Grid row r as curves y(x) over the destination columns' x: in the
        // auxiliary grid (y of `from`) and in the destination (y of `to`), both at x of `to`.
        sampleLines(rows, cols, w, [&](int r, int c) { return P(to, r, c).x; },
                    [&](int r, int c) { return P(from, r, c).y; }, rowAux);
        sampleLines(rows, cols, w, [&](int r, int c) { return P(to, r, c).x; },
                    [&](int r, int c) { return P(to, r, c).y; }, rowDst);
        for (int x = 0; x < w; ++x) {
            // Column x: destination y -> auxiliary y through the rows' crossings.
            fitMap(&rowDst[static_cast<std::size_t>(x) * rows], &rowAux[static_cast<std::size_t>(x) * rows], rows, 1);
            float* ex = &edges[static_cast<std::size_t>(x) * (h + 1)];  // column-major: contiguous writes
            sp.evalIncreasing(-0.5, 1.0, h + 1, 1.0, [&](int i, double v) { ex[i] = static_cast<float>(v); });
        }
        // Resample row by row (the columns' reads stay in a few neighbouring rows: cache-friendly).
        float* drow = rowBuf.data();
        const std::size_t es = static_cast<std::size_t>(h) + 1;
        for (int y = 0; y < h; ++y) {
            const float* e = &edges[static_cast<std::size_t>(y)];  // e[x * es], e[x * es + 1]
            const std::ptrdiff_t stride = 4 * static_cast<std::ptrdiff_t>(w);
            if (simd)
                for (int x = 0; x < w; ++x) boxAverage<true>(aux.data() + 4 * x, stride, h, e[x * es], e[x * es + 1], drow + 4 * x);
            else
                for (int x = 0; x < w; ++x) boxAverage<false>(aux.data() + 4 * x, stride, h, e[x * es], e[x * es + 1], drow + 4 * x);
            sink(y, static_cast<const float*>(drow));
        }
    }

    // Bytes of u * pa + v * pb for n floats.
    static void toBytes(const float* pa, const float* pb, float u, float v, std::size_t n, std::uint8_t* out,
                        bool simd) {
        std::size_t i = 0;
#if INBETWEEN_F4
        const F4 uu = f4splat(u), vv = f4splat(v);
        if (simd)
            for (; i + 4 <= n; i += 4) storeBytes(f4add(f4mul(uu, f4load(pa + i)), f4mul(vv, f4load(pb + i))), out + i);
#else
        (void)simd;
#endif
        for (; i < n; ++i) out[i] = toByte(u * pa[i] + v * pb[i]);
    }

    // which: 0 = A, 1 = B, 2 = the dissolved frame.
    void render(double t, int which, std::uint8_t* out) {
        const MeshGrid mid = lerpGrid(ga, gb, t);
        const std::size_t rowN = 4u * static_cast<std::size_t>(w);
        if (which != 2) {  // one warp, rounded row by row
            warp(which == 0 ? a.data() : b.data(), which == 0 ? ga : gb, mid,
                 [&](int y, const float* row) { toBytes(row, row, 1.0f, 0.0f, rowN, out + rowN * y, simd); });
            return;
        }
        // A's warp is stored; B's is dissolved with it row by row as it is made (frameAndWarps:
        // both warps are rounded on the way too).
        warp(a.data(), ga, mid, [&](int y, const float* row) {
            std::memcpy(wa.data() + rowN * y, row, rowN * sizeof(float));
            if (warpOut[0]) toBytes(row, row, 1.0f, 0.0f, rowN, warpOut[0] + rowN * y, simd);
        });
        const float u = static_cast<float>(1.0 - t), v = static_cast<float>(t);
        warp(b.data(), gb, mid, [&](int y, const float* row) {
            toBytes(wa.data() + rowN * y, row, u, v, rowN, out + rowN * y, simd);
            if (warpOut[1]) toBytes(row, row, 1.0f, 0.0f, rowN, warpOut[1] + rowN * y, simd);
        });
    }
};

}  // namespace detail

Image meshWarp(const Image& src, const MeshGrid& from, const MeshGrid& to) {
    const char* fn = "meshWarp";
    checkImage(src, fn, "src");
    checkGrid(from, fn, "from");
    checkGrid(to, fn, "to");
    checkTopology(from, to, fn, "from", "to");
    detail::MeshKernel k;
    k.init(src.width, src.height);
    const std::vector<float> f = toFloat(src);
    Image out{src.width, src.height, std::vector<std::uint8_t>(src.data.size())};
    const std::size_t rowN = 4u * static_cast<std::size_t>(src.width);
    k.warp(f.data(), from, to, [&](int y, const float* row) {
        detail::MeshKernel::toBytes(row, row, 1.0f, 0.0f, rowN, out.data.data() + rowN * y, true);
    });
    return out;
}

MeshMorph::MeshMorph(const Image& a, const Image& b, MeshGrid gridA, MeshGrid gridB, bool simd) {
    const char* fn = "meshMorph";
    checkImage(a, fn, "imageA");
    checkImage(b, fn, "imageB");
    checkSameSize(a, b, fn, "imageA", "imageB");
    checkGrid(gridA, fn, "gridA");
    checkGrid(gridB, fn, "gridB");
    checkTopology(gridA, gridB, fn, "gridA", "gridB");
    k_ = std::make_unique<detail::MeshKernel>();
    k_->init(a.width, a.height);
    k_->a = toFloat(a);
    k_->b = toFloat(b);
    k_->ga = std::move(gridA);
    k_->gb = std::move(gridB);
    k_->simd = simd;
}
MeshMorph::MeshMorph(MeshMorph&&) noexcept = default;
MeshMorph& MeshMorph::operator=(MeshMorph&&) noexcept = default;
MeshMorph::~MeshMorph() = default;

int MeshMorph::width() const { return k_->w; }
int MeshMorph::height() const { return k_->h; }
const MeshGrid& MeshMorph::gridA() const { return k_->ga; }
const MeshGrid& MeshMorph::gridB() const { return k_->gb; }
void MeshMorph::setGrids(MeshGrid gridA, MeshGrid gridB) {
    const char* fn = "MeshMorph.setGrids";
    checkGrid(gridA, fn, "gridA");
    checkGrid(gridB, fn, "gridB");
    checkTopology(gridA, gridB, fn, "gridA", "gridB");
    k_->ga = std::move(gridA);
    k_->gb = std::move(gridB);
}
MeshGrid MeshMorph::gridAt(double t) const {
    requireT(t, "MeshMorph.gridAt");
    return lerpGrid(k_->ga, k_->gb, t);
}
void MeshMorph::frame(double t, std::uint8_t* out) {
    requireT(t, "MeshMorph.frame");
    k_->render(t, 2, out);
}
void MeshMorph::frameAndWarps(double t, std::uint8_t* frame, std::uint8_t* warpA, std::uint8_t* warpB) {
    requireT(t, "MeshMorph.frameAndWarps");
    k_->warpOut[0] = warpA;
    k_->warpOut[1] = warpB;
    k_->render(t, 2, frame);  // throws nothing past the check above
    k_->warpOut[0] = k_->warpOut[1] = nullptr;
}
void MeshMorph::warpA(double t, std::uint8_t* out) {
    requireT(t, "MeshMorph.warpA");
    k_->render(t, 0, out);
}
void MeshMorph::warpB(double t, std::uint8_t* out) {
    requireT(t, "MeshMorph.warpB");
    k_->render(t, 1, out);
}
Image MeshMorph::frame(double t) { return renderedImage(k_->w, k_->h, [&](std::uint8_t* o) { frame(t, o); }); }
Image MeshMorph::warpA(double t) { return renderedImage(k_->w, k_->h, [&](std::uint8_t* o) { warpA(t, o); }); }
Image MeshMorph::warpB(double t) { return renderedImage(k_->w, k_->h, [&](std::uint8_t* o) { warpB(t, o); }); }

}  // namespace inbetween
