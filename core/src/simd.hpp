// SPDX-License-Identifier: MIT
// Internal: the SIMD types of the core's kernels, behind one set of names.
//
//   Lane2 / Mask2 / Bits2   two doubles (and their comparison masks, bit patterns) as a GCC /
//                           Clang vector extension: SSE2 natively, SIMD128 in the WASM build;
//                           ordinary arithmetic operators, and the helpers below where an
//                           operation needs the platform's instruction. INBETWEEN_LANE2 is
//                           defined where they exist; the kernels keep a scalar loop for the
//                           other compilers and for a batch's odd last element.
//   F4                      four floats (the image kernels): WASM SIMD128 or SSE2 intrinsics,
//                           behind INBETWEEN_F4 (1 where available, 0 elsewhere).
//
// Every helper does the operation its scalar counterpart does, lane by lane, so a kernel
// gives the same bits whichever path runs.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

#if defined(__wasm_simd128__)
#include <wasm_simd128.h>
#elif defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace inbetween {
namespace simd {

#if defined(__GNUC__) || defined(__clang__)
#define INBETWEEN_LANE2 1
typedef double Lane2 __attribute__((vector_size(16)));
typedef long long Mask2 __attribute__((vector_size(16)));           // all ones where true
typedef unsigned long long Bits2 __attribute__((vector_size(16)));  // a lane's bit pattern

inline Lane2 splat(double v) { return Lane2{v, v}; }
inline Lane2 load2(const double* p) {
    Lane2 v;
    std::memcpy(&v, p, sizeof v);
    return v;
}
inline void store2(double* p, Lane2 v) { std::memcpy(p, &v, sizeof v); }

inline Lane2 sqrt(Lane2 x) {
#if defined(__wasm_simd128__)
    return (Lane2)wasm_f64x2_sqrt((v128_t)x);
#elif defined(__SSE2__)
    return _mm_sqrt_pd(x);
#else
    return Lane2{std::sqrt(x[0]), std::sqrt(x[1])};
#endif
}
inline Lane2 abs(Lane2 x) { return (Lane2)((Mask2)x & Mask2{0x7fffffffffffffffLL, 0x7fffffffffffffffLL}); }

// a < lo ? lo : a and hi < a ? hi : a, for a not NaN (one instruction each).
inline Lane2 maxWith(Lane2 a, double lo) {
#if defined(__wasm_simd128__)
    return (Lane2)wasm_f64x2_pmax((v128_t)a, (v128_t)splat(lo));
#elif defined(__SSE2__)
    return _mm_max_pd(a, splat(lo));
#else
    const Mask2 m = a < lo;
    return (Lane2)((m & (Mask2)splat(lo)) | (~m & (Mask2)a));
#endif
}
inline Lane2 minWith(Lane2 a, double hi) {
#if defined(__wasm_simd128__)
    return (Lane2)wasm_f64x2_pmin((v128_t)a, (v128_t)splat(hi));
#elif defined(__SSE2__)
    return _mm_min_pd(a, splat(hi));
#else
    const Mask2 m = hi < a;
    return (Lane2)((m & (Mask2)splat(hi)) | (~m & (Mask2)a));
#endif
}

inline Bits2 bitsOf(Lane2 v) { return (Bits2)v; }
inline Lane2 fromBits(Bits2 b) { return (Lane2)b; }
// 1 where t >= at, else 0.
inline Lane2 stepAt(Lane2 t, double at) { return fromBits(static_cast<Bits2>(t >= at) & 0x3ff0000000000000ULL); }
// -x where d < 0, x elsewhere: the sign bit of d + 0 (+0 for d = -0, as d < 0 is false
// there) xor-ed into x (a mask from d < 0 would become a 3-instruction bitselect in WASM).
inline Lane2 flipWhereNegative(Lane2 x, Lane2 d) {
    const long long sign = static_cast<long long>(0x8000000000000000ULL);
    return (Lane2)((Mask2)x ^ ((Mask2)(d + 0.0) & Mask2{sign, sign}));
}
inline Mask2 both(Mask2 a, Mask2 b) { return a & b; }

// The first and the second lanes of a and b: (a0, b0) and (a1, b1) (unpcklpd / unpckhpd
// natively, i64x2 shuffles in WASM).
#if defined(__clang__)
inline Lane2 lows(Lane2 a, Lane2 b) { return __builtin_shufflevector(a, b, 0, 2); }
inline Lane2 highs(Lane2 a, Lane2 b) { return __builtin_shufflevector(a, b, 1, 3); }
#else
inline Lane2 lows(Lane2 a, Lane2 b) { return __builtin_shuffle(a, b, Mask2{0, 2}); }
inline Lane2 highs(Lane2 a, Lane2 b) { return __builtin_shuffle(a, b, Mask2{1, 3}); }
#endif
#endif  // INBETWEEN_LANE2

// The scalar counterparts, for kernels written once for double and Lane2.
inline double abs(double x) { return std::fabs(x); }
inline double sqrt(double x) { return std::sqrt(x); }
inline double flipWhereNegative(double x, double d) { return d < 0.0 ? -x : x; }
inline bool both(bool a, bool b) { return static_cast<bool>(static_cast<int>(a) & static_cast<int>(b)); }

#if defined(__wasm_simd128__)
#define INBETWEEN_F4 1
using F4 = v128_t;
inline F4 f4splat(float v) { return wasm_f32x4_splat(v); }
inline F4 f4load(const float* p) { return wasm_v128_load(p); }
inline void f4store(float* p, F4 v) { wasm_v128_store(p, v); }
inline F4 f4add(F4 a, F4 b) { return wasm_f32x4_add(a, b); }
inline F4 f4sub(F4 a, F4 b) { return wasm_f32x4_sub(a, b); }
inline F4 f4mul(F4 a, F4 b) { return wasm_f32x4_mul(a, b); }
inline F4 f4div(F4 a, F4 b) { return wasm_f32x4_div(a, b); }
inline F4 f4sqrt(F4 a) { return wasm_f32x4_sqrt(a); }
inline F4 f4min(F4 a, F4 b) { return wasm_f32x4_min(a, b); }
inline F4 f4max(F4 a, F4 b) { return wasm_f32x4_max(a, b); }
inline F4 f4lt(F4 a, F4 b) { return wasm_f32x4_lt(a, b); }
inline F4 f4gt(F4 a, F4 b) { return wasm_f32x4_gt(a, b); }
inline F4 f4select(F4 mask, F4 a, F4 b) { return wasm_v128_bitselect(a, b, mask); }  // mask ? a : b
// b < a ? b : a and a < b ? b : a (NaN: a), one instruction each: a select on a comparison
// costs three or four.
inline F4 f4pmin(F4 a, F4 b) { return wasm_f32x4_pmin(a, b); }
inline F4 f4pmax(F4 a, F4 b) { return wasm_f32x4_pmax(a, b); }
// Truncated toward zero (|v| < 2^31), as a float and as int32 lanes.
inline F4 f4trunc(F4 v) { return wasm_f32x4_convert_i32x4(wasm_i32x4_trunc_sat_f32x4(v)); }
inline void f4storeInt(F4 v, std::int32_t* out) { wasm_v128_store(out, wasm_i32x4_trunc_sat_f32x4(v)); }
// Lane L of v in all four lanes.
template <int L>
inline F4 f4broadcast(F4 v) { return wasm_i32x4_shuffle(v, v, L, L, L, L); }
// Four float channels (already clamped to [0, 255.5)) -> four bytes, truncated.
inline void f4storeBytes(F4 v, std::uint8_t* out) {
    const v128_t i = wasm_i32x4_trunc_sat_f32x4(v);
    const v128_t s = wasm_u16x8_narrow_i32x4(i, i);
    wasm_v128_store32_lane(out, wasm_u8x16_narrow_i16x8(s, s), 0);
}
#elif defined(__SSE2__)
#define INBETWEEN_F4 1
using F4 = __m128;
inline F4 f4splat(float v) { return _mm_set1_ps(v); }
inline F4 f4load(const float* p) { return _mm_loadu_ps(p); }
inline void f4store(float* p, F4 v) { _mm_storeu_ps(p, v); }
inline F4 f4add(F4 a, F4 b) { return _mm_add_ps(a, b); }
inline F4 f4sub(F4 a, F4 b) { return _mm_sub_ps(a, b); }
inline F4 f4mul(F4 a, F4 b) { return _mm_mul_ps(a, b); }
inline F4 f4div(F4 a, F4 b) { return _mm_div_ps(a, b); }
inline F4 f4sqrt(F4 a) { return _mm_sqrt_ps(a); }
inline F4 f4min(F4 a, F4 b) { return _mm_min_ps(a, b); }
inline F4 f4max(F4 a, F4 b) { return _mm_max_ps(a, b); }
inline F4 f4lt(F4 a, F4 b) { return _mm_cmplt_ps(a, b); }
inline F4 f4gt(F4 a, F4 b) { return _mm_cmpgt_ps(a, b); }
inline F4 f4select(F4 mask, F4 a, F4 b) { return _mm_or_ps(_mm_and_ps(mask, a), _mm_andnot_ps(mask, b)); }
inline F4 f4pmin(F4 a, F4 b) { return _mm_min_ps(b, a); }  // minps(x, y) = x < y ? x : y
inline F4 f4pmax(F4 a, F4 b) { return _mm_max_ps(b, a); }  // maxps(x, y) = x > y ? x : y
inline F4 f4trunc(F4 v) { return _mm_cvtepi32_ps(_mm_cvttps_epi32(v)); }
inline void f4storeInt(F4 v, std::int32_t* out) { _mm_storeu_si128(reinterpret_cast<__m128i*>(out), _mm_cvttps_epi32(v)); }
template <int L>
inline F4 f4broadcast(F4 v) { return _mm_shuffle_ps(v, v, _MM_SHUFFLE(L, L, L, L)); }
inline void f4storeBytes(F4 v, std::uint8_t* out) {
    const __m128i i = _mm_cvttps_epi32(v);
    const __m128i s = _mm_packs_epi32(i, i);
    const int b = _mm_cvtsi128_si32(_mm_packus_epi16(s, s));
    std::memcpy(out, &b, 4);
}
#else
#define INBETWEEN_F4 0
#endif

}  // namespace simd
}  // namespace inbetween
