// SPDX-License-Identifier: MIT
// wasm/bindings/shape_rings.cpp: Embind glue for inbetween/shape_rings.hpp.
//
// The JS layer (wasm/js/shape_rings.js) has checked the types and options and hands over the
// keys as a JS array (per key) of JS arrays of flat Float64Arrays (x0 y0 x1 y1 ...) with a
// matching array of arrays of closed flags, enums as integers (their C++ order). The core
// checks the values. The interpolator is an Owned object; at(t) writes into a reused buffer.
#include "common.hpp"
#include "shape_io.hpp"

#include "inbetween/shape_rings.hpp"

namespace inbetween::wasm {
namespace {

struct JsRings {
    explicit JsRings(MultiShapeInterpolator v) : value(std::move(v)) {}
    MultiShapeInterpolator value;
    std::vector<glm::dvec2> buffer;  // at(t): reused across calls
    LiveCounter counter;
};

std::vector<MultiKeyShape> multiKeys(const val& keys, const val& closed) {
    const std::size_t K = lengthOf(keys);
    std::vector<MultiKeyShape> out(K);
    std::vector<double> flat;
    for (std::size_t k = 0; k < K; ++k) {
        const val rings = keys[k], flags = closed[k];
        out[k].resize(lengthOf(rings));
        for (std::size_t i = 0; i < out[k].size(); ++i) out[k][i] = keyShapeIn(rings[i], flags[i].as<bool>(), flat);
    }
    return out;
}

val flatPoints(const std::vector<glm::dvec2>& p) {
    return copyOut(reinterpret_cast<const double*>(p.data()), 2 * p.size());
}

val ints(const std::vector<int>& v) {
    return val(emscripten::typed_memory_view(v.size(), v.data())).call<val>("slice");
}

JsRings makeRings(val keys, val closed, val times, val spline, val fillRule, val mode, bool rotate, bool reverse,
                  int samples) {
    MultiShapeOptions o;
    o.times = toVector(times);
    o.spline = enumArg(spline, "options.spline", kSplines);
    o.fillRule = enumArg(fillRule, "options.fillRule", kFillRules);
    o.association.mode = enumArg(mode, "options.association", kAssociationModes);
    o.association.rotate = rotate;
    o.association.reverse = reverse;
    o.association.samples = samples;
    return JsRings(MultiShapeInterpolator(multiKeys(keys, closed), o));
}

val roles(val rings, val closed, val fillRule) {
    val keys = val::array(), flags = val::array();
    keys.set(0, rings);
    flags.set(0, closed);
    const std::vector<RingRole> r = ringRoles(multiKeys(keys, flags)[0], enumArg(fillRule, "options.fillRule", kFillRules));
    std::vector<int> asInts(r.size());
    for (std::size_t i = 0; i < r.size(); ++i) asInts[i] = static_cast<int>(r[i]);
    return ints(asInts);
}

double vertexCount(const JsRings& s) { return static_cast<double>(s.value.vertexCount()); }
double keyCount(const JsRings& s) { return static_cast<double>(s.value.keyCount()); }
val times(const JsRings& s) { return copyOut(s.value.times()); }

val offsets(const JsRings& s) {
    std::vector<double> o(s.value.offsets().begin(), s.value.offsets().end());
    return copyOut(o);
}

// Per track: { role (0 outer, 1 hole, 2 open), closed, parent, ring: Int32Array (per key, -1
// a point), point: Float64Array (x, y per key), keys: [Float64Array per key], original:
// [Int32Array per key], parameter }.
val tracks(const JsRings& s) {
    val out = val::array();
    const std::vector<RingTrack>& all = s.value.tracks();
    for (std::size_t j = 0; j < all.size(); ++j) {
        const RingTrack& t = all[j];
        val r = val::object();
        r.set("role", static_cast<int>(t.role));
        r.set("closed", t.closed);
        r.set("parent", t.parent);
        r.set("ring", ints(t.ring));
        r.set("point", flatPoints(t.point));
        val keys = val::array(), original = val::array();
        for (std::size_t k = 0; k < t.association.keys.size(); ++k) {
            keys.set(k, flatPoints(t.association.keys[k]));
            original.set(k, ints(t.association.original[k]));
        }
        r.set("keys", keys);
        r.set("original", original);
        r.set("parameter", copyOut(t.association.parameter));
        out.set(j, r);
    }
    return out;
}

val at(JsRings& s, double t, val out) {
    s.buffer.resize(s.value.vertexCount());
    s.value.at(t, s.buffer.data());
    return copyOut(reinterpret_cast<const double*>(s.buffer.data()), 2 * s.buffer.size(), out);
}

}  // namespace
}  // namespace inbetween::wasm

EMSCRIPTEN_BINDINGS(inbetween_shape_rings) {
    using namespace emscripten;
    using namespace inbetween::wasm;

    IB_CLASS(JsRings, "MultiShapeInterpolator")
        .method<&vertexCount>("vertexCount")
        .method<&keyCount>("keyCount")
        .method<&times>("times")
        .method<&offsets>("offsets")
        .method<&tracks>("tracks")
        .method<&at>("at");

    IB_FUNCTION_AS("multiShapeInterpolator", makeRings, "shapeInterpolator");
    IB_FUNCTION("ringRoles", roles);
}
