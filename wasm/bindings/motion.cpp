// SPDX-License-Identifier: MIT
// wasm/bindings/motion.cpp: Embind glue for inbetween/motion.hpp and the path half of
// inbetween/css.hpp (svgPath, for offset-path keyframes).
//
// A Motion owns copies of its curve and ease (the core copies them), so the JS Curve and
// Ease passed in may be disposed afterwards. impliedDistanceTime returns an Owned<Ease>, the
// type easing.cpp binds as "Ease".
#include "common.hpp"

#include "inbetween/css.hpp"
#include "inbetween/motion.hpp"

namespace inbetween::wasm {
namespace {

using JsCurve = Owned<Curve>;
using JsEase = Owned<Ease>;
using JsMotion = Owned<Motion>;

JsMotion makeMotion(const JsCurve& curve, const JsEase& ease, double tolerance) {
    ArcLengthTableOptions o;
    o.tolerance = tolerance;
    return JsMotion(Motion(curve.value, *ease.value, o));
}

JsEase makeImplied(const JsCurve& curve) {
    return JsEase(impliedDistanceTime(curve.value));
}

std::string curvePath(const JsCurve& curve, int digits) {
    return svgPath(curve.value, digits);
}

// ---- Motion members ------------------------------------------------------------------------

int dim(const JsMotion& m) { return m.value.table().curve().dim(); }
int degree(const JsMotion& m) { return m.value.table().curve().degree(); }
double length(const JsMotion& m) { return m.value.length(); }
std::string easeName(const JsMotion& m) { return m.value.ease().name(); }

val position(const JsMotion& m, double t) {
    return toArray(m.value.position(t), dim(m));
}
val velocity(const JsMotion& m, double t) {
    return toArray(m.value.velocity(t), dim(m));
}
val acceleration(const JsMotion& m, double t) {
    return toArray(m.value.acceleration(t), dim(m));
}
double speed(const JsMotion& m, double t) {
    return m.value.speed(t);
}
double distance(const JsMotion& m, double t) {
    return m.value.distance(t);
}
double parameter(const JsMotion& m, double t) {
    return m.value.parameter(t);
}

val positions(const JsMotion& m, val ts, val out) {
    Scratch& s = scratch();
    const std::size_t n = lengthOf(ts);
    const std::size_t k = n * static_cast<std::size_t>(dim(m));
    if (s.out.size() < k) s.out.resize(k);
    copyIn(ts, s.in);  // after the resize: the view must see the current memory
    m.value.positions(s.in.data(), n, s.out.data());
    return copyOut(s.out.data(), k, out);
}

// The path() string of the motion's own curve copy (2D, degree <= 3; the core throws else).
std::string path(const JsMotion& m, int digits) {
    return svgPath(m.value.table().curve(), digits);
}

// The ease's CSS linear() string and the error reached: { css, maxError }.
val easing(const JsMotion& m, double tolerance) {
    const CssLinear r = toCssLinear(m.value.ease(), tolerance);
    val out = val::object();
    out.set("css", r.css);
    out.set("maxError", r.maxError);
    return out;
}

}  // namespace
}  // namespace inbetween::wasm

EMSCRIPTEN_BINDINGS(inbetween_motion) {
    using namespace emscripten;
    using namespace inbetween::wasm;

    IB_CLASS(JsMotion, "Motion")
        .method<&dim>("dim")
        .method<&degree>("degree")
        .method<&length>("length")
        .method<&easeName>("easeName")
        .method<&position>("position")
        .method<&velocity>("velocity")
        .method<&acceleration>("acceleration")
        .method<&speed>("speed")
        .method<&distance>("distance")
        .method<&parameter>("parameter")
        .method<&positions>("positions", "sample")
        .method<&path>("path")
        .method<&easing>("easing");

    IB_FUNCTION("motion", makeMotion);
    IB_FUNCTION("impliedDistanceTime", makeImplied);
    IB_FUNCTION("svgPath", curvePath);
}
