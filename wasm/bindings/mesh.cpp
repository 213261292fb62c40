// SPDX-License-Identifier: MIT
// wasm/bindings/mesh.cpp: Embind glue for inbetween/mesh.hpp.
//
// The JS layer (wasm/js/mesh.js) checks types and shapes (meshdata.js) and the generator
// options; the core checks values. A mesh crosses once, into an Owned<MeshState> ("MeshHandle")
// that the JS Mesh wraps; its positions and triangles are copied out once for the JS side.
#include "mesh_io.hpp"
#include "mesh_state.hpp"

namespace inbetween::wasm {
namespace {

JsMesh makeJsMesh(val positions, val triangles) {
    return JsMesh(MeshState(meshIn(positions, triangles, "mesh")));
}

TerrainOptions terrainOptions(double size, int resolution, double seed, double height, int octaves) {
    TerrainOptions o;
    o.size = size;
    o.resolution = resolution;
    o.seed = static_cast<std::uint32_t>(seed);  // an integer in [0, 2^32), checked in JS
    o.height = height;
    o.octaves = octaves;
    return o;
}

JsMesh jsTerrain(double size, int resolution, double seed, double height, int octaves) {
    return JsMesh(MeshState(terrain(terrainOptions(size, resolution, seed, height, octaves))));
}
double jsTerrainHeight(double size, int resolution, double seed, double height, int octaves, double x, double z) {
    return terrainHeight(terrainOptions(size, resolution, seed, height, octaves), x, z);
}
JsMesh jsPlaneGrid(double w, double d, int nx, int nz) {
    return JsMesh(MeshState(planeGrid(w, d, nx, nz)));
}
JsMesh jsCube(double size, int n) {
    return JsMesh(MeshState(cube(size, n)));
}
JsMesh jsUvSphere(double r, int segments, int rings) {
    return JsMesh(MeshState(uvSphere(r, segments, rings)));
}
JsMesh jsTorus(double R, double r, int radial, int tubular) {
    return JsMesh(MeshState(torus(R, r, radial, tubular)));
}
JsMesh jsCylinder(double r, double h, int segments, int stacks, bool capped) {
    return JsMesh(MeshState(cylinder(r, h, segments, stacks, capped)));
}

val positions(const JsMesh& m) { return positionsOut(m.value.mesh->positions); }
val triangles(const JsMesh& m) { return trianglesOut(m.value.mesh->triangles); }
val vNormals(const JsMesh& m) { return positionsOut(vertexNormals(*m.value.mesh)); }
val fNormals(const JsMesh& m) { return positionsOut(faceNormals(*m.value.mesh)); }

val topologyOf(const JsMesh& m) {
    const MeshTopology& t = m.value.topo();
    val o = val::object();
    o.set("closed", t.isClosed());
    o.set("manifold", t.isManifold());
    o.set("eulerCharacteristic", t.eulerCharacteristic());
    o.set("components", t.componentCount());
    o.set("edges", static_cast<double>(t.edgeCount()));
    o.set("boundaryEdges", static_cast<double>(t.boundaryEdgeCount()));
    o.set("nonManifoldEdges", static_cast<double>(t.nonManifoldEdgeCount()));
    return o;
}

val neighbours(const JsMesh& m) {  // 3 per triangle, -1 on a boundary / non-manifold edge
    const MeshTopology& t = m.value.topo();
    std::vector<double> out(3 * t.triangleCount());
    for (std::size_t i = 0; i < t.triangleCount(); ++i)
        for (int e = 0; e < 3; ++e) out[3 * i + e] = static_cast<double>(t.neighbour(i, e));
    return copyOut(out);
}

val boundsOf(const JsMesh& m) {
    const auto b = bounds(*m.value.mesh);
    val o = val::object();
    o.set("min", toArray(b[0], 3));
    o.set("max", toArray(b[1], 3));
    return o;
}

}  // namespace

EMSCRIPTEN_BINDINGS(inbetween_mesh) {
    using namespace emscripten;
    IB_CLASS_AS(JsMesh, "MeshHandle", "Mesh")
        .method<&positions>("positions")
        .method<&triangles>("triangles")
        .method<&vNormals>("vertexNormals")
        .method<&fNormals>("faceNormals")
        .method<&topologyOf>("topology")
        .method<&neighbours>("neighbours")
        .method<&boundsOf>("bounds");
    IB_FUNCTION_AS("meshMake", makeJsMesh, "mesh");
    IB_FUNCTION_AS("meshTerrain", jsTerrain, "terrain");
    IB_FUNCTION_AS("meshTerrainHeight", jsTerrainHeight, "terrainHeight");
    IB_FUNCTION_AS("meshPlaneGrid", jsPlaneGrid, "planeGrid");
    IB_FUNCTION_AS("meshCube", jsCube, "cube");
    IB_FUNCTION_AS("meshUvSphere", jsUvSphere, "uvSphere");
    IB_FUNCTION_AS("meshTorus", jsTorus, "torus");
    IB_FUNCTION_AS("meshCylinder", jsCylinder, "cylinder");
}

}  // namespace inbetween::wasm
