// Image morphing (inbetween/morph.hpp): feature lines (Figs. 110-113, EQ 73), two-pass mesh
// warping (Figs. 104-108), cross-dissolve and sequences (Fig. 109).
//
// Speed: the per-line constants are computed once per frame; the per-pixel work runs row by
// row over flat float arrays (the feature kernel loops over x for one line at a time, so the
// SIMD path below does 4 pixels per instruction); one weight per pixel
// and line serves both warps of a frame; images are held as float RGBA so a bilinear tap is
// one 4-lane load; every buffer lives in the morpher and is reused.
#include "inbetween/morph.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <utility>

#include "check.hpp"

// 4-lane float SIMD: WASM SIMD128 (the -msimd128 build) or SSE2 (every x86-64), behind one
// set of names; the scalar loops are the fallback (and FeatureMorphOptions::simd = false).
// Both do the same operations in the same order, so they give the same bytes.
#if defined(__wasm_simd128__)
#include <wasm_simd128.h>
#define INBETWEEN_MORPH_SIMD 1
namespace inbetween { namespace {
using f4 = v128_t;
inline f4 f4splat(float v) { return wasm_f32x4_splat(v); }
inline f4 f4load(const float* p) { return wasm_v128_load(p); }
inline void f4store(float* p, f4 v) { wasm_v128_store(p, v); }
inline f4 f4add(f4 a, f4 b) { return wasm_f32x4_add(a, b); }
inline f4 f4sub(f4 a, f4 b) { return wasm_f32x4_sub(a, b); }
inline f4 f4mul(f4 a, f4 b) { return wasm_f32x4_mul(a, b); }
inline f4 f4div(f4 a, f4 b) { return wasm_f32x4_div(a, b); }
inline f4 f4sqrt(f4 a) { return wasm_f32x4_sqrt(a); }
inline f4 f4min(f4 a, f4 b) { return wasm_f32x4_min(a, b); }
inline f4 f4max(f4 a, f4 b) { return wasm_f32x4_max(a, b); }
inline f4 f4lt(f4 a, f4 b) { return wasm_f32x4_lt(a, b); }
inline f4 f4gt(f4 a, f4 b) { return wasm_f32x4_gt(a, b); }
inline f4 f4select(f4 mask, f4 a, f4 b) { return wasm_v128_bitselect(a, b, mask); }  // mask ? a : b
// Four float channels (already clamped to [0, 255.5)) -> four bytes, truncated.
inline void f4storeBytes(f4 v, std::uint8_t* out) {
    const v128_t i = wasm_i32x4_trunc_sat_f32x4(v);
    const v128_t s = wasm_u16x8_narrow_i32x4(i, i);
    wasm_v128_store32_lane(out, wasm_u8x16_narrow_i16x8(s, s), 0);
}
}}  // namespace inbetween::(anonymous)
#elif defined(__SSE2__)
#include <emmintrin.h>
#define INBETWEEN_MORPH_SIMD 1
namespace inbetween { namespace {
using f4 = __m128;
inline f4 f4splat(float v) { return _mm_set1_ps(v); }
inline f4 f4load(const float* p) { return _mm_loadu_ps(p); }
inline void f4store(float* p, f4 v) { _mm_storeu_ps(p, v); }
inline f4 f4add(f4 a, f4 b) { return _mm_add_ps(a, b); }
inline f4 f4sub(f4 a, f4 b) { return _mm_sub_ps(a, b); }
inline f4 f4mul(f4 a, f4 b) { return _mm_mul_ps(a, b); }
inline f4 f4div(f4 a, f4 b) { return _mm_div_ps(a, b); }
inline f4 f4sqrt(f4 a) { return _mm_sqrt_ps(a); }
inline f4 f4min(f4 a, f4 b) { return _mm_min_ps(a, b); }
inline f4 f4max(f4 a, f4 b) { return _mm_max_ps(a, b); }
inline f4 f4lt(f4 a, f4 b) { return _mm_cmplt_ps(a, b); }
inline f4 f4gt(f4 a, f4 b) { return _mm_cmpgt_ps(a, b); }
inline f4 f4select(f4 mask, f4 a, f4 b) { return _mm_or_ps(_mm_and_ps(mask, a), _mm_andnot_ps(mask, b)); }
inline void f4storeBytes(f4 v, std::uint8_t* out) {
    const __m128i i = _mm_cvttps_epi32(v);
    const __m128i s = _mm_packs_epi32(i, i);
    const int b = _mm_cvtsi128_si32(_mm_packus_epi16(s, s));
    std::memcpy(out, &b, 4);
}
}}  // namespace inbetween::(anonymous)
#else
#define INBETWEEN_MORPH_SIMD 0
#endif


namespace inbetween {
namespace {

using detail::fail;

constexpr double kMinLength = 1e-9;    // shorter input lines are rejected
constexpr double kSkipLength = 1e-6;   // shorter intermediate lines are left out of a frame

bool finite2(const glm::dvec2& p) { return std::isfinite(p.x) && std::isfinite(p.y); }

void requireT(double t, const char* fn) { detail::requireFinite(t, fn, "t"); }

void checkSameSize(const Image& a, const Image& b, const char* fn, const char* an, const char* bn) {
    if (a.width != b.width || a.height != b.height)
        fail(fn, ": ", bn, " is ", b.width, " x ", b.height, " but ", an, " is ", a.width, " x ", a.height,
             ": the images must have the same size (scale one to the other first)");
}

void checkOptions(const FeatureMorphOptions& o, const char* fn) {
    if (!(std::isfinite(o.a) && o.a > 0.0)) fail(fn, ": options.a must be a finite number > 0 (got ", o.a, ")");
    if (!(std::isfinite(o.b) && o.b >= 0.0 && o.b <= 8.0)) fail(fn, ": options.b must be in [0, 8] (got ", o.b, ")");
    if (!(std::isfinite(o.p) && o.p >= 0.0 && o.p <= 4.0)) fail(fn, ": options.p must be in [0, 4] (got ", o.p, ")");
    if (o.mode != LineMode::Absolute && o.mode != LineMode::Relative) fail(fn, ": options.mode is not a LineMode");
    if (o.interpolation != LineInterpolation::Endpoints && o.interpolation != LineInterpolation::CenterAngleLength)
        fail(fn, ": options.interpolation is not a LineInterpolation");
}

void checkSegment(const glm::dvec2& p1, const glm::dvec2& p2, const char* fn, const char* arg, std::size_t i,
                  const char* which) {
    if (!finite2(p1) || !finite2(p2)) fail(fn, ": ", arg, "[", i, "].", which, " has a NaN or infinite coordinate");
    const double len = glm::length(p2 - p1);
    if (!(len > kMinLength))
        fail(fn, ": ", arg, "[", i, "].", which, " has zero length (its two endpoints coincide at (", p1.x, ", ", p1.y,
             "))");
}

void checkLines(const std::vector<LinePair>& lines, const char* fn, const char* arg) {
    if (lines.empty()) fail(fn, ": ", arg, " needs at least 1 line pair (got 0)");
    for (std::size_t i = 0; i < lines.size(); ++i) {
        checkSegment(lines[i].a1, lines[i].a2, fn, arg, i, "a");
        checkSegment(lines[i].b1, lines[i].b2, fn, arg, i, "b");
    }
}

void checkSegments(const std::vector<Segment>& s, const char* fn, const char* arg) {
    if (s.empty()) fail(fn, ": ", arg, " needs at least 1 line (got 0)");
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (!finite2(s[i].p1) || !finite2(s[i].p2)) fail(fn, ": ", arg, "[", i, "] has a NaN or infinite coordinate");
        if (!(glm::length(s[i].p2 - s[i].p1) > kMinLength)) fail(fn, ": ", arg, "[", i, "] has zero length");
    }
}

// Float RGBA copy of an image.
std::vector<float> toFloat(const Image& im) {
    std::vector<float> f(im.data.size());
    for (std::size_t i = 0; i < f.size(); ++i) f[i] = im.data[i];
    return f;
}

inline std::uint8_t toByte(float v) {
    v += 0.5f;  // round half up
    v = v < 0.0f ? 0.0f : (v > 255.0f ? 255.0f : v);
    return static_cast<std::uint8_t>(v);
}

// Bilinear tap of a float RGBA image, coordinates clamped to the pixel centres' range.
inline void bilinear(const float* img, int w, int h, float x, float y, float out[4]) {
    x = std::min(std::max(x, 0.0f), static_cast<float>(w - 1));
    y = std::min(std::max(y, 0.0f), static_cast<float>(h - 1));
    int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
    if (x0 > w - 2) x0 = std::max(w - 2, 0);
    if (y0 > h - 2) y0 = std::max(h - 2, 0);
    const float fx = x - static_cast<float>(x0), fy = y - static_cast<float>(y0);
    const std::ptrdiff_t dx = w > 1 ? 4 : 0, dy = h > 1 ? 4 * static_cast<std::ptrdiff_t>(w) : 0;
    const float* p00 = img + 4 * (static_cast<std::ptrdiff_t>(y0) * w + x0);
    const float* p10 = p00 + dx;
    const float* p01 = p00 + dy;
    const float* p11 = p01 + dx;
    for (int c = 0; c < 4; ++c) {
        const float top = p00[c] + fx * (p10[c] - p00[c]);
        const float bot = p01[c] + fx * (p11[c] - p01[c]);
        out[c] = top + fy * (bot - top);
    }
}

#if INBETWEEN_MORPH_SIMD
inline f4 bilinearSimd(const float* img, int w, int h, float x, float y) {
    x = std::min(std::max(x, 0.0f), static_cast<float>(w - 1));
    y = std::min(std::max(y, 0.0f), static_cast<float>(h - 1));
    int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
    if (x0 > w - 2) x0 = std::max(w - 2, 0);
    if (y0 > h - 2) y0 = std::max(h - 2, 0);
    const f4 fx = f4splat(x - static_cast<float>(x0));
    const f4 fy = f4splat(y - static_cast<float>(y0));
    const std::ptrdiff_t dx = w > 1 ? 4 : 0, dy = h > 1 ? 4 * static_cast<std::ptrdiff_t>(w) : 0;
    const float* p = img + 4 * (static_cast<std::ptrdiff_t>(y0) * w + x0);
    const f4 p00 = f4load(p), p10 = f4load(p + dx);
    const f4 p01 = f4load(p + dy), p11 = f4load(p + dy + dx);
    const f4 top = f4add(p00, f4mul(fx, f4sub(p10, p00)));
    const f4 bot = f4add(p01, f4mul(fx, f4sub(p11, p01)));
    return f4add(top, f4mul(fy, f4sub(bot, top)));
}

// Four float channels -> four bytes, rounded half up, saturated.
inline void storeBytes(f4 v, std::uint8_t* out) {
    v = f4min(f4max(f4add(v, f4splat(0.5f)), f4splat(0.0f)), f4splat(255.0f));
    f4storeBytes(v, out);
}
#endif

}  // namespace

// ---- images --------------------------------------------------------------------------------

void checkImage(const Image& image, const char* fn, const char* arg) {
    if (image.width <= 0 || image.height <= 0)
        fail(fn, ": ", arg, " must not be empty (got ", image.width, " x ", image.height, ")");
    if (image.width > 16384 || image.height > 16384)
        fail(fn, ": ", arg, " must be at most 16384 pixels wide and high (got ", image.width, " x ", image.height, ")");
    const std::size_t need = 4u * static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
    if (image.data.size() != need)
        fail(fn, ": ", arg, ".data must hold 4 * width * height = ", need, " bytes (got ", image.data.size(), ")");
}

glm::vec4 sampleBilinear(const Image& image, double x, double y) {
    const char* fn = "sampleBilinear";
    checkImage(image, fn, "image");
    detail::requireFinite(x, fn, "x");
    detail::requireFinite(y, fn, "y");
    // Same arithmetic as the kernels, on the bytes.
    const int w = image.width, h = image.height;
    const double cx = std::min(std::max(x, 0.0), static_cast<double>(w - 1));
    const double cy = std::min(std::max(y, 0.0), static_cast<double>(h - 1));
    int x0 = static_cast<int>(cx), y0 = static_cast<int>(cy);
    if (x0 > w - 2) x0 = std::max(w - 2, 0);
    if (y0 > h - 2) y0 = std::max(h - 2, 0);
    const int x1 = w > 1 ? x0 + 1 : x0, y1 = h > 1 ? y0 + 1 : y0;
    const float fx = static_cast<float>(cx - x0), fy = static_cast<float>(cy - y0);
    glm::vec4 out;
    auto at = [&](int xx, int yy, int c) {
        return static_cast<float>(image.data[4 * (static_cast<std::size_t>(yy) * w + xx) + c]);
    };
    for (int c = 0; c < 4; ++c) {
        const float top = at(x0, y0, c) + fx * (at(x1, y0, c) - at(x0, y0, c));
        const float bot = at(x0, y1, c) + fx * (at(x1, y1, c) - at(x0, y1, c));
        out[c] = top + fy * (bot - top);
    }
    return out;
}

Image crossDissolve(const Image& a, const Image& b, double t) {
    const char* fn = "crossDissolve";
    checkImage(a, fn, "a");
    checkImage(b, fn, "b");
    checkSameSize(a, b, fn, "a", "b");
    requireT(t, fn);
    Image out{a.width, a.height, std::vector<std::uint8_t>(a.data.size())};
    const float s = static_cast<float>(1.0 - t), u = static_cast<float>(t);
    for (std::size_t i = 0; i < a.data.size(); ++i)
        out.data[i] = toByte(s * static_cast<float>(a.data[i]) + u * static_cast<float>(b.data[i]));
    return out;
}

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
        const double pi = 3.14159265358979323846;
        while (turn > pi) turn -= 2 * pi;
        while (turn <= -pi) turn += 2 * pi;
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

struct FeatureKernel {
    int w = 0, h = 0, wp = 0;  // wp: w rounded up to 4 (the SIMD rows)
    std::vector<float> a, b;   // float RGBA
    std::vector<LinePair> lines;
    FeatureMorphOptions opt;
    // Reused per frame.
    std::vector<LineConst> lc;
    std::vector<float> xs, sw, sx[2], sy[2];
    std::uint8_t* warpOut[2] = {nullptr, nullptr};  // frameAndWarps: where the two warps go

    void init(int width, int height) {
        w = width;
        h = height;
        wp = (w + 3) & ~3;
        xs.resize(wp);
        for (int x = 0; x < wp; ++x) xs[x] = static_cast<float>(x);
        sw.resize(wp);
        for (auto* v : {&sx[0], &sy[0], &sx[1], &sy[1]}) v->resize(wp);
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

    // Scalar (auto-vectorized) accumulation of one line over one row.
    template <int N, int B>
    void accumulateScalar(const LineConst& c, float y, float a, float bexp, float capv) {
        const float wy = y - c.p1y, wy2 = y - c.p2y;
        float* __restrict ws = sw.data();
        float* __restrict ax = sx[0].data();
        float* __restrict ay = sy[0].data();
        float* __restrict bx = sx[1].data();
        float* __restrict by = sy[1].data();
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
            float wgt;
            if (B == 0) wgt = base * base;  // b = 2
            else if (B == 1) wgt = base;    // b = 1
            else if (B == 2) wgt = 1.0f;    // b = 0
            else wgt = std::pow(base, bexp);
            ws[x] += wgt;
            ax[x] += wgt * (qa0 + v * qa2 + cr * qa4);
            ay[x] += wgt * (qa1 + v * qa3 + cr * qa5);
            if (N == 2) {
                bx[x] += wgt * (qb0 + v * qb2 + cr * qb4);
                by[x] += wgt * (qb1 + v * qb3 + cr * qb5);
            }
        }
    }

#if INBETWEEN_MORPH_SIMD
    template <int N, int B>
    void accumulateSimd(const LineConst& c, float y, float a, float bexp, float capv) {
        const f4 p1x = f4splat(c.p1x), p2x = f4splat(c.p2x);
        const f4 wy = f4splat(y - c.p1y), wy2 = f4splat(y - c.p2y);
        const f4 vx = f4splat(c.vx), vy = f4splat(c.vy), il2 = f4splat(c.invL2);
        const f4 lenp = f4splat(c.lenp), av = f4splat(a), cp = f4splat(capv);
        const f4 zero = f4splat(0.0f), one = f4splat(1.0f);
        const f4 wyvy = f4mul(wy, vy), wyvx = f4mul(wy, vx);
        const f4 wyy = f4mul(wy, wy), wyy2 = f4mul(wy2, wy2);
        f4 q[2][6];
        for (int s = 0; s < N; ++s)
            for (int k = 0; k < 6; ++k) q[s][k] = f4splat(c.q[s][k]);
        for (int x = 0; x < wp; x += 4) {
            const f4 xv = f4load(&xs[x]);
            const f4 wx = f4sub(xv, p1x);
            const f4 v = f4mul(f4add(f4mul(wx, vx), wyvy), il2);
            const f4 cr = f4sub(f4mul(wx, vy), wyvx);
            const f4 wx2 = f4sub(xv, p2x);
            const f4 dBefore = f4add(f4mul(wx, wx), wyy);
            const f4 dAfter = f4add(f4mul(wx2, wx2), wyy2);
            const f4 dOn = f4mul(f4mul(cr, cr), il2);
            f4 d2 = f4select(f4gt(v, one), dAfter, dOn);
            d2 = f4select(f4lt(v, zero), dBefore, d2);
            f4 base = f4div(lenp, f4add(av, f4sqrt(d2)));
            base = f4select(f4lt(base, cp), base, cp);
            f4 wgt;
            if (B == 0) wgt = f4mul(base, base);
            else if (B == 1) wgt = base;
            else if (B == 2) wgt = one;
            else {
                float lanes[4];
                f4store(lanes, base);
                for (float& l : lanes) l = std::pow(l, bexp);
                wgt = f4load(lanes);
            }
            f4store(&sw[x], f4add(f4load(&sw[x]), wgt));
            for (int s = 0; s < N; ++s) {
                const f4 qx = f4add(f4add(q[s][0], f4mul(v, q[s][2])), f4mul(cr, q[s][4]));
                const f4 qy = f4add(f4add(q[s][1], f4mul(v, q[s][3])), f4mul(cr, q[s][5]));
                f4store(&sx[s][x], f4add(f4load(&sx[s][x]), f4mul(wgt, qx)));
                f4store(&sy[s][x], f4add(f4load(&sy[s][x]), f4mul(wgt, qy)));
            }
        }
    }
#endif

    template <int N, int B>
    void accumulateRow(float y, bool simd, float a, float bexp, float capv) {
        std::fill(sw.begin(), sw.end(), 0.0f);
        for (int s = 0; s < N; ++s) {
            std::fill(sx[s].begin(), sx[s].end(), 0.0f);
            std::fill(sy[s].begin(), sy[s].end(), 0.0f);
        }
#if INBETWEEN_MORPH_SIMD
        if (simd) {
            for (const LineConst& c : lc) accumulateSimd<N, B>(c, y, a, bexp, capv);
            return;
        }
#else
        (void)simd;
#endif
        for (const LineConst& c : lc) accumulateScalar<N, B>(c, y, a, bexp, capv);
    }

    // Warps src[0..n) (float RGBA) to the lines prepared, mixing them with weights mix[0..n):
    // n = 1 is one warp, n = 2 with (1 - t, t) a morph frame.
    template <int N, int B>
    // Rows [y0, y1) into out (which holds those rows only).
    void runRows(const float* src[2], const float mix[2], std::uint8_t* out, int y0, int y1) {
        const bool simd = opt.simd;
        const float a = static_cast<float>(opt.a), bexp = static_cast<float>(opt.b), capv = cap();
        const bool none = lc.empty();  // every line degenerate this frame: the identity
        for (int y = y0; y < y1; ++y) {
            const float fy = static_cast<float>(y);
            if (!none) accumulateRow<N, B>(fy, simd, a, bexp, capv);
            const std::size_t off = 4 * static_cast<std::size_t>(y - y0) * w;
            std::uint8_t* row = out + off;
            // With both warps wanted as well (frameAndWarps), their rows come from the same taps.
            std::uint8_t* rowA = warpOut[0] ? warpOut[0] + off : nullptr;
            std::uint8_t* rowB = warpOut[1] ? warpOut[1] + off : nullptr;
            for (int x = 0; x < w; ++x) {
                float qx[2], qy[2];
                for (int s = 0; s < N; ++s) {
                    if (none) {
                        qx[s] = xs[x];
                        qy[s] = fy;
                    } else {
                        const float inv = 1.0f / sw[x];
                        qx[s] = sx[s][x] * inv;
                        qy[s] = sy[s][x] * inv;
                    }
                }
#if INBETWEEN_MORPH_SIMD
                if (simd) {
                    const f4 c0 = bilinearSimd(src[0], w, h, qx[0], qy[0]);
                    f4 acc = f4mul(f4splat(mix[0]), c0);
                    if (N == 2) {
                        const f4 c1 = bilinearSimd(src[1], w, h, qx[1], qy[1]);
                        acc = f4add(acc, f4mul(f4splat(mix[1]), c1));
                        if (rowA) storeBytes(f4mul(f4splat(1.0f), c0), rowA + 4 * x);
                        if (rowB) storeBytes(f4mul(f4splat(1.0f), c1), rowB + 4 * x);
                    }
                    storeBytes(acc, row + 4 * x);
                    continue;
                }
#endif
                float c0[4], c1[4] = {0, 0, 0, 0};
                bilinear(src[0], w, h, qx[0], qy[0], c0);
                if (N == 2) bilinear(src[1], w, h, qx[1], qy[1], c1);
                for (int k = 0; k < 4; ++k) row[4 * x + k] = toByte(mix[0] * c0[k] + (N == 2 ? mix[1] * c1[k] : 0.0f));
                if (N == 2 && rowA)
                    for (int k = 0; k < 4; ++k) rowA[4 * x + k] = toByte(1.0f * c0[k] + 0.0f);
                if (N == 2 && rowB)
                    for (int k = 0; k < 4; ++k) rowB[4 * x + k] = toByte(1.0f * c1[k] + 0.0f);
            }
        }
    }

    template <int N>
    void run(const float* src[2], const float mix[2], std::uint8_t* out, int y0, int y1) {
        const double b = opt.b;
        if (b == 2.0) runRows<N, 0>(src, mix, out, y0, y1);
        else if (b == 1.0) runRows<N, 1>(src, mix, out, y0, y1);
        else if (b == 0.0) runRows<N, 2>(src, mix, out, y0, y1);
        else runRows<N, 3>(src, mix, out, y0, y1);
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
Image FeatureMorph::frame(double t) {
    Image im{k_->w, k_->h, std::vector<std::uint8_t>(4u * k_->w * k_->h)};
    frame(t, im.data.data());
    return im;
}
Image FeatureMorph::warpA(double t) {
    Image im{k_->w, k_->h, std::vector<std::uint8_t>(4u * k_->w * k_->h)};
    warpA(t, im.data.data());
    return im;
}
Image FeatureMorph::warpB(double t) {
    Image im{k_->w, k_->h, std::vector<std::uint8_t>(4u * k_->w * k_->h)};
    warpB(t, im.data.data());
    return im;
}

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
        auto endSlope = [](double d, double) { return d; };
        m[0] = endSlope((y[1] - y[0]) / (x[1] - x[0]), m[1]);
        m[n - 1] = endSlope((y[n - 1] - y[n - 2]) / (x[n - 1] - x[n - 2]), m[n - 2]);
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
#if INBETWEEN_MORPH_SIMD
    f4 acc4 = f4splat(0.0f);
#endif
    float acc[4] = {0, 0, 0, 0};
    auto add = [&](int k, float cover) {
        const float* q = p + stride * k;
#if INBETWEEN_MORPH_SIMD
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
#if INBETWEEN_MORPH_SIMD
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
    if (cols > 4096 || rows > 4096) fail(fn, ": cols and rows must be <= 4096 (got ", cols, " x ", rows, ")");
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
    if (g.cols > 4096 || g.rows > 4096) fail(fn, ": ", arg, " must have at most 4096 columns and rows (got ", g.cols, " x ", g.rows, ")");
    const std::size_t n = static_cast<std::size_t>(g.cols) * g.rows;
    if (g.points.size() != n)
        fail(fn, ": ", arg, " has ", g.points.size(), " points, cols x rows = ", g.cols, " x ", g.rows, " needs ", n);
    for (std::size_t i = 0; i < n; ++i)
        if (!finite2(g.points[i])) fail(fn, ": ", arg, ".points[", i, "] has a NaN or infinite coordinate");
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
#if INBETWEEN_MORPH_SIMD
        const f4 uu = f4splat(u), vv = f4splat(v);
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
Image MeshMorph::frame(double t) {
    Image im{k_->w, k_->h, std::vector<std::uint8_t>(4u * k_->w * k_->h)};
    frame(t, im.data.data());
    return im;
}
Image MeshMorph::warpA(double t) {
    Image im{k_->w, k_->h, std::vector<std::uint8_t>(4u * k_->w * k_->h)};
    warpA(t, im.data.data());
    return im;
}
Image MeshMorph::warpB(double t) {
    Image im{k_->w, k_->h, std::vector<std::uint8_t>(4u * k_->w * k_->h)};
    warpB(t, im.data.data());
    return im;
}

// ---- sequences (Fig. 109) ------------------------------------------------------------------

namespace {
void checkKeys(const std::vector<LineKey>& keys, const char* fn) {
    if (keys.empty()) fail(fn, ": keys needs at least 1 key (got 0)");
    for (std::size_t i = 0; i < keys.size(); ++i) {
        detail::requireFinite(keys[i].frame, fn, "keys[].frame");
        if (i > 0 && !(keys[i].frame > keys[i - 1].frame))
            fail(fn, ": keys[", i, "].frame must be greater than keys[", i - 1, "].frame (got ", keys[i].frame,
                 " after ", keys[i - 1].frame, ")");
        if (keys[i].lines.size() != keys[0].lines.size())
            fail(fn, ": keys[", i, "].lines must have as many line pairs as keys[0].lines (", keys[0].lines.size(),
                 "), got ", keys[i].lines.size());
        const std::string arg = "keys[" + std::to_string(i) + "].lines";
        checkLines(keys[i].lines, fn, arg.c_str());
    }
}
}  // namespace

std::vector<LinePair> linesAtFrame(const std::vector<LineKey>& keys, double f) {
    const char* fn = "linesAtFrame";
    checkKeys(keys, fn);
    detail::requireFinite(f, fn, "frame");
    if (f <= keys.front().frame) return keys.front().lines;
    if (f >= keys.back().frame) return keys.back().lines;
    std::size_t k = 0;
    while (k + 1 < keys.size() && keys[k + 1].frame < f) ++k;
    const LineKey &k0 = keys[k], &k1 = keys[k + 1];
    const double s = (f - k0.frame) / (k1.frame - k0.frame);
    std::vector<LinePair> out(k0.lines.size());
    auto mix = [s](const glm::dvec2& p, const glm::dvec2& q) { return p + (q - p) * s; };
    for (std::size_t i = 0; i < out.size(); ++i) {
        const LinePair &p = k0.lines[i], &q = k1.lines[i];
        out[i] = {mix(p.a1, q.a1), mix(p.a2, q.a2), mix(p.b1, q.b1), mix(p.b2, q.b2)};
        // Lerped endpoints of two valid lines can meet; keep such a frame valid.
        if (!(glm::length(out[i].a2 - out[i].a1) > kMinLength) || !(glm::length(out[i].b2 - out[i].b1) > kMinLength))
            out[i] = s < 0.5 ? p : q;
    }
    return out;
}

SequenceMorph::SequenceMorph(std::vector<Image> framesA, std::vector<Image> framesB, std::vector<LineKey> keys,
                             const FeatureMorphOptions& options) {
    const char* fn = "sequenceMorph";
    if (framesA.empty()) fail(fn, ": framesA needs at least 1 image (got 0)");
    if (framesB.size() != framesA.size())
        fail(fn, ": framesB must have as many images as framesA (", framesA.size(), "), got ", framesB.size());
    for (std::size_t i = 0; i < framesA.size(); ++i) {
        const std::string an = "framesA[" + std::to_string(i) + "]", bn = "framesB[" + std::to_string(i) + "]";
        checkImage(framesA[i], fn, an.c_str());
        checkImage(framesB[i], fn, bn.c_str());
        checkSameSize(framesA[0], framesA[i], fn, "framesA[0]", an.c_str());
        checkSameSize(framesA[0], framesB[i], fn, "framesA[0]", bn.c_str());
    }
    checkKeys(keys, fn);
    checkOptions(options, fn);
    a_ = std::move(framesA);
    b_ = std::move(framesB);
    keys_ = std::move(keys);
    options_ = options;
}
SequenceMorph::SequenceMorph(SequenceMorph&&) noexcept = default;
SequenceMorph& SequenceMorph::operator=(SequenceMorph&&) noexcept = default;
SequenceMorph::~SequenceMorph() = default;

int SequenceMorph::frames() const { return static_cast<int>(a_.size()); }
int SequenceMorph::width() const { return a_[0].width; }
int SequenceMorph::height() const { return a_[0].height; }

std::vector<LinePair> SequenceMorph::linesAt(int i) const {
    if (i < 0 || i >= frames()) fail("SequenceMorph.linesAt: i must be in [0, ", frames() - 1, "] (got ", i, ")");
    return linesAtFrame(keys_, i);
}

void SequenceMorph::frame(int i, double t, std::uint8_t* out) {
    const char* fn = "SequenceMorph.frame";
    if (i < 0 || i >= frames()) fail(fn, ": i must be in [0, ", frames() - 1, "] (got ", i, ")");
    requireT(t, fn);
    if (current_ != i || !morph_) {
        morph_ = std::make_unique<FeatureMorph>(a_[i], b_[i], linesAtFrame(keys_, i), options_);
        current_ = i;
    }
    morph_->frame(t, out);
}
Image SequenceMorph::frame(int i, double t) {
    Image im{width(), height(), std::vector<std::uint8_t>(4u * width() * height())};
    frame(i, t, im.data.data());
    return im;
}
Image SequenceMorph::frame(int i) { return frame(i, frames() > 1 ? static_cast<double>(i) / (frames() - 1) : 0.0); }

}  // namespace inbetween
