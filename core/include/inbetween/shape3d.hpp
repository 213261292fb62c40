// SPDX-License-Identifier: MIT
// inbetween/shape3d.hpp: 3D shape interpolation between objects whose topology differs
// (different vertex counts and connectivity): the methods of Figs. 114-124.
//
// - Star-shaped polyhedra (Figs. 114-115): a closed mesh is star-shaped when some point
//   sees every face from inside; the set of such points (the kernel) is the intersection of
//   the inner half-spaces of all face planes. starKernel() finds the point that maximizes
//   the smallest distance to the face planes by linear programming (a revised simplex on
//   the 4-variable LP's dual, Dantzig pricing with a switch to Bland's rule, so it
//   terminates). StarInterpolator casts the same rays (the vertices of a geodesic
//   icosphere) from each object's kernel point, interpolates the radii and the centres and
//   builds the in-between mesh on the icosphere's triangles.
// - Axial slices (Figs. 116-118): each object gets a central axis (the principal axis of
//   its surface through its area centroid, or one given), slices perpendicular to it at
//   evenly spread heights, each slice a star-shaped polygon about the axis point sampled
//   along `rays` rays (Sampling::Rays), or the plane-mesh contour resampled at equal arc
//   length (Sampling::Contours, Fig. 119: contours on parallel planes associated by
//   normalized arc length, as in Fig. 124). Points are interpolated in the axis frame
//   (Fig. 116: height along the axis, angle and radius about it; frames slerped), and the
//   surface is rebuilt as a tube with two caps.
// - Sphere mapping with merged topology (Figs. 120-124; Kent, Carlson and Parent 1992):
//   both genus-0 meshes are mapped onto the unit sphere without fold-overs (central
//   projection from a kernel point, fold-over free for star-shaped meshes; spherical
//   relaxation for mildly non-star ones; else the front/back split of Fig. 123 with Tutte
//   embeddings of the two disks, see sphereMap), their edge
//   graphs are overlaid (each edge's intersection list, Fig. 121), the faces of the merged
//   graph (convex spherical polygons, each inside one triangle of A and one of B) are
//   triangulated (Fig. 122), every merged vertex is located in both meshes (gnomonic
//   barycentric coordinates on the sphere-mapped triangles, under which a mapped triangle's
//   great arcs are its flat edges), and positions are interpolated linearly. At t = 0 the
//   merged mesh lies exactly on A's surface (each merged triangle inside one triangle of A),
//   at t = 1 exactly on B's. associateByDistance() is Fig. 124's association of two
//   boundaries by normalized distance.
//
// Conventions: meshes are inbetween::Mesh (mesh.hpp), triangles counter-clockwise seen from
// outside. t is in [0, 1] (round-off outside is clamped; more than 1e-12 outside throws).
// Tolerances are relative to the mesh's bounding-box diagonal. Inputs are not modified.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "inbetween/errors.hpp"
#include "inbetween/mesh.hpp"

namespace inbetween {

// ---- kernel and sphere directions ------------------------------------------------------

struct KernelResult {
    bool starShaped = false;  // clearance > 1e-7 * (bounding-box diagonal)
    glm::dvec3 point{0.0};    // the LP optimum: the point farthest inside all face planes
    double clearance = 0.0;   // min over faces of its signed distance inside the face plane
};
// The mesh must be closed and consistently oriented with positive volume (checked).
// Zero-area faces impose no constraint.
KernelResult starKernel(const Mesh& mesh);

// The unit directions of a geodesic icosphere of frequency n (10 n^2 + 2 vertices,
// 20 n^2 triangles, outward), n = max(1, round(sqrt((directions - 2) / 10))).
// directions in [12, 2'000'002].
Mesh sphereDirections(int directions);

// ---- star-shaped interpolation (Figs. 114-115) -----------------------------------------

struct StarOptions {
    int directions = 2562;  // approximate ray count (see sphereDirections)
};

class StarInterpolator {
public:
    // Both meshes closed, oriented outward and star-shaped (throws naming the mesh).
    StarInterpolator(const Mesh& a, const Mesh& b, const StarOptions& options = {});

    Mesh at(double t) const;
    std::size_t vertexCount() const { return directions_.size(); }
    const std::vector<Triangle>& triangles() const { return triangles_; }
    const std::vector<glm::dvec3>& directions() const { return directions_; }
    const std::vector<double>& radiiA() const { return radiiA_; }
    const std::vector<double>& radiiB() const { return radiiB_; }
    const KernelResult& kernelA() const { return kernelA_; }
    const KernelResult& kernelB() const { return kernelB_; }

private:
    std::vector<glm::dvec3> directions_;
    std::vector<Triangle> triangles_;
    std::vector<double> radiiA_, radiiB_;
    KernelResult kernelA_, kernelB_;
};

// ---- axial slices (Figs. 116-119) ------------------------------------------------------

enum class SliceSampling { Rays, Contours };

struct AxialOptions {
    int slices = 32;  // 2..4096
    int rays = 48;    // 3..4096 points per slice
    SliceSampling sampling = SliceSampling::Rays;
    // The axis directions (through each object's area centroid); default: the principal
    // axis (largest variance of the surface), signed so its largest component is positive.
    std::optional<glm::dvec3> axisA, axisB;
};

struct AxisFrame {
    glm::dvec3 origin{0.0};  // on the axis: the area centroid
    glm::dvec3 x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};  // z = axis; x, y span the slice planes
    double hMin = 0.0, hMax = 0.0;  // the object's extent along z from origin
};

class AxialInterpolator {
public:
    // Any checked mesh with a non-zero extent along its axis; closed meshes give closed
    // slices (an open mesh may leave rays without a hit: radius 0 there).
    AxialInterpolator(const Mesh& a, const Mesh& b, const AxialOptions& options = {});

    // Tube: vertex 0 = the bottom cap point, then slices x rays (slice-major), then the top.
    Mesh at(double t) const;
    const std::vector<Triangle>& triangles() const { return triangles_; }
    const AxisFrame& frameA() const { return frameA_; }
    const AxisFrame& frameB() const { return frameB_; }
    int slices() const { return slices_; }
    int rays() const { return rays_; }

private:
    AxisFrame frameA_, frameB_;
    std::vector<glm::dvec3> localA_, localB_;  // sample points in each object's axis frame
    std::vector<Triangle> triangles_;
    int slices_ = 0, rays_ = 0;
};

// Fig. 124: two polylines associated by normalized distance. Both get a vertex at every
// normalized arc-length distance either has (the union of the two lists, merged where they
// differ by < 1e-9), so a[i] and b[i] correspond. Closed polylines include the closing edge
// (the first vertex is not repeated in the output). Each needs >= 2 points and length > 0.
struct Association {
    std::vector<glm::dvec3> a, b;
    std::vector<double> fractions;  // normalized distances, ascending from 0
};
Association associateByDistance(const std::vector<glm::dvec3>& a, const std::vector<glm::dvec3>& b,
                                bool closed);

// ---- sphere mapping with merged topology (Figs. 120-124) -------------------------------

// Which sphere map (sphereMap, SphereMapInterpolator): Auto tries central projection
// (star-shaped meshes), then spherical relaxation (a bounded number of sweeps), then the
// front/back split (Fig. 123); the others force one method (and throw when it fails).
enum class SphereMapping { Auto, Central, Relaxation, Split };

struct SphereMapOptions {
    SphereMapping mapping = SphereMapping::Auto;
};

struct SphereMap {
    std::vector<glm::dvec3> positions;  // unit vectors, one per vertex
    glm::dvec3 center{0.0};             // the projection centre (kernel point or area centroid)
    std::string method;                 // "central projection", "spherical relaxation" or "front/back split"
    SphereMapping mapping = SphereMapping::Central;  // the method used (never Auto)
};
// Fold-over free map of a closed, manifold, genus-0 (one component, V - E + F = 2) mesh
// without zero-area faces onto the unit sphere. Star-shaped meshes: central projection from
// the kernel point (fold-over free by construction). Others: spherical relaxation from the
// central projection about the area centroid (Gauss-Seidel sweeps to the normalized mean of
// the neighbours, the map re-centred after each), accepted once no triangle is flipped and
// the triangles cover the sphere once; it untangles mildly non-star shapes (the vase) but
// not every mesh (a tube bent through 270 degrees). Then the front/back split (Fig. 123,
// see sphereSplit): the mesh cut into two disks along a loop of edges, each embedded in the
// plane by Tutte's barycentric embedding with the loop on a circle by normalized arc length
// (Fig. 124), the front lifted into a cap by the gnomonic projection (straight edges become
// great arcs, so no fold-over), the back onto the rest of the sphere by an inversion and
// the inverse stereographic projection; verified (no flipped triangle, total area 4 pi).
// Other genera throw naming the Euler characteristic.
SphereMap sphereMap(const Mesh& mesh, const SphereMapOptions& options = {});

// Fig. 123's split of a genus-0 mesh into a front and a back disk sharing one loop of edges.
struct SphereSplit {
    std::vector<std::uint32_t> loop;     // the cut loop's vertices in order (front on the left)
    std::vector<double> loopFractions;   // normalized arc length of each loop vertex (Fig. 124)
    std::vector<std::uint8_t> back;      // per triangle: 0 front disk, 1 back disk
    std::vector<glm::dvec2> plane;       // per vertex: its Tutte position in the unit disk of
                                         // its disk (loop vertices on the unit circle at angle
                                         // 2 pi loopFractions, the same for both disks)
    double latitude = 0.0;               // the loop's latitude on the sphere (radians)
    int attempt = 0;                     // which seed / growth rule gave it (0 = the first)
    std::size_t solverIterations = 0;    // conjugate-gradient iterations (both disks, x and y)
};
// The split and the planar embeddings the Split mapping uses (checks as sphereMap).
SphereSplit sphereSplit(const Mesh& mesh);

class SphereMapInterpolator {
public:
    SphereMapInterpolator(const Mesh& a, const Mesh& b, const SphereMapOptions& options = {});

    Mesh at(double t) const;
    // The merged mesh on the unit sphere (its topology; positions are sphere points).
    const Mesh& merged() const { return merged_; }
    const std::vector<glm::dvec3>& positionsA() const { return posA_; }
    const std::vector<glm::dvec3>& positionsB() const { return posB_; }
    const SphereMap& mapA() const { return mapA_; }
    const SphereMap& mapB() const { return mapB_; }
    std::size_t intersectionCount() const { return intersections_; }  // edge crossings
    std::size_t steinerCount() const { return steiner_; }  // face centres added (Fig. 122)
    int perturbation() const { return perturbation_; }  // retries to leave a degenerate overlay

private:
    SphereMap mapA_, mapB_;
    Mesh merged_;
    std::vector<glm::dvec3> posA_, posB_;
    std::size_t intersections_ = 0, steiner_ = 0;
    int perturbation_ = 0;
};

// ---- shapes for demos and tests --------------------------------------------------------

// A star-shaped spiky ball: the icosphere of `directions` with radius
// r(d) = radius * (1 + spike * max(0, cos(spikes-fold pattern))) (star-shaped about the
// origin for spike > -1). spikes in 1..64, spike in (-1, 10].
Mesh starShape(double radius = 1.0, int spikes = 6, double spike = 0.6, int directions = 642);
// A closed vase along y (revolution of a profile with a neck and a flared lip), capped;
// not star-shaped. segments >= 3, stacks >= 2.
Mesh vase(double height = 2.0, int segments = 48, int stacks = 48);
// A simple character (head, body, arms, legs) as a radial function on an icosphere about
// the body centre: closed, genus 0, star-shaped by construction, y up.
Mesh character(double height = 2.0, int directions = 2562);

}  // namespace inbetween
