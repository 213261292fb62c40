// SPDX-License-Identifier: MIT
// Orientations as unit quaternions and their interpolation. See quaternion.hpp; slerpBatch is
// in quaternion_batch.cpp.
//
// Numerical choices (each is tested in tests/native/test_quaternion.cpp):
// - The angle between q1 and q2 on S^3 (EQ 53's theta) is computed as
//   2 atan2(|q1 - q2|, |q1 + q2|), accurate for tiny and for near-pi angles alike (acos of the
//   dot loses half the digits near 0 and pi).
// - slerp's weights sin(x theta) / sin(theta) are written x sinc(x theta) / sinc(theta), with
//   a series for sinc near 0, so equal and nearly equal inputs need no special branch and
//   never divide by zero. Results are renormalized: unit to ~1e-16.
// - Antipodal case (only reachable with shortest = false): when q2 is within ~1e-9 of -q1
//   the great circle through them is undefined. We take the one through p = q1 k (the
//   quaternion q1 times the unit pure quaternion k, exactly perpendicular to q1): the path
//   runs q1 -> p (u = 1/2) -> q2, i.e. one full turn about q1's own z axis.
// - Curve end rule (open curves, all three methods): a phantom key beyond each end, the
//   reflection of the neighbour through the end key, q_-1 = Double(q_1, q_0) (and likewise
//   at the far end). For Bezier this makes the end handle point straight at the neighbour
//   (a_0 = slerp(q_0, q_1, k)); for squad it makes s_0 = q_0.
// - Angular velocity: a 6th-order central difference of the segment's own formula (each
//   segment is an analytic function of its local t, extended a little past [0, 1]), step
//   h = 2e-3: truncation ~h^6 |q^(7)| / 140 < 1e-15 for rotations of up to ~pi per
//   segment, rounding ~1.5 eps / h ~ 2e-13. Absolute accuracy ~1e-12 rad per unit u. At a
//   key the segment on the right is used (the left one at u = segments).
// - Constant angular speed: per segment 8 panels of 5-point Gauss-Legendre on |omega|
//   (|omega| is analytic inside a segment, error far below the derivative's 1e-12); the
//   inverse is binary search over the panels then safeguarded Newton inside one.
#include "inbetween/quaternion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "check.hpp"
#include "constants.hpp"
#include "parallel.hpp"

namespace inbetween {

using detail::fail;
using glm::dvec3;

namespace {

using detail::kPi;
constexpr double kUnitTol = 1e-6;

inline double norm4(const Quat& q) { return std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z); }
inline double dot4(const Quat& a, const Quat& b) { return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z; }
inline bool finite4(const Quat& q) {
    return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}
inline Quat scaled(const Quat& q, double s) { return Quat(q.w * s, q.x * s, q.y * s, q.z * s); }
inline Quat add(const Quat& a, const Quat& b) { return Quat(a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z); }
inline Quat sub(const Quat& a, const Quat& b) { return Quat(a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z); }
inline Quat mul(const Quat& a, const Quat& b) {
    return Quat(a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
                a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
                a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
                a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w);
}
inline Quat conj(const Quat& q) { return Quat(q.w, -q.x, -q.y, -q.z); }
inline Quat normalized(const Quat& q) { return scaled(q, 1.0 / norm4(q)); }

void requireQuat(const Quat& q, const char* fn, const char* arg) {
    if (!finite4(q)) fail(fn, ": ", arg, " has a NaN or infinite component");
    const double n = norm4(q);
    if (!(std::fabs(n - 1.0) <= kUnitTol))
        fail(fn, ": ", arg, " must be a unit quaternion (norm within 1e-6 of 1, got ", n, ")");
}

// sin(t) / t, exact at 0.
inline double sinc(double t) {
    const double t2 = t * t;
    if (t2 < 1e-8) return 1.0 - t2 / 6.0 * (1.0 - t2 / 20.0);  // next term t^6/5040 < 1e-24
    return std::sin(t) / t;
}

// Angle between unit q1 and q2 on S^3 (EQ 53's theta), in [0, pi].
inline double sphereAngle(const Quat& a, const Quat& b) {
    return 2.0 * std::atan2(norm4(sub(a, b)), norm4(add(a, b)));
}

// EQ 54 without the shortest-arc flip; q1, q2 unit (checked by the callers).
Quat slerpRaw(const Quat& q1, const Quat& q2, double u) {
    const double theta = sphereAngle(q1, q2);
    if (kPi - theta < 2e-9) {
        // Antipodal: |q1 + q2| < ~1e-9, the plane of interpolation is undefined. Fixed
        // choice: through p = q1 k, which is exactly perpendicular to q1 (see the file head).
        const Quat p(-q1.z, q1.y, -q1.x, q1.w);
        if (std::fabs(u) > 2.0) {
            // The same circle, q1 -> p -> q2 at the angle pi u, reduced by its period 2 (2 u
            // overflows for u near the double range).
            const double phi = kPi * std::fmod(u, 2.0);
            return normalized(add(scaled(q1, std::cos(phi)), scaled(p, std::sin(phi))));
        }
        if (u <= 0.5) return slerpRaw(q1, p, 2.0 * u);
        return slerpRaw(p, q2, 2.0 * u - 1.0);
    }
    if (std::fabs(u) > 2.0) {
        // Far extrapolation: (1 - u) q1 + u q2 cancels to nothing for nearby q1, q2 when u is
        // huge (slerp(q, q, 1e300) came out NaN). The same great circle as the rotation from q1
        // by the angle u theta towards q2: cos(phi) q1 + sin(phi) e, e the unit part of q2
        // across q1, phi reduced by the circle's period 2 pi / theta.
        const Quat across = sub(q2, scaled(q1, dot4(q1, q2)));
        const double n = norm4(across);
        if (!(n > 0.0) || !(theta > 0.0)) return q1;  // the same quaternion: every u gives q1
        const double period = 2.0 * kPi / theta;
        const double phi = std::isfinite(period) ? theta * std::fmod(u, period) : u * theta;
        return normalized(add(scaled(q1, std::cos(phi)), scaled(across, std::sin(phi) / n)));
    }
    const double s = sinc(theta);
    const double a = (1.0 - u) * sinc((1.0 - u) * theta) / s;
    const double b = u * sinc(u * theta) / s;
    return normalized(add(scaled(q1, a), scaled(q2, b)));
}

// Double(p, q) = 2 (p . q) q - p: p reflected through q on the sphere.
inline Quat doubleQ(const Quat& p, const Quat& q) { return sub(scaled(q, 2.0 * dot4(p, q)), p); }
// Bisect(p, q) = (p + q) / |p + q|  (Fig. 56 erratum: slerp(p, q, 1/2)).
inline Quat bisect(const Quat& p, const Quat& q) {
    const Quat s = add(p, q);
    const double n = norm4(s);
    if (n < 1e-9) return slerpRaw(p, q, 0.5);
    return scaled(s, 1.0 / n);
}

Quat expRaw(const dvec3& v) {
    // |v| scaled (no overflow of the squares near the double range); sin(t) / t as sinc(t)
    // where t is small, as sin(t) times the unit direction where it is large.
    const double t = detail::robustLength(v);
    if (t > 1.0) {
        const dvec3 d = detail::robustNormalize(v);
        const double s = std::sin(t);
        return Quat(std::cos(t), d.x * s, d.y * s, d.z * s);
    }
    const double s = sinc(t);
    return Quat(std::cos(t), v.x * s, v.y * s, v.z * s);
}
// log of a unit quaternion as a 3-vector: (theta / 2) axis, theta/2 in [0, pi].
dvec3 logRaw(const Quat& q) {
    const double vn = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
    if (vn == 0.0) return q.w >= 0.0 ? dvec3(0.0) : dvec3(kPi, 0.0, 0.0);
    const double h = std::atan2(vn, q.w);
    return dvec3(q.x, q.y, q.z) * (h / vn);
}

// Row-major rotation matrix of a unit quaternion.
void rowMatrix(const Quat& q, double R[3][3]) {
    const double w = q.w, x = q.x, y = q.y, z = q.z;
    R[0][0] = 1 - 2 * (y * y + z * z); R[0][1] = 2 * (x * y - w * z);     R[0][2] = 2 * (x * z + w * y);
    R[1][0] = 2 * (x * y + w * z);     R[1][1] = 1 - 2 * (x * x + z * z); R[1][2] = 2 * (y * z - w * x);
    R[2][0] = 2 * (x * z - w * y);     R[2][1] = 2 * (y * z + w * x);     R[2][2] = 1 - 2 * (x * x + y * y);
}

// Axis indices of an Euler order (first, second, third applied) and its parity.
void eulerAxes(EulerOrder order, int& i, int& j, int& k, const char* fn) {
    switch (order) {
        case EulerOrder::XYZ: i = 0; j = 1; k = 2; return;
        case EulerOrder::XZY: i = 0; j = 2; k = 1; return;
        case EulerOrder::YXZ: i = 1; j = 0; k = 2; return;
        case EulerOrder::YZX: i = 1; j = 2; k = 0; return;
        case EulerOrder::ZXY: i = 2; j = 0; k = 1; return;
        case EulerOrder::ZYX: i = 2; j = 1; k = 0; return;
    }
    fail(fn, ": order is not one of the six EulerOrder values");
}

Quat axisQuat(int axis, double angle) {
    const double c = std::cos(0.5 * angle), s = std::sin(0.5 * angle);
    return Quat(c, axis == 0 ? s : 0.0, axis == 1 ? s : 0.0, axis == 2 ? s : 0.0);
}

}  // namespace

// ---- conversions ---------------------------------------------------------------------

Quat fromAxisAngle(const dvec3& axis, double angle) {
    if (!detail::finite(axis)) fail("fromAxisAngle: axis has a NaN or infinite coordinate");
    detail::requireFinite(angle, "fromAxisAngle", "angle");
    // Any non-zero length, tiny or near the double range: only the direction counts.
    if (!(detail::robustLength(axis) > 0.0)) fail("fromAxisAngle: axis must be non-zero");
    const dvec3 a = detail::robustNormalize(axis);
    const double s = std::sin(0.5 * angle);
    return Quat(std::cos(0.5 * angle), a.x * s, a.y * s, a.z * s);
}

AxisAngle toAxisAngle(const Quat& q0) {
    requireQuat(q0, "toAxisAngle", "q");
    const Quat q = q0.w < 0.0 ? scaled(q0, -1.0) : q0;
    const double vn = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
    if (vn == 0.0) return {dvec3(1.0, 0.0, 0.0), 0.0};
    return {dvec3(q.x, q.y, q.z) / vn, 2.0 * std::atan2(vn, q.w)};
}

Quat fromEuler(const dvec3& angles, EulerOrder order) {
    if (!detail::finite(angles)) fail("fromEuler: angles has a NaN or infinite coordinate");
    int i, j, k;
    eulerAxes(order, i, j, k, "fromEuler");
    return mul(mul(axisQuat(i, angles[i]), axisQuat(j, angles[j])), axisQuat(k, angles[k]));
}

dvec3 toEuler(const Quat& q, EulerOrder order) {
    requireQuat(q, "toEuler", "q");
    int i, j, k;
    eulerAxes(order, i, j, k, "toEuler");
    double R[3][3];
    rowMatrix(normalized(q), R);
    // R = R_i(a) R_j(b) R_k(c); for an even permutation (XYZ, YZX, ZXY) R[i][k] = sin b,
    // for an odd one -sin b (three.js's Euler.setFromRotationMatrix, written once).
    const bool even = (j == (i + 1) % 3);
    const double s = even ? 1.0 : -1.0;
    dvec3 out(0.0);
    const double sb = std::clamp(s * R[i][k], -1.0, 1.0);
    const double cb = std::hypot(R[i][i], R[i][j]);
    out[j] = std::atan2(sb, cb);
    if (cb > 1e-10) {
        out[i] = std::atan2(-s * R[j][k], R[k][k]);
        out[k] = std::atan2(-s * R[i][j], R[i][i]);
    } else {  // gimbal lock: b = +-pi/2, only a +- c is defined; c = 0 (three.js's choice)
        out[i] = std::atan2(s * R[k][j], R[j][j]);
        out[k] = 0.0;
    }
    return out;
}

Quat fromMatrix(const glm::dmat3& m) {
    double R[3][3];
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
            R[r][c] = m[c][r];  // glm is column-major: m[column][row]
            if (!std::isfinite(R[r][c])) fail("fromMatrix: rotation has a NaN or infinite entry");
        }
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) {
            double d = 0.0;
            for (int r = 0; r < 3; ++r) d += R[r][a] * R[r][b];
            const double e = d - (a == b ? 1.0 : 0.0);
            if (!(std::fabs(e) <= kUnitTol))
                fail("fromMatrix: rotation must be orthonormal within 1e-6 (column ", a, " . column ", b,
                     " = ", d, ")");
        }
    const double det = R[0][0] * (R[1][1] * R[2][2] - R[1][2] * R[2][1]) -
                       R[0][1] * (R[1][0] * R[2][2] - R[1][2] * R[2][0]) +
                       R[0][2] * (R[1][0] * R[2][1] - R[1][1] * R[2][0]);
    if (!(std::fabs(det - 1.0) <= kUnitTol))
        fail("fromMatrix: rotation must have determinant +1 within 1e-6 (got ", det, ")");
    // Shepperd (1978): pivot on the largest of 4w^2 - 1 = trace and 4x^2 - 1 etc.
    const double tr = R[0][0] + R[1][1] + R[2][2];
    Quat q;
    if (tr >= R[0][0] && tr >= R[1][1] && tr >= R[2][2]) {
        const double r = std::sqrt(1.0 + tr), f = 0.5 / r;
        q = Quat(0.5 * r, (R[2][1] - R[1][2]) * f, (R[0][2] - R[2][0]) * f, (R[1][0] - R[0][1]) * f);
    } else if (R[0][0] >= R[1][1] && R[0][0] >= R[2][2]) {
        const double r = std::sqrt(1.0 + 2.0 * R[0][0] - tr), f = 0.5 / r;
        q = Quat((R[2][1] - R[1][2]) * f, 0.5 * r, (R[0][1] + R[1][0]) * f, (R[0][2] + R[2][0]) * f);
    } else if (R[1][1] >= R[2][2]) {
        const double r = std::sqrt(1.0 + 2.0 * R[1][1] - tr), f = 0.5 / r;
        q = Quat((R[0][2] - R[2][0]) * f, (R[0][1] + R[1][0]) * f, 0.5 * r, (R[1][2] + R[2][1]) * f);
    } else {
        const double r = std::sqrt(1.0 + 2.0 * R[2][2] - tr), f = 0.5 / r;
        q = Quat((R[1][0] - R[0][1]) * f, (R[0][2] + R[2][0]) * f, (R[1][2] + R[2][1]) * f, 0.5 * r);
    }
    if (q.w < 0.0) q = scaled(q, -1.0);
    return normalized(q);
}

glm::dmat3 toMatrix(const Quat& q) {
    requireQuat(q, "toMatrix", "q");
    double R[3][3];
    rowMatrix(normalized(q), R);
    glm::dmat3 m;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) m[c][r] = R[r][c];
    return m;
}

double dot(const Quat& a, const Quat& b) {
    requireQuat(a, "dot", "a");
    requireQuat(b, "dot", "b");
    return dot4(a, b);
}

Quat closer(const Quat& reference, const Quat& q) {
    requireQuat(reference, "closer", "reference");
    requireQuat(q, "closer", "q");
    return dot4(reference, q) >= 0.0 ? q : scaled(q, -1.0);
}

// ---- slerp and friends ---------------------------------------------------------------

Quat slerp(const Quat& q1, const Quat& q2, double u, bool shortest) {
    requireQuat(q1, "slerp", "q1");
    requireQuat(q2, "slerp", "q2");
    detail::requireFinite(u, "slerp", "u");
    if (shortest && dot4(q1, q2) < 0.0) return slerpRaw(q1, scaled(q2, -1.0), u);
    return slerpRaw(q1, q2, u);
}

Quat nlerp(const Quat& q1, const Quat& q2, double u, bool shortest) {
    requireQuat(q1, "nlerp", "q1");
    requireQuat(q2, "nlerp", "q2");
    detail::requireFinite(u, "nlerp", "u");
    const Quat b = (shortest && dot4(q1, q2) < 0.0) ? scaled(q2, -1.0) : q2;
    // (1 - u) q1 + u b; far outside [0, 1] divided by |u| first (same direction), so a huge u
    // neither overflows nor rounds (1 - u) to -u and cancels q1 away.
    const Quat s = std::fabs(u) <= 2.0 ? add(scaled(q1, 1.0 - u), scaled(b, u))
                                       : scaled(add(scaled(q1, 1.0 / u), sub(b, q1)), u > 0.0 ? 1.0 : -1.0);
    const double n = norm4(s);
    if (n < 1e-9) return slerpRaw(q1, b, u);  // opposite inputs at the midpoint: slerp's choice
    return scaled(s, 1.0 / n);
}

Quat exp(const Quat& pure) {
    if (!finite4(pure)) fail("exp: pure has a NaN or infinite component");
    if (!(std::fabs(pure.w) <= 1e-12)) fail("exp: pure must have w = 0 within 1e-12 (got ", pure.w, ")");
    return expRaw(dvec3(pure.x, pure.y, pure.z));
}

Quat log(const Quat& unit) {
    requireQuat(unit, "log", "unit");
    const dvec3 v = logRaw(normalized(unit));
    return Quat(0.0, v.x, v.y, v.z);
}

Quat pow(const Quat& unit, double t) {
    requireQuat(unit, "pow", "unit");
    detail::requireFinite(t, "pow", "t");
    const dvec3 l = logRaw(normalized(unit));
    const double half = detail::robustLength(l);  // half the rotation angle
    if (!std::isfinite(t * half))
        fail("pow: t times the half angle of unit (", half, ") must be finite (got t = ", t, ")");
    return expRaw(t * l);
}

// ---- QuaternionCurve -----------------------------------------------------------------

// Parameters per part of a split sample (inbetween/parallel.hpp): fewer than twice as many stay
// on the calling thread.
constexpr std::size_t kSamplesPerPart = 4096;

namespace {

// Squad's inner control: s = q exp(-(log(q^-1 next) + log(q^-1 prev)) / 4).
Quat squadControl(const Quat& prev, const Quat& q, const Quat& next) {
    const Quat qi = conj(q);
    const dvec3 l = logRaw(mul(qi, next)) + logRaw(mul(qi, prev));
    return normalized(mul(q, expRaw(-0.25 * l)));
}

// Catmull-Rom on the sphere: the Barry-Goldman pyramid, uniform knots -1, 0, 1, 2.
Quat catmullRomEval(const Quat& q0, const Quat& q1, const Quat& q2, const Quat& q3, double t) {
    const Quat l01 = slerpRaw(q0, q1, t + 1.0);
    const Quat l12 = slerpRaw(q1, q2, t);
    const Quat l23 = slerpRaw(q2, q3, t - 1.0);
    const Quat l012 = slerpRaw(l01, l12, 0.5 * (t + 1.0));
    const Quat l123 = slerpRaw(l12, l23, 0.5 * t);
    return slerpRaw(l012, l123, t);
}

// 5-point Gauss-Legendre on [-1, 1].
const double kGLx[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831, 0.9061798459386640};
const double kGLw[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665,
                        0.2369268850561891};
constexpr int kPanels = 8;

}  // namespace

QuaternionCurve::QuaternionCurve(const std::vector<Quat>& keys, const QuaternionCurveOptions& options)
    : options_(options) {
    const char* fn = "QuaternionCurve";
    switch (options.method) {
        case QuaternionMethod::Bezier: case QuaternionMethod::Squad: case QuaternionMethod::CatmullRom: break;
        default: fail(fn, ": method is not a QuaternionMethod value");
    }
    const std::size_t minKeys = options.closed ? 3 : 2;
    if (keys.size() < minKeys)
        fail(fn, ": keys needs at least ", minKeys, " quaternions", options.closed ? " when closed" : "",
             " (got ", keys.size(), ")");
    if (!(std::isfinite(options.k) && options.k > 0.0))
        fail(fn, ": k must be a finite number > 0 (got ", options.k, ")");
    for (std::size_t i = 0; i < keys.size(); ++i) {
        if (!finite4(keys[i])) fail(fn, ": keys[", i, "] has a NaN or infinite component");
        const double nq = norm4(keys[i]);
        if (!(std::fabs(nq - 1.0) <= kUnitTol))
            fail(fn, ": keys[", i, "] must be a unit quaternion (norm within 1e-6 of 1, got ", nq, ")");
    }
    keys_ = keys;
    for (std::size_t i = 1; i < keys_.size(); ++i)
        if (dot4(keys_[i - 1], keys_[i]) < 0.0) keys_[i] = scaled(keys_[i], -1.0);

    const int n = static_cast<int>(keys_.size());
    const int segs = segments();
    // Key j with wrap (closed) or phantom reflection (open), made closer to `ref`.
    auto key = [&](int j, const Quat& ref) {
        Quat q;
        if (options_.closed) q = keys_[((j % n) + n) % n];
        else if (j < 0) q = doubleQ(keys_[1], keys_[0]);
        else if (j >= n) q = doubleQ(keys_[n - 2], keys_[n - 1]);
        else q = keys_[j];
        return dot4(ref, q) >= 0.0 ? q : scaled(q, -1.0);
    };
    controls_.assign(2 * static_cast<std::size_t>(segs), Quat(1, 0, 0, 0));
    if (options_.method == QuaternionMethod::Bezier) {
        // a_j for every key j of a segment start, b_j for every segment end.
        for (int s = 0; s < segs; ++s) {
            for (int side = 0; side < 2; ++side) {
                const int j = s + side;
                const Quat q = key(j, side == 0 ? keys_[s] : key(s + 1, keys_[s]));
                const Quat prev = key(j - 1, q), next = key(j + 1, q);
                const Quat a = slerpRaw(q, bisect(doubleQ(prev, q), next), options_.k);
                controls_[2 * s + side] = side == 0 ? a : normalized(doubleQ(a, q));
            }
        }
    } else if (options_.method == QuaternionMethod::Squad) {
        for (int s = 0; s < segs; ++s) {
            const Quat q0 = keys_[s];
            const Quat q1 = key(s + 1, q0);
            controls_[2 * s] = squadControl(key(s - 1, q0), q0, q1);
            controls_[2 * s + 1] = squadControl(key(s, q1), q1, key(s + 2, q1));
        }
    } else {
        for (int s = 0; s < segs; ++s) {
            const Quat q1 = key(s, keys_[s]);
            const Quat q0 = key(s - 1, q1);
            const Quat q2 = key(s + 1, q1);
            controls_[2 * s] = q0;
            controls_[2 * s + 1] = key(s + 2, q2);
        }
    }

    // Constant angular speed table: cumulative turning angle at panel boundaries.
    angleU_.assign(1, 0.0);
    angleS_.assign(1, 0.0);
    for (int s = 0; s < segs; ++s)
        for (int p = 0; p < kPanels; ++p) {
            const double a = s + double(p) / kPanels, b = s + double(p + 1) / kPanels;
            const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
            double sum = 0.0;
            for (int g = 0; g < 5; ++g) {
                const double uu = mid + half * kGLx[g];
                const glm::dvec3 w = angularVelocity(uu);
                sum += kGLw[g] * std::sqrt(w.x * w.x + w.y * w.y + w.z * w.z);
            }
            angleU_.push_back(b);
            angleS_.push_back(angleS_.back() + half * sum);
        }
    angleU_.back() = segs;
}

int QuaternionCurve::segments() const {
    const int n = static_cast<int>(keys_.size());
    return options_.closed ? n : n - 1;
}

std::vector<Quat> QuaternionCurve::controlPoints(int segment) const {
    if (segment < 0 || segment >= segments())
        fail("QuaternionCurve.controlPoints: segment must be in [0, ", segments() - 1, "] (got ", segment, ")");
    return {controls_[2 * segment], controls_[2 * segment + 1]};
}

namespace {

// Segment s evaluated at local t (any t near [0, 1]: the formulas extend analytically).
Quat evalSegment(QuaternionMethod m, const std::vector<Quat>& keys, const std::vector<Quat>& ctl,
                 bool closed, int s, double t) {
    const int n = static_cast<int>(keys.size());
    const Quat q0 = keys[s];
    Quat q1 = keys[closed ? (s + 1) % n : s + 1];
    if (dot4(q0, q1) < 0.0) q1 = scaled(q1, -1.0);
    const Quat& c0 = ctl[2 * s];
    const Quat& c1 = ctl[2 * s + 1];
    switch (m) {
        case QuaternionMethod::Bezier: {  // Fig. 56
            const Quat p1 = slerpRaw(q0, c0, t), p2 = slerpRaw(c0, c1, t), p3 = slerpRaw(c1, q1, t);
            const Quat p12 = slerpRaw(p1, p2, t), p23 = slerpRaw(p2, p3, t);
            return slerpRaw(p12, p23, t);
        }
        case QuaternionMethod::Squad:
            return slerpRaw(slerpRaw(q0, q1, t), slerpRaw(c0, c1, t), 2.0 * t * (1.0 - t));
        case QuaternionMethod::CatmullRom:  // c0, c1: the neighbour keys q_s-1, q_s+2
            return catmullRomEval(c0, q0, q1, c1, t);
    }
    return q0;
}

}  // namespace

Quat QuaternionCurve::at(double u) const {
    const int segs = segments();
    u = detail::clampIntoDomain(u, 0.0, segs, "QuaternionCurve.at", "u");
    const int s = std::min(static_cast<int>(std::floor(u)), segs - 1);
    const double t = u - s;
    if (t == 0.0) return keys_[s];  // exact at the keys
    if (t == 1.0) {
        const Quat q1 = keys_[options_.closed ? (s + 1) % keys_.size() : s + 1];
        return dot4(keys_[s], q1) >= 0.0 ? q1 : scaled(q1, -1.0);
    }
    return evalSegment(options_.method, keys_, controls_, options_.closed, s, t);
}

void QuaternionCurve::sample(const double* us, std::size_t n, double* out) const {
    if (n == 0) return;
    if (!us) fail("QuaternionCurve.sample: us must not be null");
    if (!out) fail("QuaternionCurve.sample: out must not be null");
    // Each u on its own (at() keeps no state); a part stops at its first bad u, and the lowest
    // part's error is the serial loop's.
    detail::parallel_for(n, kSamplesPerPart, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
            const Quat q = at(us[i]);
            out[4 * i] = q.x; out[4 * i + 1] = q.y; out[4 * i + 2] = q.z; out[4 * i + 3] = q.w;
        }
    });
}

glm::dvec3 QuaternionCurve::angularVelocity(double u) const {
    const int segs = segments();
    u = detail::clampIntoDomain(u, 0.0, segs, "QuaternionCurve.angularVelocity", "u");
    const int s = std::min(static_cast<int>(std::floor(u)), segs - 1);
    const double t = u - s;
    const double h = 2e-3;
    auto f = [&](double tt) { return evalSegment(options_.method, keys_, controls_, options_.closed, s, tt); };
    const Quat q = f(t);
    const Quat d1 = sub(f(t + h), f(t - h)), d2 = sub(f(t + 2 * h), f(t - 2 * h)),
               d3 = sub(f(t + 3 * h), f(t - 3 * h));
    const Quat d = scaled(add(sub(scaled(d1, 45.0), scaled(d2, 9.0)), d3), 1.0 / (60.0 * h));
    const Quat w = mul(d, conj(q));
    return 2.0 * dvec3(w.x, w.y, w.z);
}

double QuaternionCurve::totalAngle() const { return angleS_.back(); }

double QuaternionCurve::parameterAtFraction(double fraction) const {
    fraction = detail::clampIntoDomain(fraction, 0.0, 1.0, "QuaternionCurve.parameterAtFraction", "fraction");
    const double total = angleS_.back();
    if (!(total > 0.0)) return fraction * segments();  // no rotation at all: any u; use linear
    const double target = fraction * total;
    if (fraction == 0.0) return 0.0;
    if (fraction == 1.0) return segments();
    // Panel k with angleS_[k] <= target <= angleS_[k+1].
    std::size_t k = std::upper_bound(angleS_.begin(), angleS_.end(), target) - angleS_.begin();
    k = std::min(std::max<std::size_t>(k, 1), angleS_.size() - 1) - 1;
    double lo = angleU_[k], hi = angleU_[k + 1];
    const double s0 = angleS_[k], s1 = angleS_[k + 1];
    auto speed = [&](double uu) {
        const glm::dvec3 w = angularVelocity(uu);
        return std::sqrt(w.x * w.x + w.y * w.y + w.z * w.z);
    };
    auto cumulative = [&](double uu) {  // angle from angleU_[k] to uu, 5-point Gauss-Legendre
        const double a = angleU_[k], mid = 0.5 * (a + uu), half = 0.5 * (uu - a);
        double sum = 0.0;
        for (int g = 0; g < 5; ++g) sum += kGLw[g] * speed(mid + half * kGLx[g]);
        return s0 + half * sum;
    };
    double u = s1 > s0 ? lo + (hi - lo) * (target - s0) / (s1 - s0) : lo;
    for (int it = 0; it < 30; ++it) {
        const double g = cumulative(u) - target;
        if (std::fabs(g) <= 1e-14 * std::max(1.0, total)) break;
        if (g > 0) hi = u; else lo = u;
        const double sp = speed(u);
        double next = sp > 0.0 ? u - g / sp : 0.5 * (lo + hi);
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        if (hi - lo < 1e-15) break;
        u = next;
    }
    return u;
}

}  // namespace inbetween
