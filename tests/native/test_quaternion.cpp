// SPDX-License-Identifier: MIT
// Quaternions: conversions, slerp (EQ 54) and its relatives, and QuaternionCurve.
// Independent references: GLM's own quaternion / matrix code (angleAxis, mat3_cast, rotate,
// quaternion-vector product), closed forms (angle linear in u, Fig. 56's normalized sum),
// and finite differences / chord sums written here.
#include "helpers.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "inbetween/quaternion.hpp"

using namespace inbetween;
using th::dvec3;
using th::has;

namespace {

const double kPi = 3.14159265358979323846;
const double kNaN = std::numeric_limits<double>::quiet_NaN();


double qnorm(const Quat& q) { return std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z); }
double qdist(const Quat& a, const Quat& b) {
    return std::sqrt((a.w - b.w) * (a.w - b.w) + (a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) +
                     (a.z - b.z) * (a.z - b.z));
}
// Same rotation: q or -q.
double rotDist(const Quat& a, const Quat& b) { return std::min(qdist(a, b), qdist(a, -b)); }
// Angle on S^3 between two unit quaternions, written here with acos on the clamped dot
// (fine away from 0 and pi) or via the half-chord for small angles.
double sphereAngle(const Quat& a, const Quat& b) {
    const double c = a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
    if (c > 0.9) return 2.0 * std::asin(0.5 * qdist(a, b));
    if (c < -0.9) return kPi - 2.0 * std::asin(0.5 * qdist(a, -b));
    return std::acos(c);
}
// Rotation angle in [0, pi] between two orientations.
double rotAngle(const Quat& a, const Quat& b) {
    const Quat r = glm::conjugate(a) * b;
    const double v = std::sqrt(r.x * r.x + r.y * r.y + r.z * r.z);
    return 2.0 * std::atan2(v, std::fabs(r.w));
}

#define CHECK_QUAT_NEAR(a, b, tol)                                                                  \
    do {                                                                                            \
        const Quat qa_ = (a), qb_ = (b);                                                            \
        INFO("lhs (" << qa_.w << ", " << qa_.x << ", " << qa_.y << ", " << qa_.z << ")  rhs ("     \
                     << qb_.w << ", " << qb_.x << ", " << qb_.y << ", " << qb_.z << ")  |diff| " \
                     << qdist(qa_, qb_));                                                           \
        CHECK(qdist(qa_, qb_) <= (tol));                                                            \
    } while (0)

Quat randomQuat(th::Rng& r) {
    for (;;) {
        Quat q(r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1));
        const double n = qnorm(q);
        if (n > 0.2 && n < 1.0) return q / n;
    }
}

// [x, y, z, w] quadruples, the layout slerpBatch takes.
std::vector<double> flatXyzw(const std::vector<Quat>& qs) {
    std::vector<double> f(4 * qs.size());
    for (std::size_t i = 0; i < qs.size(); ++i) {
        f[4 * i] = qs[i].x; f[4 * i + 1] = qs[i].y; f[4 * i + 2] = qs[i].z; f[4 * i + 3] = qs[i].w;
    }
    return f;
}

// slerpBatch over the flat pairs a, b (of qa, qb) against scalar slerp pair by pair: the
// output, the worst distance to slerp's result, the worst | |q| - 1 | and whether all is finite.
struct BatchRun {
    std::vector<double> out;
    double worst = 0.0, worstNorm = 0.0;
    bool finite = true;
};
BatchRun runBatch(const std::vector<Quat>& qa, const std::vector<Quat>& qb, const std::vector<double>& us,
                  const std::vector<double>& a, const std::vector<double>& b) {
    BatchRun run;
    run.out.resize(4 * us.size());
    slerpBatch(a.data(), b.data(), us.data(), us.size(), run.out.data());
    for (std::size_t i = 0; i < us.size(); ++i) {
        const Quat ref = slerp(qa[i], qb[i], us[i]);
        const double* o = &run.out[4 * i];
        const Quat got(o[3], o[0], o[1], o[2]);
        run.finite = run.finite && std::isfinite(got.w) && std::isfinite(got.x) && std::isfinite(got.y) &&
                     std::isfinite(got.z);
        run.worst = std::max(run.worst, qdist(ref, got));
        run.worstNorm = std::max(run.worstNorm, std::fabs(qnorm(got) - 1.0));
    }
    return run;
}
dvec3 randomAxis(th::Rng& r) {
    for (;;) {
        dvec3 v(r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1));
        const double n = th::norm(v);
        if (n > 0.2 && n < 1.0) return v / n;
    }
}

// A small set of keys with uneven spacing and a large turn between two of them.
std::vector<Quat> sampleKeys() {
    return {fromAxisAngle({0, 0, 1}, 0.0), fromAxisAngle({0, 0, 1}, 0.7), fromAxisAngle({1, 1, 0}, 1.2),
            fromAxisAngle({1, -2, 0.5}, 2.6), fromAxisAngle({0, 1, 0}, -0.4)};
}

// Independent angular velocity: central difference of at() with a small step, 2nd order.
dvec3 fdOmega(const QuaternionCurve& c, double u, double h = 1e-5) {
    const Quat d = (c.at(u + h) - c.at(u - h)) / (2 * h);
    const Quat w = d * glm::conjugate(c.at(u));
    return 2.0 * dvec3(w.x, w.y, w.z);
}

// Turning angle between u0 and u1 by chord sums (underestimates by O(step^2)).
double chordAngle(const QuaternionCurve& c, double u0, double u1, int steps) {
    double s = 0.0;
    Quat prev = c.at(u0);
    for (int i = 1; i <= steps; ++i) {
        const Quat q = c.at(u0 + (u1 - u0) * i / steps);
        s += rotAngle(prev, q);
        prev = q;
    }
    return s;
}

QuaternionCurve curveWith(const std::vector<Quat>& keys, QuaternionMethod method, bool closed) {
    return QuaternionCurve(keys, QuaternionCurveOptions{method, QuaternionCurveOptions{}.k, closed});
}

}  // namespace

// ---- slerp -------------------------------------------------------------------------------

TEST_CASE("slerp: endpoints, unit length and angle linear in u on random pairs", "[quaternion]") {
    th::Rng r(11);
    for (int trial = 0; trial < 200; ++trial) {
        const Quat q1 = randomQuat(r), q2 = randomQuat(r);
        const Quat q2c = (q1.w * q2.w + q1.x * q2.x + q1.y * q2.y + q1.z * q2.z) < 0 ? -q2 : q2;
        const double theta = sphereAngle(q1, q2c);
        CHECK_QUAT_NEAR(slerp(q1, q2, 0.0), q1, 1e-15);
        CHECK_QUAT_NEAR(slerp(q1, q2, 1.0), q2c, 1e-15);
        // Independent: q1 * angleAxis(u * angle, axis) with the relative rotation from GLM.
        const Quat rel = glm::conjugate(q1) * q2c;
        const double ang = 2.0 * std::atan2(std::sqrt(rel.x * rel.x + rel.y * rel.y + rel.z * rel.z), rel.w);
        const dvec3 axis = glm::normalize(dvec3(rel.x, rel.y, rel.z));
        for (int k = 0; k <= 10; ++k) {
            const double u = k / 10.0;
            const Quat s = slerp(q1, q2, u);
            CHECK(std::fabs(qnorm(s) - 1.0) <= 1e-15);
            CHECK(std::fabs(sphereAngle(q1, s) - u * theta) <= 1e-12);  // constant angular speed
            CHECK_QUAT_NEAR(s, q1 * glm::angleAxis(u * ang, axis), 1e-13);
        }
    }
}

TEST_CASE("slerp: Fig. 56's midpoint is the normalized sum (a + b) / |a + b|", "[quaternion]") {
    th::Rng r(12);
    for (int trial = 0; trial < 100; ++trial) {
        const Quat a = randomQuat(r), b = randomQuat(r);
        const Quat s = a + b;
        CHECK_QUAT_NEAR(slerp(a, b, 0.5, false), s / qnorm(s), 1e-14);
    }
}

TEST_CASE("slerp: equal, nearly equal, opposite and 180-degree-apart inputs", "[quaternion]") {
    th::Rng r(13);
    for (int trial = 0; trial < 50; ++trial) {
        const Quat q = randomQuat(r);
        const dvec3 axis = randomAxis(r);
        // equal
        for (double u : {0.0, 0.3, 0.5, 1.0}) CHECK_QUAT_NEAR(slerp(q, q, u), q, 1e-15);
        // 1e-9 apart (rotation angle 2e-9 => S^3 angle 1e-9): matches the axis-angle form
        const Quat near = q * glm::angleAxis(2e-9, axis);
        for (double u : {0.0, 0.25, 0.5, 0.75, 1.0}) {
            const Quat s = slerp(q, near, u);
            CHECK(std::fabs(qnorm(s) - 1.0) <= 1e-15);
            CHECK_QUAT_NEAR(s, q * glm::angleAxis(u * 2e-9, axis), 2e-16 * 4);
        }
        // q2 = -q1: the same rotation; shortest gives q1 itself
        for (double u : {0.0, 0.3, 0.5, 1.0}) CHECK_QUAT_NEAR(slerp(q, -q, u), q, 1e-15);
        // q2 = -q1 the long way: unit, finite, a great circle of constant speed ending at -q1
        for (int k = 0; k <= 8; ++k) {
            const double u = k / 8.0;
            const Quat s = slerp(q, -q, u, false);
            CHECK(std::fabs(qnorm(s) - 1.0) <= 1e-15);
            CHECK(std::fabs(sphereAngle(q, s) - u * kPi) <= 1e-12);
        }
        CHECK_QUAT_NEAR(slerp(q, -q, 1.0, false), -q, 1e-15);
        // 180-degree-apart rotations: dot = 0, S^3 angle pi/2
        const Quat opp = q * glm::angleAxis(kPi, axis);
        CHECK(std::fabs(q.w * opp.w + q.x * opp.x + q.y * opp.y + q.z * opp.z) < 1e-15);
        for (int k = 0; k <= 8; ++k) {
            const double u = k / 8.0;
            const Quat s = slerp(q, opp, u);
            CHECK(std::fabs(qnorm(s) - 1.0) <= 1e-15);
            CHECK(std::fabs(rotAngle(q, s) - u * kPi) <= 1e-12);
        }
        // nlerp's midpoint at q2 = -q1 (long way) is finite and unit too
        const Quat m = nlerp(q, -q, 0.5, false);
        CHECK(std::fabs(qnorm(m) - 1.0) <= 1e-15);
    }
}

TEST_CASE("slerp: shortest flips q2, not shortest keeps it; extrapolation", "[quaternion]") {
    const Quat q1 = fromAxisAngle({0, 0, 1}, 0.2);
    const Quat q2 = -fromAxisAngle({0, 0, 1}, 1.0);  // dot < 0
    for (double u : {0.0, 0.3, 0.7, 1.0}) {
        // shortest: rotation angle 0.2 + 0.8u about z (closed form)
        CHECK(rotDist(slerp(q1, q2, u), fromAxisAngle({0, 0, 1}, 0.2 + 0.8 * u)) <= 1e-15);
        CHECK_QUAT_NEAR(slerp(q1, q2, u), slerp(q1, -q2, u, false), 1e-15);
        // long way: the S^3 angle is pi - 0.4, traversed linearly
        const Quat s = slerp(q1, q2, u, false);
        CHECK(std::fabs(sphereAngle(q1, s) - u * (kPi - 0.4)) <= 1e-12);
    }
    CHECK_QUAT_NEAR(slerp(q1, q2, 1.0, false), q2, 1e-15);
    // extrapolation keeps turning at the same rate about the same axis
    CHECK_QUAT_NEAR(slerp(q1, -q2, 2.0), fromAxisAngle({0, 0, 1}, 1.8), 1e-15);
    CHECK_QUAT_NEAR(slerp(q1, -q2, -1.0), fromAxisAngle({0, 0, 1}, -0.6), 1e-15);
}

TEST_CASE("nlerp is the normalized linear blend", "[quaternion]") {
    th::Rng r(14);
    for (int trial = 0; trial < 50; ++trial) {
        const Quat a = randomQuat(r), b = randomQuat(r);
        const Quat bc = (a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z) < 0 ? -b : b;
        const double u = r.uniform();
        const Quat l = a * (1 - u) + bc * u;
        CHECK_QUAT_NEAR(nlerp(a, b, u), l / qnorm(l), 1e-15);
    }
}

TEST_CASE("slerpBatch agrees with slerp ([x, y, z, w] layout)", "[quaternion]") {
    th::Rng r(15);
    const std::size_t n = 2000;
    std::vector<double> a, b, us(n);
    std::vector<Quat> qa(n), qb(n);
    for (std::size_t i = 0; i < n; ++i) {
        qa[i] = randomQuat(r);
        switch (i % 5) {
            case 0: qb[i] = qa[i]; break;
            case 1: qb[i] = qa[i] * glm::angleAxis(1e-9, randomAxis(r)); break;
            case 2: qb[i] = -qa[i] * glm::angleAxis(0.3, randomAxis(r)); break;
            case 3: qb[i] = qa[i] * glm::angleAxis(kPi, randomAxis(r)); break;
            default: qb[i] = randomQuat(r);
        }
        us[i] = (i % 50 == 7) ? r.uniform(-1.0, 2.0) : r.uniform();
        if (i % 97 == 0) us[i] = 0.0;
        if (i % 89 == 0) us[i] = 1.0;
    }
    a = flatXyzw(qa);
    b = flatXyzw(qb);
    BatchRun run = runBatch(qa, qb, us, a, b);
    std::vector<double>& out = run.out;
    CHECK(run.worst <= 2e-15);
    CHECK(run.worstNorm <= 1e-15);

    a[4 * 17 + 1] = 1.5;
    REQUIRE_THROWS_WITH(slerpBatch(a.data(), b.data(), us.data(), n, out.data()), has("q1s[17]"));
    a[4 * 17 + 1] = qa[17].y;
    // just outside the tolerance (|q| = 1 - 1.0000001e-6: |q|^2 - 1 = -1.9999992e-6, inside a
    // test of |q|^2 - 1 against 2e-6, so the kernel's flag must be tighter than that)
    for (int k = 0; k < 4; ++k) a[4 * 31 + k] *= 1.0 - 1.0000001e-6;
    REQUIRE_THROWS_WITH(slerpBatch(a.data(), b.data(), us.data(), n, out.data()), has("q1s[31]"));
    for (int k = 0; k < 4; ++k) a[4 * 31 + k] = k == 0 ? qa[31].x : k == 1 ? qa[31].y : k == 2 ? qa[31].z : qa[31].w;
    us[23] = kNaN;
    REQUIRE_THROWS_WITH(slerpBatch(a.data(), b.data(), us.data(), n, out.data()), has("us[23]"));
    REQUIRE_THROWS_WITH(slerpBatch(nullptr, b.data(), us.data(), 1, out.data()), has("q1s"));
    REQUIRE_NOTHROW(slerpBatch(nullptr, nullptr, nullptr, 0, nullptr));
}

TEST_CASE("slerpBatch against slerp: near-equal, dot ~ 0, off-unit inputs, every lane position", "[quaternion]") {
    th::Rng r(16);
    const std::size_t n = 4001;  // odd: the vector loop and the scalar tail both run
    std::vector<double> a, b, us(n);
    std::vector<Quat> qa(n), qb(n);
    for (std::size_t i = 0; i < n; ++i) {
        qa[i] = randomQuat(r);
        const double sg = (i % 2) ? -1.0 : 1.0;  // both signs of the dot
        switch (i % 6) {
            case 0: qb[i] = sg * qa[i] * glm::angleAxis(std::pow(10.0, r.uniform(-9.0, -4.0)), randomAxis(r)); break;
            case 1: qb[i] = sg * qa[i] * glm::angleAxis(kPi + r.uniform(-1e-6, 1e-6), randomAxis(r)); break;  // dot ~ 0
            case 2: qb[i] = sg * qa[i] * glm::angleAxis(kPi * (1.0 - 1e-12 * (i % 3)), randomAxis(r)); break;
            case 3: qb[i] = sg * qa[i] * glm::angleAxis(r.uniform(0.0, 2.0 * kPi), randomAxis(r)); break;
            case 4: qb[i] = qa[i]; break;
            default: qb[i] = randomQuat(r);
        }
        us[i] = (i % 13 == 5) ? 0.0 : (i % 13 == 6) ? 1.0 : r.uniform();
        if (i % 7 == 3) {  // off-unit within the tolerance
            qa[i] = qa[i] * (1.0 + r.uniform(-9e-7, 9e-7));
            qb[i] = qb[i] * (1.0 + r.uniform(-9e-7, 9e-7));
        }
    }
    a = flatXyzw(qa);
    b = flatXyzw(qb);
    BatchRun run = runBatch(qa, qb, us, a, b);
    const std::vector<double>& out = run.out;
    CHECK(run.finite);
    CHECK(run.worst <= 2e-15);
    CHECK(run.worstNorm <= 1e-15);
    // A pair gives the same result wherever it sits (vector lane or scalar tail).
    for (std::size_t i = 0; i < 12; ++i) {
        double one[4];
        slerpBatch(&a[4 * i], &b[4 * i], &us[i], 1, one);
        for (int k = 0; k < 4; ++k) CHECK(std::fabs(one[k] - out[4 * i + k]) <= 2e-16);
    }
}

// The batch kernel takes theta^2 from a polynomial in y = 1 - |q1 . q2| (no atan): a dense
// grid of angles checks it where that is hardest: theta -> 0 (y carries the dot's absolute
// rounding), the middle, and theta -> pi/2 from both sides of dot = 0 (the flip). Bound:
// the same 2e-15 as above, ~4x the measured worst (4.7e-16): both sides round to a few
// 1e-16, and the kernel's theta^2 error (<~2e-15 absolute) moves the output's angle by at
// most 0.033 of it.
TEST_CASE("slerpBatch against slerp over a dense grid of angles from 0 to pi/2", "[quaternion]") {
    th::Rng r(17);
    std::vector<double> thetas;  // angle on S^3 (half the rotation angle)
    for (int i = 0; i <= 4000; ++i) thetas.push_back(0.5 * kPi * i / 4000.0);
    for (int k = 0; k <= 240; ++k) thetas.push_back(std::pow(10.0, -12.0 + k / 20.0));  // 1e-12 .. 1
    for (int k = 1; k <= 15; ++k) {
        thetas.push_back(0.5 * kPi - std::pow(10.0, -k));
        thetas.push_back(0.5 * kPi + std::pow(10.0, -k));  // dot < 0: flipped to pi/2 - 10^-k
    }
    const double fixedU[] = {0.0, 1e-9, 1e-3, 0.25, 0.5, 0.75, 1.0 - 1e-3, 1.0};
    const std::size_t n = thetas.size() * 10;
    std::vector<double> a, b, us(n);
    std::vector<Quat> qa(n), qb(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double theta = thetas[i / 10];
        qa[i] = randomQuat(r);
        qb[i] = qa[i] * glm::angleAxis(2.0 * theta, randomAxis(r));
        if (i % 2) qb[i] = -qb[i];  // both signs of the dot
        us[i] = (i % 10 < 8) ? fixedU[i % 10] : r.uniform();
    }
    a = flatXyzw(qa);
    b = flatXyzw(qb);
    const BatchRun run = runBatch(qa, qb, us, a, b);
    CHECK(run.worst <= 2e-15);
    CHECK(run.worstNorm <= 1e-15);
}

// ---- exp, log, pow -----------------------------------------------------------------------

TEST_CASE("exp, log and pow against the axis-angle closed forms", "[quaternion]") {
    th::Rng r(16);
    for (int trial = 0; trial < 100; ++trial) {
        const dvec3 axis = randomAxis(r);
        const double angle = r.uniform(0.0, 0.999 * kPi * 2);  // rotation angle; S^3 half-angle < pi
        const Quat q = fromAxisAngle(axis, angle);
        const Quat l = inbetween::log(q);
        CHECK(l.w == 0.0);
        CHECK_VEC_NEAR(dvec3(l.x, l.y, l.z), 0.5 * angle * axis, 1e-13);
        CHECK_QUAT_NEAR(inbetween::exp(l), q, 1e-15);
        const double t = r.uniform(-2.0, 2.0);
        CHECK_QUAT_NEAR(inbetween::pow(q, t), glm::angleAxis(t * angle, axis), 1e-13);
    }
    CHECK_QUAT_NEAR(inbetween::exp(Quat(0, 0, 0, 0)), Quat(1, 0, 0, 0), 0.0);
    CHECK_QUAT_NEAR(inbetween::log(Quat(1, 0, 0, 0)), Quat(0, 0, 0, 0), 0.0);
    // log(-1): any axis is right; the documented one is x, with half-angle pi
    CHECK_QUAT_NEAR(inbetween::exp(inbetween::log(Quat(-1, 0, 0, 0))), Quat(-1, 0, 0, 0), 1e-15);
    REQUIRE_THROWS_WITH(inbetween::exp(Quat(0.1, 1, 0, 0)), has("exp: pure must have w = 0"));
    REQUIRE_THROWS_WITH(inbetween::log(Quat(2, 0, 0, 0)), has("log: unit must be a unit quaternion"));
    REQUIRE_THROWS_WITH(inbetween::pow(Quat(1, 0, 0, 0), kNaN), has("pow: t must be finite"));
}

// ---- conversions -------------------------------------------------------------------------

TEST_CASE("axis-angle round trip and conventions", "[quaternion]") {
    th::Rng r(17);
    for (int trial = 0; trial < 200; ++trial) {
        const dvec3 axis = randomAxis(r);
        const double angle = r.uniform(1e-3, kPi - 1e-3);
        const Quat q = fromAxisAngle(axis * r.uniform(0.1, 10.0), angle);  // any axis length
        CHECK_QUAT_NEAR(q, glm::angleAxis(angle, axis), 1e-15);
        const AxisAngle aa = toAxisAngle(r.uniform() < 0.5 ? q : -q);  // either sign
        CHECK(std::fabs(aa.angle - angle) <= 1e-12);
        CHECK_VEC_NEAR(aa.axis, axis, 1e-12);
    }
    const AxisAngle id = toAxisAngle(Quat(1, 0, 0, 0));
    CHECK(id.angle == 0.0);
    CHECK(id.axis == dvec3(1, 0, 0));
    REQUIRE_THROWS_WITH(fromAxisAngle(dvec3(0.0), 1.0), has("fromAxisAngle: axis must be non-zero"));
    REQUIRE_THROWS_WITH(fromAxisAngle(dvec3(kNaN, 0, 0), 1.0), has("axis"));
    REQUIRE_THROWS_WITH(fromAxisAngle(dvec3(1, 0, 0), kNaN), has("fromAxisAngle: angle must be finite"));
}

TEST_CASE("Euler angles: six orders against GLM matrix products, round trips, gimbal lock", "[quaternion]") {
    using glm::dmat4;
    const dvec3 axes[3] = {dvec3(1, 0, 0), dvec3(0, 1, 0), dvec3(0, 0, 1)};
    const EulerOrder orders[6] = {EulerOrder::XYZ, EulerOrder::XZY, EulerOrder::YXZ,
                                  EulerOrder::YZX, EulerOrder::ZXY, EulerOrder::ZYX};
    const int seq[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    th::Rng r(18);
    for (int o = 0; o < 6; ++o) {
        for (int trial = 0; trial < 50; ++trial) {
            dvec3 ang(r.uniform(-kPi, kPi), r.uniform(-kPi, kPi), r.uniform(-kPi, kPi));
            ang[seq[o][1]] = r.uniform(-0.49 * kPi, 0.49 * kPi);  // middle angle away from lock
            const Quat q = fromEuler(ang, orders[o]);
            // Intrinsic: R = R_first R_second R_third, built from GLM's rotate.
            dmat4 m(1.0);
            for (int k = 0; k < 3; ++k) m = glm::rotate(m, ang[seq[o][k]], axes[seq[o][k]]);
            const glm::dmat3 ref(m);
            const dvec3 v(r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1));
            CHECK_VEC_NEAR(toMatrix(q) * v, ref * v, 1e-14);
            CHECK_VEC_NEAR(q * v, ref * v, 1e-14);  // GLM's q v q* agrees
            // toEuler recovers the same angles (unique when the middle is in (-pi/2, pi/2))
            CHECK_VEC_NEAR(toEuler(q, orders[o]), ang, 1e-12);
            CHECK_VEC_NEAR(toEuler(-q, orders[o]), ang, 1e-12);
        }
        // gimbal lock: middle angle +-pi/2; the last axis's angle is 0 and the rotation is kept
        for (double mid : {0.5 * kPi, -0.5 * kPi}) {
            dvec3 ang(0.3, -0.8, 1.1);
            ang[seq[o][1]] = mid;
            const Quat q = fromEuler(ang, orders[o]);
            const dvec3 e = toEuler(q, orders[o]);
            CHECK(e[seq[o][2]] == 0.0);
            CHECK(std::fabs(e[seq[o][1]] - mid) <= 1e-7);
            CHECK(rotDist(fromEuler(e, orders[o]), q) <= 1e-12);
        }
    }
    // a three.js value: Euler(0.1, 0.2, 0.3, 'XYZ') -> quaternion, by hand from half angles
    const double cx = std::cos(0.05), sx = std::sin(0.05), cy = std::cos(0.1), sy = std::sin(0.1),
                 cz = std::cos(0.15), sz = std::sin(0.15);
    const Quat three(cx * cy * cz - sx * sy * sz, sx * cy * cz + cx * sy * sz, cx * sy * cz - sx * cy * sz,
                     cx * cy * sz + sx * sy * cz);
    CHECK_QUAT_NEAR(fromEuler({0.1, 0.2, 0.3}, EulerOrder::XYZ), three, 1e-16 * 4);
    REQUIRE_THROWS_WITH(fromEuler(dvec3(kNaN, 0, 0)), has("fromEuler: angles"));
    REQUIRE_THROWS_WITH(toEuler(Quat(0.5, 0, 0, 0)), has("toEuler: q must be a unit quaternion"));
}

TEST_CASE("matrix: toMatrix matches GLM, Shepperd round trip on every pivot, bad matrices throw", "[quaternion]") {
    th::Rng r(19);
    std::vector<Quat> qs;
    for (int i = 0; i < 200; ++i) qs.push_back(randomQuat(r));
    // near-180-degree rotations about each axis exercise the x, y, z pivots
    for (const dvec3& ax : {dvec3(1, 0, 0), dvec3(0, 1, 0), dvec3(0, 0, 1), dvec3(1, 1, 1)})
        for (double a : {kPi, kPi - 1e-7, 3.0}) qs.push_back(fromAxisAngle(ax, a));
    for (const Quat& q : qs) {
        const glm::dmat3 m = toMatrix(q);
        const glm::dmat3 g = glm::mat3_cast(q);
        for (int c = 0; c < 3; ++c) CHECK_VEC_NEAR(m[c], g[c], 4e-15);
        const Quat back = fromMatrix(m);
        CHECK(back.w >= 0.0);
        CHECK(rotDist(back, q) <= 1e-15 * 4);
    }
    glm::dmat3 bad = toMatrix(qs[0]) * 1.01;
    REQUIRE_THROWS_WITH(fromMatrix(bad), has("fromMatrix: rotation must be orthonormal"));
    glm::dmat3 refl = toMatrix(qs[0]);
    refl[0] = -refl[0];
    REQUIRE_THROWS_WITH(fromMatrix(refl), has("fromMatrix: rotation must have determinant +1"));
    glm::dmat3 nan(1.0);
    nan[1][2] = kNaN;
    REQUIRE_THROWS_WITH(fromMatrix(nan), has("fromMatrix: rotation has a NaN"));
    REQUIRE_NOTHROW(fromMatrix(glm::dmat3(1.0 + 2e-7)));  // columns' dots 1 + 4e-7, det 1 + 6e-7
    REQUIRE_THROWS(fromMatrix(glm::dmat3(1.0 + 1e-6)));
}

TEST_CASE("dot (EQ 53) and closer (Fig. 51)", "[quaternion]") {
    const Quat a = fromAxisAngle({0, 0, 1}, 0.5), b = fromAxisAngle({0, 0, 1}, 1.5);
    CHECK(std::fabs(dot(a, b) - std::cos(0.5)) <= 1e-15);  // half the rotation angle apart
    CHECK(closer(a, -b) == b);
    CHECK(closer(a, b) == b);
    REQUIRE_THROWS_WITH(dot(Quat(0, 0, 0, 0), a), has("dot: a must be a unit quaternion"));
    REQUIRE_THROWS_WITH(closer(a, Quat(kNaN, 0, 0, 0)), has("closer: q has a NaN"));
    REQUIRE_THROWS_WITH(slerp(a, Quat(1.1, 0, 0, 0), 0.5), has("slerp: q2 must be a unit quaternion"));
    REQUIRE_THROWS_WITH(slerp(a, b, kNaN), has("slerp: u must be finite"));
}

// ---- QuaternionCurve ---------------------------------------------------------------------

TEST_CASE("QuaternionCurve: every method passes through its keys, open and closed", "[quaternion]") {
    std::vector<Quat> keys = sampleKeys();
    keys[2] = -keys[2];  // Fig. 51: the curve must flip it back
    for (auto m : {QuaternionMethod::Bezier, QuaternionMethod::Squad, QuaternionMethod::CatmullRom})
        for (bool closed : {false, true}) {
            const QuaternionCurve c = curveWith(keys, m, closed);
            REQUIRE(c.segments() == (closed ? 5 : 4));
            for (std::size_t i = 1; i < c.keys().size(); ++i)
                CHECK(glm::dot(c.keys()[i - 1], c.keys()[i]) >= 0.0);
            for (int i = 0; i <= c.segments(); ++i) {
                CHECK(rotDist(c.at(i), keys[i % keys.size()]) <= 1e-15);
                // and approaching the key from inside the segments (C0)
                if (i > 0) CHECK(rotDist(c.at(i - 1e-9), keys[i % keys.size()]) <= 1e-8);
                if (i < c.segments()) CHECK(rotDist(c.at(i + 1e-9), keys[i]) <= 1e-8);
            }
            for (int k = 0; k <= 40; ++k) CHECK(std::fabs(qnorm(c.at(k * c.segments() / 40.0)) - 1.0) <= 1e-15);
            const auto cp = c.controlPoints(1);
            CHECK(cp.size() == 2);
        }
}

TEST_CASE("QuaternionCurve: Bezier controls follow Figs. 52-55", "[quaternion]") {
    const std::vector<Quat> keys = sampleKeys();
    const QuaternionCurve c(keys);
    // Interior key 1: a_1 = slerp(q1, Bisect(Double(q0, q1), q2), 1/3), b_1 = Double(a_1, q1),
    // written here with GLM's operators.
    const Quat q0 = keys[0], q1 = keys[1], q2 = keys[2];
    const Quat dbl = 2.0 * glm::dot(q0, q1) * q1 - q0;
    const Quat bis = glm::normalize(dbl + q2);
    const Quat a1 = glm::slerp(q1, bis, 1.0 / 3.0);
    const Quat b1 = 2.0 * glm::dot(a1, q1) * q1 - a1;
    CHECK_QUAT_NEAR(c.controlPoints(1)[0], a1, 1e-14);
    CHECK_QUAT_NEAR(c.controlPoints(0)[1], b1, 1e-14);
    // End rule: a_0 = slerp(q0, q1, k)
    CHECK_QUAT_NEAR(c.controlPoints(0)[0], glm::slerp(q0, q1, 1.0 / 3.0), 1e-14);
    // Two keys: every control lies on the great circle, so the curve is a rotation about one
    // axis and its total angle is the keys' rotation angle.
    const QuaternionCurve two({fromAxisAngle({1, 2, 3}, 0.2), fromAxisAngle({1, 2, 3}, 1.7)});
    CHECK(std::fabs(two.totalAngle() - 1.5) <= 1e-10);
    for (double u : {0.2, 0.5, 0.9}) {
        const AxisAngle aa = toAxisAngle(two.at(u));
        CHECK_VEC_NEAR(aa.axis, glm::normalize(dvec3(1, 2, 3)), 1e-13);
    }
}

TEST_CASE("QuaternionCurve: angular velocity is right and continuous at interior keys", "[quaternion]") {
    const std::vector<Quat> keys = sampleKeys();
    for (auto m : {QuaternionMethod::Bezier, QuaternionMethod::Squad, QuaternionMethod::CatmullRom})
        for (bool closed : {false, true}) {
            const QuaternionCurve c = curveWith(keys, m, closed);
            INFO("method " << int(m) << " closed " << closed);
            // against an independent central difference of at()
            for (double u : {0.13, 0.5, 1.77, 2.31, 3.5}) CHECK_VEC_NEAR(c.angularVelocity(u), fdOmega(c, u), 1e-8);
            // one-sided limits at interior keys: the right segment at the key vs the left one just before it
            for (int i = 1; i < c.segments(); ++i) {
                const dvec3 right = c.angularVelocity(i);
                const dvec3 left = c.angularVelocity(i - 1e-10);
                if (m != QuaternionMethod::CatmullRom) CHECK_VEC_NEAR(left, right, 1e-8);
                CHECK(th::norm(right) > 0.01);
            }
            if (closed && m != QuaternionMethod::CatmullRom)
                CHECK_VEC_NEAR(c.angularVelocity(0.0), c.angularVelocity(c.segments() - 1e-10), 1e-8);
        }
}

TEST_CASE("QuaternionCurve: constant angular speed reparameterization", "[quaternion]") {
    const std::vector<Quat> keys = sampleKeys();
    for (auto m : {QuaternionMethod::Bezier, QuaternionMethod::Squad, QuaternionMethod::CatmullRom}) {
        QuaternionCurveOptions o;
        o.method = m;
        const QuaternionCurve c(keys, o);
        const double total = c.totalAngle();
        CHECK(std::fabs(total - chordAngle(c, 0.0, c.segments(), 4000)) <= 1e-5 * total);
        const int N = 8;
        double prevU = 0.0;
        CHECK(c.parameterAtFraction(0.0) == 0.0);
        CHECK(c.parameterAtFraction(1.0) == c.segments());
        for (int j = 1; j <= N; ++j) {
            const double u = c.parameterAtFraction(double(j) / N);
            CHECK(u > prevU);
            // equal fractions cover equal angles (measured by an independent chord sum)
            CHECK(std::fabs(chordAngle(c, prevU, u, 400) - total / N) <= 1e-5 * total);
            prevU = u;
        }
        // |omega(u(f))| du/df = total (constant): check by differencing u(f)
        for (double f : {0.1, 0.45, 0.8}) {
            const double h = 1e-5;  // truncation ~h^2: measured 1e-7 relative here
            const double dudf = (c.parameterAtFraction(f + h) - c.parameterAtFraction(f - h)) / (2 * h);
            CHECK(std::fabs(th::norm(c.angularVelocity(c.parameterAtFraction(f))) * dudf - total) <= 1e-6 * total);
        }
    }
}

TEST_CASE("QuaternionCurve: bad inputs throw naming the argument", "[quaternion]") {
    std::vector<Quat> keys = sampleKeys();
    REQUIRE_THROWS_WITH(QuaternionCurve({keys[0]}), has("QuaternionCurve: keys needs at least 2"));
    QuaternionCurveOptions closed;
    closed.closed = true;
    REQUIRE_THROWS_WITH(QuaternionCurve({keys[0], keys[1]}, closed), has("keys needs at least 3"));
    keys[3] = keys[3] * 1.001;
    REQUIRE_THROWS_WITH(QuaternionCurve(keys), has("QuaternionCurve: keys[3] must be a unit quaternion"));
    keys[3] = Quat(kNaN, 0, 0, 0);
    REQUIRE_THROWS_WITH(QuaternionCurve(keys), has("keys[3] has a NaN"));
    keys = sampleKeys();
    QuaternionCurveOptions badK;
    badK.k = kNaN;
    REQUIRE_THROWS_WITH(QuaternionCurve(keys, badK), has("QuaternionCurve: k must be"));
    const QuaternionCurve c(keys);
    REQUIRE_THROWS_WITH(c.at(4.1), has("QuaternionCurve.at: u must lie in [0, 4]"));
    REQUIRE_THROWS_WITH(c.at(kNaN), has("u must be finite"));
    REQUIRE_NOTHROW(c.at(4.0 + 1e-13));
    REQUIRE_THROWS_WITH(c.angularVelocity(-0.5), has("angularVelocity: u must lie in [0, 4]"));
    REQUIRE_THROWS_WITH(c.parameterAtFraction(1.5), has("parameterAtFraction: fraction must lie in [0, 1]"));
    REQUIRE_THROWS_WITH(c.controlPoints(4), has("controlPoints: segment"));
    std::vector<double> us = {0.0, 2.5, 4.0}, out(12);
    c.sample(us.data(), us.size(), out.data());
    const Quat mid = c.at(2.5);
    CHECK(out[4] == mid.x);
    CHECK(out[7] == mid.w);
}
