// SPDX-License-Identifier: MIT
// Feature-line morphing (inbetween/morph.hpp; Beier and Neely, Figs. 110-113, EQ 73).
//
// Speed: the per-line constants are computed once per frame; the per-pixel work runs row by
// row over flat float arrays (the kernel loops over x for one line at a time, so the SIMD
// path does 4 pixels per instruction); one weight per pixel and line serves both warps of a
// frame; images are held as float RGBA so a bilinear tap is one 4-lane load; every buffer
// lives in the morpher and is reused.
#include "inbetween/morph.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <utility>

#include "constants.hpp"
#include "morph_internal.hpp"
#include "parallel.hpp"

namespace inbetween {

using namespace morphing;  // the shared checks and pixel helpers
using detail::kPi;

// ---- feature lines -------------------------------------------------------------------------

std::vector<Segment> interpolateLines(const std::vector<LinePair>& lines, double t, LineInterpolation how) {
    const char* fn = "interpolateLines";
    checkLines(lines, fn, "lines");
    requireT(t, fn);
    std::vector<Segment> out(lines.size());
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const LinePair& l = lines[i];
        if (how == LineInterpolation::Endpoints) {
            out[i] = {l.a1 + (l.b1 - l.a1) * t, l.a2 + (l.b2 - l.a2) * t};
            continue;
        }
        // Centre, angle (the shorter way round) and length, each linearly.
        const glm::dvec2 ca = 0.5 * (l.a1 + l.a2), cb = 0.5 * (l.b1 + l.b2);
        const glm::dvec2 da = l.a2 - l.a1, db = l.b2 - l.b1;
        const double la = glm::length(da), lb = glm::length(db);
        const double tha = std::atan2(da.y, da.x);
        double turn = std::atan2(db.y, db.x) - tha;
        while (turn > kPi) turn -= 2 * kPi;
        while (turn <= -kPi) turn += 2 * kPi;
        const double th = tha + t * turn, len = la + (lb - la) * t, c = std::cos(th), s = std::sin(th);
        const glm::dvec2 centre = ca + (cb - ca) * t, half = 0.5 * len * glm::dvec2(c, s);
        out[i] = {centre - half, centre + half};
    }
    return out;
}

namespace detail {

// Per-line constants of one frame (Figs. 110-111, EQ 73), in double: each row derives its
// own float constants from them (RowLine).
struct LineConst {
    double p1x, p1y, vx, vy, l2, lenp;
    double q[2][6];  // per source: Q1.x, Q1.y, T.x, T.y, S'.x, S'.y (S' folds the mode's scale)
};

// One line's constants over one row y, in float for the kernel. Along the row every term of
// Fig. 110 is affine in x: with W = (x - P1.x, y - P1.y),
//   v = W.V / |V|^2           = x av + bv
//   cross(W, V) = u |V|       = x vy + bc
//   Q = Q1 + v T + cross S'   = x (qa.x, qa.y) + (qb.x, qb.y)  per source
// so a pixel costs two operations per term (the affine forms are computed here in double).
struct RowLine {
    float av, bv, vy, bc, l2, il2, lenp;
    float qa[2][2], qb[2][2];  // per source: slope and value at x = 0 of Q.x, Q.y

    RowLine(const LineConst& c, double y, int n) {
        const double wy = y - c.p1y;
        const double a = c.vx / c.l2, b = (wy * c.vy - c.p1x * c.vx) / c.l2, bcr = -c.p1x * c.vy - wy * c.vx;
        av = static_cast<float>(a);
        bv = static_cast<float>(b);
        vy = static_cast<float>(c.vy);
        bc = static_cast<float>(bcr);
        l2 = static_cast<float>(c.l2);
        il2 = static_cast<float>(1.0 / c.l2);
        lenp = static_cast<float>(c.lenp);
        for (int s = 0; s < 2; ++s)
            for (int k = 0; k < 2; ++k) {
                const double* q = c.q[s];
                qa[s][k] = s < n ? static_cast<float>(a * q[2 + k] + c.vy * q[4 + k]) : 0.0f;
                qb[s][k] = s < n ? static_cast<float>(q[k] + b * q[2 + k] + bcr * q[4 + k]) : 0.0f;
            }
    }
};

// One row's sums of EQ 73 over the lines, per x (w rounded up to 4): the weights and the
// weighted source points in A (x[0], y[0]) and B (x[1], y[1]). One per band of rows that runs
// at a time.
struct RowSums {
    std::vector<float> w, x[2], y[2];
    explicit RowSums(int wp) : w(wp), x{std::vector<float>(wp), std::vector<float>(wp)}, y{std::vector<float>(wp), std::vector<float>(wp)} {}
};

// The weight's parameters in float (EQ 73): a, b (and b as n + 0.5 half when it is one),
// and the clamps of the base (FeatureKernel::cap, weightFloor).
struct Weight {
    float a, b, cap, floor;
    int n;
    bool half;
};

struct FeatureKernel {
    int w = 0, h = 0, wp = 0;  // wp: w rounded up to 4 (the SIMD rows)
    std::vector<float> a, b;   // float RGBA
    std::vector<LinePair> lines;
    FeatureMorphOptions opt;
    // Reused per frame.
    std::vector<LineConst> lc;
    std::vector<float> xs;  // 0, 1, ..., wp - 1
    RowSums sums{0};
    std::uint8_t* warpOut[2] = {nullptr, nullptr};  // frameAndWarps: where the two warps go

    void init(int width, int height) {
        w = width;
        h = height;
        wp = (w + 3) & ~3;
        xs.resize(wp);
        for (int x = 0; x < wp; ++x) xs[x] = static_cast<float>(x);
        sums = RowSums(wp);
    }

    // Constants for intermediate segments `mid` and source segments src[0..n).
    void prepare(const std::vector<Segment>& mid, const std::vector<Segment>* src[2], int n) {
        lc.clear();
        for (std::size_t i = 0; i < mid.size(); ++i) {
            const glm::dvec2 v = mid[i].p2 - mid[i].p1;
            const double l2 = glm::dot(v, v), l = std::sqrt(l2);
            if (!(l > kSkipLength)) continue;  // a line that passes through zero length this frame
            LineConst c{};
            c.p1x = mid[i].p1.x;
            c.p1y = mid[i].p1.y;
            c.vx = v.x;
            c.vy = v.y;
            c.l2 = l2;
            c.lenp = std::pow(l, opt.p);  // EQ 73's length^p, once per line
            for (int s = 0; s < n; ++s) {
                const Segment& q = (*src[s])[i];
                const glm::dvec2 tq = q.p2 - q.p1;
                // cross(W, V) times this factor is u times the length of S = |T|:
                //   Absolute: Q = Q1 + v T + (cross / |V|) S / |T|;  Relative: (cross / |V|^2) S.
                const double f = opt.mode == LineMode::Absolute ? 1.0 / (l * glm::length(tq)) : 1.0 / l2;
                c.q[s][0] = q.p1.x;
                c.q[s][1] = q.p1.y;
                c.q[s][2] = tq.x;
                c.q[s][3] = tq.y;
                c.q[s][4] = tq.y * f;
                c.q[s][5] = -tq.x * f;
            }
            lc.push_back(c);
        }
    }

    // Weight bases are capped so base^b stays far below float overflow (only a tiny `a`
    // reaches the cap); the cap is the same for every line, so it never changes the ratios of
    // uncapped weights.
    float cap() const {
        const double n = std::max<std::size_t>(lc.size(), 1);
        return opt.b > 0 ? static_cast<float>(std::pow(1e30 / n, 1.0 / opt.b)) : 1.0f;
    }
    // And floored so base^b stays a normal float (>= 1e-36): a huge `a` (2.6e198 is Infinity
    // as a float) or short lines far away made every weight 0, and the warp 0 / 0. Bases
    // below the floor weigh alike, as they nearly do anyway.
    float weightFloor() const { return opt.b > 0 ? static_cast<float>(std::pow(1e-36, 1.0 / opt.b)) : 1.0f; }

    // One line's terms of EQ 73's sums over one row, for every x: the weight
    // (length^p / (a + dist))^b and the weighted source points Q (Figs. 110-111). The first
    // line of a row stores its terms (First), the others add theirs, in line order.
    //
    // dist is the distance from X to the segment P1 P2 (Beier-Neely: |u| beside the segment,
    // the distance to P1 before it, to P2 after it), computed for all three cases at once by
    // Pythagoras: dist^2 = u^2 + (e |V|)^2 with e = v - clamp(v, 0, 1), how far beyond the
    // segment X lies along it (0 beside it), and u = cross(W, V) / |V|:
    //   dist^2 = (cross^2 + (e |V|^2)^2) / |V|^2.
    template <int N, int B, bool First>
    void accumulateScalar(const RowLine& c, const Weight& k, RowSums& r) const {
        float* __restrict ws = r.w.data();
        float* __restrict ax = r.x[0].data();
        float* __restrict ay = r.y[0].data();
        float* __restrict bx = r.x[1].data();
        float* __restrict by = r.y[1].data();
        const float* __restrict xv = xs.data();
        // Constants in locals: the stores through the row pointers cannot alias them.
        const float av = c.av, bv = c.bv, vy = c.vy, bc = c.bc, l2 = c.l2, il2 = c.il2, lenp = c.lenp;
        const float qa0 = c.qa[0][0], qa1 = c.qa[0][1], qb0 = c.qb[0][0], qb1 = c.qb[0][1];
        const float qa2 = c.qa[1][0], qa3 = c.qa[1][1], qb2 = c.qb[1][0], qb3 = c.qb[1][1];
        const float a = k.a, capv = k.cap, floorv = k.floor;
        for (int x = 0; x < wp; ++x) {
            const float v = xv[x] * av + bv;   // Fig. 110's v
            const float cr = xv[x] * vy + bc;  // cross(W, V) = u |V|
            float vc = 0.0f < v ? v : 0.0f;
            vc = vc < 1.0f ? vc : 1.0f;
            const float g = (v - vc) * l2;
            const float d2 = (cr * cr + g * g) * il2;
            float base = lenp / (a + __builtin_sqrtf(d2));
            base = base < capv ? base : capv;
            base = floorv < base ? base : floorv;  // NaN too
            const float wgt = weightOf<B>(base, k);
            const float tax = wgt * (xv[x] * qa0 + qb0), tay = wgt * (xv[x] * qa1 + qb1);
            ws[x] = First ? wgt : ws[x] + wgt;
            ax[x] = First ? tax : ax[x] + tax;
            ay[x] = First ? tay : ay[x] + tay;
            if (N == 2) {
                const float tbx = wgt * (xv[x] * qa2 + qb2), tby = wgt * (xv[x] * qa3 + qb3);
                bx[x] = First ? tbx : bx[x] + tbx;
                by[x] = First ? tby : by[x] + tby;
            }
        }
    }

    // base^b: b = 2, 1 and 0 (B = 0, 1, 2), b an integer or half an odd integer (B = 3: by
    // squaring, times sqrt(base) for the half; within a few float ulps of pow), other b (B = 4).
    template <int B>
    static float weightOf(float base, const Weight& k) {
        if (B == 0) return base * base;
        if (B == 1) return base;
        if (B == 2) return 1.0f;
        if (B == 3) return powByParts(base, k);
        return std::pow(base, k.b);
    }
    static float powByParts(float base, const Weight& k) {
        float r = (k.n & 1) ? base : 1.0f, sq = base;
        for (int m = k.n >> 1; m; m >>= 1) {
            sq = sq * sq;
            if (m & 1) r = r * sq;
        }
        return k.half ? r * __builtin_sqrtf(base) : r;
    }
#if INBETWEEN_F4
    static F4 powByParts(F4 base, const Weight& k) {
        F4 r = (k.n & 1) ? base : f4splat(1.0f), sq = base;
        for (int m = k.n >> 1; m; m >>= 1) {
            sq = f4mul(sq, sq);
            if (m & 1) r = f4mul(r, sq);
        }
        return k.half ? f4mul(r, f4sqrt(base)) : r;
    }
    template <int B>
    static F4 weightOf(F4 base, const Weight& k) {
        if (B == 0) return f4mul(base, base);
        if (B == 1) return base;
        if (B == 2) return f4splat(1.0f);
        if (B == 3) return powByParts(base, k);
        float lanes[4];
        f4store(lanes, base);
        for (float& l : lanes) l = std::pow(l, k.b);
        return f4load(lanes);
    }

    // accumulateScalar() 4 pixels at a time: the same operations in the same order.
    template <int N, int B, bool First>
    void accumulateSimd(const RowLine& c, const Weight& k, RowSums& r) const {
        const F4 av = f4splat(c.av), bv = f4splat(c.bv), vy = f4splat(c.vy), bc = f4splat(c.bc);
        const F4 l2 = f4splat(c.l2), il2 = f4splat(c.il2), lenp = f4splat(c.lenp);
        const F4 a = f4splat(k.a), cp = f4splat(k.cap), fl = f4splat(k.floor);
        const F4 zero = f4splat(0.0f), one = f4splat(1.0f);
        F4 qa[2][2], qb[2][2];
        for (int s = 0; s < N; ++s)
            for (int j = 0; j < 2; ++j) {
                qa[s][j] = f4splat(c.qa[s][j]);
                qb[s][j] = f4splat(c.qb[s][j]);
            }
        float* sw = r.w.data();
        for (int x = 0; x < wp; x += 4) {
            const F4 xv = f4load(&xs[x]);
            const F4 v = f4add(f4mul(xv, av), bv);
            const F4 cr = f4add(f4mul(xv, vy), bc);
            const F4 vc = f4pmin(one, f4pmax(zero, v));  // (0 < v ? v : 0), then (< 1 ? : 1)
            const F4 g = f4mul(f4sub(v, vc), l2);
            const F4 d2 = f4mul(f4add(f4mul(cr, cr), f4mul(g, g)), il2);
            F4 base = f4div(lenp, f4add(a, f4sqrt(d2)));
            base = f4pmin(cp, base);  // base < cap ? base : cap
            base = f4pmax(fl, base);  // floor < base ? base : floor (NaN too)
            const F4 wgt = weightOf<B>(base, k);
            f4store(&sw[x], First ? wgt : f4add(f4load(&sw[x]), wgt));
            for (int s = 0; s < N; ++s) {
                const F4 tx = f4mul(wgt, f4add(f4mul(xv, qa[s][0]), qb[s][0]));
                const F4 ty = f4mul(wgt, f4add(f4mul(xv, qa[s][1]), qb[s][1]));
                float* px = r.x[s].data() + x;
                float* py = r.y[s].data() + x;
                f4store(px, First ? tx : f4add(f4load(px), tx));
                f4store(py, First ? ty : f4add(f4load(py), ty));
            }
        }
    }
#endif

    // EQ 73's sums of every line (lc, at least one) over row y.
    template <int N, int B>
    void accumulateRow(int y, bool simd, const Weight& k, RowSums& r) const {
        for (std::size_t i = 0; i < lc.size(); ++i) {
            const RowLine c(lc[i], y, N);
#if INBETWEEN_F4
            if (simd) {
                if (i == 0) accumulateSimd<N, B, true>(c, k, r);
                else accumulateSimd<N, B, false>(c, k, r);
                continue;
            }
#else
            (void)simd;
#endif
            if (i == 0) accumulateScalar<N, B, true>(c, k, r);
            else accumulateScalar<N, B, false>(c, k, r);
        }
    }

    // Warps src[0..n) (float RGBA) to the lines prepared, mixing them with weights mix[0..n):
    // n = 1 is one warp, n = 2 with (1 - t, t) a morph frame. Rows [y0, y1) into out (which
    // holds those rows only); r holds one row's sums (any RowSums sized by rowSums()).
    template <int N, int B>
    void runRows(const float* src[2], const float mix[2], std::uint8_t* out, int y0, int y1, RowSums& r) const {
        const bool simd = opt.simd;
        const double twice = 2.0 * opt.b;
        const Weight k{static_cast<float>(opt.a), static_cast<float>(opt.b), cap(), weightFloor(), static_cast<int>(opt.b),
                       twice == std::floor(twice) && twice != 2.0 * std::floor(opt.b)};
        const bool none = lc.empty();  // every line degenerate this frame: the identity
        for (int y = y0; y < y1; ++y) {
            const float fy = static_cast<float>(y);
            if (!none) accumulateRow<N, B>(y, simd, k, r);
            const std::size_t off = 4 * static_cast<std::size_t>(y - y0) * w;
            std::uint8_t* row = out + off;
            // With both warps wanted as well (frameAndWarps), their rows come from the same taps;
            // warpOut holds whole frames, so row y is at the same place for any band of rows.
            const std::size_t warpOff = 4 * static_cast<std::size_t>(y) * w;
            std::uint8_t* rowA = warpOut[0] ? warpOut[0] + warpOff : nullptr;
            std::uint8_t* rowB = warpOut[1] ? warpOut[1] + warpOff : nullptr;
#if INBETWEEN_F4
            if (simd) {
                resampleRowSimd<N>(src, mix, fy, none, r, row, rowA, rowB);
                continue;
            }
#endif
            for (int x = 0; x < w; ++x) {
                float qx[2], qy[2];
                for (int s = 0; s < N; ++s) {
                    if (none) {
                        qx[s] = xs[x];
                        qy[s] = fy;
                    } else {
                        const float inv = 1.0f / r.w[x];  // EQ 73's sum of weights
                        qx[s] = r.x[s][x] * inv;
                        qy[s] = r.y[s][x] * inv;
                    }
                }
                float c0[4], c1[4] = {0, 0, 0, 0};
                bilinear(src[0], w, h, qx[0], qy[0], c0);
                if (N == 2) bilinear(src[1], w, h, qx[1], qy[1], c1);
                for (int k = 0; k < 4; ++k) row[4 * x + k] = toByte(mix[0] * c0[k] + (N == 2 ? mix[1] * c1[k] : 0.0f));
                if (N == 2 && rowA)
                    for (int k = 0; k < 4; ++k) rowA[4 * x + k] = toByte(c0[k]);
                if (N == 2 && rowB)
                    for (int k = 0; k < 4; ++k) rowB[4 * x + k] = toByte(c1[k]);
            }
        }
    }

#if INBETWEEN_F4
    // The scalar loop of runRows() over one row, 4 pixels at a time: the source points
    // (the sums over the sum of weights), the bilinear taps (bilinear4) and the mix.
    template <int N>
    void resampleRowSimd(const float* src[2], const float mix[2], float fy, bool none, const RowSums& r, std::uint8_t* row,
                         std::uint8_t* rowA, std::uint8_t* rowB) const {
        const F4 one = f4splat(1.0f), yv = f4splat(fy), m0 = f4splat(mix[0]), m1 = f4splat(mix[1]);
        for (int x = 0; x < w; x += 4) {
            F4 qx[2], qy[2];
            const F4 inv = none ? one : f4div(one, f4load(&r.w[x]));
            for (int s = 0; s < N; ++s) {
                qx[s] = none ? f4load(&xs[x]) : f4mul(f4load(&r.x[s][x]), inv);
                qy[s] = none ? yv : f4mul(f4load(&r.y[s][x]), inv);
            }
            F4 c0[4], c1[4];
            bilinear4(src[0], w, h, qx[0], qy[0], c0);
            if (N == 2) bilinear4(src[1], w, h, qx[1], qy[1], c1);
            const int lanes = std::min(4, w - x);  // the row's last pixels: the padding is not stored
            for (int l = 0; l < lanes; ++l) {
                std::uint8_t* o = row + 4 * (x + l);
                if (N == 1) {
                    storeBytes(f4mul(m0, c0[l]), o);
                    continue;
                }
                storeBytes(f4add(f4mul(m0, c0[l]), f4mul(m1, c1[l])), o);
                if (rowA) storeBytes(c0[l], rowA + 4 * (x + l));
                if (rowB) storeBytes(c1[l], rowB + 4 * (x + l));
            }
        }
    }
#endif

    // Rows [y0, y1) in bands across the pool (inbetween/parallel.hpp), each band with its own
    // row sums: every row is computed on its own, so the bytes do not depend on the bands.
    // Bands of at least 16384 pixels; a smaller frame stays on the calling thread.
    template <int N, int B>
    void runBands(const float* src[2], const float mix[2], std::uint8_t* out, int y0, int y1) {
        const std::size_t rows = static_cast<std::size_t>(y1 - y0);
        const std::size_t grain = std::max<std::size_t>(1, 16384 / static_cast<std::size_t>(w));
        detail::parallel_for(rows, grain, [&](std::size_t b, std::size_t e) {
            std::uint8_t* band = out + 4 * b * static_cast<std::size_t>(w);
            const int from = y0 + static_cast<int>(b), to = y0 + static_cast<int>(e);
            if (b == 0 && e == rows) return runRows<N, B>(src, mix, band, from, to, sums);
            RowSums own(wp);
            runRows<N, B>(src, mix, band, from, to, own);
        });
    }

    template <int N>
    void run(const float* src[2], const float mix[2], std::uint8_t* out, int y0, int y1) {
        const double b = opt.b;
        if (b == 2.0) runBands<N, 0>(src, mix, out, y0, y1);
        else if (b == 1.0) runBands<N, 1>(src, mix, out, y0, y1);
        else if (b == 0.0) runBands<N, 2>(src, mix, out, y0, y1);
        else if (2.0 * b == std::floor(2.0 * b)) runBands<N, 3>(src, mix, out, y0, y1);  // 0.5, 1.5, 3, ...
        else runBands<N, 4>(src, mix, out, y0, y1);
    }

    // which: 0 = A, 1 = B, 2 = the dissolved frame.
    void render(double t, int which, std::uint8_t* out, int y0, int y1) {
        const std::vector<Segment> mid = interpolateLines(lines, t, opt.interpolation);
        std::vector<Segment> sa(lines.size()), sb(lines.size());
        for (std::size_t i = 0; i < lines.size(); ++i) {
            sa[i] = {lines[i].a1, lines[i].a2};
            sb[i] = {lines[i].b1, lines[i].b2};
        }
        if (which == 2) {
            const std::vector<Segment>* src[2] = {&sa, &sb};
            prepare(mid, src, 2);
            const float* img[2] = {a.data(), b.data()};
            const float mix[2] = {static_cast<float>(1.0 - t), static_cast<float>(t)};
            run<2>(img, mix, out, y0, y1);
        } else {
            const std::vector<Segment>* src[2] = {which == 0 ? &sa : &sb, nullptr};
            prepare(mid, src, 1);
            const float* img[2] = {which == 0 ? a.data() : b.data(), nullptr};
            const float mix[2] = {1.0f, 0.0f};
            run<1>(img, mix, out, y0, y1);
        }
    }
};

}  // namespace detail

Image featureWarp(const Image& src, const std::vector<Segment>& from, const std::vector<Segment>& to,
                  const FeatureMorphOptions& options) {
    const char* fn = "featureWarp";
    checkImage(src, fn, "src");
    checkSegments(from, fn, "from");
    checkSegments(to, fn, "to");
    if (from.size() != to.size())
        fail(fn, ": to must have as many lines as from (", from.size(), "), got ", to.size());
    checkOptions(options, fn);
    detail::FeatureKernel k;
    k.opt = options;
    k.init(src.width, src.height);
    k.a = toFloat(src);
    const std::vector<Segment>* s[2] = {&from, nullptr};
    k.prepare(to, s, 1);
    Image out{src.width, src.height, std::vector<std::uint8_t>(src.data.size())};
    const float* img[2] = {k.a.data(), nullptr};
    const float mix[2] = {1.0f, 0.0f};
    k.run<1>(img, mix, out.data.data(), 0, k.h);
    return out;
}

FeatureMorph::FeatureMorph(const Image& a, const Image& b, std::vector<LinePair> lines,
                           const FeatureMorphOptions& options) {
    const char* fn = "featureMorph";
    checkImage(a, fn, "imageA");
    checkImage(b, fn, "imageB");
    checkSameSize(a, b, fn, "imageA", "imageB");
    checkLines(lines, fn, "lines");
    checkOptions(options, fn);
    k_ = std::make_unique<detail::FeatureKernel>();
    k_->opt = options;
    k_->lines = std::move(lines);
    k_->init(a.width, a.height);
    k_->a = toFloat(a);
    k_->b = toFloat(b);
}
FeatureMorph::FeatureMorph(FeatureMorph&&) noexcept = default;
FeatureMorph& FeatureMorph::operator=(FeatureMorph&&) noexcept = default;
FeatureMorph::~FeatureMorph() = default;

int FeatureMorph::width() const { return k_->w; }
int FeatureMorph::height() const { return k_->h; }
const std::vector<LinePair>& FeatureMorph::lines() const { return k_->lines; }
const FeatureMorphOptions& FeatureMorph::options() const { return k_->opt; }

void FeatureMorph::setLines(std::vector<LinePair> lines) {
    checkLines(lines, "FeatureMorph.setLines", "lines");
    k_->lines = std::move(lines);
}
void FeatureMorph::setOptions(const FeatureMorphOptions& options) {
    checkOptions(options, "FeatureMorph.setOptions");
    k_->opt = options;
}
std::vector<Segment> FeatureMorph::linesAt(double t) const {
    requireT(t, "FeatureMorph.linesAt");
    return interpolateLines(k_->lines, t, k_->opt.interpolation);
}

void FeatureMorph::frame(double t, std::uint8_t* out) {
    requireT(t, "FeatureMorph.frame");
    k_->render(t, 2, out, 0, k_->h);
}
void FeatureMorph::warpA(double t, std::uint8_t* out) {
    requireT(t, "FeatureMorph.warpA");
    k_->render(t, 0, out, 0, k_->h);
}
void FeatureMorph::warpB(double t, std::uint8_t* out) {
    requireT(t, "FeatureMorph.warpB");
    k_->render(t, 1, out, 0, k_->h);
}
void FeatureMorph::frameAndWarps(double t, std::uint8_t* frame, std::uint8_t* warpA, std::uint8_t* warpB) {
    requireT(t, "FeatureMorph.frameAndWarps");
    k_->warpOut[0] = warpA;
    k_->warpOut[1] = warpB;
    try {
        k_->render(t, 2, frame, 0, k_->h);
    } catch (...) {
        k_->warpOut[0] = k_->warpOut[1] = nullptr;
        throw;
    }
    k_->warpOut[0] = k_->warpOut[1] = nullptr;
}
void FeatureMorph::frameRows(double t, int y0, int y1, std::uint8_t* out) {
    const char* fn = "FeatureMorph.frameRows";
    requireT(t, fn);
    if (y0 < 0 || y1 > k_->h || y0 >= y1)
        fail(fn, ": rows must satisfy 0 <= y0 < y1 <= height = ", k_->h, " (got ", y0, ", ", y1, ")");
    k_->render(t, 2, out, y0, y1);
}
Image FeatureMorph::frame(double t) { return renderedImage(k_->w, k_->h, [&](std::uint8_t* o) { frame(t, o); }); }
Image FeatureMorph::warpA(double t) { return renderedImage(k_->w, k_->h, [&](std::uint8_t* o) { warpA(t, o); }); }
Image FeatureMorph::warpB(double t) { return renderedImage(k_->w, k_->h, [&](std::uint8_t* o) { warpB(t, o); }); }

}  // namespace inbetween
