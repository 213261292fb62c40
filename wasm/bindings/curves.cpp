// SPDX-License-Identifier: MIT
// wasm/bindings/curves.cpp: Embind glue for inbetween/curves.hpp.
//
// The JS layer (wasm/js/curves.js) has already checked types and shapes and hands over flat
// Float64Arrays plus dim; the core checks the values. Factories return an Owned<Curve> that
// the JS wrapper disposes.
#include "common.hpp"

#include "inbetween/curves.hpp"

namespace inbetween::wasm {
namespace {

using JsCurve = Owned<Curve>;

PointList pointList(const val& flat, int dim) {
    const std::vector<double> v = toVector(flat);
    // dim is 2 or 3 (checked in JS); the PointList constructor checks it again.
    const std::size_t count = dim > 0 ? v.size() / static_cast<std::size_t>(dim) : 0;
    return PointList(v.data(), count, dim);
}

// ---- factories -----------------------------------------------------------------------------

JsCurve makeHermite(val points, val tangents, int dim, bool closed) {
    HermiteOptions o;
    o.closed = closed;
    return JsCurve(hermite(pointList(points, dim), pointList(tangents, dim), o));
}

JsCurve makeCardinal(val points, int dim, double tension, bool closed) {
    CardinalOptions o;
    o.tension = tension;
    o.closed = closed;
    return JsCurve(cardinal(pointList(points, dim), o));
}

JsCurve makeCatmullRom(val points, int dim, double alpha, bool closed) {
    CatmullRomOptions o;
    o.alpha = alpha;
    o.closed = closed;
    return JsCurve(catmullRom(pointList(points, dim), o));
}

JsCurve makeKochanekBartels(val points, int dim, double tension, double continuity,
                            double bias, bool closed) {
    KochanekBartelsOptions o;
    o.tension = tension;
    o.continuity = continuity;
    o.bias = bias;
    o.closed = closed;
    return JsCurve(kochanekBartels(pointList(points, dim), o));
}

JsCurve makeNaturalCubic(val points, int dim, bool closed) {
    NaturalCubicOptions o;
    o.closed = closed;
    return JsCurve(naturalCubic(pointList(points, dim), o));
}

JsCurve makeBezier(val points, int dim, bool closed) {
    BezierOptions o;
    o.closed = closed;
    return JsCurve(bezier(pointList(points, dim), o));
}

// knots: an empty Float64Array means "generate" (see BSplineOptions).
JsCurve makeBSpline(val points, int dim, int degree, val knots, bool clamped, bool closed) {
    BSplineOptions o;
    o.degree = degree;
    o.knots = toVector(knots);
    o.clamped = clamped;
    o.closed = closed;
    return JsCurve(bspline(pointList(points, dim), o));
}

double basis(val knots, int degree, int i, double t) {
    return bsplineBasis(toVector(knots), degree, i, t);
}

val knotsFor(int count, int degree, bool clamped) {
    return copyOut(uniformKnots(count, degree, clamped));
}

// ---- Curve members -------------------------------------------------------------------------

int dim(const JsCurve& c) { return c.value.dim(); }
int degree(const JsCurve& c) { return c.value.degree(); }
int segments(const JsCurve& c) { return c.value.segments(); }
bool closed(const JsCurve& c) { return c.value.closed(); }
double uMin(const JsCurve& c) { return c.value.uMin(); }
double uMax(const JsCurve& c) { return c.value.uMax(); }
double sizeScale(const JsCurve& c) { return c.value.sizeScale(); }
val breakpoints(const JsCurve& c) { return copyOut(c.value.breakpoints()); }

val point(const JsCurve& c, double u) {
    return toArray(c.value.point(u), c.value.dim());
}

val derivative(const JsCurve& c, double u, int order) {
    return toArray(c.value.derivative(u, order), c.value.dim());
}

double curvature(const JsCurve& c, double u) {
    return c.value.curvature(u);
}

// The fast path: one copy in, one loop in C++, one copy out (into `out` when given).
val points(const JsCurve& c, val us, val out) {
    Scratch& s = scratch();
    const std::size_t n = lengthOf(us);
    const std::size_t m = n * static_cast<std::size_t>(c.value.dim());
    if (s.out.size() < m) s.out.resize(m);
    copyIn(us, s.in);  // after the resize: the view must see the current memory
    c.value.points(s.in.data(), n, s.out.data());
    return copyOut(s.out.data(), m, out);
}

val derivatives(const JsCurve& c, val us, int order, val out) {
    Scratch& s = scratch();
    const std::size_t n = lengthOf(us);
    const std::size_t m = n * static_cast<std::size_t>(c.value.dim());
    if (s.out.size() < m) s.out.resize(m);
    copyIn(us, s.in);
    c.value.derivatives(s.in.data(), n, order, s.out.data());
    return copyOut(s.out.data(), m, out);
}

// The zero-copy path (Float64Buffer): us and out are heap addresses (common.hpp, heapIn).
void pointsHeap(const JsCurve& c, double us, double n, double out) {
    c.value.points(heapIn(us), static_cast<std::size_t>(n), heapOut(out));
}

void derivativesHeap(const JsCurve& c, double us, double n, int order, double out) {
    c.value.derivatives(heapIn(us), static_cast<std::size_t>(n), order, heapOut(out));
}

val bezierControlPoints(const JsCurve& c, int segment) {
    return copyOut(c.value.bezierControlPoints(segment), c.value.dim());
}

val powerCoefficients(const JsCurve& c, int segment) {
    return copyOut(c.value.powerCoefficients(segment), c.value.dim());
}

int segmentAt(const JsCurve& c, double u) {
    return c.value.segmentAt(u);
}

double localParameter(const JsCurve& c, double u, int segment) {
    return c.value.localParameter(u, segment);
}

// [{ u, continuity: 'none' | 'C0' | 'G1' | 'C1' | 'C2' }]
val continuity(const JsCurve& c, double relTolerance) {
    val list = val::array();
    int i = 0;
    for (const KnotContinuity& k : c.value.continuity(relTolerance)) {
        val entry = val::object();
        entry.set("u", k.u);
        entry.set("continuity", std::string(toString(k.continuity)));
        list.set(i++, entry);
    }
    return list;
}

}  // namespace
}  // namespace inbetween::wasm

EMSCRIPTEN_BINDINGS(inbetween_curves) {
    using namespace emscripten;
    using namespace inbetween::wasm;

    IB_CLASS(JsCurve, "Curve")
        .method<&dim>("dim")
        .method<&degree>("degree")
        .method<&segments>("segments")
        .method<&closed>("closed")
        .method<&uMin>("uMin")
        .method<&uMax>("uMax")
        .method<&sizeScale>("sizeScale")
        .method<&breakpoints>("breakpoints")
        .method<&point>("point")
        .method<&points>("points")
        .method<&pointsHeap>("pointsHeap")
        .method<&derivative>("derivative")
        .method<&derivatives>("derivatives")
        .method<&derivativesHeap>("derivativesHeap")
        .method<&curvature>("curvature")
        .method<&bezierControlPoints>("bezierControlPoints", "segment")
        .method<&powerCoefficients>("powerCoefficients", "segment")
        .method<&segmentAt>("segmentAt")
        .method<&localParameter>("localParameter")
        .method<&continuity>("continuity");

    IB_FUNCTION("hermite", makeHermite);
    IB_FUNCTION("cardinal", makeCardinal);
    IB_FUNCTION("catmullRom", makeCatmullRom);
    IB_FUNCTION("kochanekBartels", makeKochanekBartels);
    IB_FUNCTION("naturalCubic", makeNaturalCubic);
    IB_FUNCTION("bezier", makeBezier);
    IB_FUNCTION("bspline", makeBSpline);
    IB_FUNCTION("bsplineBasis", basis);
    IB_FUNCTION("uniformKnots", knotsFor);
}
