// SPDX-License-Identifier: MIT
// inbetween/mesh.hpp: the indexed triangle mesh every 3D topic shares (paths on surfaces,
// deformation, free-form deformation, 3D shape interpolation), its connectivity, and
// procedural generators.
//
// A Mesh is plain data: positions and triangles of three vertex indices, counter-clockwise
// seen from outside (so the face normal (b - a) x (c - a) points out). makeMesh() checks it;
// MeshTopology is the adjacency built once from a checked mesh. Generators return closed
// meshes where the shape is closed (cube, sphere, torus, capped cylinder) with shared
// vertices (no duplicated seams), so their topology is what the shape's is.
#pragma once

#include <glm/vec3.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "inbetween/errors.hpp"

namespace inbetween {

using Triangle = std::array<std::uint32_t, 3>;

struct Mesh {
    std::vector<glm::dvec3> positions;
    std::vector<Triangle> triangles;
};

// A checked mesh: at least one triangle, finite positions, indices < positions.size(),
// three distinct indices per triangle. Throws InvalidArgument naming `fn` and the first
// offending position or triangle ("mesh: triangles[4] has index 12 (only 10 positions)").
// Zero-area triangles are allowed here (a height field may have them); algorithms that
// cannot use them say so in their own checks.
Mesh makeMesh(std::vector<glm::dvec3> positions, std::vector<Triangle> triangles,
              const char* fn = "mesh");
// The same checks on an existing mesh.
void checkMesh(const Mesh& mesh, const char* fn = "mesh");

// Unit face normals ((b - a) x (c - a) normalized; a zero-area face gets (0, 0, 0)).
std::vector<glm::dvec3> faceNormals(const Mesh& mesh);
// Unit vertex normals: area-weighted sum of the incident face normals ((0, 0, 0) for a
// vertex with no non-degenerate face).
std::vector<glm::dvec3> vertexNormals(const Mesh& mesh);
double triangleArea(const Mesh& mesh, std::size_t triangle);
// Axis-aligned bounds of the positions: {min, max}.
std::array<glm::dvec3, 2> bounds(const Mesh& mesh);

// Edges, face neighbours across edges and vertex rings, built once (O(n log n)).
class MeshTopology {
public:
    explicit MeshTopology(const Mesh& mesh);  // checks the mesh first

    std::size_t vertexCount() const;
    std::size_t triangleCount() const;
    std::size_t edgeCount() const;  // undirected edges

    // The triangle across edge e of triangle t (edge e runs from corner e to corner
    // (e + 1) % 3), or -1 on a boundary edge or a non-manifold edge (more than two faces).
    std::int64_t neighbour(std::size_t t, int e) const;
    // The vertices joined to v by an edge, ascending, no repeats.
    const std::vector<std::uint32_t>& vertexNeighbours(std::size_t v) const;
    // The triangles that use v, ascending.
    const std::vector<std::uint32_t>& vertexTriangles(std::size_t v) const;

    std::size_t boundaryEdgeCount() const;     // edges with exactly one face
    std::size_t nonManifoldEdgeCount() const;  // edges with more than two faces
    bool isClosed() const;                     // no boundary and no non-manifold edge
    // Every edge has one or two faces, two faces on an edge use it in opposite directions
    // (consistent orientation) and every vertex's faces form a single fan.
    bool isManifold() const;
    int eulerCharacteristic() const;  // V - E + F, over the vertices used by some triangle
    int componentCount() const;       // connected components of the face graph

private:
    std::vector<std::int64_t> neighbours_;                // 3 per triangle
    std::vector<std::vector<std::uint32_t>> vertexNeighbours_;
    std::vector<std::vector<std::uint32_t>> vertexTriangles_;
    std::size_t edges_ = 0, boundaryEdges_ = 0, nonManifoldEdges_ = 0;
    bool consistentlyOriented_ = true, singleFans_ = true;
    int usedVertices_ = 0, components_ = 0;
};

// ---- generators ------------------------------------------------------------------------
// Sizes must be finite and > 0; counts within the stated ranges (throws otherwise).

struct TerrainOptions {
    double size = 10.0;        // square [-size/2, size/2]^2 in x and z; y is up
    int resolution = 64;       // quads per side, 1..2048 ((resolution + 1)^2 vertices)
    std::uint32_t seed = 1;    // value-noise seed (mulberry32)
    double height = 1.5;       // peak-to-peak amplitude scale
    int octaves = 4;           // fractal noise octaves, 1..12
};
// size lies in [kMinTerrainSize, kMaxTerrainSize]; terrainHeight takes |x|, |z| up to
// kTerrainReach sizes (the noise's lattice coordinates stay exact integers there).
inline constexpr double kMinTerrainSize = 1e-100;
inline constexpr double kMaxTerrainSize = 1e100;
inline constexpr double kTerrainReach = 1e9;

// A height field y = h(x, z): smooth fractal value noise, deterministic for a seed.
Mesh terrain(const TerrainOptions& options = {});
// The same height function terrain() samples, for tests and for placing points on it.
double terrainHeight(const TerrainOptions& options, double x, double z);

// A flat grid in the xz plane centred on the origin (y = 0, normals +y), nx x nz quads.
Mesh planeGrid(double width = 1.0, double depth = 1.0, int nx = 1, int nz = 1);
// An axis-aligned cube centred on the origin, each face divided n x n (n in 1..512).
Mesh cube(double size = 1.0, int subdivisions = 1);
// A sphere from `segments` (>= 3) meridians and `rings` (>= 2) latitude bands; poles shared.
Mesh uvSphere(double radius = 1.0, int segments = 32, int rings = 16);
// A torus around the y axis: major radius > minor radius > 0, radial >= 3, tubular >= 3.
Mesh torus(double majorRadius = 1.0, double minorRadius = 0.3, int radial = 32, int tubular = 16);
// A cylinder along y from -height/2 to height/2; segments >= 3, stacks >= 1; caps with a
// centre vertex when capped (then closed, genus 0).
Mesh cylinder(double radius = 0.5, double height = 1.0, int segments = 32, int stacks = 1,
              bool capped = true);

}  // namespace inbetween
