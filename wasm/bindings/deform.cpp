// SPDX-License-Identifier: MIT
// wasm/bindings/deform.cpp: Embind glue for inbetween/deform.hpp.
//
// The JS layer (wasm/js/deform.js) has checked types, shapes and option names and hands over
// flat Float64Arrays (3 numbers per vertex for warp and the global deformations, 2 per point
// for the grid and polyline deformers), a mesh as positions + triangles (triangles null for
// bare points) and each global deformation step as a plain object with every field filled
// in. The core checks the values. The deformers are Owned<T> that the JS wrappers dispose.
#include "common.hpp"
#include "mesh_io.hpp"

#include "inbetween/deform.hpp"
#include "inbetween/errors.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <variant>

namespace inbetween::wasm {
namespace {

using glm::dvec2;
using glm::dvec3;
using JsGrid = Owned<GridDeformer>;
using JsPolyline = Owned<PolylineDeformer>;

std::vector<dvec3> points3(const val& flat) {
    std::vector<double> v;
    copyIn(flat, v);
    std::vector<dvec3> p(v.size() / 3);
    for (std::size_t i = 0; i < p.size(); ++i) p[i] = {v[3 * i], v[3 * i + 1], v[3 * i + 2]};
    return p;
}

std::vector<dvec2> points2(const val& flat) {
    std::vector<double> v;
    copyIn(flat, v);
    std::vector<dvec2> p(v.size() / 2);
    for (std::size_t i = 0; i < p.size(); ++i) p[i] = {v[2 * i], v[2 * i + 1]};
    return p;
}

// Points out as interleaved numbers: into `out` (a Float64Array or Float32Array the JS layer
// has checked to be long enough) or, when it is undefined, a fresh Float64Array.
val out3(const std::vector<dvec3>& p, const val& out = val::undefined()) {
    return copyOut(reinterpret_cast<const double*>(p.data()), 3 * p.size(), out);
}

val out2(const std::vector<dvec2>& p, const val& out = val::undefined()) {
    return copyOut(reinterpret_cast<const double*>(p.data()), 2 * p.size(), out);
}

val pair(dvec2 p) {
    val a = val::array();
    a.set(0, p.x);
    a.set(1, p.y);
    return a;
}

dvec3 vec3(const val& flat) {
    const std::vector<double> v = toVector(flat);
    return v.size() >= 3 ? dvec3(v[0], v[1], v[2]) : dvec3(0.0);
}

// ---- warp --------------------------------------------------------------------------------

constexpr std::pair<const char*, WarpMetric> kMetrics[] = {
    {"hops", WarpMetric::Hops}, {"euclidean", WarpMetric::Euclidean}, {"edges", WarpMetric::Edges}};

WarpOptions warpOptions(const val& metric, int hops, double radius, double k) {
    WarpOptions o;
    o.metric = enumArg(metric, "options.metric", kMetrics);
    o.hops = hops;
    o.radius = radius;
    o.k = k;
    return o;
}

std::vector<double> weights(const val& positions, const val& triangles, int seed, const val& metric, int hops,
                            double radius, double k) {
    if (seed < 0) throw InvalidArgument("warp: seed must be a vertex index >= 0 (got " + std::to_string(seed) + ")");
    if (triangles.isNull()) return warpWeights(points3(positions), static_cast<std::size_t>(seed), radius, k);
    return warpWeights(meshIn(positions, triangles, "warp"), static_cast<std::size_t>(seed),
                       warpOptions(metric, hops, radius, k));
}

val jsWarp(val positions, val triangles, int seed, val displacement, val metric, int hops, double radius,
           double k, val out) {
    return guard([&] {
        const dvec3 d = vec3(displacement);
        if (!(std::isfinite(d.x) && std::isfinite(d.y) && std::isfinite(d.z)))
            throw InvalidArgument("warp: displacement must be finite");
        const std::vector<double> w = weights(positions, triangles, seed, metric, hops, radius, k);
        std::vector<double> p;
        copyIn(positions, p);
        for (std::size_t i = 0; i < w.size(); ++i)
            for (int c = 0; c < 3; ++c) p[3 * i + c] += w[i] * d[c];
        return copyOut(p.data(), p.size(), out);
    });
}

val jsWarpWeights(val positions, val triangles, int seed, const val& metric, int hops, double radius, double k) {
    return copyOut(weights(positions, triangles, seed, metric, hops, radius, k));
}

double jsWarpAttenuation(double x, double k) {
    return warpAttenuation(x, k);
}

// ---- global deformations -------------------------------------------------------------------

// A step object from deform.js: { type: 0 taper | 1 twist | 2 bend, axis, origin (Float64Array
// of 3), taper: profile (Float64Array of 2n), smooth; twist / bend: rate; bend: direction,
// center, regionMin, regionMax (+-Infinity when unbounded) }.
GlobalDeformation::Step step(const val& s) {
    const int type = s["type"].as<int>();
    DeformAxis axis{vec3(s["axis"]), vec3(s["origin"])};
    if (type == 0) {
        Taper t;
        t.axis = axis;
        const std::vector<double> k = toVector(s["profile"]);
        t.profile.resize(k.size() / 2);
        for (std::size_t i = 0; i < t.profile.size(); ++i) t.profile[i] = {k[2 * i], k[2 * i + 1]};
        t.interpolation = s["smooth"].as<bool>() ? ProfileInterpolation::Smooth : ProfileInterpolation::Linear;
        return t;
    }
    if (type == 1) {
        Twist t;
        t.axis = axis;
        t.rate = s["rate"].as<double>();
        return t;
    }
    Bend b;
    b.axis = axis;
    b.direction = vec3(s["direction"]);
    b.rate = s["rate"].as<double>();
    b.center = s["center"].as<double>();
    b.regionMin = s["regionMin"].as<double>();
    b.regionMax = s["regionMax"].as<double>();
    return b;
}

// single: one step through taper / twist / bend (their names in messages); else a chain.
// The chain's steps and vertices; `fn` is the JS function called (taper, twist, bend or
// deformChain), which the core's messages are given in place of its own names.
val applyChain(val vertices, val steps, bool single, val out) {
    const std::vector<dvec3> v = points3(vertices);
    const std::size_t n = lengthOf(steps);
    if (n > kMaxDeformSteps)  // before reading them
        throw InvalidArgument("deformChain: steps must number <= " + std::to_string(kMaxDeformSteps) + " (got " +
                              std::to_string(n) + ")");
    if (single && n == 1) {
        const GlobalDeformation::Step s = step(steps[0]);
        if (const auto* t = std::get_if<Taper>(&s)) return out3(taper(v, *t), out);
        if (const auto* w = std::get_if<Twist>(&s)) return out3(twist(v, *w), out);
        return out3(bend(v, std::get<Bend>(s)), out);
    }
    std::vector<GlobalDeformation::Step> list;
    for (std::size_t i = 0; i < n; ++i) list.push_back(step(steps[i]));
    return out3(GlobalDeformation(std::move(list)).apply(v), out);
}

val jsDeformChain(val vertices, val steps, bool single, val out, val fnName) {
    const std::string fn = fnName.as<std::string>();
    try {
        return applyChain(vertices, steps, single, out);
    } catch (const InvalidArgument& e) {
        throw InvalidArgument(jsMessage(fn.c_str(), e.what()));
    }
}

// ---- grid ----------------------------------------------------------------------------------

JsGrid makeGridDeformer(double ox, double oy, double w, double h, int nx, int ny, bool extrapolate) {
    return JsGrid(GridDeformer(dvec2(ox, oy), dvec2(w, h), nx, ny,
                               extrapolate ? GridOutside::Extrapolate : GridOutside::Keep));
}

int gridCellsX(const JsGrid& g) { return g.value.cellsX(); }
int gridCellsY(const JsGrid& g) { return g.value.cellsY(); }
val gridOrigin(const JsGrid& g) { return pair(g.value.origin()); }
val gridSize(const JsGrid& g) { return pair(g.value.size()); }
bool gridExtrapolates(const JsGrid& g) { return g.value.outside() == GridOutside::Extrapolate; }
val gridVertex(const JsGrid& g, int i, int j) {
    return pair(g.value.vertex(i, j));
}
val gridRestVertex(const JsGrid& g, int i, int j) {
    return pair(g.value.restVertex(i, j));
}
val gridVertices(const JsGrid& g) { return out2(g.value.vertices()); }
void gridSetVertex(JsGrid& g, int i, int j, double x, double y) {
    g.value.setVertex(i, j, dvec2(x, y));
}
void gridSetVertices(JsGrid& g, val flat) {
    g.value.setVertices(points2(flat));
}
void gridReset(JsGrid& g) { g.value.reset(); }
val gridDeform(const JsGrid& g, val flat, val out) {
    return guard([&] { return out2(g.value.deform(points2(flat)), out); });
}
int gridEmbed(JsGrid& g, val flat) {
    g.value.embed(points2(flat));
    return static_cast<int>(g.value.embeddedCount());
}
val gridDeformed(const JsGrid& g) { return out2(g.value.deformed()); }

// ---- polyline ------------------------------------------------------------------------------

JsPolyline makePolylineDeformer(val flat) {
    return JsPolyline(PolylineDeformer(points2(flat)));
}

int polyVertexCount(const JsPolyline& p) { return static_cast<int>(p.value.vertexCount()); }
val polyPolyline(const JsPolyline& p) { return out2(p.value.polyline()); }
val polyBoundaries(const JsPolyline& p) {
    return out2(p.value.boundaries());
}
val polyRegions(const JsPolyline& p, val flat) {
    const std::vector<PolylineCoord> c = p.value.locate(points2(flat));
    std::vector<std::int32_t> seg(c.size());
    std::vector<double> along(c.size()), offset(c.size());
    for (std::size_t i = 0; i < c.size(); ++i) {
        seg[i] = c[i].segment;
        along[i] = c[i].along;
        offset[i] = c[i].offset;
    }
    val r = val::object();
    r.set("segment", val(emscripten::typed_memory_view(seg.size(), seg.data())).call<val>("slice"));
    r.set("along", copyOut(along));
    r.set("offset", copyOut(offset));
    return r;
}
val polyDeform(const JsPolyline& p, val points, val polyline, val out) {
    return guard([&] { return out2(p.value.deform(points2(points), points2(polyline)), out); });
}
int polyEmbed(JsPolyline& p, val flat) {
    p.value.embed(points2(flat));
    return static_cast<int>(p.value.embeddedCount());
}
val polyDeformed(const JsPolyline& p, val polyline) {
    return out2(p.value.deformed(points2(polyline)));
}

}  // namespace
}  // namespace inbetween::wasm

EMSCRIPTEN_BINDINGS(inbetween_deform) {
    using namespace emscripten;
    using namespace inbetween::wasm;

    IB_FUNCTION_AS("deformWarp", jsWarp, "warp");
    IB_FUNCTION_AS("deformWarpWeights", jsWarpWeights, "warpWeights");
    IB_FUNCTION_AS("deformWarpAttenuation", jsWarpAttenuation, "warpAttenuation");
    bindFunction<&jsDeformChain>("deformChain", nullptr);  // fn names the JS function

    IB_CLASS(JsGrid, "GridDeformer")
        .method<&gridCellsX>("cellsX")
        .method<&gridCellsY>("cellsY")
        .method<&gridOrigin>("origin")
        .method<&gridSize>("size")
        .method<&gridExtrapolates>("extrapolates")
        .method<&gridVertex>("vertex")
        .method<&gridRestVertex>("restVertex")
        .method<&gridVertices>("vertices")
        .method<&gridSetVertex>("setVertex")
        .method<&gridSetVertices>("setVertices")
        .method<&gridReset>("reset")
        .method<&gridDeform>("deform")
        .method<&gridEmbed>("embed")
        .method<&gridDeformed>("deformed");
    IB_FUNCTION_AS("makeGridDeformer", makeGridDeformer, "gridDeformer");

    IB_CLASS(JsPolyline, "PolylineDeformer")
        .method<&polyVertexCount>("vertexCount")
        .method<&polyPolyline>("polyline")
        .method<&polyBoundaries>("boundaries")
        .method<&polyRegions>("regions")
        .method<&polyDeform>("deform")
        .method<&polyEmbed>("embed")
        .method<&polyDeformed>("deformed");
    IB_FUNCTION_AS("makePolylineDeformer", makePolylineDeformer, "polylineDeformer");
}
