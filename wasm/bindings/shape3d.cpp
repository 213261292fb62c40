// SPDX-License-Identifier: MIT
// wasm/bindings/shape3d.cpp: Embind glue for inbetween/shape3d.hpp.
//
// The JS layer (wasm/js/shape3d.js) checks types and shapes and hands over flat typed
// arrays (meshArrays); the core checks the values. The interpolators are Owned<T> handles.
#include "common.hpp"
#include "mesh_io.hpp"

#include "inbetween/shape3d.hpp"

namespace inbetween::wasm {
namespace {

using JsStar = Owned<StarInterpolator>;
using JsAxial = Owned<AxialInterpolator>;
using JsSphere = Owned<SphereMapInterpolator>;

val vec(const glm::dvec3& p) { return toArray(p, 3); }

val kernelOut(const KernelResult& k) {
    val o = val::object();
    o.set("starShaped", k.starShaped);
    o.set("point", vec(k.point));
    o.set("clearance", k.clearance);
    return o;
}

val frameOut(const AxisFrame& f) {
    val o = val::object();
    o.set("origin", vec(f.origin));
    o.set("x", vec(f.x));
    o.set("y", vec(f.y));
    o.set("z", vec(f.z));
    o.set("hMin", f.hMin);
    o.set("hMax", f.hMax);
    return o;
}

std::vector<glm::dvec3> points3(const val& flat) {
    const std::vector<double> v = toVector(flat);
    std::vector<glm::dvec3> p(v.size() / 3);
    for (std::size_t i = 0; i < p.size(); ++i) p[i] = {v[3 * i], v[3 * i + 1], v[3 * i + 2]};
    return p;
}

// ---- free functions ------------------------------------------------------------------------

val kernel(val p, val t) {
    return kernelOut(starKernel(meshIn(p, t, "starKernel: mesh")));
}

val directions(int n) {
    return meshOut(sphereDirections(n));
}

val makeStarShape(double radius, int spikes, double spike, int directions) {
    return meshOut(starShape(radius, spikes, spike, directions));
}

val makeVase(double height, int segments, int stacks) {
    return meshOut(vase(height, segments, stacks));
}

val makeCharacter(double height, int directions) {
    return meshOut(character(height, directions));
}

constexpr std::pair<const char*, SphereMapping> kMappings[] = {{"auto", SphereMapping::Auto},
                                                               {"central", SphereMapping::Central},
                                                               {"relaxation", SphereMapping::Relaxation},
                                                               {"split", SphereMapping::Split}};

SphereMapOptions mapOptions(const val& mapping) {
    SphereMapOptions o;
    o.mapping = enumArg(mapping, "options.mapping", kMappings);
    return o;
}

const char* mappingName(SphereMapping m) {
    switch (m) {
        case SphereMapping::Central: return "central";
        case SphereMapping::Relaxation: return "relaxation";
        case SphereMapping::Split: return "split";
        default: return "auto";
    }
}

val mapSphere(val p, val t, val mapping) {
    const SphereMap s = sphereMap(meshIn(p, t, "sphereMap: mesh"), mapOptions(mapping));
    val o = val::object();
    o.set("positions", positionsOut(s.positions));
    o.set("center", vec(s.center));
    o.set("method", s.method);
    o.set("mapping", std::string(mappingName(s.mapping)));
    return o;
}

val splitSphere(val p, val t) {
    const SphereSplit s = sphereSplit(meshIn(p, t, "sphereSplit: mesh"));
    val o = val::object();
    o.set("loop", val(emscripten::typed_memory_view(s.loop.size(), s.loop.data())).call<val>("slice"));
    o.set("loopFractions", copyOut(s.loopFractions));
    o.set("back", val(emscripten::typed_memory_view(s.back.size(), s.back.data())).call<val>("slice"));
    std::vector<double> plane(2 * s.plane.size());
    for (std::size_t i = 0; i < s.plane.size(); ++i) {
        plane[2 * i] = s.plane[i].x;
        plane[2 * i + 1] = s.plane[i].y;
    }
    o.set("plane", copyOut(plane));
    o.set("latitude", s.latitude);
    o.set("attempt", s.attempt);
    o.set("solverIterations", static_cast<double>(s.solverIterations));
    return o;
}

val associate(val a, val b, bool closed) {
    const Association as = associateByDistance(points3(a), points3(b), closed);
    val o = val::object();
    o.set("a", positionsOut(as.a));
    o.set("b", positionsOut(as.b));
    o.set("fractions", copyOut(as.fractions));
    return o;
}

// ---- interpolators -------------------------------------------------------------------------

JsStar makeStar(val pa, val ta, val pb, val tb, int directions) {
    StarOptions o;
    o.directions = directions;
    return JsStar(StarInterpolator(meshIn(pa, ta, "starInterpolator: meshA"),
                                   meshIn(pb, tb, "starInterpolator: meshB"), o));
}

template <class T>
val positionsAt(const T& h, double t, val out) {
    const Mesh m = h.value.at(t);
    return copyOut(reinterpret_cast<const double*>(m.positions.data()), 3 * m.positions.size(), out);
}

template <class T>
val at(const T& h, double t) {
    return meshOut(h.value.at(t));
}

template <class T>
val triangles(const T& h) {
    return trianglesOut(h.value.triangles());
}

val starInfo(const JsStar& h) {
    val o = val::object();
    o.set("kernelA", kernelOut(h.value.kernelA()));
    o.set("kernelB", kernelOut(h.value.kernelB()));
    o.set("directions", positionsOut(h.value.directions()));
    o.set("radiiA", copyOut(h.value.radiiA()));
    o.set("radiiB", copyOut(h.value.radiiB()));
    o.set("vertexCount", static_cast<double>(h.value.vertexCount()));
    return o;
}

JsAxial makeAxial(val pa, val ta, val pb, val tb, int slices, int rays, bool contours, val axisA, val axisB) {
    AxialOptions o;
    o.slices = slices;
    o.rays = rays;
    o.sampling = contours ? SliceSampling::Contours : SliceSampling::Rays;
    if (!axisA.isUndefined()) o.axisA = points3(axisA).at(0);
    if (!axisB.isUndefined()) o.axisB = points3(axisB).at(0);
    return JsAxial(AxialInterpolator(meshIn(pa, ta, "axialInterpolator: meshA"),
                                     meshIn(pb, tb, "axialInterpolator: meshB"), o));
}

val axialInfo(const JsAxial& h) {
    val o = val::object();
    o.set("frameA", frameOut(h.value.frameA()));
    o.set("frameB", frameOut(h.value.frameB()));
    o.set("slices", h.value.slices());
    o.set("rays", h.value.rays());
    return o;
}

JsSphere makeSphere(val pa, val ta, val pb, val tb, val mapping) {
    return JsSphere(SphereMapInterpolator(meshIn(pa, ta, "sphereMapInterpolator: meshA"),
                                          meshIn(pb, tb, "sphereMapInterpolator: meshB"), mapOptions(mapping)));
}

val sphereTriangles(const JsSphere& h) { return trianglesOut(h.value.merged().triangles); }

val sphereInfo(const JsSphere& h) {
    const auto& s = h.value;
    val o = val::object();
    o.set("merged", positionsOut(s.merged().positions));
    o.set("positionsA", positionsOut(s.positionsA()));
    o.set("positionsB", positionsOut(s.positionsB()));
    o.set("mapA", positionsOut(s.mapA().positions));
    o.set("mapB", positionsOut(s.mapB().positions));
    o.set("centerA", vec(s.mapA().center));
    o.set("centerB", vec(s.mapB().center));
    o.set("mappingA", std::string(mappingName(s.mapA().mapping)));
    o.set("mappingB", std::string(mappingName(s.mapB().mapping)));
    o.set("intersections", static_cast<double>(s.intersectionCount()));
    o.set("steiner", static_cast<double>(s.steinerCount()));
    o.set("perturbation", s.perturbation());
    o.set("vertexCount", static_cast<double>(s.merged().positions.size()));
    return o;
}

}  // namespace
}  // namespace inbetween::wasm

EMSCRIPTEN_BINDINGS(inbetween_shape3d) {
    using namespace emscripten;
    using namespace inbetween::wasm;

    IB_FUNCTION_AS("shape3dStarKernel", kernel, "starKernel");
    IB_FUNCTION_AS("shape3dSphereDirections", directions, "sphereDirections");
    IB_FUNCTION_AS("shape3dStarShape", makeStarShape, "starShape");
    IB_FUNCTION_AS("shape3dVase", makeVase, "vase");
    IB_FUNCTION_AS("shape3dCharacter", makeCharacter, "character");
    IB_FUNCTION_AS("shape3dSphereMap", mapSphere, "sphereMap");
    IB_FUNCTION_AS("shape3dSphereSplit", splitSphere, "sphereSplit");
    IB_FUNCTION_AS("shape3dAssociate", associate, "associateByDistance");
    IB_FUNCTION_AS("shape3dMakeStar", makeStar, "starInterpolator");
    IB_FUNCTION_AS("shape3dMakeAxial", makeAxial, "axialInterpolator");
    IB_FUNCTION_AS("shape3dMakeSphere", makeSphere, "sphereMapInterpolator");

    IB_CLASS_AS(JsStar, "StarInterpolatorHandle", "StarInterpolator")
        .method<&at<JsStar>>("at")
        .method<&positionsAt<JsStar>>("positionsAt")
        .method<&triangles<JsStar>>("triangles")
        .method<&starInfo>("info");
    IB_CLASS_AS(JsAxial, "AxialInterpolatorHandle", "AxialInterpolator")
        .method<&at<JsAxial>>("at")
        .method<&positionsAt<JsAxial>>("positionsAt")
        .method<&triangles<JsAxial>>("triangles")
        .method<&axialInfo>("info");
    IB_CLASS_AS(JsSphere, "SphereMapInterpolatorHandle", "SphereMapInterpolator")
        .method<&at<JsSphere>>("at")
        .method<&positionsAt<JsSphere>>("positionsAt")
        .method<&sphereTriangles>("triangles")
        .method<&sphereInfo>("info");
}
