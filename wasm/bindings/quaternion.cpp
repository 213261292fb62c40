// SPDX-License-Identifier: MIT
// wasm/bindings/quaternion.cpp: Embind glue for inbetween/quaternion.hpp.
//
// Quaternions cross as [x, y, z, w] arrays (a value_array over glm::dquat's x, y, z, w: the
// three.js / gl-matrix order, which is also glm's storage order), vectors as [x, y, z]. The
// JS layer (wasm/js/quaternion.js) has checked shapes, finiteness and unit length; the core
// checks the rest. slerpBatch is the fast path: one copy in per array, one core call, one
// copy out, through reused scratch buffers.
#include "common.hpp"

#include "inbetween/errors.hpp"
#include "inbetween/parallel.hpp"
#include "inbetween/quaternion.hpp"

#include <algorithm>
#include <cstring>

namespace inbetween::wasm {
namespace {

using JsQuaternionCurve = Owned<QuaternionCurve>;

Quat quatAt(const double* p) { return Quat(p[3], p[0], p[1], p[2]); }  // glm: (w, x, y, z)

std::vector<Quat> quatList(const val& flat) {
    const std::vector<double> v = toVector(flat);
    std::vector<Quat> out;
    out.reserve(v.size() / 4);
    for (std::size_t i = 0; i + 3 < v.size(); i += 4) out.push_back(quatAt(&v[i]));
    return out;
}

val flatQuats(const std::vector<Quat>& qs) {
    std::vector<double> flat;
    flat.reserve(qs.size() * 4);
    for (const Quat& q : qs) {
        flat.push_back(q.x);
        flat.push_back(q.y);
        flat.push_back(q.z);
        flat.push_back(q.w);
    }
    return copyOut(flat);
}

// ---- one-off functions ---------------------------------------------------------------------

Quat jsSlerp(const Quat& a, const Quat& b, double u, bool shortest) {
    return slerp(a, b, u, shortest);
}
Quat jsNlerp(const Quat& a, const Quat& b, double u, bool shortest) {
    return nlerp(a, b, u, shortest);
}

// The fast path. Lengths were checked in JS (4n, 4n, n; out >= 4n numbers). The pairs go
// through the heap in rounds of kSlerpChunk (13 doubles each: ~0.8 MiB of scratch, which
// stays in cache from copy-in through the kernel to copy-out; one pass over 1M pairs would
// stream 104 MiB of scratch through memory twice). The scratch buffers are reused. With
// threads (set_thread_count), a round is 16 chunks per thread, at most 2^18 pairs (27 MiB of
// scratch): each round is one split call, whose fixed cost (waking the pool's Workers and
// waiting for them, tens of microseconds) a chunk of ~0.1 ms of work cannot repay.
constexpr std::size_t kSlerpChunk = 8192;
std::size_t slerpRound() {
    const unsigned threads = thread_count();
    return threads == 1 ? kSlerpChunk : std::min<std::size_t>(kSlerpChunk * 16 * threads, std::size_t{1} << 18);
}
struct BatchScratch {
    std::vector<double> q1, q2, u, out;
};
BatchScratch& batchScratch() {
    static BatchScratch s;
    return s;
}

val jsSlerpBatch(val q1s, val q2s, val us, val out) {
    BatchScratch& s = batchScratch();
    const std::size_t n = lengthOf(us);
    val dst = out.isUndefined() ? val::global("Float64Array").new_(4 * n) : out;
    const std::size_t round = std::min(slerpRound(), n);
    if (s.out.size() < 4 * round) s.out.resize(4 * round);
    try {
        for (std::size_t p = 0; p < n; p += round) {
            const std::size_t m = std::min(round, n - p);
            copyIn(q1s.call<val>("subarray", 4 * p, 4 * (p + m)), s.q1);  // each view is made
            copyIn(q2s.call<val>("subarray", 4 * p, 4 * (p + m)), s.q2);  // after its own resize
            copyIn(us.call<val>("subarray", p, p + m), s.u);
            slerpBatch(s.q1.data(), s.q2.data(), s.u.data(), m, s.out.data());
            dst.call<void>("set", val(emscripten::typed_memory_view(4 * m, s.out.data())), 4 * p);
        }
    } catch (const InvalidArgument&) {
        // Bad input: once more in one piece, so the message names the index in the whole batch.
        const std::vector<double> a = toVector(q1s), b = toVector(q2s), u = toVector(us);
        std::vector<double> o(4 * n);
        slerpBatch(a.data(), b.data(), u.data(), n, o.data());
        throw;
    }
    return dst;
}

// The zero-copy path (Float64Buffers; lengths checked in JS).
void jsSlerpBatchHeap(double q1s, double q2s, double us, double n, double out) {
    slerpBatch(heapIn(q1s), heapIn(q2s), heapIn(us), static_cast<std::size_t>(n), heapOut(out));
}

Quat jsFromAxisAngle(const glm::dvec3& axis, double angle) {
    return fromAxisAngle(axis, angle);
}

val jsToAxisAngle(const Quat& q) {
    const AxisAngle r = toAxisAngle(q);
    val o = val::object();
    o.set("axis", toArray(r.axis, 3));
    o.set("angle", r.angle);
    return o;
}

constexpr std::pair<const char*, EulerOrder> kOrders[] = {{"XYZ", EulerOrder::XYZ}, {"XZY", EulerOrder::XZY},
                                                          {"YXZ", EulerOrder::YXZ}, {"YZX", EulerOrder::YZX},
                                                          {"ZXY", EulerOrder::ZXY}, {"ZYX", EulerOrder::ZYX}};
constexpr std::pair<const char*, QuaternionMethod> kMethods[] = {{"bezier", QuaternionMethod::Bezier},
                                                                 {"squad", QuaternionMethod::Squad},
                                                                 {"catmullRom", QuaternionMethod::CatmullRom}};

Quat jsFromEuler(const glm::dvec3& angles, val order) {
    return fromEuler(angles, enumArg(order, "order", kOrders));
}
glm::dvec3 jsToEuler(const Quat& q, val order) {
    return toEuler(q, enumArg(order, "order", kOrders));
}

// Matrices cross as 9 numbers, row-major (r[3 i + j] = M(i, j)); glm is column-major m[j][i].
Quat jsFromMatrix(val rowMajor) {
    const std::vector<double> r = toVector(rowMajor);
    glm::dmat3 m(1.0);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) m[j][i] = r[static_cast<std::size_t>(3 * i + j)];
    return fromMatrix(m);
}
val jsToMatrix(const Quat& q) {
    const glm::dmat3 m = toMatrix(q);
    val a = val::array();
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) a.set(3 * i + j, m[j][i]);
    return a;
}

double jsDot(const Quat& a, const Quat& b) {
    return dot(a, b);
}
Quat jsCloser(const Quat& reference, const Quat& q) {
    return closer(reference, q);
}
Quat jsExp(const Quat& q) {
    return inbetween::exp(q);
}
Quat jsLog(const Quat& q) {
    return inbetween::log(q);
}
Quat jsPow(const Quat& q, double t) {
    return inbetween::pow(q, t);
}

// ---- QuaternionCurve -----------------------------------------------------------------------

JsQuaternionCurve makeQuaternionCurve(val keys, val method, double k, bool closed) {
    QuaternionCurveOptions o;
    o.method = enumArg(method, "options.method", kMethods);
    o.k = k;
    o.closed = closed;
    return JsQuaternionCurve(QuaternionCurve(quatList(keys), o));
}

int segments(const JsQuaternionCurve& c) { return c.value.segments(); }
val keysOf(const JsQuaternionCurve& c) { return flatQuats(c.value.keys()); }
double totalAngle(const JsQuaternionCurve& c) {
    return c.value.totalAngle();
}

val controlPoints(const JsQuaternionCurve& c, int segment) {
    return flatQuats(c.value.controlPoints(segment));
}

Quat at(const JsQuaternionCurve& c, double u) {
    return c.value.at(u);
}

val sample(const JsQuaternionCurve& c, val us, val out) {
    Scratch& s = scratch();
    const std::size_t n = lengthOf(us);
    if (s.out.size() < 4 * n) s.out.resize(4 * n);
    copyIn(us, s.in);  // after the resize: the view must see the current memory
    c.value.sample(s.in.data(), n, s.out.data());
    return copyOut(s.out.data(), 4 * n, out);
}

glm::dvec3 angularVelocity(const JsQuaternionCurve& c, double u) {
    return c.value.angularVelocity(u);
}

double parameterAtFraction(const JsQuaternionCurve& c, double f) {
    return c.value.parameterAtFraction(f);
}

}  // namespace
}  // namespace inbetween::wasm

EMSCRIPTEN_BINDINGS(inbetween_quaternion) {
    using namespace emscripten;
    using namespace inbetween::wasm;
    using inbetween::Quat;

    value_array<Quat>("Quat")
        .element(&Quat::x)
        .element(&Quat::y)
        .element(&Quat::z)
        .element(&Quat::w);
    value_array<glm::dvec3>("Vec3")
        .element(&glm::dvec3::x)
        .element(&glm::dvec3::y)
        .element(&glm::dvec3::z);

    IB_CLASS(JsQuaternionCurve, "QuaternionCurve")
        .method<&segments>("segments")
        .method<&keysOf>("keys")
        .method<&totalAngle>("totalAngle")
        .method<&controlPoints>("controlPoints")
        .method<&at>("at")
        .method<&sample>("sample")
        .method<&angularVelocity>("angularVelocity")
        .method<&parameterAtFraction>("parameterAtFraction");

    IB_FUNCTION("slerp", jsSlerp);
    IB_FUNCTION("nlerp", jsNlerp);
    IB_FUNCTION("slerpBatch", jsSlerpBatch);
    IB_FUNCTION_AS("slerpBatchHeap", jsSlerpBatchHeap, "slerpBatch");
    IB_FUNCTION_AS("quatFromAxisAngle", jsFromAxisAngle, "quaternion.fromAxisAngle");
    IB_FUNCTION_AS("quatToAxisAngle", jsToAxisAngle, "quaternion.toAxisAngle");
    IB_FUNCTION_AS("quatFromEuler", jsFromEuler, "quaternion.fromEuler");
    IB_FUNCTION_AS("quatToEuler", jsToEuler, "quaternion.toEuler");
    IB_FUNCTION_AS("quatFromMatrix", jsFromMatrix, "quaternion.fromMatrix");
    IB_FUNCTION_AS("quatToMatrix", jsToMatrix, "quaternion.toMatrix");
    IB_FUNCTION_AS("quatDot", jsDot, "quaternion.dot");
    IB_FUNCTION_AS("quatCloser", jsCloser, "quaternion.closer");
    IB_FUNCTION_AS("quatExp", jsExp, "quaternion.exp");
    IB_FUNCTION_AS("quatLog", jsLog, "quaternion.log");
    IB_FUNCTION_AS("quatPow", jsPow, "quaternion.pow");
    IB_FUNCTION("quaternionCurve", makeQuaternionCurve);
}
