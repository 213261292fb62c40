// SPDX-License-Identifier: MIT
// slerpBatch (inbetween/quaternion.hpp): many slerps at once, branch-light, in parts across the
// thread pool. The scalar slerp and the rest of the topic: quaternion.cpp.
#include "inbetween/quaternion.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "check.hpp"
#include "parallel.hpp"
#include "simd.hpp"

namespace inbetween {

using detail::fail;

namespace {
constexpr double kUnitTol = 1e-6;  // quaternion.hpp's unit rule: |norm - 1| <= 1e-6
}  // namespace

// Quaternions per part of a split batch (inbetween/parallel.hpp): fewer than twice as many stay
// on the calling thread.
constexpr std::size_t kPairsPerPart = 4096;

// ---- slerpBatch kernel -----------------------------------------------------------------
// The angle is scalar slerp's, 2 atan2(|q1 - q2|, |q1 + q2|), written without sqrt, division
// or atan: its cosine is c = 2 (q1 . q2) / (|q1|^2 + |q2|^2) (the same angle for off-unit
// inputs too), with 2 / (|q1|^2 + |q2|^2) = 1 / (1 + h) ~ 1 - h + h^2 (|h| <= 2e-6 for valid
// input), and |c| after the shortest-arc flip. theta^2 = acos(|c|)^2 = 2 y g(y), y = 1 - |c|
// in [0, 1], is analytic in y up to its branch point at y = 2 (c = -1), so one polynomial
// covers theta in [0, pi/2]: Chebyshev interpolant of g of degree 17 (40-digit mpmath),
// relative error of the rounded coefficients 3.5e-16, theta^2 to 1.5e-15 absolute as
// evaluated. y carries c's absolute rounding (~1e-16), so near theta = 0 theta^2 is good to
// ~1e-15 absolute, not relative; that is enough: the output's angle moves by at most 0.033
// times an error of theta^2 (max over theta in [0, pi/2], u in [0, 1]), i.e. < 1e-16.
// Weights x sinc(x theta) as in slerpRaw, without the common 1 / sinc(theta) (the
// normalization r / |r| removes it; one sqrt, one division); the flip is the sign of the
// second weight. sinc: Chebyshev fit (40-digit mpmath) evaluated by Estrin's scheme, relative
// error 2e-17 (dominated by the rounding of -1/6). Two pairs per step where the compiler has
// vector extensions (SSE2 natively, SIMD128 in WASM), the same arithmetic in scalar code for
// the last odd pair (and without vector extensions).
namespace {

using simd::both;
using simd::flipWhereNegative;
#ifdef INBETWEEN_LANE2
using simd::Lane2;
using simd::Mask2;
#endif

// 2 g(y) = acos(1 - y)^2 / y, 0 <= y <= 1 (the coefficients of g doubled, exactly).
template <class V>
inline V acosSqOverY(V y) {
    const V y2 = y * y, y4 = y2 * y2, y8 = y4 * y4, y16 = y8 * y8;
    const V p0 = y * 0.3333333333336239 + 1.9999999999999996;
    const V p1 = y * 0.028571429892690216 + 0.08888888885771423;
    const V p2 = y * 0.0038484014402954602 + 0.010158700722740374;
    const V p3 = y * 0.0006435290163823803 + 0.001518746546455009;
    const V p4 = y * 0.00043231604421005654 + 0.0001621991187772483;
    const V p5 = y * 0.0014727050312996627 + -0.0007406925707234721;
    const V p6 = y * 0.0020335817845567494 + -0.0019887061600475688;
    const V p7 = y * 0.0007373475173037154 + -0.001478354195700397;
    const V p8 = y * 3.276753615926729e-05 + -0.00022509364339762017;
    const V q0 = y2 * p1 + p0, q1 = y2 * p3 + p2, q2 = y2 * p5 + p4, q3 = y2 * p7 + p6;
    return y16 * p8 + (y8 * (y4 * q3 + q2) + (y4 * q1 + q0));
}
// sin(t) / t as a polynomial in x = t^2, 0 <= t <= pi/2.
template <class V>
inline V sincOfSq(V x) {
    const V x2 = x * x, x4 = x2 * x2;
    const V p01 = x * -0.16666666666666666 + 1.0;
    const V p23 = x * -0.00019841269841208676 + 0.008333333333333186;
    const V p45 = x * -2.505210689056952e-08 + 2.7557319211229606e-06;
    const V p67 = x * -7.643026557971632e-13 + 1.605894087848656e-10;
    const V q0 = x2 * p23 + p01, q1 = x2 * p67 + p45;
    return x4 * (x4 * 2.7215749422983443e-15 + q1) + q0;
}

// One step: V = double (one pair) or Lane2 (pairs p, p + 1; M the matching mask type).
// Returns the "all in range" flag (norms near 1, u in [0, 1]) for the second pass.
template <class V, class M>
inline M slerpStep(const V& ax, const V& ay, const V& az, const V& aw, const V& bx, const V& by,
                   const V& bz, const V& bw, const V& u, V& ox, V& oy, V& oz, V& ow) {
    const V n1 = ax * ax + ay * ay + az * az + aw * aw;
    const V n2 = bx * bx + by * by + bz * bz + bw * bw;
    // same summation order as dot4, so the sign choice at dot ~ 0 matches slerp's
    const V d0 = aw * bw + ax * bx + ay * by + az * bz;
    const V e1 = n1 - 1.0, e2 = n2 - 1.0, v = 1.0 - u;
    // e1^2 + e2^2 <= 1.9999e-6^2 implies |n^2 - 1| inside (1 -+ 1e-6)^2 - 1 for both, so every
    // pair the second pass rejects is flagged; u (1 - u) >= 0 <=> u in [0, 1]; NaN fails both
    const M ok = both(e1 * e1 + e2 * e2 <= 1.9999e-6 * 1.9999e-6, u * v >= 0.0);
    const V h = (e1 + e2) * 0.5;
    const V y = 1.0 - simd::abs(d0) * (h * (h - 1.0) + 1.0);  // 1 / (1 + h) to h^2 (h^3 < 1e-17)
    const V t2 = y * acosSqOverY(y);                       // theta^2
    const V wa = v * sincOfSq(v * v * t2), wb = flipWhereNegative(u * sincOfSq(u * u * t2), d0);
    const V rx = wa * ax + wb * bx, ry = wa * ay + wb * by, rz = wa * az + wb * bz, rw = wa * aw + wb * bw;
    const V inv = 1.0 / simd::sqrt(rx * rx + ry * ry + rz * rz + rw * rw);
    ox = rx * inv; oy = ry * inv; oz = rz * inv; ow = rw * inv;
    return ok;
}

}  // namespace

// Branch-light: shortest arc, no libm call and no data-dependent branch in the main loop (see
// the kernel above); u outside [0, 1] (extrapolation) and validation failures are flagged
// there and handled in a second pass (scalar slerp / throw naming the first bad index; out
// may then be partly written).
namespace {

// Pairs [begin, end) of slerpBatch (begin even: the vector loop takes the same pairs two at a
// time as a call over all of them).
void slerpBatchPart(const double* q1s, const double* q2s, const double* us, std::size_t begin, std::size_t end,
                    double* out) {
    bool allOk = true;
    std::size_t i = begin;
#ifdef INBETWEEN_LANE2
    Mask2 okv = Mask2{-1, -1};
    for (; i + 2 <= end; i += 2) {
        const double* a = q1s + 4 * i;
        const double* b = q2s + 4 * i;
        using simd::highs;
        using simd::load2;
        using simd::lows;
        const Lane2 a01 = load2(a), a23 = load2(a + 2), a45 = load2(a + 4), a67 = load2(a + 6);
        const Lane2 b01 = load2(b), b23 = load2(b + 2), b45 = load2(b + 4), b67 = load2(b + 6);
        Lane2 ox, oy, oz, ow;
        okv &= slerpStep<Lane2, Mask2>(lows(a01, a45), highs(a01, a45), lows(a23, a67), highs(a23, a67),
                                       lows(b01, b45), highs(b01, b45), lows(b23, b67), highs(b23, b67),
                                       load2(us + i), ox, oy, oz, ow);
        double* o = out + 4 * i;
        simd::store2(o, lows(ox, oy));
        simd::store2(o + 2, lows(oz, ow));
        simd::store2(o + 4, highs(ox, oy));
        simd::store2(o + 6, highs(oz, ow));
    }
    allOk = okv[0] != 0 && okv[1] != 0;
#endif
    for (; i < end; ++i) {
        const double* a = q1s + 4 * i;
        const double* b = q2s + 4 * i;
        double* o = out + 4 * i;
        allOk &= slerpStep<double, bool>(a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3], us[i], o[0], o[1],
                                         o[2], o[3]);
    }
    if (!allOk) {
        for (std::size_t p = begin; p < end; ++p) {
            const double* a = q1s + 4 * p;
            const double* b = q2s + 4 * p;
            const double n1 = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2] + a[3] * a[3]);
            const double n2 = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2] + b[3] * b[3]);
            if (!(std::fabs(n1 - 1.0) <= kUnitTol))
                fail("slerpBatch: q1s[", p, "] must be a unit quaternion (norm within 1e-6 of 1, got ", n1, ")");
            if (!(std::fabs(n2 - 1.0) <= kUnitTol))
                fail("slerpBatch: q2s[", p, "] must be a unit quaternion (norm within 1e-6 of 1, got ", n2, ")");
            if (!std::isfinite(us[p])) fail("slerpBatch: us[", p, "] must be finite (got ", us[p], ")");
            if (us[p] < 0.0 || us[p] > 1.0) {  // extrapolation: the scalar path (std::sin)
                const Quat r = slerp(Quat(a[3], a[0], a[1], a[2]), Quat(b[3], b[0], b[1], b[2]), us[p]);
                out[4 * p] = r.x; out[4 * p + 1] = r.y; out[4 * p + 2] = r.z; out[4 * p + 3] = r.w;
            }
        }
    }
}

}  // namespace

void slerpBatch(const double* q1s, const double* q2s, const double* us, std::size_t n, double* out) {
    if (n == 0) return;
    if (!q1s) fail("slerpBatch: q1s must not be null");
    if (!q2s) fail("slerpBatch: q2s must not be null");
    if (!us) fail("slerpBatch: us must not be null");
    if (!out) fail("slerpBatch: out must not be null");
    // Parts of whole 2-pair steps, 4096 pairs at least; the lowest part's error names the
    // first bad index, as one part would.
    detail::parallel_for((n + 1) / 2, kPairsPerPart / 2, [&](std::size_t b, std::size_t e) {
        slerpBatchPart(q1s, q2s, us, 2 * b, std::min(2 * e, n), out);
    });
}

}  // namespace inbetween
