// SPDX-License-Identifier: MIT
// inbetween/curves.hpp: piecewise polynomial curves in 2D and 3D.
//
// Every family (Hermite, cardinal, Catmull-Rom, Kochanek-Bartels, natural cubic, Bezier,
// B-spline) is built into one value type, `Curve`: a list of polynomial segments with the
// same degree. Segment i covers the parameter interval [breakpoints[i], breakpoints[i+1]];
// for every family except a B-spline with user-given knots the breakpoints are 0, 1, ...,
// segments, so u runs over [0, segments] (docs/curves.md). A B-spline with its
// own knot vector keeps the knot values as its parameter, so that its continuity at the
// knots is the parametric continuity the knot multiplicities promise.
//
// Points are glm::dvec3; 2D curves keep z = 0 and report dim() == 2 (1D curves, e.g. a
// fitted position-time function of one coordinate, keep y = z = 0).
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstddef>
#include <initializer_list>
#include <string>
#include <vector>

#include "inbetween/errors.hpp"
#include "inbetween/limits.hpp"

namespace inbetween {

// Points handed to a factory: 2D or 3D, from GLM vectors or a flat interleaved array.
// Construction validates only the shape; the factories validate values (finite) and counts.
struct PointList {
    std::vector<glm::dvec3> points;  // z = 0 when dim == 2
    int dim = 3;

    PointList() = default;
    PointList(const std::vector<glm::dvec2>& p);
    PointList(const std::vector<glm::dvec3>& p);
    PointList(std::initializer_list<glm::dvec2> p);
    PointList(std::initializer_list<glm::dvec3> p);
    // `flat` holds count * dim numbers: x0 [y0 [z0]] x1 ...; dim must be 1, 2 or 3.
    PointList(const double* flat, std::size_t count, int dim);

    std::size_t size() const { return points.size(); }
};

// Continuity at a joint between two segments (Fig. 29). Ordered from weakest to strongest:
// None (a gap), C0 (positions meet), G1 (tangent directions agree), C1 (first derivatives
// equal), C2 (first and second derivatives equal).
enum class Continuity { None, C0, G1, C1, C2 };
const char* toString(Continuity c);

struct KnotContinuity {
    double u;               // parameter of the joint
    Continuity continuity;  // strongest class that holds there
};

class Curve {
public:
    // Builds a curve from per-segment power-basis coefficients (ascending powers of the local
    // parameter t in [0, 1]; segment i has coefficients[i*(degree+1) + k] for t^k) and the
    // breakpoints (segments + 1 strictly increasing values). Used by the factories; public
    // so that C++ users can wrap their own segments.
    // The basis of `coefficients`: Power as above; Bezier: per segment the degree + 1 Bezier
    // control points (Bernstein basis in t), kept for high degrees, where the power basis
    // loses all precision (its coefficients grow like 4^degree); evaluated by de Casteljau.
    enum class Basis { Power, Bezier };
    // The Bezier control points of every segment must lie within +-kMaxCurveControl (1e152,
    // inbetween/limits.hpp), or InvalidArgument.
    Curve(int dim, int degree, std::vector<double> breakpoints,
          std::vector<glm::dvec3> coefficients, bool closed, Basis basis = Basis::Power);

    int dim() const { return dim_; }
    int degree() const { return degree_; }
    int segments() const { return static_cast<int>(breaks_.size()) - 1; }
    bool closed() const { return closed_; }
    double uMin() const { return breaks_.front(); }
    double uMax() const { return breaks_.back(); }
    const std::vector<double>& breakpoints() const { return breaks_; }

    // Parameter handling: u must be finite and inside [uMin, uMax]; values outside by less
    // than 1e-12 of the domain's width are clamped (round-off from u = i / n * segments),
    // anything else throws InvalidArgument naming `what`. Returns the clamped u.
    double checkParameter(double u, const char* what = "u") const;

    glm::dvec3 point(double u) const;
    // d^order P / du^order, order >= 0 (0 is the point itself; above the degree it is 0).
    // Throws InvalidArgument where it exceeds the double range (it scales as 1 / width^order
    // of the segment: a segment 1e-300 wide in u has no finite first derivative).
    glm::dvec3 derivative(double u, int order) const;
    // Curvature |P' x P''| / |P'|^3 (computed in a frame scaled by |P'|, so huge and tiny
    // curves give finite answers); 0 where |P'| <= 1e-300 (documented fallback, not NaN);
    // throws InvalidArgument where it exceeds the double range.
    double curvature(double u) const;

    // Batch evaluation: `out` receives n * dim() numbers, interleaved.
    void points(const double* us, std::size_t n, double* out) const;
    void derivatives(const double* us, std::size_t n, int order, double* out) const;

    // Segment i as Bezier control points (degree + 1 of them) and as power-basis
    // coefficients in the local t in [0, 1], ascending: for a cubic
    // {d, c, b, a} with P(t) = a t^3 + b t^2 + c t + d (EQ 29-30).
    std::vector<glm::dvec3> bezierControlPoints(int segment) const;
    std::vector<glm::dvec3> powerCoefficients(int segment) const;
    // All of them, segment after segment (degree + 1 each), in basis(): no copy.
    const std::vector<glm::dvec3>& coefficients() const { return coeffs_; }
    Basis basis() const { return basis_; }
    // d^order/dt^order of segment s at its local t in [0, 1] (either basis).
    glm::dvec3 localDerivative(int segment, double t, int order) const { return evalLocal(segment, t, order); }

    // Index of the segment holding u (after clamping), and the local t in [0, 1].
    int segmentAt(double u) const;
    double localParameter(double u, int segment) const;

    // Continuity class at every interior joint (and at the closing joint of a closed curve,
    // reported at u = uMax). Quantities agree when they differ by less than
    // relTolerance * (their magnitude + the curve's size scale).
    std::vector<KnotContinuity> continuity(double relTolerance = 1e-9) const;

    // Bounding-box diagonal of the control data; the size scale used by tolerances.
    double sizeScale() const { return scale_; }

private:
    glm::dvec3 evalLocal(int segment, double t, int order) const;
    [[noreturn]] void derivativeOverflow(double u, int order, int segment) const;
    Continuity joint(int left, int right, double relTolerance) const;

    int dim_;
    int degree_;
    bool closed_;
    Basis basis_;
    double scale_;
    std::vector<double> breaks_;
    std::vector<glm::dvec3> coeffs_;
};

// ---- Interpolating families (Fig. 28a): the curve passes through every point. ----------

struct HermiteOptions {
    bool closed = false;  // add a segment from the last point back to the first
};
// Cubic Hermite segments: P(i) = points[i], P'(i) = tangents[i] (derivative per unit u).
Curve hermite(const PointList& points, const PointList& tangents, const HermiteOptions& = {});

struct CardinalOptions {
    double tension = 0.0;  // 0 is Catmull-Rom, 1 gives zero tangents; any finite value
    bool closed = false;
};
// Tangent (1 - tension) / 2 * (P[i+1] - P[i-1]). Open curves extend the ends by reflection:
// P[-1] = 2 P[0] - P[1], P[n] = 2 P[n-1] - P[n-2].
Curve cardinal(const PointList& points, const CardinalOptions& = {});

struct CatmullRomOptions {
    double alpha = 0.5;  // 0 uniform, 0.5 centripetal (default: no cusps), 1 chordal
    bool closed = false;
};
// Barry-Goldman form with knot spacing |P[i+1] - P[i]|^alpha; each segment is then mapped to
// a unit interval of u, so for alpha > 0 the joints are G1 (C1 in the knot parameter).
// Repeated consecutive points are allowed: their segment degenerates to a point, no NaN.
Curve catmullRom(const PointList& points, const CatmullRomOptions& = {});

struct KochanekBartelsOptions {
    double tension = 0.0;     // T: > 0 tightens, < 0 slackens
    double continuity = 0.0;  // C: != 0 breaks tangent continuity at the keys
    double bias = 0.0;        // B: > 0 overshoots towards the next key, < 0 towards the last
    bool closed = false;
};
Curve kochanekBartels(const PointList& points, const KochanekBartelsOptions& = {});

struct NaturalCubicOptions {
    bool closed = false;  // periodic C2 spline instead of zero end curvature
};
// C2 interpolating cubic with global control (Fig. 30b): solves a tridiagonal system for
// the tangents (cyclic when closed). Open: P'' = 0 at both ends.
Curve naturalCubic(const PointList& points, const NaturalCubicOptions& = {});

// ---- Approximating families (Fig. 28b) -------------------------------------------------

struct BezierOptions {
    bool closed = false;  // 3n control points; the last segment ends at the first point
};
// Piecewise cubic Bezier: 3n + 1 control points make n segments (open).
Curve bezier(const PointList& controlPoints, const BezierOptions& = {});

// The highest B-spline degree accepted (work per evaluation grows as degree^2).
inline constexpr int kMaxBSplineDegree = 64;

struct BSplineOptions {
    int degree = 3;             // >= 1, <= controlPoints - 1 and <= kMaxBSplineDegree
    std::vector<double> knots;  // empty: generated (see clamped/closed); else n + degree + 1
                                // non-decreasing values for n control points
    bool clamped = true;        // generated knots: open uniform (end points interpolated)
                                // or uniform (unclamped)
    bool closed = false;        // periodic uniform B-spline (ignores clamped; knots must be
                                // empty)
};
// B-spline curve sum B_i N_{i,k}(t) (EQ 48, Cox-de Boor). Degrees <= 3 are kept in the power
// basis; higher degrees as the Bezier control points of each span, found by de Boor's
// algorithm (blossoms: convex combinations of the control points, so the curve stays in their
// convex hull at every degree). Generated knot vectors make the
// parameter run over [0, segments]; user knots keep their own values (domain
// [knots[degree], knots[n]]). Zero-length knot spans make no segment.
Curve bspline(const PointList& controlPoints, const BSplineOptions& = {});

// Cox-de Boor recursion (EQ 48): the value of basis function N_{i,degree} at t for `knots`.
// Half-open spans [t_j, t_j+1), except that t equal to the last knot of the domain belongs to
// the last non-empty span, so that the basis sums to 1 on the closed domain.
double bsplineBasis(const std::vector<double>& knots, int degree, int i, double t);

// The knot vector bspline() would generate for `count` control points: degree >= 1,
// degree + 1 <= count <= kMaxUniformKnotCount (the vector is allocated from count alone).
inline constexpr int kMaxUniformKnotCount = 1 << 24;
std::vector<double> uniformKnots(int count, int degree, bool clamped);

}  // namespace inbetween
