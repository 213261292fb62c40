// SPDX-License-Identifier: MIT
// inbetween/arclength.hpp: arc length of a Curve and the parameter <-> distance mapping.
//
// Length(u1, u2) = integral of |P'(u)| du (EQ 31-33) by adaptive Gauss-Legendre quadrature
// (EQ 40-43), in panels that start at the curve's breakpoints (the speed is only smooth inside
// a segment) and at the speed's sharp minima (near-cusps). Two ways to accept a panel:
// - planar curves of degree <= 3 (Bezier, Hermite, Catmull-Rom, B-splines of degree <= 3 in
//   2D): the speed is |w(t)| for a complex quadratic w = x' + i y', whose zeros are known in
//   closed form, so the error of an n-point rule on a panel has a proven bound (the classical
//   bound for integrands analytic in a Bernstein ellipse). A panel gets the lowest order (4 to
//   64) whose bound fits its share of the tolerance, or is cut. The error estimate is then a
//   bound, and nothing can be fooled the way Fig. 35c fools a comparison.
// - every other curve (3D, degree > 3): Fig. 36, each panel's 10-point rule compared with the
//   sum over its halves, with a minimum subdivision depth against Fig. 35c.
//
// ArcLengthTable holds (u, s) entries (Fig. 34), built by forward differencing at equal
// steps of u or by the adaptive integration (entries at its subdivision points, Fig. 36
// whatever the curve). Whatever the method, distance(u) and parameter(s) answer against the
// exact integral within the tolerance: the table always keeps the adaptive subdivision points
// (exact cumulative length and speed) for its lookups; the method decides what entries()
// shows and what interpolate(u), the method text's EQ 36-38 estimate, uses.
#pragma once

#include <glm/vec3.hpp>

#include <cstddef>
#include <vector>

#include "inbetween/curves.hpp"

namespace inbetween {

struct IntegrationOptions {
    double tolerance = 1e-10;  // relative to the length being measured; in (0, 1] (below 64 ulps,
                               // about 1.4e-14, it acts as 64 ulps: round-off rules there)
    int minDepth = 1;          // Fig. 36 comparison: every piece is split at least this often
                               // (Fig. 35c guard); the certified path needs no guard
    int maxDepth = 30;         // a panel is never split further than this
};

struct LengthResult {
    double length = 0.0;
    double errorEstimate = 0.0;  // planar degree <= 3: a proven bound on the error of
                                 // `length` (quadrature bounds plus round-off); otherwise the
                                 // sum over accepted panels of |whole - (left + right)|, an
                                 // upper estimate
    int panels = 0;              // accepted panels
};

// Signed: u2 < u1 gives a negative length. u1, u2 inside the curve's domain.
LengthResult arcLength(const Curve& curve, double u1, double u2,
                       const IntegrationOptions& options = {});
double length(const Curve& curve, const IntegrationOptions& options = {});

enum class TableMethod {
    Adaptive,           // entries at the adaptive integration's subdivision points (Fig. 36)
    ForwardDifference,  // `samples` equal steps of u, s = sum of chord lengths (Fig. 34)
};

struct ArcLengthTableOptions {
    TableMethod method = TableMethod::Adaptive;
    int samples = 256;         // ForwardDifference: number of steps of u, >= 1
    double tolerance = 1e-10;  // relative to the total length; in (0, 1]
};

struct ArcLengthEntry {
    double u;  // parameter
    double s;  // arc length from uMin: exact (Adaptive) or chord sum (ForwardDifference)
};

class ArcLengthTable {
public:
    explicit ArcLengthTable(const Curve& curve, const ArcLengthTableOptions& options = {});

    const Curve& curve() const { return curve_; }
    double length() const { return total_; }
    double tolerance() const { return absTol_; }   // absolute, in curve units
    double errorEstimate() const { return error_; }  // of the exact lengths stored inside
    TableMethod method() const { return method_; }

    // The table itself (Fig. 34): what the playground shows.
    const std::vector<ArcLengthEntry>& entries() const { return entries_; }
    // EQ 36-38: the table's own estimate, binary search + linear interpolation of entries.
    double interpolate(double u) const;

    // s(u), exact integral to within tolerance(). u in the curve's domain (clamped within
    // round-off, else InvalidArgument).
    double distance(double u) const;
    // u(s) with |distance(u) - s| <= tolerance(); s in [0, length()] (clamped within
    // round-off, else InvalidArgument). Mostly O(1): the length is cut into pieces of equal
    // length, each with u(s) as a polynomial certified at build time to within half the
    // tolerance; elsewhere (kinks, stops, tolerances near round-off) a search of the node
    // intervals and safeguarded Newton on the exact integral (see arclength_table.cpp). The batch
    // gives the same bits as parameter(s) one by one; out may be s itself (in place), no
    // other overlap.
    double parameter(double s) const;
    void parameters(const double* s, std::size_t n, double* out) const;
    double parameterAtFraction(double fraction) const;  // fraction in [0, 1]
    // The share of [0, length()] where parameter(s) takes a certified piece (0 to 1).
    double certifiedShare() const;

    glm::dvec3 pointAt(double s) const;
    glm::dvec3 pointAtFraction(double fraction) const;
    // n >= 2 parameters / points at equal arc length, first and last at the ends.
    std::vector<double> spacedParameters(int n) const;
    std::vector<glm::dvec3> spacedPoints(int n) const;

private:
    int nodeBelowU(double u) const;
    void checkDistance(double s, const char* what) const;  // throws unless s in [0, length]
    double parameterInRange(double s) const;                // parameter() after the check
    int nodeBelowS(double s) const;                         // by binary search (build time)
    double nodeParameter(double s, int node) const;         // u(s) inside node interval `node`
    double hermiteGuess(int k, double x) const;
    double exactFromNode(int node, double u) const;
    struct PieceView;                                     // the pieces, for the query loops
    PieceView pieceView() const;
    // The constructor's steps (arclength_table.cpp), in order.
    struct Build;
    void integrateDomain(double tolerance, Build& build);
    void buildNodeIntervals(const Build& build);
    void buildPieces();
    void buildEntries(const ArcLengthTableOptions& options, std::vector<ArcLengthEntry> adaptiveEntries);
    int fitPieces(int count, std::vector<double>& coeffs, std::vector<char>& certified) const;

    Curve curve_;
    TableMethod method_;
    double absTol_ = 0.0;
    double refineStop_ = 0.0;  // where Newton stops off the pieces (and the pieces' data)
    double total_ = 0.0;
    double error_ = 0.0;
    std::vector<ArcLengthEntry> entries_;
    // The exact structure behind distance() and parameter(), whatever the method: the
    // adaptive integration's subdivision points with their exact cumulative length and
    // speed |P'(u)|, and the segment each node interval lies in.
    std::vector<double> nodeU_, nodeS_, nodeSpeed_;
    std::vector<int> nodeSegment_;
    // Per node interval: the exact length from its start as a degree-10 polynomial in
    // y in [-1, 1] (11 coefficients each; see arclength_table.cpp).
    std::vector<double> nodePoly_;
    // Per node interval: u(s) from Chebyshev interpolation, as monomial coefficients in
    // [-1, 1] (11 each), where it was verified; see arclength_table.cpp.
    std::vector<double> nodeInverse_;
    std::vector<char> nodeHasInverse_;
    // Pieces of equal length (pieceScale_ per unit length) for parameter(s) in O(1): per
    // piece, u(s) as a degree-7 polynomial (8 monomial coefficients in x in [-1, 1]) where it
    // is certified to within half the tolerance, and the node interval where a search for s
    // in the piece starts (the path of pieces that are not certified).
    std::vector<double> pieceCoeffs_;
    std::vector<char> pieceCertified_;
    std::vector<int> pieceNode_;
    double pieceScale_ = 0.0;
    // Power coefficients of dP/dt per segment (the integrand), and their degree.
    std::vector<glm::dvec3> speedCoeffs_;
    int speedDegree_ = 0;
};

}  // namespace inbetween
