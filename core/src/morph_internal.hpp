// SPDX-License-Identifier: MIT
// Internal to the morph sources (morph.cpp, morph_feature.cpp, morph_mesh.cpp): argument
// checks shared by the feature, mesh and sequence morphs, and the float RGBA pixel helpers
// of their kernels.
//
// 4-lane float SIMD (simd::F4): WASM SIMD128 (the -msimd128 build) or SSE2 (every x86-64);
// the scalar loops are the fallback (and FeatureMorphOptions::simd = false). Both do the
// same operations in the same order, so they give the same bytes.
#pragma once

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "check.hpp"
#include "inbetween/morph.hpp"
#include "simd.hpp"

namespace inbetween {
namespace morphing {

using detail::fail;
#if INBETWEEN_F4
using simd::F4;
using simd::f4add;
using simd::f4broadcast;
using simd::f4div;
using simd::f4gt;
using simd::f4load;
using simd::f4lt;
using simd::f4max;
using simd::f4min;
using simd::f4mul;
using simd::f4pmax;
using simd::f4pmin;
using simd::f4select;
using simd::f4splat;
using simd::f4sqrt;
using simd::f4store;
using simd::f4storeBytes;
using simd::f4storeInt;
using simd::f4sub;
using simd::f4trunc;
#endif

// Limits: the work of a frame grows with its pixels and a grid's cells, and the weight
// (length^p / (a + dist))^b of EQ 73 leaves float's range beyond these exponents.
constexpr int kMaxImageSide = 16384;       // pixels per side of an image
constexpr int kMaxGridSide = 4096;         // columns and rows of a mesh grid
constexpr double kMaxWeightPowerB = 8.0;   // FeatureMorphOptions::b
constexpr double kMaxLengthPowerP = 4.0;   // FeatureMorphOptions::p

constexpr double kMinLength = 1e-9;    // shorter input lines are rejected
constexpr double kSkipLength = 1e-6;   // shorter intermediate lines are left out of a frame

inline bool finite2(const glm::dvec2& p) { return std::isfinite(p.x) && std::isfinite(p.y); }

// t outside [0, 1] extrapolates; within +-kMaxCoordinate (like the coordinates it multiplies)
// the products stay finite.
inline void requireT(double t, const char* fn) { detail::requireCoordinate(t, fn, "t"); }

// A w x h RGBA8 image whose pixels render(data) writes.
template <class Render>
Image renderedImage(int w, int h, Render&& render) {
    Image im{w, h, std::vector<std::uint8_t>(4u * w * h)};
    render(im.data.data());
    return im;
}

inline void checkSameSize(const Image& a, const Image& b, const char* fn, const char* an, const char* bn) {
    if (a.width != b.width || a.height != b.height)
        fail(fn, ": ", bn, " is ", b.width, " x ", b.height, " but ", an, " is ", a.width, " x ", a.height,
             ": the images must have the same size (scale one to the other first)");
}

inline void checkOptions(const FeatureMorphOptions& o, const char* fn) {
    if (!(std::isfinite(o.a) && o.a > 0.0)) fail(fn, ": options.a must be a finite number > 0 (got ", o.a, ")");
    if (!(std::isfinite(o.b) && o.b >= 0.0 && o.b <= kMaxWeightPowerB))
        fail(fn, ": options.b must be in [0, ", kMaxWeightPowerB, "] (got ", o.b, ")");
    if (!(std::isfinite(o.p) && o.p >= 0.0 && o.p <= kMaxLengthPowerP))
        fail(fn, ": options.p must be in [0, ", kMaxLengthPowerP, "] (got ", o.p, ")");
    if (o.mode != LineMode::Absolute && o.mode != LineMode::Relative) fail(fn, ": options.mode is not a LineMode");
    if (o.interpolation != LineInterpolation::Endpoints && o.interpolation != LineInterpolation::CenterAngleLength)
        fail(fn, ": options.interpolation is not a LineInterpolation");
}

inline void checkSegment(const glm::dvec2& p1, const glm::dvec2& p2, const char* fn, const char* arg, std::size_t i,
                  const char* which) {
    if (!finite2(p1) || !finite2(p2)) fail(fn, ": ", arg, "[", i, "].", which, " has a NaN or infinite coordinate");
    for (const double v : {p1.x, p1.y, p2.x, p2.y})
        if (!(std::fabs(v) <= kMaxCoordinate))
            fail(fn, ": ", arg, "[", i, "].", which, " must have coordinates within +-", kMaxCoordinateText, " (got ", v, ")");
    const double len = glm::length(p2 - p1);
    if (!(len > kMinLength))
        fail(fn, ": ", arg, "[", i, "].", which, " has zero length (its two endpoints coincide at (", p1.x, ", ", p1.y,
             "))");
}

inline void checkLines(const std::vector<LinePair>& lines, const char* fn, const char* arg) {
    if (lines.empty()) fail(fn, ": ", arg, " needs at least 1 line pair (got 0)");
    for (std::size_t i = 0; i < lines.size(); ++i) {
        checkSegment(lines[i].a1, lines[i].a2, fn, arg, i, "a");
        checkSegment(lines[i].b1, lines[i].b2, fn, arg, i, "b");
    }
}

inline void checkSegments(const std::vector<Segment>& s, const char* fn, const char* arg) {
    if (s.empty()) fail(fn, ": ", arg, " needs at least 1 line (got 0)");
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (!finite2(s[i].p1) || !finite2(s[i].p2)) fail(fn, ": ", arg, "[", i, "] has a NaN or infinite coordinate");
        for (const double v : {s[i].p1.x, s[i].p1.y, s[i].p2.x, s[i].p2.y})
            if (!(std::fabs(v) <= kMaxCoordinate))
                fail(fn, ": ", arg, "[", i, "] must have coordinates within +-", kMaxCoordinateText, " (got ", v, ")");
        if (!(glm::length(s[i].p2 - s[i].p1) > kMinLength)) fail(fn, ": ", arg, "[", i, "] has zero length");
    }
}

// Float RGBA copy of an image.
inline std::vector<float> toFloat(const Image& im) {
    std::vector<float> f(im.data.size());
    for (std::size_t i = 0; i < f.size(); ++i) f[i] = im.data[i];
    return f;
}

inline std::uint8_t toByte(float v) {
    v += 0.5f;  // round half up
    // Written so that NaN (a warp far outside its grid, t far outside [0, 1]) gives 0: the
    // conversion of NaN to an integer is undefined.
    v = v > 0.0f ? (v < 255.0f ? v : 255.0f) : 0.0f;
    return static_cast<std::uint8_t>(v);
}

// Bilinear tap of a float RGBA image, coordinates clamped to the pixel centres' range.
inline void bilinear(const float* img, int w, int h, float x, float y, float out[4]) {
    // Clamped as std::min / max would, and NaN to 0 (never cast to int).
    x = x > 0.0f ? (x < static_cast<float>(w - 1) ? x : static_cast<float>(w - 1)) : 0.0f;
    y = y > 0.0f ? (y < static_cast<float>(h - 1) ? y : static_cast<float>(h - 1)) : 0.0f;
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

#if INBETWEEN_F4
// One corner-and-fractions tap of bilinear(): the 4 channels at p, fractions fx, fy in all lanes.
inline F4 bilinearTap(const float* p, std::ptrdiff_t dx, std::ptrdiff_t dy, F4 fx, F4 fy) {
    const F4 p00 = f4load(p), p10 = f4load(p + dx);
    const F4 p01 = f4load(p + dy), p11 = f4load(p + dy + dx);
    const F4 top = f4add(p00, f4mul(fx, f4sub(p10, p00)));
    const F4 bot = f4add(p01, f4mul(fx, f4sub(p11, p01)));
    return f4add(top, f4mul(fy, f4sub(bot, top)));
}

// bilinear() of four points (x, y lane by lane) at once: the clamp, the corner and the
// fractions computed for the four in one vector each (the same operations as bilinear(), so
// the same bits), then each point's 4 channels as one vector, out[0..3].
inline void bilinear4(const float* img, int w, int h, F4 x, F4 y, F4 out[4]) {
    const F4 zero = f4splat(0.0f);
    const F4 xHi = f4splat(static_cast<float>(w - 1)), yHi = f4splat(static_cast<float>(h - 1));
    // x > 0 ? (x < w - 1 ? x : w - 1) : 0, so NaN becomes 0: (0 < x ? x : 0), then
    // (x < w - 1 ? x : w - 1).
    x = f4pmin(xHi, f4pmax(zero, x));
    y = f4pmin(yHi, f4pmax(zero, y));
    // The corner: truncated (the clamped values are >= 0), at most w - 2 (0 for one column).
    const F4 xMax = f4splat(static_cast<float>(std::max(w - 2, 0)));
    const F4 yMax = f4splat(static_cast<float>(std::max(h - 2, 0)));
    F4 x0 = f4trunc(x), y0 = f4trunc(y);
    x0 = f4pmin(xMax, x0);
    y0 = f4pmin(yMax, y0);
    const F4 fx = f4sub(x, x0), fy = f4sub(y, y0);
    alignas(16) std::int32_t xi[4], yi[4];
    f4storeInt(x0, xi);
    f4storeInt(y0, yi);
    const std::ptrdiff_t dx = w > 1 ? 4 : 0, dy = h > 1 ? 4 * static_cast<std::ptrdiff_t>(w) : 0;
    auto at = [&](int l) { return img + 4 * (static_cast<std::ptrdiff_t>(yi[l]) * w + xi[l]); };
    out[0] = bilinearTap(at(0), dx, dy, f4broadcast<0>(fx), f4broadcast<0>(fy));
    out[1] = bilinearTap(at(1), dx, dy, f4broadcast<1>(fx), f4broadcast<1>(fy));
    out[2] = bilinearTap(at(2), dx, dy, f4broadcast<2>(fx), f4broadcast<2>(fy));
    out[3] = bilinearTap(at(3), dx, dy, f4broadcast<3>(fx), f4broadcast<3>(fy));
}

// Four float channels -> four bytes, rounded half up, saturated.
inline void storeBytes(F4 v, std::uint8_t* out) {
    v = f4min(f4max(f4add(v, f4splat(0.5f)), f4splat(0.0f)), f4splat(255.0f));
    f4storeBytes(v, out);
}
#endif

}  // namespace morphing
}  // namespace inbetween
