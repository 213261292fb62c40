// SPDX-License-Identifier: MIT
// wasm/bindings/arclength.cpp: Embind glue for inbetween/arclength.hpp.
//
// Curve lengths are Curve members on the JS side (curve.length(), curve.measure()); the
// table is its own owned object, holding its own copy of the curve.
#include "common.hpp"

#include "inbetween/arclength.hpp"

namespace inbetween::wasm {
namespace {

using JsCurve = Owned<Curve>;
using JsTable = Owned<ArcLengthTable>;

IntegrationOptions integration(double tolerance) {
    IntegrationOptions o;
    o.tolerance = tolerance;
    return o;
}

// { length, errorEstimate, panels }
val measure(const JsCurve& c, double u1, double u2, double tolerance) {
    const LengthResult r = arcLength(c.value, u1, u2, integration(tolerance));
    val out = val::object();
    out.set("length", r.length);
    out.set("errorEstimate", r.errorEstimate);
    out.set("panels", r.panels);
    return out;
}

double curveLength(const JsCurve& c, double u1, double u2, double tolerance) {
    return arcLength(c.value, u1, u2, integration(tolerance)).length;
}

constexpr std::pair<const char*, TableMethod> kMethods[] = {{"adaptive", TableMethod::Adaptive},
                                                            {"forward", TableMethod::ForwardDifference}};

JsTable makeTable(const JsCurve& c, val method, int samples, double tolerance) {
    ArcLengthTableOptions o;
    o.method = enumArg(method, "options.method", kMethods);
    o.samples = samples;
    o.tolerance = tolerance;
    return JsTable(ArcLengthTable(c.value, o));
}

int dim(const JsTable& t) { return t.value.curve().dim(); }
double length(const JsTable& t) { return t.value.length(); }
double tolerance(const JsTable& t) { return t.value.tolerance(); }
double errorEstimate(const JsTable& t) { return t.value.errorEstimate(); }
double certifiedShare(const JsTable& t) { return t.value.certifiedShare(); }
int method(const JsTable& t) {
    return t.value.method() == TableMethod::ForwardDifference ? 1 : 0;
}

double distance(const JsTable& t, double u) {
    return t.value.distance(u);
}
double interpolate(const JsTable& t, double u) {
    return t.value.interpolate(u);
}
double parameter(const JsTable& t, double s) {
    return t.value.parameter(s);
}
double parameterAtFraction(const JsTable& t, double f) {
    return t.value.parameterAtFraction(f);
}

// The batch path, as Curve.points: one copy in, one copy out.
val parameters(const JsTable& t, val ss, val out) {
    Scratch& s = scratch();
    const std::size_t n = lengthOf(ss);
    if (s.out.size() < n) s.out.resize(n);
    copyIn(ss, s.in);
    t.value.parameters(s.in.data(), n, s.out.data());
    return copyOut(s.out.data(), n, out);
}

void parametersHeap(const JsTable& t, double ss, double n, double out) {
    t.value.parameters(heapIn(ss), static_cast<std::size_t>(n), heapOut(out));
}

val pointAt(const JsTable& t, double s) {
    return toArray(t.value.pointAt(s), t.value.curve().dim());
}
val pointAtFraction(const JsTable& t, double f) {
    return toArray(t.value.pointAtFraction(f), t.value.curve().dim());
}
val spacedParameters(const JsTable& t, int n) {
    return copyOut(t.value.spacedParameters(n));
}
val spacedPoints(const JsTable& t, int n) {
    return copyOut(t.value.spacedPoints(n), t.value.curve().dim());
}

// { u: Float64Array, s: Float64Array }
val entries(const JsTable& t) {
    const auto& e = t.value.entries();
    std::vector<double> u(e.size()), s(e.size());
    for (std::size_t i = 0; i < e.size(); ++i) {
        u[i] = e[i].u;
        s[i] = e[i].s;
    }
    val out = val::object();
    out.set("u", copyOut(u));
    out.set("s", copyOut(s));
    return out;
}

}  // namespace
}  // namespace inbetween::wasm

EMSCRIPTEN_BINDINGS(inbetween_arclength) {
    using namespace emscripten;
    using namespace inbetween::wasm;

    IB_CLASS(JsTable, "ArcLengthTable")
        .method<&dim>("dim")
        .method<&length>("length")
        .method<&tolerance>("tolerance")
        .method<&errorEstimate>("errorEstimate")
        .method<&certifiedShare>("certifiedShare")
        .method<&method>("method")
        .method<&distance>("distance")
        .method<&interpolate>("interpolate")
        .method<&parameter>("parameter")
        .method<&parameters>("parameters")
        .method<&parametersHeap>("parametersHeap")
        .method<&parameterAtFraction>("parameterAtFraction")
        .method<&pointAt>("pointAt")
        .method<&pointAtFraction>("pointAtFraction")
        .method<&spacedParameters>("spacedParameters")
        .method<&spacedPoints>("spacedPoints")
        .method<&entries>("entries");

    IB_FUNCTION_AS("arcLengthTable", makeTable, "Curve.arcLength");
    IB_FUNCTION_AS("curveLength", curveLength, "Curve.length");
    IB_FUNCTION_AS("measure", measure, "Curve.measure");
}
