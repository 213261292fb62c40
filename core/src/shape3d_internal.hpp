// SPDX-License-Identifier: MIT
// Internal to the shape3d sources: mesh checks, a ray BVH, a 3x3 eigen solver and the
// geodesic icosphere shared by shape3d_star.cpp, shape3d_axial.cpp and shape3d_sphere.cpp.
#pragma once

#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <vector>

#include "inbetween/mesh.hpp"
#include "inbetween/shape3d.hpp"

namespace inbetween {

// starKernel without the mesh checks (the callers have made them), errors naming fn.
KernelResult starKernelChecked(const Mesh& mesh, const char* fn);

namespace s3d {

double diagonal(const Mesh& mesh);
double signedVolume(const Mesh& mesh);
// Area-weighted centroid of the surface.
glm::dvec3 surfaceCentroid(const Mesh& mesh);

// checkMesh, then: closed, edge-manifold and consistently oriented with positive volume.
void requireClosed(const Mesh& mesh, const char* fn, const char* arg);
// requireClosed, then one component, manifold vertices and V - E + F = 2.
void requireGenus0(const Mesh& mesh, const char* fn, const char* arg);

// Bounding-volume hierarchy over a mesh's triangles for ray casts.
class RayBvh {
public:
    explicit RayBvh(const Mesh& mesh);
    // The largest t > tMin with o + t d on the mesh (d need not be unit), or -1 when the ray
    // hits nothing. Barycentric tests are widened by 1e-9 so rays through edges hit.
    double farthest(const glm::dvec3& o, const glm::dvec3& d, double tMin = 0.0) const;

private:
    struct Node {
        glm::dvec3 lo, hi;
        std::uint32_t first = 0, count = 0;  // leaf: triangles [first, first + count)
        std::uint32_t left = 0, right = 0;   // inner (count == 0)
    };
    std::vector<Node> nodes_;
    std::vector<std::array<glm::dvec3, 3>> tris_;  // in leaf order
};

// Eigenvectors of a symmetric 3x3 matrix (columns of m), as {value, vector} sorted by
// descending value.
std::array<std::pair<double, glm::dvec3>, 3> symmetricEigen(const double m[3][3]);

// Geodesic icosphere of frequency n (unit vertices, outward triangles).
Mesh icosphere(int n);

// Flipped (or degenerate) triangles of a sphere map u, and the area its triangles cover
// (4 pi exactly once for a valid map: Van Oosterom-Strackee spherical excess).
std::size_t sphereFlips(const Mesh& mesh, const std::vector<glm::dvec3>& u, double& area);

// Fig. 123's front/back split and its sphere map (shape3d_split.cpp), the mesh already
// checked genus 0 without zero-area triangles. Throws naming fn and arg when no attempt
// gives a fold-over-free map. The split itself goes to *info when given.
SphereMap splitSphereMap(const Mesh& mesh, const char* fn, const char* arg, SphereSplit* info = nullptr);

// t checked to be finite and in [0, 1] (1e-12 of slack, then clamped), else InvalidArgument.
double checkT(double t, const char* fn);

}  // namespace s3d
}  // namespace inbetween
