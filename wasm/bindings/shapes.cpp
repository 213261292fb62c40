// SPDX-License-Identifier: MIT
// wasm/bindings/shapes.cpp: Embind glue for inbetween/shapes.hpp.
//
// The JS layer (wasm/js/shapes.js) has checked the types and options and hands over the key
// shapes as a JS array of flat Float64Arrays (x0 y0 x1 y1 ...) with a JS array of closed
// flags, enums as integers (their C++ order), and pins as three Float64Arrays (the common
// indices, the key count of each path, then t x y per key). The core checks the values.
// ShapeInterpolator is an Owned object; at(t) writes into a reused buffer and copies out.
#include "common.hpp"
#include "shape_io.hpp"

#include "inbetween/shapes.hpp"

namespace inbetween::wasm {
namespace {

struct JsInterpolator {
    explicit JsInterpolator(ShapeInterpolator v) : value(std::move(v)) {}
    ShapeInterpolator value;
    std::vector<glm::dvec2> buffer;  // at(t): reused across calls
    LiveCounter counter;
};

std::vector<KeyShape> keyShapes(const val& shapes, const val& closed) {
    const std::size_t K = lengthOf(shapes);
    std::vector<KeyShape> out(K);
    std::vector<double> flat;
    for (std::size_t k = 0; k < K; ++k) out[k] = keyShapeIn(shapes[k], closed[k].as<bool>(), flat);
    return out;
}

AssociationOptions associationOptions(const val& mode, bool rotate, bool reverse, int samples) {
    AssociationOptions o;
    o.mode = enumArg(mode, "options.association", kAssociationModes);
    o.rotate = rotate;
    o.reverse = reverse;
    o.samples = samples;
    return o;
}

val points(const std::vector<glm::dvec2>& p) {
    return copyOut(reinterpret_cast<const double*>(p.data()), 2 * p.size());
}

val ints(const std::vector<int>& v) {
    return val(emscripten::typed_memory_view(v.size(), v.data())).call<val>("slice");
}

val association(const ShapeAssociation& a) {
    val r = val::object();
    r.set("count", static_cast<double>(a.size()));
    r.set("closed", a.closed);
    r.set("byIndex", a.byIndex);
    r.set("parameter", copyOut(a.parameter));
    val keys = val::array(), original = val::array(), alignment = val::array();
    for (std::size_t k = 0; k < a.keys.size(); ++k) {
        keys.set(k, points(a.keys[k]));
        original.set(k, ints(a.original[k]));
        val al = val::object();
        al.set("offset", a.alignment[k].offset);
        al.set("shift", a.alignment[k].shift);
        al.set("reversed", a.alignment[k].reversed);
        alignment.set(k, al);
    }
    r.set("keys", keys);
    r.set("original", original);
    r.set("alignment", alignment);
    r.set("cost", copyOut(a.cost));
    return r;
}

val jsAssociate(val shapes, val closed, val mode, bool rotate, bool reverse, int samples) {
    return association(associateShapes(keyShapes(shapes, closed), associationOptions(mode, rotate, reverse, samples)));
}

JsInterpolator makeInterpolator(val shapes, val closed, val times, val spline, val mode, bool rotate, bool reverse,
                                 int samples, double pinRadius) {
    ShapeInterpolatorOptions o;
    o.times = toVector(times);
    o.spline = enumArg(spline, "options.spline", kSplines);
    o.association = associationOptions(mode, rotate, reverse, samples);
    o.pinRadius = pinRadius;
    return JsInterpolator(ShapeInterpolator(keyShapes(shapes, closed), o));
}

double vertexCount(const JsInterpolator& s) { return static_cast<double>(s.value.vertexCount()); }
double keyCount(const JsInterpolator& s) { return static_cast<double>(s.value.keyCount()); }
bool closedOf(const JsInterpolator& s) { return s.value.closed(); }
double pinRadius(const JsInterpolator& s) { return s.value.pinRadius(); }
val times(const JsInterpolator& s) { return copyOut(s.value.times()); }

val at(JsInterpolator& s, double t, val out) {
    s.buffer.resize(s.value.vertexCount());
    s.value.at(t, s.buffer.data());
    return copyOut(reinterpret_cast<const double*>(s.buffer.data()), 2 * s.buffer.size(), out);
}

val correspondence(const JsInterpolator& s) { return association(s.value.association()); }

void setPins(JsInterpolator& s, val indices, val counts, val data) {
    const std::vector<double> idx = toVector(indices), cnt = toVector(counts), d = toVector(data);
    std::vector<MovingPoint> pins(idx.size());
    std::size_t at = 0;
    for (std::size_t p = 0; p < pins.size(); ++p) {
        pins[p].index = static_cast<std::size_t>(idx[p]);  // integer >= 0, checked in JS
        const std::size_t n = static_cast<std::size_t>(cnt[p]);
        for (std::size_t j = 0; j < n && 3 * (at + 1) <= d.size(); ++j, ++at) {
            pins[p].times.push_back(d[3 * at]);
            pins[p].positions.emplace_back(d[3 * at + 1], d[3 * at + 2]);
        }
    }
    s.value.setPins(pins);
}

double commonIndex(const JsInterpolator& s, double shape, double vertex) {
    return static_cast<double>(s.value.commonIndex(static_cast<std::size_t>(shape), static_cast<std::size_t>(vertex)));
}

}  // namespace
}  // namespace inbetween::wasm

EMSCRIPTEN_BINDINGS(inbetween_shapes) {
    using namespace emscripten;
    using namespace inbetween::wasm;

    IB_CLASS(JsInterpolator, "ShapeInterpolator")
        .method<&vertexCount>("vertexCount")
        .method<&keyCount>("keyCount")
        .method<&closedOf>("closed")
        .method<&pinRadius>("pinRadius")
        .method<&times>("times")
        .method<&at>("at")
        .method<&correspondence>("correspondence")
        .method<&setPins>("setPins")
        .method<&commonIndex>("commonIndex");

    IB_FUNCTION("associateShapes", jsAssociate);
    IB_FUNCTION("shapeInterpolator", makeInterpolator);
}
