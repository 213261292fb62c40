// SPDX-License-Identifier: MIT
// Curve evaluation and the factories of every spline family. See curves.hpp.
#include "inbetween/curves.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cstring>
#include <cmath>
#include <limits>

#include "check.hpp"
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
    dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
    for (int s = 0; s < segments(); ++s)
        for (const auto& b : bezierControlPoints(s)) {
            lo = glm::min(lo, b);
            hi = glm::max(hi, b);
        }
    scale_ = glm::length(hi - lo);
}

double Curve::checkParameter(double u, const char* what) const {
    if (!std::isfinite(u)) fail("Curve: ", what, " must be finite (got ", u, ")");
    const double lo = uMin(), hi = uMax();
    const double slack = 1e-12 * (hi - lo);
    if (u < lo - slack || u > hi + slack)
        fail("Curve: ", what, " must lie in [", lo, ", ", hi, "] (got ", u, ")");
    return std::min(std::max(u, lo), hi);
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
    return evalLocal(s, t, order) / std::pow(h, order);
}

double Curve::curvature(double u) const {
    const dvec3 d1 = derivative(u, 1), d2 = derivative(u, 2);
    const double speed = glm::length(d1);
    if (speed <= 1e-300 || !(speed * speed * speed > 0.0)) return 0.0;
    return glm::length(glm::cross(d1, d2)) / (speed * speed * speed);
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

// Returns n, or the index of the first u outside [-slack, segs + slack] (NaN included).
// Branch-free body: the range test only accumulates a flag (the first bad index is found
// afterwards), and the clamps are compare-selects rather than std::min/max, whose NaN rules
// cost V8 a branchy sequence each.
template <int DIM>
std::size_t cubicUnitPoints(const dvec3* coeffs, int segs, double slack, const double* us, std::size_t n,
                            double* out) {
    const double hi = segs;
#ifdef INBETWEEN_LANE2
    // Per segment: (x, y) of d, c, b, a as four lane pairs.
    std::vector<Lane2> xy(static_cast<std::size_t>(segs) * 4);
    for (int s = 0; s < segs; ++s)
        for (int k = 0; k < 4; ++k) xy[4 * s + k] = Lane2{coeffs[4 * s + k].x, coeffs[4 * s + k].y};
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
    const double lo = uMin(), hi = uMax(), slack = 1e-12 * (hi - lo);
    // A u outside the domain (a NaN fails both comparisons) throws; `out` is then unspecified.
    auto reject = [&](std::size_t i) { checkParameter(us[i], ("us[" + std::to_string(i) + "]").c_str()); };
    const bool unit = lo == 0.0 && hi == static_cast<double>(segs) &&
                      std::all_of(breaks_.begin(), breaks_.end(), [](double b) { return b == std::floor(b); });
    if (unit && order == 0 && degree_ == 3 && dim_ >= 2 && basis_ == Basis::Power) {
        const std::size_t done = dim_ == 2 ? cubicUnitPoints<2>(coeffs_.data(), segs, slack, us, n, out)
                                           : cubicUnitPoints<3>(coeffs_.data(), segs, slack, us, n, out);
        if (done < n) reject(done);
        return;
    }
    for (std::size_t i = 0; i < n; ++i)
        if (!(us[i] >= lo - slack && us[i] <= hi + slack)) reject(i);
    const std::size_t stride = static_cast<std::size_t>(dim_);
    for (std::size_t i = 0; i < n; ++i) {
        const double u = std::min(std::max(us[i], lo), hi);
        const auto it = std::upper_bound(breaks_.begin(), breaks_.end(), u);
        const int s = std::min(std::max(static_cast<int>(it - breaks_.begin()) - 1, 0), segs - 1);
        const double a = breaks_[s], h = breaks_[s + 1] - a;
        const dvec3 p = evalLocal(s, (u - a) / h, order) / std::pow(h, order);
        out[i * stride] = p.x;
        if (stride >= 2) out[i * stride + 1] = p.y;
        if (stride == 3) out[i * stride + 2] = p.z;
    }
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

// ---- Building blocks ---------------------------------------------------------------

namespace {

void checkPointList(const PointList& p, const char* fn, const char* arg, std::size_t min) {
    if (p.dim < 1 || p.dim > 3) fail(fn, ": ", arg, " must be 1D, 2D or 3D (got dim ", p.dim, ")");
    detail::requireCount(p.size(), min, fn, arg);
    detail::requireCoordinates(p.points, fn, arg);
}

void checkFinite(double v, const char* fn, const char* arg) { detail::requireFinite(v, fn, arg); }

std::vector<double> unitBreakpoints(std::size_t segments) {
    std::vector<double> b(segments + 1);
    for (std::size_t i = 0; i <= segments; ++i) b[i] = static_cast<double>(i);
    return b;
}

// Cubic Hermite segment from p0 to p1 with tangents m0, m1 (per unit local t), appended in
// ascending power order d, c, b, a.
void appendHermite(std::vector<dvec3>& c, const dvec3& p0, const dvec3& p1, const dvec3& m0,
                   const dvec3& m1) {
    c.push_back(p0);
    c.push_back(m0);
    c.push_back(-3.0 * p0 + 3.0 * p1 - 2.0 * m0 - m1);
    c.push_back(2.0 * p0 - 2.0 * p1 + m0 + m1);
}

// Point i of an interpolating family, with the open ends extended by reflection
// (P[-1] = 2 P[0] - P[1], P[n] = 2 P[n-1] - P[n-2]) and closed curves wrapping around.
dvec3 extended(const std::vector<dvec3>& p, long i, bool closed) {
    const long n = static_cast<long>(p.size());
    if (closed) return p[static_cast<std::size_t>(((i % n) + n) % n)];
    if (i < 0) return 2.0 * p[0] - p[1];
    if (i >= n) return 2.0 * p[n - 1] - p[n - 2];
    return p[static_cast<std::size_t>(i)];
}

// Builds the Hermite curve through p with outgoing tangent out(i) at the start of segment i
// and incoming tangent in(i+1) at its end.
template <class Out, class In>
Curve hermiteFrom(const PointList& pts, bool closed, Out outgoing, In incoming) {
    const auto& p = pts.points;
    const std::size_t n = p.size();
    const std::size_t segs = closed ? n : n - 1;
    std::vector<dvec3> c;
    c.reserve(segs * 4);
    for (std::size_t i = 0; i < segs; ++i)
        appendHermite(c, p[i], p[(i + 1) % n], outgoing(i), incoming((i + 1) % n, i));
    return Curve(pts.dim, 3, unitBreakpoints(segs), std::move(c), closed);
}

}  // namespace

// ---- Interpolating families --------------------------------------------------------

Curve hermite(const PointList& points, const PointList& tangents, const HermiteOptions& opt) {
    checkPointList(points, "hermite", "points", 2);
    if (tangents.size() != points.size())
        fail("hermite: tangents must have one tangent per point (got ", tangents.size(), " for ",
             points.size(), " points)");
    if (tangents.dim != points.dim)
        fail("hermite: tangents must have the dimension of points (", tangents.dim, " vs ", points.dim, ")");
    detail::requireCoordinates(tangents.points, "hermite", "tangents");
    const auto& m = tangents.points;
    return hermiteFrom(points, opt.closed, [&](std::size_t i) { return m[i]; },
                       [&](std::size_t j, std::size_t) { return m[j]; });
}

Curve cardinal(const PointList& points, const CardinalOptions& opt) {
    checkPointList(points, "cardinal", "points", opt.closed ? 3 : 2);
    checkFinite(opt.tension, "cardinal", "tension");
    const auto& p = points.points;
    const bool closed = opt.closed;
    const double k = (1.0 - opt.tension) / 2.0;
    auto tangent = [&](std::size_t i) {
        const long j = static_cast<long>(i);
        return k * (extended(p, j + 1, closed) - extended(p, j - 1, closed));
    };
    return hermiteFrom(points, closed, tangent, [&](std::size_t j, std::size_t) { return tangent(j); });
}

Curve kochanekBartels(const PointList& points, const KochanekBartelsOptions& opt) {
    checkPointList(points, "kochanekBartels", "points", opt.closed ? 3 : 2);
    checkFinite(opt.tension, "kochanekBartels", "tension");
    checkFinite(opt.continuity, "kochanekBartels", "continuity");
    checkFinite(opt.bias, "kochanekBartels", "bias");
    const auto& p = points.points;
    const bool closed = opt.closed;
    const double t = opt.tension, c = opt.continuity, b = opt.bias;
    auto chords = [&](std::size_t i, dvec3& back, dvec3& ahead) {
        const long j = static_cast<long>(i);
        back = extended(p, j, closed) - extended(p, j - 1, closed);
        ahead = extended(p, j + 1, closed) - extended(p, j, closed);
    };
    // Kochanek & Bartels 1984: source (outgoing) and destination (incoming) tangents at P_i.
    auto outgoing = [&](std::size_t i) {
        dvec3 back, ahead;
        chords(i, back, ahead);
        return (1 - t) * (1 + b) * (1 + c) / 2 * back + (1 - t) * (1 - b) * (1 - c) / 2 * ahead;
    };
    auto incoming = [&](std::size_t i, std::size_t) {
        dvec3 back, ahead;
        chords(i, back, ahead);
        return (1 - t) * (1 + b) * (1 - c) / 2 * back + (1 - t) * (1 - b) * (1 + c) / 2 * ahead;
    };
    return hermiteFrom(points, closed, outgoing, incoming);
}

Curve catmullRom(const PointList& points, const CatmullRomOptions& opt) {
    checkPointList(points, "catmullRom", "points", opt.closed ? 3 : 2);
    checkFinite(opt.alpha, "catmullRom", "alpha");
    if (opt.alpha < 0.0 || opt.alpha > 1.0)
        fail("catmullRom: alpha must lie in [0, 1] (got ", opt.alpha, ")");
    const auto& p = points.points;
    const bool closed = opt.closed;
    const long n = static_cast<long>(p.size());
    // Knot interval of the chord from extended point i to i + 1, for i in [-1, n - 1].
    std::vector<double> d(static_cast<std::size_t>(n + 1));
    double largest = 0.0;
    for (long i = -1; i < n; ++i) {
        const double len = glm::length(extended(p, i + 1, closed) - extended(p, i, closed));
        d[static_cast<std::size_t>(i + 1)] = std::pow(len, opt.alpha);
        largest = std::max(largest, d[static_cast<std::size_t>(i + 1)]);
    }
    // A repeated point makes a zero interval: give it a tiny one instead. The chord across it
    // is exactly zero, so its terms vanish rather than becoming 0/0.
    const double tiny = largest > 0.0 ? largest * 1e-12 : 1.0;
    for (auto& v : d) v = std::max(v, tiny);
    auto interval = [&](long i) { return d[static_cast<std::size_t>(i + 1)]; };  // chord i -> i+1
    // Tangent at P_i in the knot parameter (Barry-Goldman / non-uniform Catmull-Rom).
    auto knotTangent = [&](long i) {
        const double d0 = interval(closed ? ((i - 1) % n + n) % n : i - 1);
        const double d1 = interval(closed ? (i % n + n) % n : i);
        const dvec3 pm = extended(p, i - 1, closed), pi = extended(p, i, closed),
                    pp = extended(p, i + 1, closed);
        return (pi - pm) / d0 - (pp - pm) / (d0 + d1) + (pp - pi) / d1;
    };
    // Segment i spans knot interval d_i; mapped to unit u its tangents scale by d_i.
    auto outgoing = [&](std::size_t i) { return interval(static_cast<long>(i)) * knotTangent(static_cast<long>(i)); };
    auto incoming = [&](std::size_t j, std::size_t seg) {
        return interval(static_cast<long>(seg)) * knotTangent(static_cast<long>(j));
    };
    return hermiteFrom(points, closed, outgoing, incoming);
}

namespace {

// Solves the tridiagonal system sub[i] x[i-1] + diag[i] x[i] + sup[i] x[i+1] = r[i]
// (Thomas algorithm; the natural-spline matrices are diagonally dominant, so no pivoting).
std::vector<dvec3> solveTridiagonal(std::vector<double> sub, std::vector<double> diag,
                                    std::vector<double> sup, std::vector<dvec3> r) {
    const std::size_t n = diag.size();
    for (std::size_t i = 1; i < n; ++i) {
        const double w = sub[i] / diag[i - 1];
        diag[i] -= w * sup[i - 1];
        r[i] -= w * r[i - 1];
    }
    std::vector<dvec3> x(n);
    x[n - 1] = r[n - 1] / diag[n - 1];
    for (std::size_t i = n - 1; i-- > 0;) x[i] = (r[i] - sup[i] * x[i + 1]) / diag[i];
    return x;
}

}  // namespace

Curve naturalCubic(const PointList& points, const NaturalCubicOptions& opt) {
    checkPointList(points, "naturalCubic", "points", opt.closed ? 3 : 2);
    const auto& p = points.points;
    const std::size_t n = p.size();
    std::vector<dvec3> m;
    if (!opt.closed) {
        // P'' = 0 at both ends; C2 at interior joints: m[i-1] + 4 m[i] + m[i+1] = 3 (P[i+1] - P[i-1]).
        std::vector<double> sub(n, 1.0), diag(n, 4.0), sup(n, 1.0);
        std::vector<dvec3> r(n);
        diag[0] = 2.0;
        diag[n - 1] = 2.0;
        r[0] = 3.0 * (p[1] - p[0]);
        r[n - 1] = 3.0 * (p[n - 1] - p[n - 2]);
        for (std::size_t i = 1; i + 1 < n; ++i) r[i] = 3.0 * (p[i + 1] - p[i - 1]);
        m = solveTridiagonal(sub, diag, sup, r);
    } else {
        // Periodic: the same rows wrapping around. Cyclic system solved by Sherman-Morrison:
        // A = T + u v^T with u = (g, 0.., 1), v = (1, 0.., 1/g), g = -diag[0].
        std::vector<dvec3> r(n);
        for (std::size_t i = 0; i < n; ++i) r[i] = 3.0 * (p[(i + 1) % n] - p[(i + n - 1) % n]);
        const double g = -4.0;
        std::vector<double> sub(n, 1.0), diag(n, 4.0), sup(n, 1.0);
        diag[0] = 4.0 - g;
        diag[n - 1] = 4.0 - 1.0 / g;
        std::vector<dvec3> x = solveTridiagonal(sub, diag, sup, r);
        std::vector<dvec3> uvec(n, dvec3(0.0));
        uvec[0] = dvec3(g);
        uvec[n - 1] = dvec3(1.0);
        std::vector<dvec3> z = solveTridiagonal(sub, diag, sup, uvec);
        const dvec3 factor = (x[0] + x[n - 1] / g) / (dvec3(1.0) + z[0] + z[n - 1] / g);
        m.resize(n);
        for (std::size_t i = 0; i < n; ++i) m[i] = x[i] - factor * z[i];
    }
    return hermiteFrom(points, opt.closed, [&](std::size_t i) { return m[i]; },
                       [&](std::size_t j, std::size_t) { return m[j]; });
}

// ---- Approximating families --------------------------------------------------------

Curve bezier(const PointList& cp, const BezierOptions& opt) {
    const char* fn = "bezier";
    if (opt.closed) {
        checkPointList(cp, fn, "controlPoints", 3);
        if (cp.size() % 3 != 0)
            fail(fn, ": controlPoints of a closed curve must number 3n (got ", cp.size(), ")");
    } else {
        checkPointList(cp, fn, "controlPoints", 4);
        if ((cp.size() - 1) % 3 != 0)
            fail(fn, ": controlPoints must number 3n + 1 (got ", cp.size(), ")");
    }
    const auto& p = cp.points;
    const std::size_t n = p.size();
    const std::size_t segs = opt.closed ? n / 3 : (n - 1) / 3;
    std::vector<dvec3> c;
    c.reserve(segs * 4);
    for (std::size_t s = 0; s < segs; ++s) {
        const dvec3 &p0 = p[3 * s], &p1 = p[3 * s + 1], &p2 = p[3 * s + 2], &p3 = p[(3 * s + 3) % n];
        c.push_back(p0);
        c.push_back(3.0 * (p1 - p0));
        c.push_back(3.0 * (p2 - 2.0 * p1 + p0));
        c.push_back(p3 - 3.0 * p2 + 3.0 * p1 - p0);
    }
    return Curve(cp.dim, 3, unitBreakpoints(segs), std::move(c), opt.closed);
}

std::vector<double> uniformKnots(int count, int degree, bool clamped) {
    if (degree < 1) fail("uniformKnots: degree must be >= 1 (got ", degree, ")");
    // count <= degree rather than count < degree + 1: no overflow for a degree near INT_MAX.
    if (count <= degree)
        fail("uniformKnots: count must be >= degree + 1 = ", static_cast<long long>(degree) + 1, " (got ", count, ")");
    if (count > kMaxUniformKnotCount)
        fail("uniformKnots: count must be <= ", kMaxUniformKnotCount, " (got ", count, ")");
    std::vector<double> k(static_cast<std::size_t>(count + degree + 1));
    for (int i = 0; i < count + degree + 1; ++i)
        k[i] = clamped ? std::min(std::max(i - degree, 0), count - degree) : i - degree;
    return k;
}

namespace {

// The highest degree bspline() keeps in the power basis: a cubic's conversion loses at most a
// few ulps; beyond that the Bezier basis is kept.
constexpr int kMaxPowerDegree = 3;

void checkKnots(const std::vector<double>& knots, int degree, const char* fn) {
    for (std::size_t i = 0; i < knots.size(); ++i) {
        detail::requireFinite(knots[i], fn, "knots");
        if (i > 0 && knots[i] < knots[i - 1])
            fail(fn, ": knots must be non-decreasing (knots[", i, "] = ", knots[i], " < knots[", i - 1,
                 "] = ", knots[i - 1], ")");
    }
    const std::size_t m = knots.size();
    for (std::size_t i = 0; i + degree + 1 < m; ++i)
        if (knots[i] == knots[i + degree + 1])
            fail(fn, ": knots must not repeat more than degree + 1 = ", degree + 1, " times (knots[", i,
                 "] to knots[", i + degree + 1, "] are equal)");
}

// Polynomial helpers on ascending coefficient vectors.
using Poly = std::vector<double>;
Poly mulLinear(const Poly& p, double c0, double c1) {  // p * (c0 + c1 t)
    Poly r(p.size() + 1, 0.0);
    for (std::size_t i = 0; i < p.size(); ++i) {
        r[i] += c0 * p[i];
        r[i + 1] += c1 * p[i];
    }
    return r;
}
void addTo(Poly& a, const Poly& b) {
    if (a.size() < b.size()) a.resize(b.size(), 0.0);
    for (std::size_t i = 0; i < b.size(); ++i) a[i] += b[i];
}

}  // namespace

Curve bspline(const PointList& cp, const BSplineOptions& opt) {
    const char* fn = "bspline";
    checkPointList(cp, fn, "controlPoints", 2);
    const int p = opt.degree;
    const int count = static_cast<int>(cp.size());
    if (p < 1) fail(fn, ": degree must be >= 1 (got ", p, ")");
    if (p > count - 1)
        fail(fn, ": degree must be <= controlPoints - 1 = ", count - 1, " (got ", p, ")");
    if (p > kMaxBSplineDegree) fail(fn, ": degree must be <= ", kMaxBSplineDegree, " (got ", p, ")");
    std::vector<dvec3> pts = cp.points;
    std::vector<double> knots;
    if (opt.closed) {
        if (!opt.knots.empty()) fail(fn, ": knots must be empty for a closed (periodic) B-spline");
        for (int i = 0; i < p; ++i) pts.push_back(cp.points[static_cast<std::size_t>(i)]);
        knots = uniformKnots(static_cast<int>(pts.size()), p, false);
    } else if (opt.knots.empty()) {
        knots = uniformKnots(count, p, opt.clamped);
    } else {
        knots = opt.knots;
        if (knots.size() != static_cast<std::size_t>(count + p + 1))
            fail(fn, ": knots must number controlPoints + degree + 1 = ", count + p + 1, " (got ",
                 knots.size(), ")");
        checkKnots(knots, p, fn);
        if (!(knots[static_cast<std::size_t>(p)] < knots[static_cast<std::size_t>(count)]))
            fail(fn, ": knots must leave a non-empty domain [knots[degree], knots[controlPoints]]");
    }
    const int n = static_cast<int>(pts.size());
    std::vector<double> breaks;
    std::vector<dvec3> coeffs;
    if (p > kMaxPowerDegree) {
        // Each non-empty span [t_j, t_j+1) becomes one segment held by its Bezier control
        // points: b_k is the blossom of the span's p + 1 control points at (t_j x (p - k),
        // t_j+1 x k), by de Boor's algorithm. Every step is a convex combination (the blossom's
        // arguments lie in the span), so no precision is lost at any degree.
        std::vector<dvec3> d(static_cast<std::size_t>(p + 1));
        for (int j = p; j < n; ++j) {
            const double tj = knots[j], tj1 = knots[j + 1];
            if (!(tj1 > tj)) continue;
            for (int k = 0; k <= p; ++k) {
                for (int r = 0; r <= p; ++r) d[r] = pts[j - p + r];
                for (int level = 1; level <= p; ++level) {
                    const double u = level <= p - k ? tj : tj1;  // the level-th blossom argument
                    for (int r = p; r >= level; --r) {
                        const int i = j - p + r;
                        const double lo = knots[i], hi = knots[i + p + 1 - level];
                        const double alpha = (u - lo) / (hi - lo);
                        d[r] = (1.0 - alpha) * d[r - 1] + alpha * d[r];
                    }
                }
                coeffs.push_back(d[p]);
            }
            breaks.push_back(tj);
        }
        breaks.push_back(knots[static_cast<std::size_t>(n)]);
        return Curve(cp.dim, p, std::move(breaks), std::move(coeffs), opt.closed, Curve::Basis::Bezier);
    }
    // Each non-empty span [t_j, t_j+1) of the domain becomes one segment. On it the p + 1
    // basis functions N_{j-p..j, p} are polynomials in the local t: build them with the
    // Cox-de Boor recursion (EQ 48) on coefficient vectors, where t = t_j + h * local.
    for (int j = p; j < n; ++j) {
        const double tj = knots[j], h = knots[j + 1] - tj;
        if (!(h > 0.0)) continue;
        std::vector<Poly> N{Poly{1.0}};  // N[r] = N_{j-k+r, k}
        for (int k = 1; k <= p; ++k) {
            std::vector<Poly> next(static_cast<std::size_t>(k + 1), Poly(static_cast<std::size_t>(k + 1), 0.0));
            for (int r = 0; r <= k; ++r) {
                const int i = j - k + r;
                // (t - t_i) / (t_{i+k} - t_i) * N_{i,k-1}: N_{i,k-1} is N[r-1] (absent for r = 0)
                if (r >= 1) {
                    const double den = knots[i + k] - knots[i];
                    if (den > 0.0) addTo(next[r], mulLinear(N[r - 1], (tj - knots[i]) / den, h / den));
                }
                // (t_{i+k+1} - t) / (t_{i+k+1} - t_{i+1}) * N_{i+1,k-1}: that is N[r] (absent for r = k)
                if (r < k) {
                    const double den = knots[i + k + 1] - knots[i + 1];
                    if (den > 0.0) addTo(next[r], mulLinear(N[r], (knots[i + k + 1] - tj) / den, -h / den));
                }
            }
            N = std::move(next);
        }
        for (int k = 0; k <= p; ++k) {
            dvec3 c(0.0);
            for (int r = 0; r <= p; ++r) c += N[r][k] * pts[j - p + r];
            coeffs.push_back(c);
        }
        breaks.push_back(tj);
    }
    breaks.push_back(knots[static_cast<std::size_t>(n)]);
    return Curve(cp.dim, p, std::move(breaks), std::move(coeffs), opt.closed);
}

double bsplineBasis(const std::vector<double>& knots, int degree, int i, double t) {
    const char* fn = "bsplineBasis";
    if (degree < 0) fail(fn, ": degree must be >= 0 (got ", degree, ")");
    if (knots.size() < static_cast<std::size_t>(degree + 2))
        fail(fn, ": knots must number at least degree + 2 = ", degree + 2, " (got ", knots.size(), ")");
    for (std::size_t k = 0; k < knots.size(); ++k) {
        detail::requireFinite(knots[k], fn, "knots");
        if (k > 0 && knots[k] < knots[k - 1]) fail(fn, ": knots must be non-decreasing (at knots[", k, "])");
    }
    const int count = static_cast<int>(knots.size()) - degree - 1;  // number of basis functions
    if (i < 0 || i >= count) fail(fn, ": i must lie in [0, ", count - 1, "] (got ", i, ")");
    detail::requireFinite(t, fn, "t");
    const int m = static_cast<int>(knots.size()) - 1;
    if (t < knots.front() || t > knots.back()) return 0.0;
    // The span holding t: half-open [t_s, t_s+1), except that the end of the domain
    // (t_count) and the last knot belong to the last non-empty span before them.
    const double end = knots[static_cast<std::size_t>(count)];
    int s = -1;
    if (t == end || t == knots.back()) {
        const int limit = t == end ? count : m;
        for (int j = limit - 1; j >= 0; --j)
            if (knots[j] < knots[j + 1]) { s = j; break; }
    } else {
        s = static_cast<int>(std::upper_bound(knots.begin(), knots.end(), t) - knots.begin()) - 1;
    }
    if (s < 0) return 0.0;
    // Triangle of N_{r,k} for r = i..i+degree-k, from the degree-0 indicators upward.
    std::vector<double> N(static_cast<std::size_t>(degree + 1));
    for (int r = 0; r <= degree; ++r) N[r] = (i + r == s) ? 1.0 : 0.0;
    for (int k = 1; k <= degree; ++k)
        for (int r = 0; r + k <= degree; ++r) {
            const int a = i + r;
            double v = 0.0;
            const double d0 = knots[a + k] - knots[a], d1 = knots[a + k + 1] - knots[a + 1];
            if (d0 > 0.0) v += (t - knots[a]) / d0 * N[r];
            if (d1 > 0.0) v += (knots[a + k + 1] - t) / d1 * N[r + 1];
            N[r] = v;
        }
    return N[0];
}

}  // namespace inbetween
