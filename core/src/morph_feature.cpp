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

// Per-line constants of one frame, in float for the kernel (Figs. 110-111, EQ 73).
struct LineConst {
    float p1x, p1y, p2x, p2y, vx, vy, invL2, lenp;
    float q[2][6];  // per source: Q1.x, Q1.y, T.x, T.y, S'.x, S'.y (S' folds the mode's scale)
};

// One row's sums of EQ 73 over the lines, per x (w rounded up to 4): the weights and the
// weighted source points in A (x[0], y[0]) and B (x[1], y[1]). One per band of rows that runs
// at a time.
struct RowSums {
    std::vector<float> w, x[2], y[2];
    explicit RowSums(int wp) : w(wp), x{std::vector<float>(wp), std::vector<float>(wp)}, y{std::vector<float>(wp), std::vector<float>(wp)} {}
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
            c.p1x = static_cast<float>(mid[i].p1.x);
            c.p1y = static_cast<float>(mid[i].p1.y);
            c.p2x = static_cast<float>(mid[i].p2.x);
            c.p2y = static_cast<float>(mid[i].p2.y);
            c.vx = static_cast<float>(v.x);
            c.vy = static_cast<float>(v.y);
            c.invL2 = static_cast<float>(1.0 / l2);
            c.lenp = static_cast<float>(std::pow(l, opt.p));
            for (int s = 0; s < n; ++s) {
                const Segment& q = (*src[s])[i];
                const glm::dvec2 tq = q.p2 - q.p1;
                // cross(W, V) times this factor is u times the length of S = |T|:
                //   Absolute: Q = Q1 + v T + (cross / |V|) S / |T|;  Relative: (cross / |V|^2) S.
                const double f = opt.mode == LineMode::Absolute ? 1.0 / (l * glm::length(tq)) : 1.0 / l2;
                c.q[s][0] = static_cast<float>(q.p1.x);
                c.q[s][1] = static_cast<float>(q.p1.y);
                c.q[s][2] = static_cast<float>(tq.x);
                c.q[s][3] = static_cast<float>(tq.y);
                c.q[s][4] = static_cast<float>(tq.y * f);
                c.q[s][5] = static_cast<float>(-tq.x * f);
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
    template <int N, int B, bool First>
    void accumulateScalar(const LineConst& c, float y, float a, float bexp, float capv, float floorv, RowSums& r) const {
        const float wy = y - c.p1y, wy2 = y - c.p2y;
        float* __restrict ws = r.w.data();
        float* __restrict ax = r.x[0].data();
        float* __restrict ay = r.y[0].data();
        float* __restrict bx = r.x[1].data();
        float* __restrict by = r.y[1].data();
        const float* __restrict xv = xs.data();
        // Constants in locals: the stores through the row pointers cannot alias them.
        const float p1x = c.p1x, p2x = c.p2x, vx = c.vx, vy = c.vy, il2 = c.invL2, lenp = c.lenp;
        const float qa0 = c.q[0][0], qa1 = c.q[0][1], qa2 = c.q[0][2], qa3 = c.q[0][3], qa4 = c.q[0][4], qa5 = c.q[0][5];
        const float qb0 = c.q[1][0], qb1 = c.q[1][1], qb2 = c.q[1][2], qb3 = c.q[1][3], qb4 = c.q[1][4], qb5 = c.q[1][5];
        const float wyy = wy * wy, wyy2 = wy2 * wy2, wyvy = wy * vy, wyvx = wy * vx;
        for (int x = 0; x < wp; ++x) {
            const float wx = xv[x] - p1x;
            const float v = (wx * vx + wyvy) * il2;  // Fig. 110, parenthesised
            const float cr = wx * vy - wyvx;         // cross(W, V) = u |V|
            const float wx2 = xv[x] - p2x;
            const float dOn = cr * cr * il2, dBefore = wx * wx + wyy, dAfter = wx2 * wx2 + wyy2;
            const float d2 = v < 0.0f ? dBefore : (v > 1.0f ? dAfter : dOn);
            float base = lenp / (a + __builtin_sqrtf(d2));
            base = base < capv ? base : capv;
            base = base > floorv ? base : floorv;  // NaN too
            float wgt;
            if (B == 0) wgt = base * base;  // b = 2
            else if (B == 1) wgt = base;    // b = 1
            else if (B == 2) wgt = 1.0f;    // b = 0
            else wgt = std::pow(base, bexp);
            const float tax = wgt * (qa0 + v * qa2 + cr * qa4), tay = wgt * (qa1 + v * qa3 + cr * qa5);
            ws[x] = First ? wgt : ws[x] + wgt;
            ax[x] = First ? tax : ax[x] + tax;
            ay[x] = First ? tay : ay[x] + tay;
            if (N == 2) {
                const float tbx = wgt * (qb0 + v * qb2 + cr * qb4), tby = wgt * (qb1 + v * qb3 + cr * qb5);
                bx[x] = First ? tbx : bx[x] + tbx;
                by[x] = First ? tby : by[x] + tby;
            }
        }
    }

#if INBETWEEN_F4
    // accumulateScalar() 4 pixels at a time: the same operations in the same order.
    template <int N, int B, bool First>
    void accumulateSimd(const LineConst& c, float y, float a, float bexp, float capv, float floorv, RowSums& r) const {
        const F4 p1x = f4splat(c.p1x), p2x = f4splat(c.p2x);
        const F4 wy = f4splat(y - c.p1y), wy2 = f4splat(y - c.p2y);
        const F4 vx = f4splat(c.vx), vy = f4splat(c.vy), il2 = f4splat(c.invL2);
        const F4 lenp = f4splat(c.lenp), av = f4splat(a), cp = f4splat(capv), fl = f4splat(floorv);
        const F4 zero = f4splat(0.0f), one = f4splat(1.0f);
        const F4 wyvy = f4mul(wy, vy), wyvx = f4mul(wy, vx);
        const F4 wyy = f4mul(wy, wy), wyy2 = f4mul(wy2, wy2);
        F4 q[2][6];
        for (int s = 0; s < N; ++s)
            for (int k = 0; k < 6; ++k) q[s][k] = f4splat(c.q[s][k]);
        float* sw = r.w.data();
        for (int x = 0; x < wp; x += 4) {
            const F4 xv = f4load(&xs[x]);
            const F4 wx = f4sub(xv, p1x);
            const F4 v = f4mul(f4add(f4mul(wx, vx), wyvy), il2);
            const F4 cr = f4sub(f4mul(wx, vy), wyvx);
            const F4 wx2 = f4sub(xv, p2x);
            const F4 dBefore = f4add(f4mul(wx, wx), wyy);
            const F4 dAfter = f4add(f4mul(wx2, wx2), wyy2);
            const F4 dOn = f4mul(f4mul(cr, cr), il2);
            F4 d2 = f4select(f4gt(v, one), dAfter, dOn);
            d2 = f4select(f4lt(v, zero), dBefore, d2);
            F4 base = f4div(lenp, f4add(av, f4sqrt(d2)));
            base = f4pmin(cp, base);  // base < cap ? base : cap
            base = f4pmax(fl, base);  // floor < base ? base : floor (NaN too)
            F4 wgt;
            if (B == 0) wgt = f4mul(base, base);
            else if (B == 1) wgt = base;
            else if (B == 2) wgt = one;
            else {
                float lanes[4];
                f4store(lanes, base);
                for (float& l : lanes) l = std::pow(l, bexp);
                wgt = f4load(lanes);
            }
            f4store(&sw[x], First ? wgt : f4add(f4load(&sw[x]), wgt));
            for (int s = 0; s < N; ++s) {
                const F4 qx = f4add(f4add(q[s][0], f4mul(v, q[s][2])), f4mul(cr, q[s][4]));
                const F4 qy = f4add(f4add(q[s][1], f4mul(v, q[s][3])), f4mul(cr, q[s][5]));
                float* px = r.x[s].data() + x;
                float* py = r.y[s].data() + x;
                f4store(px, First ? f4mul(wgt, qx) : f4add(f4load(px), f4mul(wgt, qx)));
                f4store(py, First ? f4mul(wgt, qy) : f4add(f4load(py), f4mul(wgt, qy)));
            }
        }
    }
#endif

    // EQ 73's sums of every line (lc, at least one) over row y.
    template <int N, int B>
    void accumulateRow(float y, bool simd, float a, float bexp, float capv, float floorv, RowSums& r) const {
#if INBETWEEN_F4
        if (simd) {
            accumulateSimd<N, B, true>(lc[0], y, a, bexp, capv, floorv, r);
            for (std::size_t i = 1; i < lc.size(); ++i) accumulateSimd<N, B, false>(lc[i], y, a, bexp, capv, floorv, r);
            return;
        }
#else
        (void)simd;
#endif
        accumulateScalar<N, B, true>(lc[0], y, a, bexp, capv, floorv, r);
        for (std::size_t i = 1; i < lc.size(); ++i) accumulateScalar<N, B, false>(lc[i], y, a, bexp, capv, floorv, r);
    }

    // Warps src[0..n) (float RGBA) to the lines prepared, mixing them with weights mix[0..n):
    // n = 1 is one warp, n = 2 with (1 - t, t) a morph frame. Rows [y0, y1) into out (which
    // holds those rows only); r holds one row's sums (any RowSums sized by rowSums()).
    template <int N, int B>
    void runRows(const float* src[2], const float mix[2], std::uint8_t* out, int y0, int y1, RowSums& r) const {
        const bool simd = opt.simd;
        const float a = static_cast<float>(opt.a), bexp = static_cast<float>(opt.b), capv = cap(), floorv = weightFloor();
        const bool none = lc.empty();  // every line degenerate this frame: the identity
        for (int y = y0; y < y1; ++y) {
            const float fy = static_cast<float>(y);
            if (!none) accumulateRow<N, B>(fy, simd, a, bexp, capv, floorv, r);
            const std::size_t off = 4 * static_cast<std::size_t>(y - y0) * w;
            std::uint8_t* row = out + off;
            // With both warps wanted as well (frameAndWarps), their rows come from the same taps.
            std::uint8_t* rowA = warpOut[0] ? warpOut[0] + off : nullptr;
            std::uint8_t* rowB = warpOut[1] ? warpOut[1] + off : nullptr;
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

    template <int N>
    void run(const float* src[2], const float mix[2], std::uint8_t* out, int y0, int y1) {
        const double b = opt.b;
        if (b == 2.0) runRows<N, 0>(src, mix, out, y0, y1, sums);
        else if (b == 1.0) runRows<N, 1>(src, mix, out, y0, y1, sums);
        else if (b == 0.0) runRows<N, 2>(src, mix, out, y0, y1, sums);
        else runRows<N, 3>(src, mix, out, y0, y1, sums);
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
