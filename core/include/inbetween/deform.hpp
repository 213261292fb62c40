// SPDX-License-Identifier: MIT
// inbetween/deform.hpp: deforming an object's vertices.
//
// - Warping (Fig. 82, EQ 64): a seed vertex is displaced and the displacement spreads to its
//   neighbourhood, attenuated by EQ 64's power functions of the normalized distance x:
//     k >= 0: S(x) = 1 - x^(k+1)        (stays near 1 close to the seed: a rigid bulge)
//     k <  0: S(x) = (1 - x)^(1-k)      (falls fast from the seed: a sharp spike)
//   with x = i / (n + 1) for a vertex i edges (hops) from the seed of a neighbourhood of n
//   hops, or x = d / r for a vertex at distance d within a radius r. Erratum: the method text
//   prints the k < 0 exponent as -k; then k -> 0- gives S = 1 everywhere while k = 0 gives
//   the linear 1 - x. With 1 - k both branches are the linear ramp at k = 0, the family is
//   continuous in k and the two branches mirror each other (S_k(x) = 1 - S_-k(1 - x)), as
//   Fig. 83's plot of power functions shows.
// - 2D grid deformation (Figs. 84-86, EQ 65): points are embedded in the cells of a regular
//   rest grid by their local (u, v) in [0, 1]^2; after the grid's vertices move, a point is
//   the bilinear blend of its cell's four moved corners, EQ 65: (1-u)(1-v) P00 + (1-u) v P01
//   + u (1-v) P10 + u v P11, P_ij the corner at cell offset (i, j).
// - Polyline deformation (Figs. 87-89): see PolylineDeformer.
// - Global deformations (Barr 1984, Figs. 90-92, EQ 66): taper, twist and bend about an axis
//   line (any unit direction through any origin), composable in sequence. Each works in a
//   canonical frame (u, v, a): a the axis, and, for bend, v the bend direction and u = v x a
//   (Barr's x, y = a, z = v: right-handed since x = y x z). Points are expressed in that
//   frame relative to the origin, deformed, and mapped back.
//
// Conventions: double precision; 3D vertices for warp and the global deformations, 2D
// points for the grid and polyline deformers. Every function validates its input and throws
// InvalidArgument naming the function, the argument and the rule; inputs are not modified.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <variant>
#include <vector>

#include "inbetween/errors.hpp"
#include "inbetween/mesh.hpp"

namespace inbetween {

// ---- warping (Fig. 82, EQ 64) ------------------------------------------------------------

// EQ 64 (corrected exponent, see above) at x in [0, 1] (clamped); k finite.
double warpAttenuation(double x, double k);

enum class WarpMetric {
    Hops,       // mesh edges from the seed (breadth first), x = i / (hops + 1)
    Euclidean,  // straight-line distance from the seed, x = d / radius
    Edges,      // shortest path along mesh edges (Dijkstra), x = d / radius
};

struct WarpOptions {
    WarpMetric metric = WarpMetric::Hops;
    int hops = 1;          // Hops: 0..1e6 (0 moves the seed only)
    double radius = 1.0;   // Euclidean / Edges: > 0
    double k = 0.0;        // EQ 64's shape parameter
};

// S for every vertex (1 at the seed, 0 outside the neighbourhood). The mesh is checked;
// seed < positions.size().
std::vector<double> warpWeights(const Mesh& mesh, std::size_t seed, const WarpOptions& options = {});
// Euclidean metric only (no topology needed): the same for bare points.
std::vector<double> warpWeights(const std::vector<glm::dvec3>& points, std::size_t seed,
                                double radius, double k);
// The warped positions: p_i + S_i * displacement.
std::vector<glm::dvec3> warp(const Mesh& mesh, std::size_t seed, const glm::dvec3& displacement,
                             const WarpOptions& options = {});
std::vector<glm::dvec3> warp(const std::vector<glm::dvec3>& points, std::size_t seed,
                             const glm::dvec3& displacement, double radius, double k);

// ---- 2D grid deformation (Figs. 84-86, EQ 65) ---------------------------------------------

enum class GridOutside {
    Keep,         // points outside the rest grid stay where they are
    Extrapolate,  // they follow the nearest border cell's bilinear map (u, v outside [0, 1])
};

class GridDeformer {
public:
    // A rest grid over [origin, origin + size] with cellsX x cellsY cells (1..1024 each);
    // size > 0 in both coordinates.
    GridDeformer(glm::dvec2 origin, glm::dvec2 size, int cellsX, int cellsY,
                 GridOutside outside = GridOutside::Keep);

    int cellsX() const { return nx_; }
    int cellsY() const { return ny_; }
    glm::dvec2 origin() const { return origin_; }
    glm::dvec2 size() const { return size_; }
    GridOutside outside() const { return outside_; }

    // Vertex (i, j), 0 <= i <= cellsX, 0 <= j <= cellsY; stored at j * (cellsX + 1) + i.
    glm::dvec2 vertex(int i, int j) const;
    glm::dvec2 restVertex(int i, int j) const;
    const std::vector<glm::dvec2>& vertices() const { return vertices_; }
    void setVertex(int i, int j, glm::dvec2 p);  // p finite
    void setVertices(const std::vector<glm::dvec2>& vertices);  // (cellsX+1)(cellsY+1), finite
    void reset();

    // The point through the current grid (rest-space input, finite).
    glm::dvec2 map(glm::dvec2 p) const;
    std::vector<glm::dvec2> deform(const std::vector<glm::dvec2>& points) const;
    // Stored points (their cell and (u, v) computed once) and their current images.
    void embed(const std::vector<glm::dvec2>& points);
    std::size_t embeddedCount() const { return embedded_.size(); }
    std::vector<glm::dvec2> deformed() const;

private:
    struct Cell {
        int i = -1, j = -1;  // -1: outside and kept
        double u = 0.0, v = 0.0;
        glm::dvec2 rest{0.0};
    };
    Cell locate(glm::dvec2 p) const;
    glm::dvec2 apply(const Cell& c) const;
    void checkIndex(const char* fn, int i, int j) const;

    glm::dvec2 origin_, size_;
    int nx_, ny_;
    GridOutside outside_;
    std::vector<glm::dvec2> vertices_;
    std::vector<Cell> embedded_;
};

// ---- polyline deformation (Figs. 87-89) ---------------------------------------------------

// Where a point sits relative to a polyline (Fig. 88).
struct PolylineCoord {
    int segment = 0;      // 0 .. vertexCount - 2
    double along = 0.0;   // fraction between the segment's two boundary lines, measured on
                          // the line parallel to the segment at the point's offset
    double offset = 0.0;  // signed distance from the segment's line, + on the left
    bool alongSegment = false;  // past the crossing of the boundary lines (see below): along
                                // is then measured along the segment itself, 0 at vertex i
};

// A polyline through a 2D figure (Fig. 87) cuts the plane into one region per segment,
// bounded by the angle bisectors at interior vertices and the perpendiculars at the two end
// vertices (Fig. 88). A point in segment j's region is recorded by its signed offset d from
// the segment's line and the fraction t at which it divides the chord between the two
// boundary lines along the parallel at offset d. Remapping (Fig. 89) finds the same
// boundary lines of the deformed polyline and puts the point at fraction t of the chord at
// offset d. A point on a bisector is equidistant from both segments' lines, so the map is
// continuous across region boundaries; an unchanged polyline reproduces every point and a
// rigidly moved one moves the figure rigidly.
// Region choice: the segments whose region (between its boundary lines; the first and last
// regions extend past the end perpendiculars) holds the point are candidates; the one whose
// segment is nearest wins; with none (possible far from a sharp bend), the nearest segment.
// Far inside a sharp bend, past where the two boundary lines cross, the chord reverses:
// there t is measured along the segment itself (documented, no NaN).
class PolylineDeformer {
public:
    // At least 2 vertices, finite, consecutive vertices distinct, and no turn of 180 degrees
    // (a segment doubling back on the previous one has no bisector region).
    explicit PolylineDeformer(std::vector<glm::dvec2> polyline);

    std::size_t vertexCount() const { return polyline_.size(); }
    const std::vector<glm::dvec2>& polyline() const { return polyline_; }
    // Unit direction of each vertex's boundary line (end perpendiculars, interior bisectors).
    std::vector<glm::dvec2> boundaries() const;

    PolylineCoord locate(glm::dvec2 p) const;
    std::vector<PolylineCoord> locate(const std::vector<glm::dvec2>& points) const;
    // Rebuilds points from their coordinates against another polyline with the same vertex
    // count (checked like the rest polyline).
    std::vector<glm::dvec2> remap(const std::vector<PolylineCoord>& coords,
                                  const std::vector<glm::dvec2>& newPolyline) const;
    std::vector<glm::dvec2> deform(const std::vector<glm::dvec2>& points,
                                   const std::vector<glm::dvec2>& newPolyline) const;

    void embed(const std::vector<glm::dvec2>& points);
    std::size_t embeddedCount() const { return embedded_.size(); }
    std::vector<glm::dvec2> deformed(const std::vector<glm::dvec2>& newPolyline) const;

private:
    std::vector<glm::dvec2> polyline_;
    std::vector<PolylineCoord> embedded_;
};

// ---- global deformations (Barr 1984; Figs. 90-92, EQ 66) ----------------------------------

// The axis line: a unit direction (normalized here; not zero) through origin; the axial
// coordinate a of a point p is dot(p - origin, axis).
struct DeformAxis {
    glm::dvec3 axis{0.0, 0.0, 1.0};
    glm::dvec3 origin{0.0, 0.0, 0.0};
};

enum class ProfileInterpolation { Linear, Smooth };

// Taper (Fig. 90): the components across the axis scaled by f(a): p' = o + a axis + f(a) r,
// r the offset from the axis line. f interpolates keys (a, scale), a strictly increasing
// (at least one key), held constant past the end keys; Smooth is the monotone cubic
// (Fritsch-Carlson) through them, which never overshoots between keys.
struct Taper {
    DeformAxis axis{};  // default z
    std::vector<glm::dvec2> profile{{0.0, 1.0}, {1.0, 0.0}};
    ProfileInterpolation interpolation = ProfileInterpolation::Linear;
};

// Twist (Fig. 91): rotation about the axis by theta = rate * a (right-hand rule about axis).
struct Twist {
    DeformAxis axis{};  // default z
    double rate = 0.0;  // radians per unit length
};

// Bend (Barr 1984; EQ 66 corrected). In the frame (x = u, y = a, z = v), with v the bend
// direction and rate k, centre y0 and region [ymin, ymax]:
//   y~ = clamp(y, ymin, ymax), theta = k (y~ - y0)
//   X = x
//   Y = -sin(theta) (z - 1/k) + y0 + cos(theta) (y - y~)
//   Z =  cos(theta) (z - 1/k) + 1/k + sin(theta) (y - y~)
// Inside the region y = y~ and the last terms vanish: the axis (z = 0) runs on the circle of
// radius 1/k about (y0, 1/k), keeping its length; outside, the shape continues straight
// along the circle's tangent (cos theta, sin theta) at the region's end, so the map is C0
// across ymin and ymax, C1 on the axis, and G1 off it (inside the region a fibre at z is
// stretched by 1 - k z, outside by 1: Barr's bend keeps lengths on the axis only). The printed EQ 66 drops the parentheses around (z - 1/k) in the
// region branch and the sign of Z. The 1/k terms are evaluated in a form stable as k -> 0
// (from h = theta/2: sin(theta)/k = (y~ - y0) sinc(h) cos(h), (1 - cos theta)/k =
// (y~ - y0) sin(h) sinc(h)), so k = 0 is the identity and negative k bends towards -v.
struct Bend {
    DeformAxis axis{{0.0, 1.0, 0.0}, {0.0, 0.0, 0.0}};  // default y
    glm::dvec3 direction{0.0, 0.0, 1.0};  // made perpendicular to the axis; must not be parallel
    double rate = 0.0;
    double center = 0.0;
    double regionMin = -std::numeric_limits<double>::infinity();
    double regionMax = std::numeric_limits<double>::infinity();
};

std::vector<glm::dvec3> taper(const std::vector<glm::dvec3>& vertices, const Taper& t);
std::vector<glm::dvec3> twist(const std::vector<glm::dvec3>& vertices, const Twist& t);
std::vector<glm::dvec3> bend(const std::vector<glm::dvec3>& vertices, const Bend& b);

// The profile f(a) of a taper (checks the keys).
double taperProfile(const Taper& t, double a);

// Global deformations applied in sequence, each to the previous one's output.
// The most steps a GlobalDeformation holds (the cost is steps x vertices).
inline constexpr std::size_t kMaxDeformSteps = 1000;

class GlobalDeformation {
public:
    using Step = std::variant<Taper, Twist, Bend>;
    GlobalDeformation() = default;
    explicit GlobalDeformation(std::vector<Step> steps);  // checks every step
    GlobalDeformation& then(Step step);                   // checks it; returns *this
    const std::vector<Step>& steps() const { return steps_; }
    glm::dvec3 apply(const glm::dvec3& p) const;
    std::vector<glm::dvec3> apply(const std::vector<glm::dvec3>& vertices) const;

private:
    std::vector<Step> steps_;
};

}  // namespace inbetween
