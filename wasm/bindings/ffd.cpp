// SPDX-License-Identifier: MIT
// wasm/bindings/ffd.cpp: Embind glue for inbetween/ffd.hpp.
//
// The JS layer (wasm/js/ffd.js) has checked the options and shapes and hands over vectors as
// Float64Arrays of 3, counts as plain numbers, matrices as 16 numbers (column-major, like
// three.js's Matrix4.elements) and lattices as Lattice handles. Batch deformation goes
// through the shared scratch buffers: no allocation per call after the first large one.
#include "common.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "inbetween/errors.hpp"
#include "inbetween/ffd.hpp"

namespace inbetween::wasm {
namespace {

using JsLattice = Owned<Lattice>;
using JsKeys = Owned<LatticeKeys>;

glm::dvec3 vec3(const val& flat) {
    const std::vector<double> v = toVector(flat);
    return v.size() >= 3 ? glm::dvec3(v[0], v[1], v[2]) : glm::dvec3(0.0);
}

std::vector<glm::dvec3> points3(const val& flat) {
    const std::vector<double> v = toVector(flat);
    std::vector<glm::dvec3> p(v.size() / 3);
    for (std::size_t i = 0; i < p.size(); ++i) p[i] = {v[3 * i], v[3 * i + 1], v[3 * i + 2]};
    return p;
}

val flatOut(const std::vector<glm::dvec3>& p) {
    return copyOut(reinterpret_cast<const double*>(p.data()), 3 * p.size());
}

constexpr std::pair<const char*, LatticeKind> kKinds[] = {{"box", LatticeKind::Box}, {"cylinder", LatticeKind::Cylinder}};
constexpr std::pair<const char*, OutsidePoints> kOutside[] = {{"keep", OutsidePoints::Keep},
                                                               {"extrapolate", OutsidePoints::Extrapolate}};
constexpr std::pair<const char*, LatticeFace> kFaces[] = {{"s", LatticeFace::S}, {"t", LatticeFace::T}, {"u", LatticeFace::U}};

JsLattice makeLattice(val kind, val origin, val s, val t, val u, int l, int m, int n, int dl, int dm, int dn,
                      val outside) {
    LatticeOptions o;
    o.kind = enumArg(kind, "options.kind", kKinds);
    o.origin = vec3(origin);
    o.s = vec3(s);
    o.t = vec3(t);
    o.u = vec3(u);
    o.divisions = {l, m, n};
    o.degree = {dl, dm, dn};
    o.outside = enumArg(outside, "options.outside", kOutside);
    return JsLattice(Lattice(o));
}

val counts(const JsLattice& L) {
    const auto c = L.value.counts();
    val a = val::array();
    for (int i = 0; i < 3; ++i) a.set(i, c[i]);
    return a;
}
val controlPoints(const JsLattice& L) { return flatOut(L.value.controlPoints()); }
val restPoints(const JsLattice& L) { return flatOut(L.value.restPoints()); }
void setControlPoint(JsLattice& L, int i, int j, int k, double x, double y, double z) {
    L.value.setControlPoint(i, j, k, {x, y, z});
}
void setControlPoints(JsLattice& L, val flat) {
    L.value.setControlPoints(points3(flat));
}
void reset(JsLattice& L) { L.value.reset(); }
val localCoordinates(const JsLattice& L, double x, double y, double z) {
    return toArray(L.value.localCoordinates({x, y, z}), 3);
}
bool contains(const JsLattice& L, double x, double y, double z) { return L.value.contains({x, y, z}); }

val deform(const JsLattice& L, val flat, val out) {
    // In place in the scratch buffer: one heap buffer touched instead of two. The core
    // checks finiteness in the same pass.
    Scratch& sc = scratch();
    copyIn(flat, sc.in);
    const std::size_t n = sc.in.size() / 3;
    if (n) L.value.deform(sc.in.data(), sc.in.data(), n);
    return copyOut(sc.in.data(), 3 * n, out);
}

// The zero-copy path (Float64Buffers; n points, lengths checked in JS).
void deformHeap(const JsLattice& L, double in, double n, double out) {
    L.value.deform(heapIn(in), heapOut(out), static_cast<std::size_t>(n));
}

// The zero-copy path for Float32Buffers (three.js geometry): floats in, floats out, through a
// stack block of doubles, so the core computes as for doubles and each result is rounded to
// float once (static_cast rounds to nearest, as TypedArray.set does on the copying path).
// `in` and `out` may be the same buffer: a block is read before it is written.
void deformHeapF32(const JsLattice& L, double in, double n, double out) {
    guard([&] {
        const float* src = reinterpret_cast<const float*>(static_cast<std::uintptr_t>(in));
        float* dst = reinterpret_cast<float*>(static_cast<std::uintptr_t>(out));
        const std::size_t count = static_cast<std::size_t>(n);
        constexpr std::size_t kBlock = 512;  // points per block: 12 KB of doubles on the stack
        double block[3 * kBlock];
        for (std::size_t p = 0; p < count; p += kBlock) {
            const std::size_t m = std::min(kBlock, count - p);
            for (std::size_t i = 0; i < 3 * m; ++i) block[i] = src[3 * p + i];
            try {
                L.value.deform(block, block, m);
            } catch (const InvalidArgument&) {
                // Once more over the whole input, so the message names the index in the batch.
                std::vector<double> all(src, src + 3 * count);
                L.value.deform(all.data(), all.data(), count);
                throw;
            }
            for (std::size_t i = 0; i < 3 * m; ++i) dst[3 * p + i] = static_cast<float>(block[i]);
        }
    });
}

val jacobian(const JsLattice& L, double x, double y, double z) {
    const glm::dmat3 J = L.value.jacobian({x, y, z});
    val a = val::array();
    for (int r = 0; r < 3; ++r) {
        val row = val::array();
        for (int c = 0; c < 3; ++c) row.set(c, J[c][r]);
        a.set(r, row);
    }
    return a;
}

JsLattice transformed(const JsLattice& L, val matrix) {
    const std::vector<double> m = toVector(matrix);
    glm::dmat4 M(1.0);
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) M[c][r] = m.size() == 16 ? m[4 * c + r] : 0.0;
    return JsLattice(L.value.transformed(M));
}

JsLattice deformedBy(const JsLattice& L, const JsLattice& parent) {
    return JsLattice(L.value.deformedBy(parent.value));
}

std::vector<const Lattice*> latticeList(const val& arr) {
    std::vector<const Lattice*> v(lengthOf(arr));
    for (std::size_t i = 0; i < v.size(); ++i)
        v[i] = &arr[i].as<JsLattice*>(emscripten::allow_raw_pointers())->value;
    return v;
}

val report(const ContinuityReport& r) {
    val o = val::object();
    o.set("samples", r.samples);
    o.set("positionGap", r.positionGap);
    o.set("derivativeJump", r.derivativeJump);
    o.set("relativeJump", r.relativeJump);
    o.set("continuity", std::string(r.continuity == 1 ? "C1" : r.continuity == 0 ? "C0" : "none"));
    return o;
}

val join(JsLattice& a, JsLattice& b, val face, bool keepA, int samples) {
    JoinOptions o;
    o.face = enumArg(face, "options.face", kFaces);
    o.keepA = keepA;
    o.samples = samples;
    return report(joinLattices(a.value, b.value, o));
}

val continuity(const JsLattice& a, const JsLattice& b, val face, int samples) {
    JoinOptions o;
    o.face = enumArg(face, "options.face", kFaces);
    o.samples = samples;
    return report(latticeContinuity(a.value, b.value, o));
}

val hierarchical(const JsLattice& parent, val children, val flat) {
    return flatOut(deformHierarchical(parent.value, latticeList(children), points3(flat)));
}

JsKeys makeKeys(val times, val lattices) {
    if (lengthOf(lattices) > kMaxLatticeKeys)  // before copying them
        throw InvalidArgument("latticeKeys: lattices must number <= " + std::to_string(kMaxLatticeKeys) +
                              " (got " + std::to_string(lengthOf(lattices)) + ")");
    std::vector<Lattice> keys;
    for (const Lattice* l : latticeList(lattices)) keys.push_back(*l);
    return JsKeys(LatticeKeys(toVector(times), std::move(keys)));
}

JsLattice keysAt(const JsKeys& k, double t) {
    return JsLattice(k.value.at(t));
}

val keysTimes(const JsKeys& k) { return copyOut(k.value.times()); }

}  // namespace
}  // namespace inbetween::wasm

EMSCRIPTEN_BINDINGS(inbetween_ffd) {
    using namespace emscripten;
    using namespace inbetween::wasm;

    IB_CLASS(JsLattice, "Lattice")
        .method<&counts>("counts")
        .method<&controlPoints>("controlPoints")
        .method<&restPoints>("restPoints")
        .method<&setControlPoint>("setControlPoint")
        .method<&setControlPoints>("setControlPoints")
        .method<&reset>("reset")
        .method<&localCoordinates>("localCoordinates")
        .method<&contains>("contains")
        .method<&deform>("deform")
        .method<&deformHeap>("deformHeap")
        .method<&deformHeapF32>("deformHeapF32")
        .method<&jacobian>("jacobian")
        .method<&transformed>("transformed")
        .method<&deformedBy>("deformedBy");

    IB_CLASS(JsKeys, "LatticeKeys")
        .method<&keysAt>("at")
        .method<&keysTimes>("times");

    IB_FUNCTION("lattice", makeLattice);
    IB_FUNCTION("joinLattices", join);
    IB_FUNCTION("latticeContinuity", continuity);
    IB_FUNCTION("deformHierarchical", hierarchical);
    IB_FUNCTION("latticeKeys", makeKeys);
}
