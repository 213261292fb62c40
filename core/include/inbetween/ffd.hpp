// SPDX-License-Identifier: MIT
// inbetween/ffd.hpp: free-form deformation (Sederberg and Parry 1986; EQ 67-72, Figs. 93-103).
//
// A Lattice is a parallelepiped (or a cylinder) of control points embedded in space. A point
// X is located in the lattice's local coordinates and mapped through the trivariate
// polynomial of the control points; moving control points deforms everything inside.
// - Frame (EQ 67-70): origin P0 and axes S, T, U, any three vectors spanning a volume (not
//   necessarily orthogonal). X = P0 + s S + t T + u U with
//     s = (T x U).(X - P0) / ((T x U).S), t = (U x S).(X - P0) / ((U x S).T),
//     u = (S x T).(X - P0) / ((S x T).U);  the inside is 0 <= s, t, u <= 1.
//   Zero-volume axes (|S.(T x U)| <= 1e-12 |S||T||U|) throw.
// - Control points: divisions (l, m, n) give (l + 1) x (m + 1) x (n + 1) points P_ijk,
//   stored with k fastest: index = (i * (m + 1) + j) * (n + 1) + k.
// - Degree per axis, 1 <= degree <= divisions. degree == divisions is the classic
//   Sederberg-Parry lattice, one Bernstein polynomial over the whole box (EQ 72), the
//   undeformed points at P0 + i/l S + j/m T + k/n U (EQ 71). degree < divisions makes that
//   axis a uniform clamped B-spline with divisions + 1 - degree spans (knots 0 repeated
//   degree + 1 times, evenly spaced interior knots, 1 repeated degree + 1 times): edits stay
//   local. A B-spline with no interior knot is the Bernstein basis, so the two agree when
//   degree == divisions. The undeformed control points sit at the Greville abscissae (the
//   knot averages; i/l for Bernstein), which reproduces X exactly (linear precision).
// - Cylinder kind (Fig. 96): axes S and T are the radius vectors at theta = 0 and 90
//   degrees, U the axis (from the base centre P0). Local coordinates (r, theta, z):
//   X - P0 = r cos(2 pi theta) S + r sin(2 pi theta) T + z U, inside r <= 1, 0 <= z <= 1,
//   theta periodic in [0, 1). Control points: (l + 1) radial rings (clamped B-spline in r),
//   m around (a periodic uniform B-spline in theta, m >= degree + 1, control point j at
//   theta = j / m), (n + 1) along the axis (clamped in z). Since a B-spline cannot reproduce
//   a circle, the cylinder deforms by displacement: X' = X + sum B_ijk (P_ijk - rest_ijk),
//   so the undeformed cylinder is exactly the identity; an affine map of its control points
//   moves points by that map only up to the spline's approximation of the circle. At r = 0
//   theta is taken as 0: the control points of ring 0 all sit on the axis, and moving them
//   differently tears the deformation there (move ring 0 as one).
// - Points outside: left alone (OutsidePoints::Keep, the default, as in Sederberg-Parry:
//   continuous when the lattice's outer control points are not moved) or extrapolated
//   (OutsidePoints::Extrapolate: the polynomial of the nearest span continued). Points
//   within 1e-12 of the boundary count as inside.
//
// Lattice C1 joins (Fig. 95): joinLattices() makes the shared face's control points and the
// planes on either side collinear with the spacing the two parameterizations need, and
// latticeContinuity() measures the jump of position and of the Jacobian dX'/dX at sample
// points on the shared face. Sequential (Fig. 97), hierarchical (Fig. 98) and animated
// (Figs. 99-103) FFDs are built from transformed(), deformedBy() and LatticeKeys.
#pragma once

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <cstddef>
#include <vector>

#include "inbetween/errors.hpp"

namespace inbetween {

enum class LatticeKind { Box, Cylinder };
enum class OutsidePoints { Keep, Extrapolate };

struct LatticeOptions {
    LatticeKind kind = LatticeKind::Box;
    glm::dvec3 origin{0.0, 0.0, 0.0};
    glm::dvec3 s{1.0, 0.0, 0.0};  // box: the edge vectors; cylinder: radius at theta = 0
    glm::dvec3 t{0.0, 1.0, 0.0};  // cylinder: radius at theta = 90 degrees
    glm::dvec3 u{0.0, 0.0, 1.0};  // cylinder: the axis
    // Box: divisions per axis (l, m, n), control points = divisions + 1, 1..64.
    // Cylinder: radial rings - 1, control points around (3..64), axial divisions.
    std::array<int, 3> divisions{3, 3, 3};
    std::array<int, 3> degree{3, 3, 3};  // 1 <= degree <= divisions (around: <= count - 1), <= 20
    OutsidePoints outside = OutsidePoints::Keep;
};

class Lattice {
public:
    explicit Lattice(const LatticeOptions& options);

    const LatticeOptions& options() const { return o_; }
    LatticeKind kind() const { return o_.kind; }
    // Control points per axis (box: divisions + 1; cylinder around: divisions[1]).
    std::array<int, 3> counts() const { return {axes_[0].count, axes_[1].count, axes_[2].count}; }
    std::size_t index(int i, int j, int k) const;  // throws if out of range
    const std::vector<glm::dvec3>& controlPoints() const { return points_; }
    const std::vector<glm::dvec3>& restPoints() const { return rest_; }  // undeformed
    glm::dvec3 controlPoint(int i, int j, int k) const { return points_[index(i, j, k)]; }
    void setControlPoint(int i, int j, int k, const glm::dvec3& p);
    void setControlPoints(const std::vector<glm::dvec3>& points);  // all, same count
    void reset();                                                  // back to rest

    // (s, t, u) for a box, (r, theta, z) for a cylinder (EQ 67-69).
    glm::dvec3 localCoordinates(const glm::dvec3& x) const;
    bool contains(const glm::dvec3& x) const;  // inside (with the 1e-12 margin)
    glm::dvec3 deform(const glm::dvec3& x) const;
    // n points, interleaved x y z, in -> out (may be the same array). No allocation per
    // point. A non-finite point throws (after the pass; out is then unspecified).
    void deform(const double* in, double* out, std::size_t n) const;
    std::vector<glm::dvec3> deform(const std::vector<glm::dvec3>& points) const;
    // dX'/dX at x (columns: the images of the unit axes); the identity outside with Keep.
    // At r = 0 on a cylinder: the one-sided value at theta = 0.
    glm::dmat3 jacobian(const glm::dvec3& x) const;

    // The lattice (frame, rest and control points) carried by an affine map: the
    // deformation tool moved relative to the object (Figs. 99-100). m must be affine
    // (last row 0 0 0 1) with an invertible linear part.
    Lattice transformed(const glm::dmat4& m) const;
    // Hierarchical FFD (Fig. 98): this lattice (the child, in the parent's undeformed space)
    // with its control points deformed by the parent; its frame stays where it was, so the
    // child locates points in undeformed space and maps them into the parent's deformed one.
    Lattice deformedBy(const Lattice& parent) const;

    struct Axis {
        int degree = 1, count = 2;
        bool periodic = false;
        std::vector<double> knots;  // clamped: count + degree + 1 knots on [0, 1]
        // Per span, the degree + 1 non-zero basis functions as polynomials in the offset from
        // the span's start (power basis, (degree + 1)^2 numbers per span; periodic: one span).
        int spans = 1;
        std::vector<double> coef;
    };

    // The frame [s t u] as Q R (Gram-Schmidt, twice): local coordinates solve R l = Q^T (X - P0)
    // by back substitution, which is backward stable, so a point inside the lattice is
    // reproduced to round-off of the lattice's size however skewed the frame (the explicit
    // inverse rows_ lose the frame's condition number instead). inv: 1 / R's diagonal.
    struct Frame {
        glm::dvec3 q[3];
        double r01 = 0.0, r02 = 0.0, r12 = 0.0;
        double inv[3] = {1.0, 1.0, 1.0};
    };

private:
    // Box lattices of one degree <= 3 on every axis evaluate from the power form of each cell
    // (knot span box): cells_ holds (d + 1)^3 x 3 coefficients per cell, refreshed when
    // control points change (only the cells a changed point touches).
    void updateCells(int i, int j, int k);  // i < 0: every cell
    int fastDegree_ = 0;                    // 0: no power form, evaluate the basis per point
    std::vector<double> cells_;

    LatticeOptions o_;
    std::array<Axis, 3> axes_;
    Frame frame_;         // local coordinates of points (deform, contains, localCoordinates)
    glm::dvec3 rows_[3];  // (T x U)/V, (U x S)/V, (S x T)/V: the gradients of the local coordinates
    std::vector<glm::dvec3> points_, rest_, offsets_;  // offsets_ = points_ - rest_ (cylinder)
};

// ---- C1 between adjacent lattices (Fig. 95) ----------------------------------------------

enum class LatticeFace { S, T, U };  // a's face at 1 along that axis meets b's face at 0

struct ContinuityReport {
    int samples = 0;              // points on the shared face where it was measured
    double positionGap = 0.0;     // max |Fa(x) - Fb(x)|
    double derivativeJump = 0.0;  // max over samples of max |Ja(x) - Jb(x)| entries
    double relativeJump = 0.0;    // derivativeJump / max |J| entry there
    int continuity = -1;          // 1: C1, 0: C0, -1: none (gap > 1e-9 scale, jump > 1e-9)
};

struct JoinOptions {
    LatticeFace face = LatticeFace::S;
    // false: the shared plane moves to the point between its neighbours that makes the
    // derivative continuous (both lattices change, their other planes do not); true: a is
    // kept and b's first two planes are set from a's last two.
    bool keepA = false;
    int samples = 9;  // samples x samples points on the shared face for the report, 2..64
};

// Checks that a and b are boxes meeting at the face (b.origin = a.origin + a's axis along
// the face, the other two axes equal, same counts and degrees on them), then constrains the
// control points and reports the continuity measured afterwards.
ContinuityReport joinLattices(Lattice& a, Lattice& b, const JoinOptions& options = {});
// The same measurement without changing anything (same checks).
ContinuityReport latticeContinuity(const Lattice& a, const Lattice& b, const JoinOptions& options = {});

// ---- composition (Figs. 97-98) -------------------------------------------------------------

// Sequential FFDs (Fig. 97): lattices[0] first, then lattices[1] on its result, ...
std::vector<glm::dvec3> deformSequential(const std::vector<const Lattice*>& lattices,
                                         const std::vector<glm::dvec3>& points);
// Hierarchical FFDs (Fig. 98): each child is carried by the parent (deformedBy); a point
// inside a child (the first that contains it) is deformed by the carried child, every other
// point by the parent. Children should keep their outer control points at rest so the
// result is continuous at their boundary (exactly so where the parent is affine).
std::vector<glm::dvec3> deformHierarchical(const Lattice& parent, const std::vector<const Lattice*>& children,
                                           const std::vector<glm::dvec3>& points);

// ---- key-framed lattices (Figs. 102-103) ---------------------------------------------------

// Control points interpolated over time between key lattices of the same kind, frame and
// counts: per control point a C1 piecewise cubic Hermite in time with Catmull-Rom tangents
// (P(k+1) - P(k-1)) / (t(k+1) - t(k-1)), one-sided differences at the ends (linear for two
// keys). Times strictly increasing; t outside [first, last] is clamped.
// The most keys a LatticeKeys holds (each is a whole lattice).
inline constexpr std::size_t kMaxLatticeKeys = 10000;

class LatticeKeys {
public:
    LatticeKeys(std::vector<double> times, std::vector<Lattice> keys);
    const std::vector<double>& times() const { return times_; }
    std::size_t size() const { return keys_.size(); }
    Lattice at(double t) const;
    std::vector<glm::dvec3> deform(double t, const std::vector<glm::dvec3>& points) const;

private:
    std::vector<double> times_;
    std::vector<Lattice> keys_;
};

}  // namespace inbetween
