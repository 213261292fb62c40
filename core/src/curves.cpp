// SPDX-License-Identifier: MIT
// Curve evaluation (points, derivatives, curvature, basis conversions, continuity at the
// joints). The families that build curves: curves_interpolating.cpp, curves_approximating.cpp.
// See curves.hpp.
#include "inbetween/curves.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cstring>
#include <cmath>
#include <limits>

#include "check.hpp"
#include "parallel.hpp"
#include "simd.hpp"

namespace inbetween {

using glm::dvec3;
using detail::fail;

// ---- PointList ---------------------------------------------------------------------

PointList::PointList(const std::vector<glm::dvec2>& p) : dim(2) {
    points.reserve(p.size());
    for (const auto& q : p) points.emplace_back(q.x, q.y, 0.0);
}
PointList::PointList(const std::vector<glm::dvec3>& p) : points(p), dim(3) {}
PointList::PointList(std::initializer_list<glm::dvec2> p) : PointList(std::vector<glm::dvec2>(p)) {}
PointList::PointList(std::initializer_list<glm::dvec3> p) : PointList(std::vector<glm::dvec3>(p)) {}
PointList::PointList(const double* flat, std::size_t count, int d) : dim(d) {
    if (d < 1 || d > 3) fail("PointList: dim must be 1, 2 or 3 (got ", d, ")");
    if (count > 0 && flat == nullptr) fail("PointList: flat must not be null");
    points.resize(count);
    for (std::size_t i = 0; i < count; ++i)
        points[i] = dvec3(flat[i * d], d >= 2 ? flat[i * d + 1] : 0.0, d == 3 ? flat[i * d + 2] : 0.0);
}

const char* toString(Continuity c) {
    switch (c) {
        case Continuity::None: return "none";
        case Continuity::C0: return "C0";
        case Continuity::G1: return "G1";
        case Continuity::C1: return "C1";
        case Continuity::C2: return "C2";
    }
    return "none";
}

// ---- Curve -------------------------------------------------------------------------

namespace {

double binomial(int n, int k) {
    double r = 1.0;
    for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
    return r;
}

// Power basis (ascending) -> Bezier control points of the same degree:
// b_k = sum_{i<=k} C(k,i) / C(n,i) a_i.
std::vector<dvec3> powerToBezier(const dvec3* a, int n) {
    std::vector<dvec3> b(n + 1, dvec3(0.0));
    for (int k = 0; k <= n; ++k)
        for (int i = 0; i <= k; ++i) b[k] += (binomial(k, i) / binomial(n, i)) * a[i];
    return b;
}

// Bezier control points -> power basis (ascending): a_i = C(n,i) sum_{k<=i} (-1)^(i-k) C(i,k) b_k.
std::vector<dvec3> bezierToPower(const dvec3* b, int n) {
    std::vector<dvec3> a(n + 1, dvec3(0.0));
    for (int i = 0; i <= n; ++i) {
        for (int k = 0; k <= i; ++k) a[i] += (((i - k) % 2 ? -1.0 : 1.0) * binomial(i, k)) * b[k];
        a[i] *= binomial(n, i);
    }
    return a;
}

}  // namespace

Curve::Curve(int dim, int degree, std::vector<double> breakpoints, std::vector<dvec3> coefficients,
             bool closed, Basis basis)
    : dim_(dim), degree_(degree), closed_(closed), basis_(basis), scale_(0.0), breaks_(std::move(breakpoints)),
      coeffs_(std::move(coefficients)) {
    if (dim_ < 1 || dim_ > 3) fail("Curve: dim must be 1, 2 or 3 (got ", dim_, ")");
    if (degree_ < 0) fail("Curve: degree must be >= 0 (got ", degree_, ")");
    if (breaks_.size() < 2) fail("Curve: breakpoints needs at least 2 values (got ", breaks_.size(), ")");
    for (std::size_t i = 0; i < breaks_.size(); ++i) {
        detail::requireFinite(breaks_[i], "Curve", "breakpoints");
        if (i > 0 && !(breaks_[i] > breaks_[i - 1]))
            fail("Curve: breakpoints must be strictly increasing (breakpoints[", i, "] = ", breaks_[i],
                 " <= ", breaks_[i - 1], ")");
    }
    // degree_ + 1 in size_t: no int overflow for a degree near INT_MAX.
    const std::size_t expected = (breaks_.size() - 1) * (static_cast<std::size_t>(degree_) + 1);
    if (coeffs_.size() != expected)
        fail("Curve: coefficients needs segments * (degree + 1) = ", expected, " values (got ",
             coeffs_.size(), ")");
    detail::requireFinitePoints(coeffs_, "Curve", "coefficients");
    for (auto& c : coeffs_) {  // unused coordinates are exactly 0
        if (dim_ < 3) c.z = 0.0;
        if (dim_ < 2) c.y = 0.0;
    }

    // Size scale: bounding-box diagonal of all Bezier control points (contains the curve).
    // Within +-kMaxCurveControl, so that the diagonal and squared lengths of differences
    // (speeds, tolerances) stay finite.
    dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
    for (int s = 0; s < segments(); ++s) {
        const std::vector<dvec3> control = bezierControlPoints(s);
        for (std::size_t k = 0; k < control.size(); ++k) {
            const dvec3& b = control[k];
            for (int d = 0; d < 3; ++d)
                if (!(std::fabs(b[d]) <= kMaxCurveControl))
                    fail("Curve: coefficients must give Bezier control points within +-", kMaxCurveControlText,
                         " (segment ", s, ", control point ", k, " has ", b[d], ")");
            lo = glm::min(lo, b);
            hi = glm::max(hi, b);
        }
    }
    scale_ = detail::robustLength(hi - lo);
}

double Curve::checkParameter(double u, const char* what) const {
    return detail::clampIntoDomain(u, uMin(), uMax(), "Curve", what);
}

int Curve::segmentAt(double u) const {
    u = checkParameter(u);
    const int n = segments();
    // upper_bound finds the first breakpoint > u; the segment starts one before it.
    const auto it = std::upper_bound(breaks_.begin(), breaks_.end(), u);
    int s = static_cast<int>(it - breaks_.begin()) - 1;
    return std::min(std::max(s, 0), n - 1);
}

double Curve::localParameter(double u, int segment) const {
    if (segment < 0 || segment >= segments())
        fail("Curve: segment must lie in [0, ", segments() - 1, "] (got ", segment, ")");
    const double a = breaks_[segment], b = breaks_[segment + 1];
    return (checkParameter(u) - a) / (b - a);
}

// d^order/dt^order of segment `s` at local t: Horner on the differentiated coefficients, or
// for the Bezier basis de Casteljau on the differenced control points
// (d/dt of sum b_k B_k,n is n sum (b_k+1 - b_k) B_k,n-1).
dvec3 Curve::evalLocal(int s, double t, int order) const {
    const dvec3* c = &coeffs_[static_cast<std::size_t>(s) * (degree_ + 1)];
    if (order > degree_) return dvec3(0.0);
    if (basis_ == Basis::Bezier) {
        // On the stack up to the B-spline degree limit (the hot path of arc length).
        dvec3 local[kMaxBSplineDegree + 1];
        std::vector<dvec3> heap;
        dvec3* b = local;
        if (degree_ > kMaxBSplineDegree) {
            heap.resize(static_cast<std::size_t>(degree_ + 1));
            b = heap.data();
        }
        std::copy(c, c + degree_ + 1, b);
        double factor = 1.0;
        for (int k = 0; k < order; ++k) {
            const int n = degree_ - k;
            factor *= n;
            for (int i = 0; i < n; ++i) b[i] = b[i + 1] - b[i];
        }
        const int n = degree_ - order;
        for (int r = 1; r <= n; ++r)
            for (int i = 0; i + r <= n; ++i) b[i] = (1.0 - t) * b[i] + t * b[i + 1];
        return factor * b[0];
    }
    dvec3 r(0.0);
    for (int k = degree_; k >= order; --k) {
        double f = 1.0;  // k! / (k - order)!
        for (int j = 0; j < order; ++j) f *= (k - j);
        r = r * t + f * c[k];
    }
    return r;
}

glm::dvec3 Curve::point(double u) const { return derivative(u, 0); }

glm::dvec3 Curve::derivative(double u, int order) const {
    if (order < 0) fail("Curve: order must be >= 0 (got ", order, ")");
    const int s = segmentAt(u);
    const double a = breaks_[s], h = breaks_[s + 1] - a;
    const double t = (checkParameter(u) - a) / h;
    const dvec3 d = evalLocal(s, t, order) / std::pow(h, order);
    if (!detail::finite(d)) derivativeOverflow(u, order, s);
    return d;
}

void Curve::derivativeOverflow(double u, int order, int segment) const {
    fail("Curve: the order-", order, " derivative at u = ", u, " exceeds the double range (segment ", segment, " is ",
         breaks_[segment + 1] - breaks_[segment], " wide in u; derivatives scale as 1 / width^order)");
}

double Curve::curvature(double u) const {
    const dvec3 d1 = derivative(u, 1), d2 = derivative(u, 2);
    // |d1 x d2| / |d1|^3 in the frame scaled by |d1| (scale-covariant): no overflow of the
    // cross product or the cube for huge derivatives, no underflow for tiny ones.
    const double speed = detail::robustLength(d1);
    if (!(speed > 1e-300)) return 0.0;
    const dvec3 unit = d1 / speed;
    const double kappa = detail::robustLength(glm::cross(unit, d2)) / speed / speed;
    if (!std::isfinite(kappa))
        fail("Curve: the curvature at u = ", u, " exceeds the double range (|P'| = ", speed, ", |P''| = ",
             detail::robustLength(d2), ")");
    return kappa;
}

void Curve::points(const double* us, std::size_t n, double* out) const { derivatives(us, n, 0, out); }

namespace {

// The hot loop of batch evaluation for cubic segments on unit breakpoints (every family but
// user-knot B-splines): the segment is floor(u), then Horner. x and y are evaluated as one
// two-lane vector where the compiler has vector extensions (GCC, Clang: SSE2 natively,
// SIMD128 in WASM), which halves the arithmetic of the loop.
#ifdef INBETWEEN_LANE2
using simd::Lane2;
#endif

// Parameters per part of a split batch (inbetween/parallel.hpp): fewer than twice as many
// stay on the calling thread.
constexpr std::size_t kPointsPerPart = 4096;

// Returns n, or the index of the first u outside [-slack, segs + slack] (NaN included).
// Branch-free body: the range test only accumulates a flag (the first bad index is found
// afterwards), and the clamps are compare-selects rather than std::min/max, whose NaN rules
// cost V8 a branchy sequence each.
// Per segment: (x, y) of d, c, b, a as four lane pairs, built once per call and shared by its
// parts (empty without lane vectors).
struct CubicLanes {
#ifdef INBETWEEN_LANE2
    std::vector<Lane2> xy;
    CubicLanes(const dvec3* coeffs, int segs) : xy(static_cast<std::size_t>(segs) * 4) {
        for (int s = 0; s < segs; ++s)
            for (int k = 0; k < 4; ++k) xy[4 * s + k] = Lane2{coeffs[4 * s + k].x, coeffs[4 * s + k].y};
    }
#else
    CubicLanes(const dvec3*, int) {}
#endif
};

template <int DIM>
std::size_t cubicUnitPoints(const dvec3* coeffs, const CubicLanes& lanes, int segs, double slack, const double* us,
                            std::size_t n, double* out) {
    const double hi = segs;
#ifdef INBETWEEN_LANE2
    const std::vector<Lane2>& xy = lanes.xy;
#else
    (void)lanes;
#endif
    bool bad = false;
    std::size_t i = 0;
#if defined(__wasm_simd128__)
    // Two u per step for the index arithmetic: the range test, the clamps, the truncation
    // (i32x4.trunc_sat_f64x2_zero, one instruction where scalar code has a guarded one per u)
    // and t as f64x2 operations; then one Horner per point as below.
    {
        const v128_t lo = wasm_f64x2_splat(-slack), top = wasm_f64x2_splat(hi + slack), zero = wasm_f64x2_splat(0.0),
                     hiv = wasm_f64x2_splat(hi), last = wasm_i32x4_splat(segs - 1);
        v128_t badv = wasm_i64x2_splat(0);
        for (; i + 2 <= n; i += 2) {
            const v128_t u0 = wasm_v128_load(us + i);
            badv = wasm_v128_or(badv, wasm_v128_not(wasm_v128_and(wasm_f64x2_ge(u0, lo), wasm_f64x2_le(u0, top))));
            v128_t u = wasm_v128_bitselect(u0, zero, wasm_f64x2_ge(u0, zero));  // a NaN becomes 0
            u = wasm_f64x2_pmin(u, hiv);
            const v128_t sv = wasm_i32x4_min(wasm_i32x4_trunc_sat_f64x2_zero(u), last);
            const v128_t tv = wasm_f64x2_sub(u, wasm_f64x2_convert_low_i32x4(sv));
            const int s0 = wasm_i32x4_extract_lane(sv, 0), s1 = wasm_i32x4_extract_lane(sv, 1);
            const double t0 = wasm_f64x2_extract_lane(tv, 0), t1 = wasm_f64x2_extract_lane(tv, 1);
            const Lane2* v0 = &xy[4 * static_cast<std::size_t>(s0)];
            const Lane2* v1 = &xy[4 * static_cast<std::size_t>(s1)];
            const Lane2 p0 = ((v0[3] * t0 + v0[2]) * t0 + v0[1]) * t0 + v0[0];
            const Lane2 p1 = ((v1[3] * t1 + v1[2]) * t1 + v1[1]) * t1 + v1[0];
            std::memcpy(out + i * DIM, &p0, sizeof p0);
            std::memcpy(out + (i + 1) * DIM, &p1, sizeof p1);  // DIM 2: the next point; DIM 3: z below
            if (DIM == 3) {
                const dvec3* c0 = coeffs + 4 * s0;
                const dvec3* c1 = coeffs + 4 * s1;
                out[i * 3 + 2] = ((c0[3].z * t0 + c0[2].z) * t0 + c0[1].z) * t0 + c0[0].z;
                out[i * 3 + 5] = ((c1[3].z * t1 + c1[2].z) * t1 + c1[1].z) * t1 + c1[0].z;
            }
        }
        bad = (wasm_i64x2_extract_lane(badv, 0) | wasm_i64x2_extract_lane(badv, 1)) != 0;
    }
#endif
    for (; i < n; ++i) {
        const double u0 = us[i];
        bad |= !(u0 >= -slack && u0 <= hi + slack);
        double u = u0 >= 0.0 ? u0 : 0.0;  // a NaN becomes 0 here (and is reported through `bad`)
        u = u > hi ? hi : u;
        int s = static_cast<int>(u);
        s = s < segs ? s : segs - 1;
        const double t = u - s;
        const dvec3* c = coeffs + 4 * s;
#ifdef INBETWEEN_LANE2
        const Lane2* v = &xy[4 * static_cast<std::size_t>(s)];
        const Lane2 p = ((v[3] * t + v[2]) * t + v[1]) * t + v[0];
        std::memcpy(out + i * DIM, &p, sizeof p);  // one 16-byte store
#else
        out[i * DIM] = ((c[3].x * t + c[2].x) * t + c[1].x) * t + c[0].x;
        out[i * DIM + 1] = ((c[3].y * t + c[2].y) * t + c[1].y) * t + c[0].y;
#endif
        if (DIM == 3) out[i * DIM + 2] = ((c[3].z * t + c[2].z) * t + c[1].z) * t + c[0].z;
    }
    if (!bad) return n;
    std::size_t first = 0;
    while (us[first] >= -slack && us[first] <= hi + slack) ++first;
    return first;
}

}  // namespace

void Curve::derivatives(const double* us, std::size_t n, int order, double* out) const {
    if (order < 0) fail("Curve: order must be >= 0 (got ", order, ")");
    if (n > 0 && (us == nullptr || out == nullptr)) fail("Curve: us and out must not be null");
    const int segs = segments();
    const double lo = uMin(), hi = uMax(), slack = detail::kDomainSlack * (hi - lo);
    // A u outside the domain (a NaN fails both comparisons) throws; `out` is then unspecified.
    auto reject = [&](std::size_t i) { checkParameter(us[i], ("us[" + std::to_string(i) + "]").c_str()); };
    const bool unit = lo == 0.0 && hi == static_cast<double>(segs) &&
                      std::all_of(breaks_.begin(), breaks_.end(), [](double b) { return b == std::floor(b); });
    if (unit && order == 0 && degree_ == 3 && dim_ >= 2 && basis_ == Basis::Power) {
        const CubicLanes lanes(coeffs_.data(), segs);
        // Parts of whole pairs: the WASM loop takes two u at a time, and each pair then comes out
        // of the same instructions whatever the thread count.
        detail::parallel_for((n + 1) / 2, kPointsPerPart / 2, [&](std::size_t b, std::size_t e) {
            const std::size_t begin = 2 * b, m = std::min(2 * e, n) - begin;
            const std::size_t done =
                dim_ == 2 ? cubicUnitPoints<2>(coeffs_.data(), lanes, segs, slack, us + begin, m, out + 2 * begin)
                          : cubicUnitPoints<3>(coeffs_.data(), lanes, segs, slack, us + begin, m, out + 3 * begin);
            if (done < m) reject(begin + done);  // the lowest part's: the first bad u
        });
        return;
    }
    for (std::size_t i = 0; i < n; ++i)
        if (!(us[i] >= lo - slack && us[i] <= hi + slack)) reject(i);
    const std::size_t stride = static_cast<std::size_t>(dim_);
    // Every u is valid now; a part stops at its first overflowing derivative, and the lowest
    // part's error is the first one in us.
    detail::parallel_for(n, kPointsPerPart, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
            const double u = std::min(std::max(us[i], lo), hi);
            const auto it = std::upper_bound(breaks_.begin(), breaks_.end(), u);
            const int s = std::min(std::max(static_cast<int>(it - breaks_.begin()) - 1, 0), segs - 1);
            const double a = breaks_[s], h = breaks_[s + 1] - a;
            const dvec3 p = evalLocal(s, (u - a) / h, order) / std::pow(h, order);
            if (!detail::finite(p)) derivativeOverflow(u, order, s);
            out[i * stride] = p.x;
            if (stride >= 2) out[i * stride + 1] = p.y;
            if (stride == 3) out[i * stride + 2] = p.z;
        }
    });
}

std::vector<glm::dvec3> Curve::bezierControlPoints(int segment) const {
    if (segment < 0 || segment >= segments())
        fail("Curve: segment must lie in [0, ", segments() - 1, "] (got ", segment, ")");
    const auto first = coeffs_.begin() + static_cast<std::ptrdiff_t>(segment) * (degree_ + 1);
    if (basis_ == Basis::Bezier) return std::vector<dvec3>(first, first + degree_ + 1);
    return powerToBezier(&*first, degree_);
}

std::vector<glm::dvec3> Curve::powerCoefficients(int segment) const {
    if (segment < 0 || segment >= segments())
        fail("Curve: segment must lie in [0, ", segments() - 1, "] (got ", segment, ")");
    const auto first = coeffs_.begin() + static_cast<std::ptrdiff_t>(segment) * (degree_ + 1);
    if (basis_ == Basis::Bezier) return bezierToPower(&*first, degree_);
    return std::vector<dvec3>(first, first + degree_ + 1);
}

// The joint between the end of segment `left` and the start of segment `right`.
Continuity Curve::joint(int left, int right, double tol) const {
    auto deriv = [&](int s, double t, int k) {
        return evalLocal(s, t, k) / std::pow(breaks_[s + 1] - breaks_[s], k);
    };
    auto same = [&](const dvec3& a, const dvec3& b) {
        return glm::length(a - b) <= tol * (glm::length(a) + glm::length(b) + scale_);
    };
    if (!same(deriv(left, 1.0, 0), deriv(right, 0.0, 0))) return Continuity::None;
    const dvec3 a1 = deriv(left, 1.0, 1), b1 = deriv(right, 0.0, 1);
    // Velocities are compared relative to their own size: scale_ has units of length, a
    // derivative units of length per u, and both vanish together only at a true stop.
    const double la = glm::length(a1), lb = glm::length(b1);
    const bool c1 = glm::length(a1 - b1) <= tol * (la + lb) || (la == 0.0 && lb == 0.0);
    if (!c1) {
        if (la > 0.0 && lb > 0.0 && glm::length(a1 / la - b1 / lb) <= std::max(tol, 1e-12))
            return Continuity::G1;
        return Continuity::C0;
    }
    const dvec3 a2 = deriv(left, 1.0, 2), b2 = deriv(right, 0.0, 2);
    const double l2 = glm::length(a2) + glm::length(b2);
    if (glm::length(a2 - b2) <= tol * (l2 + la + lb) || l2 == 0.0) return Continuity::C2;
    return Continuity::C1;
}

std::vector<KnotContinuity> Curve::continuity(double relTolerance) const {
    detail::requirePositive(relTolerance, "continuity", "relTolerance");
    std::vector<KnotContinuity> out;
    for (int s = 1; s < segments(); ++s) out.push_back({breaks_[s], joint(s - 1, s, relTolerance)});
    if (closed_) out.push_back({uMax(), joint(segments() - 1, 0, relTolerance)});
    return out;
}

}  // namespace inbetween
