// SPDX-License-Identifier: MIT
// wasm/bindings/surface.cpp: Embind glue for inbetween/surface.hpp.
//
// Paths run on a MeshHandle (mesh_state.hpp), whose SurfaceMesh (topology + grid) is built on
// the first call and kept. Points cross as Float64Arrays of 3 (checked in JS); a path comes
// back as { points: Float64Array (3 per point), faces: Uint32Array, reason, steps, length,
// planePoint, planeNormal }.
#include "mesh_state.hpp"

namespace inbetween::wasm {
namespace {

glm::dvec3 vec3(const val& flat) {
    const std::vector<double> v = toVector(flat);
    return v.size() >= 3 ? glm::dvec3(v[0], v[1], v[2]) : glm::dvec3(0.0);
}

val pathOut(const SurfacePath& p) {
    val o = val::object();
    o.set("points", copyOut(p.points, 3));
    o.set("faces", val(emscripten::typed_memory_view(p.faces.size(), p.faces.data())).call<val>("slice"));
    o.set("reason", std::string(toString(p.end)));
    o.set("steps", static_cast<double>(p.steps));
    o.set("length", p.length);
    o.set("planePoint", toArray(p.planePoint, 3));
    o.set("planeNormal", toArray(p.planeNormal, 3));
    return o;
}

// normal: an empty array when not given; maxSteps 0: the default.
val jsSurfacePath(const JsMesh& m, val from, val to, val normal, double tolerance, double maxSteps) {
    SurfacePathOptions o;
    if (lengthOf(normal) >= 3) o.normal = vec3(normal);
    o.tolerance = tolerance;
    o.maxSteps = static_cast<std::size_t>(maxSteps);
    return pathOut(surfacePath(m.value.surf("surfacePath"), vec3(from), vec3(to), o));
}

val jsDownhillPath(const JsMesh& m, val from, val gravity, double tolerance, double maxSteps) {
    DownhillOptions o;
    o.gravity = vec3(gravity);
    o.tolerance = tolerance;
    o.maxSteps = static_cast<std::size_t>(maxSteps);
    return pathOut(downhillPath(m.value.surf("downhillPath"), vec3(from), o));
}

val jsClosestPoint(const JsMesh& m, val p) {
    const SurfaceHit h = m.value.surf("Mesh.closestPoint").closestPoint(vec3(p));
    val o = val::object();
    o.set("point", toArray(h.point, 3));
    o.set("triangle", h.triangle);
    o.set("barycentric", toArray(h.barycentric, 3));
    o.set("distance", h.distance);
    return o;
}

void jsPrepare(const JsMesh& m) {
    m.value.surf("Mesh.prepare");
}

}  // namespace

EMSCRIPTEN_BINDINGS(inbetween_surface) {
    using namespace emscripten;
    IB_FUNCTION("surfacePath", jsSurfacePath);
    IB_FUNCTION_AS("surfaceDownhillPath", jsDownhillPath, "downhillPath");
    IB_FUNCTION_AS("surfaceClosestPoint", jsClosestPoint, "Mesh.closestPoint");
    IB_FUNCTION_AS("surfacePrepare", jsPrepare, "Mesh.prepare");
}

}  // namespace inbetween::wasm
