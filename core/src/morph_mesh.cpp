// SPDX-License-Identifier: MIT
// Two-pass mesh warping (inbetween/morph.hpp; Figs. 104-108): grids, their interpolation,
// and the mesh morph, with the same float RGBA kernels and buffers as the feature morph.
#include "inbetween/morph.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "morph_internal.hpp"
#include "parallel.hpp"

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

// The work space of one band of rows or columns: every thread has its own.
struct MeshScratch {
    Pchip sp;
    // Per pixel line of the band, the grid lines' crossings: the 1D map of that line goes from
    // mapFrom (output coordinate) to mapTo (input coordinate).
    std::vector<double> mapFrom, mapTo;
    std::vector<float> edges;       // pass 1: the source x of one row's pixel edges
    std::vector<float> rowA, rowB;  // pass 2: one row of the band, per warp

    // The map of one pixel line through (from[i], to[i]), dropping points that would fold
    // (from not increasing), into sp.
    void fitMap(const double* from, const double* to, int n) {
        sp.x.clear();
        sp.y.clear();
        for (int i = 0; i < n; ++i) {
            if (!sp.x.empty() && !(from[i] > sp.x.back() + 1e-9)) continue;
            sp.x.push_back(from[i]);
            sp.y.push_back(to[i]);
        }
        sp.fit();
    }

    // Grid line k of `lines` as a curve value(k, i) over along(k, i), i over its `knots`
    // grid points, sampled at the integer positions first .. first + count - 1: sample s goes
    // to out[(s - first) * lines + k] (one row of crossings per pixel line).
    template <class Along, class Value>
    void sampleLines(int lines, int knots, int first, int count, Along along, Value value, std::vector<double>& out) {
        out.resize(static_cast<std::size_t>(lines) * count);
        double* o = out.data();
        for (int k = 0; k < lines; ++k) {
            sp.x.resize(knots);
            sp.y.resize(knots);
            for (int i = 0; i < knots; ++i) {
                sp.x[i] = along(k, i);
                sp.y[i] = value(k, i);
            }
            sp.fit();
            sp.evalIncreasing(static_cast<double>(first), 1.0, count, 0.0,
                              [&](int s, double v) { o[static_cast<std::size_t>(s) * lines + k] = v; });
        }
    }
};

// The mesh warp as its two passes, each over a range of its own lines (Smythe 1990):
// pass 1 resamples rows of the source into the auxiliary image, pass 2 columns of the
// auxiliary image into the destination. A pixel of pass 1 reads one source row, through that
// row's map; a column of pass 2 reads one column of the auxiliary image. So bands of rows of
// pass 1, then bands of columns of pass 2, are independent (threads sharing the auxiliary
// image), and so is a band of columns of both passes (workers that share nothing: pass 1 made
// for just the columns that pass 2 reads). Every pixel is computed by the same operations
// whatever the bands.
struct MeshKernel {
    int w = 0, h = 0;
    std::vector<float> a, b;
    MeshGrid ga, gb;
    bool simd = true;
    // The first pass (float RGBA) of both warps for a band of n columns: row y holds A's
    // 4 n floats, then B's (8 n floats a row); a single warp (warpA, warpB, meshWarp) uses
    // rows of 8 w floats, A's half.
    std::vector<float> firstPass;
    // Pass 2, per warp: the auxiliary y of every destination pixel edge, column x's h + 1 at
    // x * (h + 1) (a band of columns writes its own part).
    std::vector<float> edgesA, edgesB;

    void init(int width, int height) {
        w = width;
        h = height;
        firstPass.resize(8u * static_cast<std::size_t>(w) * h);
        edgesA.resize(static_cast<std::size_t>(w) * (h + 1));
        edgesB.resize(edgesA.size());
    }

    // Pass 1 (Figs. 106-107) of the warp of src (float RGBA, w x h) from grid `from` to grid
    // `to`, rows [y0, y1), columns [x0, x1): auxiliary pixel (x, y) goes to
    // aux + (y - y0) * auxStride + 4 (x - x0).
    void firstPassRows(const float* src, const MeshGrid& from, const MeshGrid& to, int y0, int y1, int x0, int x1,
                       float* aux, std::ptrdiff_t auxStride, MeshScratch& s) const {
        const int cols = from.cols, rows = from.rows, n = y1 - y0, nx = x1 - x0;
        auto P = [&](const MeshGrid& g, int r, int c) { return g.points[static_cast<std::size_t>(r) * cols + c]; };
        // Grid column c as curves x(y) over the source rows' y: in the auxiliary grid (x of
        // `to`, y of `from`) and in the source (x of `from`).
        s.sampleLines(cols, rows, y0, n, [&](int c, int r) { return P(from, r, c).y; },
                      [&](int c, int r) { return P(to, r, c).x; }, s.mapFrom);
        s.sampleLines(cols, rows, y0, n, [&](int c, int r) { return P(from, r, c).y; },
                      [&](int c, int r) { return P(from, r, c).x; }, s.mapTo);
        s.edges.resize(static_cast<std::size_t>(nx) + 1);
        float* e = s.edges.data();
        for (int i = 0; i < n; ++i) {
            // Scanline y0 + i: auxiliary x -> source x through the columns' crossings, at the
            // band's pixel edges x0 - 0.5 .. x1 - 0.5.
            s.fitMap(&s.mapFrom[static_cast<std::size_t>(i) * cols], &s.mapTo[static_cast<std::size_t>(i) * cols], cols);
            s.sp.evalIncreasing(x0 - 0.5, 1.0, nx + 1, 1.0, [&](int k, double v) { e[k] = static_cast<float>(v); });
            const float* srow = src + 4 * static_cast<std::size_t>(y0 + i) * w;
            float* arow = aux + auxStride * i;
            if (simd)
                for (int x = 0; x < nx; ++x) boxAverage<true>(srow, 4, w, e[x], e[x + 1], arow + 4 * x);
            else
                for (int x = 0; x < nx; ++x) boxAverage<false>(srow, 4, w, e[x], e[x + 1], arow + 4 * x);
        }
    }

    // Pass 2 (Fig. 108), its maps: for columns [x0, x1) of the warp from `from` to `to`, the
    // auxiliary y of every destination pixel edge, h + 1 per column, column by column from
    // edges (column x0's).
    void columnEdges(const MeshGrid& from, const MeshGrid& to, int x0, int x1, MeshScratch& s, float* edges) const {
        const int cols = from.cols, rows = from.rows, n = x1 - x0;
        auto P = [&](const MeshGrid& g, int r, int c) { return g.points[static_cast<std::size_t>(r) * cols + c]; };
        // Grid row r as curves y(x) over the destination columns' x: in the destination (y of
        // `to`) and in the auxiliary grid (y of `from`), both at x of `to`.
        s.sampleLines(rows, cols, x0, n, [&](int r, int c) { return P(to, r, c).x; },
                      [&](int r, int c) { return P(to, r, c).y; }, s.mapFrom);
        s.sampleLines(rows, cols, x0, n, [&](int r, int c) { return P(to, r, c).x; },
                      [&](int r, int c) { return P(from, r, c).y; }, s.mapTo);
        const std::size_t es = static_cast<std::size_t>(h) + 1;
        for (int i = 0; i < n; ++i) {
            // Column x0 + i: destination y -> auxiliary y through the rows' crossings.
            s.fitMap(&s.mapFrom[static_cast<std::size_t>(i) * rows], &s.mapTo[static_cast<std::size_t>(i) * rows], rows);
            float* ex = &edges[static_cast<std::size_t>(i) * es];  // column-major: contiguous writes
            s.sp.evalIncreasing(-0.5, 1.0, h + 1, 1.0, [&](int k, double v) { ex[k] = static_cast<float>(v); });
        }
    }

    // Pass 2, row y of n columns: column i of the auxiliary image at aux + 4 i (rows auxStride
    // apart), its edges at edges[i * (h + 1)], resampled into out[4 i ..].
    void resampleRow(const float* aux, std::ptrdiff_t auxStride, const float* edges, int n, int y, float* out) const {
        const std::size_t es = static_cast<std::size_t>(h) + 1;
        const float* e = &edges[static_cast<std::size_t>(y)];  // e[i * es], e[i * es + 1]
        if (simd)
            for (int i = 0; i < n; ++i) boxAverage<true>(aux + 4 * i, auxStride, h, e[i * es], e[i * es + 1], out + 4 * i);
        else
            for (int i = 0; i < n; ++i) boxAverage<false>(aux + 4 * i, auxStride, h, e[i * es], e[i * es + 1], out + 4 * i);
    }

    // Pass 2 of both warps to the grid `mid`, columns [x0, x1): A's auxiliary column x0 at
    // auxA, B's at auxB (rows auxStride apart; auxB null for A's warp alone). Each destination
    // row of the band goes to sink(y, rowA, rowB), row by row (the columns' reads stay in a few
    // neighbouring rows: cache-friendly).
    template <class Sink>
    void secondPassColumns(const float* auxA, const float* auxB, std::ptrdiff_t auxStride, const MeshGrid& fromA,
                           const MeshGrid& fromB, const MeshGrid& mid, int x0, int x1, MeshScratch& s,
                           Sink&& sink) {
        const int n = x1 - x0;
        const std::size_t rowN = 4u * static_cast<std::size_t>(n);
        float* ea = edgesA.data() + static_cast<std::size_t>(x0) * (h + 1);
        float* eb = edgesB.data() + static_cast<std::size_t>(x0) * (h + 1);
        columnEdges(fromA, mid, x0, x1, s, ea);
        if (auxB) columnEdges(fromB, mid, x0, x1, s, eb);
        s.rowA.resize(rowN);
        s.rowB.resize(auxB ? rowN : 0);
        for (int y = 0; y < h; ++y) {
            resampleRow(auxA, auxStride, ea, n, y, s.rowA.data());
            if (auxB) resampleRow(auxB, auxStride, eb, n, y, s.rowB.data());
            sink(y, static_cast<const float*>(s.rowA.data()), static_cast<const float*>(s.rowB.data()));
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

    // Columns [x0, x1) of the first pass of both warps at t, every row, into firstPass: row y
    // holds A's 4 (x1 - x0) floats, then B's. Bands of rows in parallel.
    void firstPassColumns(double t, int x0, int x1) {
        const MeshGrid mid = lerpGrid(ga, gb, t);
        const int n = x1 - x0;
        const std::ptrdiff_t stride = 8 * static_cast<std::ptrdiff_t>(n);
        float* out = firstPass.data();
        parallel_for(static_cast<std::size_t>(h), static_cast<std::size_t>(std::max(1, kPixelsPerTask / n)),
                     [&](auto i0, auto i1) {
                         MeshScratch s;
                         const int y0 = static_cast<int>(i0), y1 = static_cast<int>(i1);
                         float* o = out + stride * y0;
                         firstPassRows(a.data(), ga, mid, y0, y1, x0, x1, o, stride, s);
                         firstPassRows(b.data(), gb, mid, y0, y1, x0, x1, o + 4 * n, stride, s);
                     });
    }

    // Columns [x0, x1) of the frame at t from the first pass `aux` (A's column x0 at aux, B's
    // at aux + bOffset, rows auxStride apart) into out (column x0 of row y at out + y *
    // outStride), dissolved; warpA / warpB (if not null, laid out like out) get the warps.
    void frameBand(double t, const float* aux, std::ptrdiff_t bOffset, std::ptrdiff_t auxStride, int x0, int x1,
                   std::uint8_t* out, std::ptrdiff_t outStride, std::uint8_t* warpA = nullptr,
                   std::uint8_t* warpB = nullptr) {
        const MeshGrid mid = lerpGrid(ga, gb, t);
        const float u = static_cast<float>(1.0 - t), v = static_cast<float>(t);
        const std::size_t grain = static_cast<std::size_t>(std::max(1, kPixelsPerTask / h));
        parallel_for(static_cast<std::size_t>(x1 - x0), grain, [&](auto i0, auto i1) {
            MeshScratch s;
            const int b0 = x0 + static_cast<int>(i0), b1 = x0 + static_cast<int>(i1);
            const std::ptrdiff_t at = 4 * static_cast<std::ptrdiff_t>(i0);
            const std::size_t rowN = 4u * static_cast<std::size_t>(b1 - b0);
            secondPassColumns(aux + at, aux + bOffset + at, auxStride, ga, gb, mid, b0, b1, s,
                              [&](int y, const float* ra, const float* rb) {
                                  const std::ptrdiff_t o = outStride * y + at;
                                  toBytes(ra, rb, u, v, rowN, out + o, simd);
                                  if (warpA) toBytes(ra, ra, 1.0f, 0.0f, rowN, warpA + o, simd);
                                  if (warpB) toBytes(rb, rb, 1.0f, 0.0f, rowN, warpB + o, simd);
                              });
        });
    }

    // The whole warp of src from grid `from` to grid `to`, rounded, into out (w x h RGBA8):
    // pass 1 into the first half of firstPass's rows, then pass 2.
    void warp(const float* src, const MeshGrid& from, const MeshGrid& to, std::uint8_t* out) {
        const std::ptrdiff_t stride = 8 * static_cast<std::ptrdiff_t>(w);
        float* aux = firstPass.data();
        parallel_for(static_cast<std::size_t>(h), static_cast<std::size_t>(std::max(1, kPixelsPerTask / w)),
                     [&](auto i0, auto i1) {
                         MeshScratch s;
                         firstPassRows(src, from, to, static_cast<int>(i0), static_cast<int>(i1), 0, w,
                                       aux + stride * static_cast<std::ptrdiff_t>(i0), stride, s);
                     });
        const std::ptrdiff_t outStride = 4 * static_cast<std::ptrdiff_t>(w);
        parallel_for(static_cast<std::size_t>(w), static_cast<std::size_t>(std::max(1, kPixelsPerTask / h)),
                     [&](auto i0, auto i1) {
                         MeshScratch s;
                         const int b0 = static_cast<int>(i0), b1 = static_cast<int>(i1);
                         const std::size_t rowN = 4u * static_cast<std::size_t>(b1 - b0);
                         secondPassColumns(aux + 4 * b0, nullptr, stride, from, from, to, b0, b1, s,
                                           [&](int y, const float* r, const float*) {
                                               toBytes(r, r, 1.0f, 0.0f, rowN, out + outStride * y + 4 * b0, simd);
                                           });
                     });
    }

    // which: 0 = A warped, 1 = B warped, 2 = the dissolved frame (with both warps rounded into
    // warpA / warpB when not null).
    void render(double t, int which, std::uint8_t* out, std::uint8_t* warpA = nullptr, std::uint8_t* warpB = nullptr) {
        if (which != 2) {
            const MeshGrid mid = lerpGrid(ga, gb, t);
            warp(which == 0 ? a.data() : b.data(), which == 0 ? ga : gb, mid, out);
            return;
        }
        frameColumns(t, 0, w, out, 4 * static_cast<std::ptrdiff_t>(w), warpA, warpB);
    }

    // Columns [x0, x1) of the frame at t: pass 1 for just those columns (every row), then
    // pass 2 over them; out as for frameBand.
    void frameColumns(double t, int x0, int x1, std::uint8_t* out, std::ptrdiff_t outStride,
                      std::uint8_t* warpA = nullptr, std::uint8_t* warpB = nullptr) {
        const std::ptrdiff_t n = x1 - x0;
        firstPassColumns(t, x0, x1);
        frameBand(t, firstPass.data(), 4 * n, 8 * n, x0, x1, out, outStride, warpA, warpB);
    }

    // Pixels of one task of parallel_for (a band of rows or columns): enough to outweigh its
    // start and its grid lines' sampling.
    static constexpr int kPixelsPerTask = 16384;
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
    k.warp(f.data(), from, to, out.data.data());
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
    k_->render(t, 2, frame, warpA, warpB);
}
void MeshMorph::warpA(double t, std::uint8_t* out) {
    requireT(t, "MeshMorph.warpA");
    k_->render(t, 0, out);
}
void MeshMorph::warpB(double t, std::uint8_t* out) {
    requireT(t, "MeshMorph.warpB");
    k_->render(t, 1, out);
}
void MeshMorph::frameColumns(double t, int x0, int x1, std::uint8_t* out) {
    const char* fn = "MeshMorph.frameColumns";
    requireT(t, fn);
    if (x0 < 0 || x1 > k_->w || x0 >= x1)
        fail(fn, ": columns must satisfy 0 <= x0 < x1 <= width = ", k_->w, " (got ", x0, ", ", x1, ")");
    k_->frameColumns(t, x0, x1, out, 4 * static_cast<std::ptrdiff_t>(x1 - x0));
}
Image MeshMorph::frame(double t) { return renderedImage(k_->w, k_->h, [&](std::uint8_t* o) { frame(t, o); }); }
Image MeshMorph::warpA(double t) { return renderedImage(k_->w, k_->h, [&](std::uint8_t* o) { warpA(t, o); }); }
Image MeshMorph::warpB(double t) { return renderedImage(k_->w, k_->h, [&](std::uint8_t* o) { warpB(t, o); }); }

}  // namespace inbetween
