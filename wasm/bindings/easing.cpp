// SPDX-License-Identifier: MIT
// wasm/bindings/easing.cpp: Embind glue for inbetween/easing.hpp and the ease half of
// inbetween/css.hpp (toCssLinear, toCssCubicBezier).
//
// Every factory returns an Owned<Ease> (a DistanceTime behind a unique_ptr) that the JS Ease
// wrapper (wasm/js/easing.js) disposes. The JS layer has checked types and mapped the
// option names to the small integer codes used here; the core checks the values.
#include "common.hpp"

#include "inbetween/css.hpp"
#include "inbetween/easing.hpp"

namespace inbetween::wasm {
namespace {

using JsEase = Owned<Ease>;

// ---- factories -----------------------------------------------------------------------------

JsEase makeEaseSine() {
    return JsEase(easeSine());
}

JsEase makeEaseSineConstant(double k1, double k2) {
    return JsEase(easeSineConstant(k1, k2));
}

JsEase makeEaseConstantAcceleration(double t1, double t2) {
    return JsEase(easeConstantAcceleration(t1, t2));
}

JsEase makeCubicBezierEase(double x1, double y1, double x2, double y2) {
    return JsEase(cubicBezierEase(x1, y1, x2, y2));
}

constexpr std::pair<const char*, StepJump> kJumps[] = {
    {"start", StepJump::Start}, {"end", StepJump::End}, {"none", StepJump::None}, {"both", StepJump::Both}};
constexpr std::pair<const char*, VelocityInterpolation> kVelocityInterpolations[] = {
    {"linear", VelocityInterpolation::Linear}, {"spline", VelocityInterpolation::Spline}};
constexpr std::pair<const char*, Normalize> kNormalize[] = {
    {"none", Normalize::None}, {"scale", Normalize::Scale}, {"adjustEnd", Normalize::AdjustEnd}};

JsEase makeSteps(int n, val jump) {
    return JsEase(steps(n, enumArg(jump, "jump", kJumps)));
}

JsEase makePenner(val name) {
    return JsEase(penner(name.as<std::string>()));
}

val names() {
    val list = val::array();
    int i = 0;
    for (const std::string& n : pennerNames()) list.set(i++, n);
    return list;
}

// keys as two Float64Arrays of the same length (checked in JS).
JsEase makeFromKeys(val ts, val ss, bool monotone) {
    const std::vector<double> t = toVector(ts), s = toVector(ss);
    std::vector<DistanceKey> keys(t.size());
    for (std::size_t i = 0; i < t.size(); ++i) keys[i] = {t[i], i < s.size() ? s[i] : 0.0};
    DistanceKeysOptions o;
    o.monotone = monotone;
    return JsEase(distanceTimeFromKeys(keys, o));
}

// `fixed` holds 0/1 per key. The normalization report is written into the JS object `report`.
JsEase makeFromVelocity(val ts, val vs, val fixed, val interpolation, val normalize,
                        val report) {
    const std::vector<double> t = toVector(ts), v = toVector(vs), f = toVector(fixed);
    std::vector<VelocityKey> keys(t.size());
    for (std::size_t i = 0; i < t.size(); ++i)
        keys[i] = {t[i], i < v.size() ? v[i] : 0.0, i < f.size() && f[i] != 0.0};
    VelocityOptions o;
    o.interpolation = enumArg(interpolation, "options.interpolation", kVelocityInterpolations);
    o.normalize = enumArg(normalize, "options.normalize", kNormalize);
    VelocityEase r = distanceTimeFromVelocity(keys, o);
    report.set("originalDistance", r.report.originalDistance);
    report.set("factor", r.report.factor);
    report.set("firstAdjusted", r.report.firstAdjusted);
    report.set("velocities", copyOut(r.report.velocities));
    return JsEase(std::move(r.ease));
}

// ---- Ease members --------------------------------------------------------------------------

std::string name(const JsEase& e) { return e.value->name(); }

double at(const JsEase& e, double t) {
    return e.value->at(t);
}
double velocity(const JsEase& e, double t) {
    return e.value->velocity(t);
}
double acceleration(const JsEase& e, double t) {
    return e.value->acceleration(t);
}

val sample(const JsEase& e, val ts, val out) {
    // In place (DistanceTime::sample allows ts == out): one heap buffer, less memory traffic.
    Scratch& s = scratch();
    copyIn(ts, s.in);
    const std::size_t n = s.in.size();
    e.value->sample(s.in.data(), n, s.in.data());
    return copyOut(s.in.data(), n, out);
}

void sampleHeap(const JsEase& e, double ts, double n, double out) {
    e.value->sample(heapIn(ts), static_cast<std::size_t>(n), heapOut(out));
}

val discontinuities(const JsEase& e) {
    return copyOut(e.value->discontinuities());
}

// { css, stops: [{ t, s }], maxError }
val cssLinear(const JsEase& e, double tolerance) {
    const CssLinear r = toCssLinear(*e.value, tolerance);
    val stops = val::array();
    int i = 0;
    for (const auto& [t, s] : r.stops) {
        val stop = val::object();
        stop.set("t", t);
        stop.set("s", s);
        stops.set(i++, stop);
    }
    val out = val::object();
    out.set("css", r.css);
    out.set("stops", stops);
    out.set("maxError", r.maxError);
    return out;
}

// The string, or null when the ease is not exactly a cubic-bezier().
val cssCubicBezier(const JsEase& e) {
    const std::optional<std::string> css = toCssCubicBezier(*e.value);
    return css ? val(*css) : val::null();
}

}  // namespace
}  // namespace inbetween::wasm

EMSCRIPTEN_BINDINGS(inbetween_easing) {
    using namespace emscripten;
    using namespace inbetween::wasm;

    IB_CLASS(JsEase, "Ease")
        .method<&name>("name")
        .method<&at>("at")
        .method<&velocity>("velocity")
        .method<&acceleration>("acceleration")
        .method<&sample>("sample")
        .method<&sampleHeap>("sampleHeap")
        .method<&discontinuities>("discontinuities")
        .method<&cssLinear>("toCssLinear")
        .method<&cssCubicBezier>("toCssCubicBezier");

    IB_FUNCTION("easeSine", makeEaseSine);
    IB_FUNCTION("easeSineConstant", makeEaseSineConstant);
    IB_FUNCTION("easeConstantAcceleration", makeEaseConstantAcceleration);
    IB_FUNCTION("cubicBezierEase", makeCubicBezierEase);
    IB_FUNCTION("steps", makeSteps);
    IB_FUNCTION("penner", makePenner);
    IB_FUNCTION("pennerNames", names);
    IB_FUNCTION("distanceTimeFromKeys", makeFromKeys);
    IB_FUNCTION("distanceTimeFromVelocity", makeFromVelocity);
}
