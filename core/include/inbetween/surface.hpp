// SPDX-License-Identifier: MIT
// inbetween/surface.hpp: paths on a polygonal surface (Figs. 74-75): the curve where a plane
// through two surface points cuts the mesh, and the downhill path a ball or a drop of water
// takes under gravity.
//
// Conventions:
// - A SurfaceMesh is a checked Mesh (mesh.hpp) with what the walks need built once: its
//   MeshTopology, unit face normals and a uniform grid of triangle boxes (for finding the
//   face that holds a point). Build it once per mesh and reuse it: on a 1M-triangle terrain
//   the build costs far more than one path.
// - "On the mesh": a point whose distance to the closest triangle is at most
//   tolerance * size(), size() being the bounding-box diagonal (tolerance 1e-5 by default).
//   Points further away throw InvalidArgument ("surfacePath: from is off the mesh: 0.5
//   from the closest triangle (tolerance 1.7e-05)"); points within it are projected onto
//   the mesh, so every point of a path lies on it.
// - Plane path (Fig. 74): the plane holds `from` and `to` and, unless its normal is given,
//   the average of the surface normals at the two points, so it stands "upright" on the
//   surface: normal = (to - from) x nAvg. A given normal has its component along to - from
//   removed (the plane must hold both points). The walk starts in the face holding `from`,
//   leaves it through the cut edge that heads towards `to`, and crosses edges face to face
//   (each crossing is the plane-edge intersection) until it reaches the face holding `to`.
//   Vertices exactly on the plane count as being on its negative side (simulation of
//   simplicity), so every face is cut by 0 or 2 edges, the next face is always the one
//   across the exit edge and a plane through a vertex or along an edge is followed
//   consistently (repeated points at a vertex are merged).
// - Downhill path (Fig. 75): in a face with unit normal N the downhill direction is gravity
//   projected onto the face, D = g - (g . N) N (= (N x g) x N; the text's Fig. 75 builds
//   it from two cross products, whose order decides uphill or downhill). The walk moves
//   along D to the face's edge and continues in the next face. Where the next face's D
//   points back across the edge (a valley) it follows the edge downhill to its vertex; at a
//   vertex it takes the steepest of the incident faces whose D points into that face, and
//   only when there is none (valleys meet there) the steepest edge down. It stops at a
//   local minimum, a flat face, the boundary, or after maxSteps.
// - Every walk has a step limit and reports why it ended; nothing loops forever or returns
//   NaN.
#pragma once

#include <glm/vec3.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "inbetween/errors.hpp"
#include "inbetween/mesh.hpp"

namespace inbetween {

// The closest point of a mesh to a query point.
struct SurfaceHit {
    std::uint32_t triangle = 0;
    glm::dvec3 point{0.0};        // on the triangle
    glm::dvec3 barycentric{0.0};  // of `point` in the triangle (sums to 1)
    double distance = 0.0;        // |query - point|
};

class SurfaceMesh {
public:
    explicit SurfaceMesh(Mesh mesh, const char* fn = "SurfaceMesh");  // checks the mesh

    const Mesh& mesh() const { return mesh_; }
    const MeshTopology& topology() const { return topology_; }
    const std::vector<glm::dvec3>& faceNormals() const { return normals_; }
    double size() const { return size_; }  // bounding-box diagonal (> 0 for a real mesh)

    // The exact closest point on the mesh (searches growing neighbourhoods of the grid).
    SurfaceHit closestPoint(const glm::dvec3& p) const;
    // The closest point among triangles within `radius` of p, or nothing.
    std::optional<SurfaceHit> closestWithin(const glm::dvec3& p, double radius) const;
    // Every triangle within `radius` of p (ascending).
    std::vector<std::uint32_t> trianglesNear(const glm::dvec3& p, double radius) const;

private:
    template <class F>
    void forCells(const glm::dvec3& lo, const glm::dvec3& hi, F&& f) const;

    Mesh mesh_;
    MeshTopology topology_;
    std::vector<glm::dvec3> normals_;
    double size_ = 0.0;
    glm::dvec3 origin_{0.0}, hi_{0.0};  // bounding box
    double cell_ = 1.0;
    std::array<int, 3> cells_{{1, 1, 1}};
    std::vector<std::uint32_t> cellStart_, cellTriangles_;  // CSR: cell -> triangles
};

enum class PathEnd {
    Reached,   // plane path: arrived at `to`
    Boundary,  // walked off the mesh's boundary (or a non-manifold edge)
    Loop,      // plane path: came back to the start without meeting `to` (another part of the cut)
    MaxSteps,  // the step limit
    Minimum,   // downhill: no way down (a pit or a valley's lowest point)
    Flat,      // downhill: on a face with no slope (|D| <= 1e-9 |g|)
};
// "reached", "boundary", "loop", "maxSteps", "minimum", "flat".
const char* toString(PathEnd end);

struct SurfacePath {
    std::vector<glm::dvec3> points;       // on the mesh; the first is the start (projected)
    // faces[i] holds points[i] and points[i + 1] (the last one: the face holding the end).
    std::vector<std::uint32_t> faces;
    PathEnd end = PathEnd::MaxSteps;
    std::size_t steps = 0;                // faces entered (plane) / moves made (downhill)
    double length = 0.0;                  // polyline length
    // plane path: the cutting plane (unit normal; when from and to locate at the same point,
    // a one-point path, any plane through it: options.normal, or one holding the face normal)
    glm::dvec3 planePoint{0.0}, planeNormal{0.0};
};

struct SurfacePathOptions {
    std::optional<glm::dvec3> normal;  // the plane's normal; default (to - from) x nAvg
    double tolerance = 1e-5;           // "on the mesh", relative to size(); in (0, 0.1]
    std::size_t maxSteps = 0;          // faces to cross; 0: triangle count + 2 (always enough)
};
SurfacePath surfacePath(const SurfaceMesh& mesh, const glm::dvec3& from, const glm::dvec3& to,
                        const SurfacePathOptions& options = {});

struct DownhillOptions {
    glm::dvec3 gravity{0.0, -1.0, 0.0};  // any non-zero vector; only its direction matters
    double tolerance = 1e-5;             // as above
    std::size_t maxSteps = 100000;       // moves (face crossings, edge runs), >= 1
};
SurfacePath downhillPath(const SurfaceMesh& mesh, const glm::dvec3& from,
                         const DownhillOptions& options = {});

}  // namespace inbetween
