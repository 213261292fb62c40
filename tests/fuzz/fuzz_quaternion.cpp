// fuzz_quaternion: conversions (axis-angle, Euler, matrices), slerp / nlerp / batch slerp,
// exp / log / pow, quaternion curves (Bezier, squad, Catmull-Rom; open and closed) with
// angular velocity and constant angular speed, and frames along a curve (Frenet,
// rotation-minimizing, centre of interest).
// Checks on a normal return: every orientation is a unit quaternion and finite; batch slerp
// equals slerp; a curve passes through its keys; frames are orthonormal and right-handed.
#include <algorithm>
#include <cmath>

#include "curve_input.hpp"
#include "inbetween/frames.hpp"
#include "inbetween/quaternion.hpp"

using namespace inbetween;
using glm::dvec3;

namespace {

double len(const dvec3& v) { return std::sqrt(glm::dot(v, v)); }
bool unit(const Quat& q) {
    const double n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
    return std::isfinite(n) && std::fabs(n - 1.0) <= 1e-9;
}
Quat rawQuat(fuzz::Input& in) {
    const double x = in.number(), y = in.number(), z = in.number();
    return Quat(in.number(), x, y, z);
}
// A unit key most of the time (from axis-angle), a raw quadruple otherwise.
Quat key(fuzz::Input& in) {
    if (in.byte() == 0xFF) return rawQuat(in);
    const dvec3 axis = in.vec3();
    const double angle = in.number();
    Quat q;
    if (!fuzz::tries([&] { q = fromAxisAngle(axis, angle); })) return Quat(1, 0, 0, 0);
    return q;
}

void fuzzConversions(fuzz::Input& in) {
    const dvec3 axis = in.vec3();
    const double angle = in.number();
    fuzz::tries([&] {
        const Quat q = fromAxisAngle(axis, angle);
        FUZZ_CHECK(unit(q));
        const AxisAngle aa = toAxisAngle(q);
        FUZZ_CHECK(fuzz::finite(aa.axis) && std::isfinite(aa.angle));
        FUZZ_CHECK(std::fabs(len(aa.axis) - 1.0) <= 1e-9);
        for (int o = 0; o < 6; ++o) {
            const dvec3 e = toEuler(q, static_cast<EulerOrder>(o));
            FUZZ_CHECK(fuzz::finite(e));
            const Quat back = fromEuler(e, static_cast<EulerOrder>(o));
            FUZZ_CHECK(unit(back));
            FUZZ_CHECK(std::fabs(std::fabs(dot(back, q)) - 1.0) <= 1e-6);  // same rotation
        }
        const Quat m = fromMatrix(toMatrix(q));
        FUZZ_CHECK(unit(m) && std::fabs(std::fabs(dot(m, q)) - 1.0) <= 1e-9);
    });
    const dvec3 euler = in.vec3();
    fuzz::tries([&] { FUZZ_CHECK(unit(fromEuler(euler, static_cast<EulerOrder>(in.choice(6))))); });
    glm::dmat3 mat;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) mat[c][r] = in.number();
    fuzz::tries([&] { FUZZ_CHECK(unit(fromMatrix(mat))); });
    const Quat raw = rawQuat(in);
    fuzz::tries([&] { FUZZ_CHECK(unit(exp(raw))); });
    fuzz::tries([&] { const Quat l = log(raw); FUZZ_CHECK(std::isfinite(l.x + l.y + l.z) && l.w == 0.0); });
    const double t = in.number();
    fuzz::tries([&] { FUZZ_CHECK(unit(pow(raw, t))); });
    fuzz::tries([&] { FUZZ_CHECK(fuzz::finite(toEuler(raw))); });
}

void fuzzSlerp(fuzz::Input& in) {
    const Quat a = key(in), b = in.flag() ? -key(in) : key(in);
    const double u = in.number();
    const bool shortest = in.flag();
    fuzz::tries([&] { FUZZ_CHECK(unit(slerp(a, b, u, shortest))); });
    fuzz::tries([&] { FUZZ_CHECK(unit(nlerp(a, b, u, shortest))); });
    const double q1[4] = {a.x, a.y, a.z, a.w}, q2[4] = {b.x, b.y, b.z, b.w};
    double out[4];
    fuzz::tries([&] {
        slerpBatch(q1, q2, &u, 1, out);
        const Quat s = slerp(a, b, u);
        FUZZ_CHECK(std::fabs(out[0] - s.x) + std::fabs(out[1] - s.y) + std::fabs(out[2] - s.z) +
                       std::fabs(out[3] - s.w) <= 1e-12);
    });
}

void fuzzCurve(fuzz::Input& in) {
    std::vector<Quat> keys(in.choice(16));
    for (Quat& q : keys) q = key(in);
    QuaternionCurveOptions o;
    o.method = static_cast<QuaternionMethod>(in.choice(3));
    o.k = in.number() / 4.0;
    o.closed = in.flag();
    const QuaternionCurve c(keys, o);
    const int n = c.segments();
    FUZZ_CHECK(n >= 1);
    for (int i = 0; i <= n; ++i) {
        const Quat q = c.at(i);
        FUZZ_CHECK(unit(q));
        const Quat k = c.keys()[static_cast<std::size_t>(i) % c.keys().size()];
        FUZZ_CHECK(std::fabs(std::fabs(dot(q, k)) - 1.0) <= 1e-9);
    }
    for (int i = 0; i < n; ++i)
        for (const Quat& q : c.controlPoints(i)) FUZZ_CHECK(unit(q));
    std::vector<double> us;
    for (int i = 0; i < 8; ++i) {
        const double f = in.unit();
        us.push_back((f >= 0.0 && f <= 1.0 ? f : 0.5) * n);
    }
    std::vector<double> out(4 * us.size());
    c.sample(us.data(), us.size(), out.data());
    FUZZ_CHECK(fuzz::allFinite(out.data(), out.size()));
    for (double u : us) {
        FUZZ_CHECK(unit(c.at(u)));
        FUZZ_CHECK(fuzz::finite(c.angularVelocity(u)));
    }
    const double total = c.totalAngle();
    FUZZ_CHECK(std::isfinite(total) && total >= 0.0);
    const double f = in.unit();
    fuzz::tries([&] {
        const double u = c.parameterAtFraction(f);
        FUZZ_CHECK(u >= 0.0 && u <= n);
    });
}

void fuzzFrames(fuzz::Input& in) {
    fuzz::CurveInput used;
    const Curve c = fuzz::buildCurve(in, used, 16);
    std::vector<double> us = fuzz::sampleParameters(in, c, 6);
    if (!in.flag()) std::sort(us.begin(), us.end());
    FrameOptions o;
    o.method = static_cast<FrameMethod>(in.choice(3));
    o.center = in.vec3();
    o.up = in.vec3();
    if (in.flag()) o.initialNormal = in.vec3();
    o.closeTwist = in.flag();
    o.bank = in.number();
    const FramesResult r = frames(c, us, o);
    FUZZ_CHECK(r.frames.size() == us.size());
    FUZZ_CHECK(std::isfinite(r.closingTwist));
    for (const Frame& f : r.frames) {
        FUZZ_CHECK(fuzz::finite(f.position));
        for (const dvec3& v : {f.tangent, f.normal, f.binormal}) FUZZ_CHECK(std::fabs(len(v) - 1.0) <= 1e-9);
        FUZZ_CHECK(std::fabs(glm::dot(f.tangent, f.normal)) <= 1e-9);
        FUZZ_CHECK(len(glm::cross(f.tangent, f.normal) - f.binormal) <= 1e-9);
    }
    for (const auto& span : r.filled) FUZZ_CHECK(std::isfinite(span.first) && std::isfinite(span.second));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return fuzz::run([&] {
        fuzz::Input in(data, size);
        switch (in.choice(4)) {
            case 0: fuzzConversions(in); return;
            case 1: fuzzSlerp(in); return;
            case 2: fuzzCurve(in); return;
            default: fuzzFrames(in); return;
        }
    });
}
