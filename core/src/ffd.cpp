// SPDX-License-Identifier: MIT
// Free-form deformation (Sederberg and Parry 1986; EQ 67-72, Figs. 93-103).
//
// Decisions where the header leaves room:
// - EQ 72's Bernstein sum is evaluated as a B-spline (clamped knots): with no interior knot
//   that is the Bernstein basis itself, so one code path serves both. The per-axis basis is
//   the Cox-de Boor triangle for the span holding the coordinate; a coordinate outside
//   [0, 1] (Extrapolate) uses the first / last span's polynomial.
// - The tensor sum contracts the fastest axis (u, k) first: (d+1)^2 sums of d+1 terms, then
//   d+1 of d+1, then one: fewer multiplications than forming every weight product, and no
//   allocation per point.
// - Periodic theta (cylinder): uniform knots at integers, shifted so that basis j peaks at
//   theta = j / count.
// - The 1e-12 margin: a point on a face (round-off either way) must not flip between
//   deformed and left alone.
// The batch kernels of deform() are in ffd_batch.cpp, joins between lattices in
// ffd_join.cpp, lattices used together (sequence, hierarchy, key frames) in ffd_compose.cpp.
#include "inbetween/ffd.hpp"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "check.hpp"
#include "ffd_internal.hpp"

namespace inbetween {

namespace {

using glm::dvec3;
using detail::fail;

using namespace ffd_detail;  // kMargin, kMaxDegree, kTwoPi, spanIndex, solveFrame

constexpr int kMaxDivisions = 64;

// One axis's basis at a coordinate: the degree + 1 non-zero values (and derivatives with
// respect to the coordinate), for control points first .. first + degree (periodic: mod count).
struct AxisEval {
    int first = 0;
    double n[kMaxDegree + 1];
    double dn[kMaxDegree + 1];
};

// Cox-de Boor triangle (the B-spline basis of degree d on knot span `span`, x in or near
// [knots[span], knots[span + 1]]): n[0..d] = N_{span-d..span}. With `lower`, the degree d - 1
// values are kept there (for derivatives).
inline void basisFunctions(const double* knots, int span, double x, int d, double* n, double* lower) {
    double left[kMaxDegree + 1], right[kMaxDegree + 1];
    n[0] = 1.0;
    for (int j = 1; j <= d; ++j) {
        if (lower && j == d)
            for (int r = 0; r < d; ++r) lower[r] = n[r];
        left[j] = x - knots[span + 1 - j];
        right[j] = knots[span + j] - x;
        double saved = 0.0;
        for (int r = 0; r < j; ++r) {
            const double tmp = n[r] / (right[r + 1] + left[j - r]);
            n[r] = saved + right[r + 1] * tmp;
            saved = left[j - r] * tmp;
        }
        n[j] = saved;
    }
    if (lower && d == 0) lower[0] = 0.0;
}

// Integer knots 0, 1, 2, ... for the periodic (uniform) axis.
struct UniformKnots {
    double k[2 * kMaxDegree + 2];
    UniformKnots() {
        for (int i = 0; i < 2 * kMaxDegree + 2; ++i) k[i] = i;
    }
};
const UniformKnots kUniform;

inline void evalAxis(const Lattice::Axis& a, double x, AxisEval& e, bool derivative) {
    const int d = a.degree;
    double lower[kMaxDegree + 1];
    const double* knots;
    int span;
    double at;
    double scale;  // d(knot parameter) / dx
    if (a.periodic) {
        const double y = x * a.count + 0.5 * (d + 1);
        const double fl = std::floor(y);
        e.first = static_cast<int>(fl) - d;
        knots = kUniform.k;
        span = d;
        at = d + (y - fl);
        scale = a.count;
    } else {
        const int spans = a.count - d;
        const int kk = spanIndex(x, spans);
        e.first = kk;
        knots = a.knots.data();
        span = d + kk;
        at = x;
        scale = 1.0;
    }
    basisFunctions(knots, span, at, d, e.n, derivative ? lower : nullptr);
    if (!derivative) return;
    // N'_{i,d} = d/(u_{i+d} - u_i) N_{i,d-1} - d/(u_{i+d+1} - u_{i+1}) N_{i+1,d-1}
    for (int r = 0; r <= d; ++r) {
        const int i = span - d + r;
        double v = 0.0;
        if (r >= 1) {
            const double w = knots[i + d] - knots[i];
            if (w > 0.0) v += lower[r - 1] / w;
        }
        if (r < d) {
            const double w = knots[i + d + 1] - knots[i + 1];
            if (w > 0.0) v -= lower[r] / w;
        }
        e.dn[r] = d * v * scale;
    }
}

Lattice::Axis clampedAxis(int count, int degree) {
    Lattice::Axis a;
    a.degree = degree;
    a.count = count;
    const int spans = count - degree;
    a.knots.assign(static_cast<std::size_t>(count + degree + 1), 0.0);
    for (int i = 0; i < spans - 1; ++i) a.knots[degree + 1 + i] = static_cast<double>(i + 1) / spans;
    for (int i = count; i < count + degree + 1; ++i) a.knots[i] = 1.0;
    return a;
}

// Greville abscissa of control point i: the average of knots i+1 .. i+d (i / (count - 1)
// for Bernstein). Linear precision: sum N_i(x) g_i = x.
double greville(const Lattice::Axis& a, int i) {
    if (a.periodic) return static_cast<double>(i) / a.count;
    double s = 0.0;
    for (int k = 1; k <= a.degree; ++k) s += a.knots[i + k];
    return s / a.degree;
}

// The Cox-de Boor triangle of basisFunctions() run on polynomials in tau = x - knots[span]:
// left[j] = tau + (knots[span] - knots[span + 1 - j]), right[j] = (knots[span + j] -
// knots[span]) - tau, and the divisions are by knot differences (constants). Out: (d + 1)^2
// coefficients, basis r's coefficient of tau^p at [r * (d + 1) + p].
void spanPolynomials(const double* knots, int span, int d, double* out) {
    using Poly = std::array<double, kMaxDegree + 1>;
    Poly n[kMaxDegree + 1];
    for (auto& p : n) p.fill(0.0);
    n[0][0] = 1.0;
    double left[kMaxDegree + 1], right[kMaxDegree + 1];  // the constant parts
    for (int j = 1; j <= d; ++j) {
        left[j] = knots[span] - knots[span + 1 - j];
        right[j] = knots[span + j] - knots[span];
        Poly saved;
        saved.fill(0.0);
        for (int r = 0; r < j; ++r) {
            const double den = right[r + 1] + left[j - r];
            Poly tmp;
            for (int p = 0; p <= d; ++p) tmp[p] = den != 0.0 ? n[r][p] / den : 0.0;
            Poly next = saved;  // saved + (right - tau) * tmp
            for (int p = 0; p <= d; ++p) {
                next[p] += right[r + 1] * tmp[p];
                if (p > 0) next[p] -= tmp[p - 1];
            }
            n[r] = next;
            for (int p = 0; p <= d; ++p) saved[p] = left[j - r] * tmp[p] + (p > 0 ? tmp[p - 1] : 0.0);
        }
        n[j] = saved;
    }
    for (int r = 0; r <= d; ++r)
        for (int p = 0; p <= d; ++p) out[r * (d + 1) + p] = n[r][p];
}

void buildPolynomials(Lattice::Axis& a) {
    const int d = a.degree, w = (d + 1) * (d + 1);
    a.spans = a.periodic ? 1 : a.count - d;
    a.coef.assign(static_cast<std::size_t>(a.spans) * w, 0.0);
    for (int sp = 0; sp < a.spans; ++sp) {
        if (a.periodic) spanPolynomials(kUniform.k, d, d, &a.coef[0]);
        else spanPolynomials(a.knots.data(), d + sp, d, &a.coef[static_cast<std::size_t>(sp) * w]);
    }
}

// Classical Gram-Schmidt with one reorthogonalization pass: Q orthogonal to round-off while
// the frame's condition number times epsilon stays below 1 (the volume check keeps it there).
Lattice::Frame frameOf(const dvec3& s, const dvec3& t, const dvec3& u) {
    Lattice::Frame f;
    const double r00 = detail::robustLength(s);
    f.q[0] = s / r00;
    dvec3 v = t;
    for (int pass = 0; pass < 2; ++pass) {
        const double c = glm::dot(f.q[0], v);
        v -= c * f.q[0];
        f.r01 += c;
    }
    const double r11 = detail::robustLength(v);
    f.q[1] = v / r11;
    v = u;
    for (int pass = 0; pass < 2; ++pass) {
        const double c0 = glm::dot(f.q[0], v);
        v -= c0 * f.q[0];
        const double c1 = glm::dot(f.q[1], v);
        v -= c1 * f.q[1];
        f.r02 += c0;
        f.r12 += c1;
    }
    const double r22 = detail::robustLength(v);
    f.q[2] = v / r22;
    f.inv[0] = 1.0 / r00;
    f.inv[1] = 1.0 / r11;
    f.inv[2] = 1.0 / r22;
    return f;
}

}  // namespace

// ---- Lattice -------------------------------------------------------------------------------

Lattice::Lattice(const LatticeOptions& o) : o_(o) {
    const char* fn = "lattice";
    if (o.kind != LatticeKind::Box && o.kind != LatticeKind::Cylinder)
        fail(fn, ": kind must be box or cylinder (got ", static_cast<int>(o.kind), ")");
    if (o.outside != OutsidePoints::Keep && o.outside != OutsidePoints::Extrapolate)
        fail(fn, ": outside must be keep or extrapolate (got ", static_cast<int>(o.outside), ")");
    const dvec3* vs[4] = {&o.origin, &o.s, &o.t, &o.u};
    const char* names[4] = {"origin", "s", "t", "u"};
    for (int i = 0; i < 4; ++i) detail::requireCoordinates(*vs[i], fn, names[i]);
    const bool cyl = o.kind == LatticeKind::Cylinder;
    for (int a = 0; a < 3; ++a) {
        const int div = o.divisions[a], deg = o.degree[a];
        const bool around = cyl && a == 1;
        const int lo = around ? 3 : 1;
        if (div < lo || div > kMaxDivisions)
            fail(fn, ": divisions[", a, "] must be an integer in [", lo, ", ", kMaxDivisions, "] (got ", div, ")");
        const int count = around ? div : div + 1;
        if (deg < 1) fail(fn, ": degree[", a, "] must be >= 1 (got ", deg, ")");
        if (deg > kMaxDegree) fail(fn, ": degree[", a, "] must be <= ", kMaxDegree, " (got ", deg, ")");
        if (deg > count - 1)
            fail(fn, ": degree[", a, "] must be <= ", around ? "the control points around - 1 (" : "divisions (",
                 count - 1, ") (got ", deg, ")");
        if (around) {
            axes_[a].degree = deg;
            axes_[a].count = count;
            axes_[a].periodic = true;
        } else {
            axes_[a] = clampedAxis(count, deg);
        }
        buildPolynomials(axes_[a]);
    }
    // The triple product in units of |s||t||u| (from unit vectors: no product of three
    // lengths to underflow or overflow); 1 for orthogonal axes, 0 for coplanar ones.
    const double ls = detail::robustLength(o.s), lt = detail::robustLength(o.t), lu = detail::robustLength(o.u);
    if (!(ls > 0.0 && lt > 0.0 && lu > 0.0))
        fail(fn, ": s, t, u must span a volume (|s| = ", ls, ", |t| = ", lt, ", |u| = ", lu, ")");
    const dvec3 sh = o.s / ls, th = o.t / lt, uh = o.u / lu;
    const double ratio = glm::dot(sh, glm::cross(th, uh));
    if (!(std::fabs(ratio) > 1e-12))
        fail(fn, ": s, t, u must span a volume (s . (t x u) / (|s||t||u|) = ", ratio, ")");
    // EQ 67-69: the three denominators are the same triple product, ratio |s||t||u|.
    rows_[0] = glm::cross(th, uh) / (ratio * ls);
    rows_[1] = glm::cross(uh, sh) / (ratio * lt);
    rows_[2] = glm::cross(sh, th) / (ratio * lu);
    frame_ = frameOf(o.s, o.t, o.u);
    for (int a = 0; a < 3; ++a)
        if (!detail::finite(rows_[a]) || !detail::finite(frame_.q[a]) || !std::isfinite(frame_.inv[a]))
            fail(fn, ": s, t, u are too short to invert in double precision (|s| = ", ls, ", |t| = ", lt,
                 ", |u| = ", lu, ")");

    const int cl = axes_[0].count, cm = axes_[1].count, cn = axes_[2].count;
    rest_.resize(static_cast<std::size_t>(cl) * cm * cn);
    for (int i = 0; i < cl; ++i)
        for (int j = 0; j < cm; ++j)
            for (int k = 0; k < cn; ++k) {
                const double g0 = greville(axes_[0], i), g1 = greville(axes_[1], j), g2 = greville(axes_[2], k);
                dvec3 p;
                if (cyl) {
                    const double th = kTwoPi * g1;
                    p = o.origin + g0 * std::cos(th) * o.s + g0 * std::sin(th) * o.t + g2 * o.u;
                } else {
                    p = o.origin + g0 * o.s + g1 * o.t + g2 * o.u;  // EQ 71 (Greville spacing)
                }
                rest_[(static_cast<std::size_t>(i) * cm + j) * cn + k] = p;
            }
    points_ = rest_;
    offsets_.assign(rest_.size(), dvec3(0.0));
    const int d = axes_[0].degree;
    const std::size_t cells = static_cast<std::size_t>(axes_[0].spans) * axes_[1].spans * axes_[2].spans;
    if (!cyl && d <= 3 && axes_[1].degree == d && axes_[2].degree == d &&
        cells * (d + 1) * (d + 1) * (d + 1) * 3 <= (std::size_t(1) << 20)) {
        fastDegree_ = d;
        cells_.assign(cells * (d + 1) * (d + 1) * (d + 1) * 3, 0.0);
        updateCells(-1, 0, 0);
    }
}

// Cell (c0, c1, c2)'s polynomial in the offsets (tau0, tau1, tau2) from its corner:
// coefficient of tau0^p tau1^q tau2^r at [((r * n + q) * n + p) * 3 + xyz], n = d + 1, so
// that Horner runs over contiguous blocks (tau2 over n^2 x 3 numbers, then tau1, then tau0).
void Lattice::updateCells(int ci, int cj, int ck) {
    if (fastDegree_ == 0) return;
    const int d = fastDegree_, n = d + 1, w = n * n;
    const int sp[3] = {axes_[0].spans, axes_[1].spans, axes_[2].spans};
    int lo[3] = {0, 0, 0}, hi[3] = {sp[0] - 1, sp[1] - 1, sp[2] - 1};
    if (ci >= 0) {  // the cells whose basis includes control point (ci, cj, ck): spans c - d .. c
        const int c[3] = {ci, cj, ck};
        for (int a = 0; a < 3; ++a) {
            lo[a] = std::max(0, c[a] - d);
            hi[a] = std::min(sp[a] - 1, c[a]);
        }
    }
    const int cm = axes_[1].count, cn = axes_[2].count;
    const std::size_t block = static_cast<std::size_t>(n) * n * n * 3;
    for (int s0 = lo[0]; s0 <= hi[0]; ++s0)
        for (int s1 = lo[1]; s1 <= hi[1]; ++s1)
            for (int s2 = lo[2]; s2 <= hi[2]; ++s2) {
                const double* A0 = axes_[0].coef.data() + static_cast<std::size_t>(s0) * w;
                const double* A1 = axes_[1].coef.data() + static_cast<std::size_t>(s1) * w;
                const double* A2 = axes_[2].coef.data() + static_cast<std::size_t>(s2) * w;
                double* C = cells_.data() + ((static_cast<std::size_t>(s0) * sp[1] + s1) * sp[2] + s2) * block;
                for (int r = 0; r < n; ++r)
                    for (int q = 0; q < n; ++q)
                        for (int p = 0; p < n; ++p) {
                            dvec3 acc(0.0);
                            for (int i = 0; i < n; ++i)
                                for (int j = 0; j < n; ++j) {
                                    const double wij = A0[i * n + p] * A1[j * n + q];
                                    if (wij == 0.0) continue;
                                    const dvec3* row = &points_[(static_cast<std::size_t>(s0 + i) * cm + s1 + j) * cn + s2];
                                    dvec3 z(0.0);
                                    for (int k = 0; k < n; ++k) z += A2[k * n + r] * row[k];
                                    acc += wij * z;
                                }
                            double* out = C + ((static_cast<std::size_t>(r) * n + q) * n + p) * 3;
                            out[0] = acc.x;
                            out[1] = acc.y;
                            out[2] = acc.z;
                        }
            }
}

std::size_t Lattice::index(int i, int j, int k) const {
    const int c[3] = {i, j, k};
    const char* names[3] = {"i", "j", "k"};
    for (int a = 0; a < 3; ++a)
        if (c[a] < 0 || c[a] >= axes_[a].count)
            fail("Lattice.index: ", names[a], " must be in [0, ", axes_[a].count - 1, "] (got ", c[a], ")");
    return (static_cast<std::size_t>(i) * axes_[1].count + j) * axes_[2].count + k;
}

void Lattice::setControlPoint(int i, int j, int k, const glm::dvec3& p) {
    detail::requireCoordinates(p, "Lattice.setControlPoint", "p");
    const int c[3] = {i, j, k};
    const char* names[3] = {"i", "j", "k"};
    for (int a = 0; a < 3; ++a)
        if (c[a] < 0 || c[a] >= axes_[a].count)
            fail("Lattice.setControlPoint: ", names[a], " must be in [0, ", axes_[a].count - 1, "] (got ", c[a], ")");
    const std::size_t idx = index(i, j, k);
    points_[idx] = p;
    offsets_[idx] = p - rest_[idx];
    updateCells(i, j, k);
}

void Lattice::setControlPoints(const std::vector<glm::dvec3>& points) {
    if (points.size() != points_.size())
        fail("Lattice.setControlPoints: points must hold ", points_.size(), " control points (got ", points.size(), ")");
    ffd_detail::requireControlPoints(points, "Lattice.setControlPoints", "points");
    points_ = points;
    for (std::size_t i = 0; i < points_.size(); ++i) offsets_[i] = points_[i] - rest_[i];
    updateCells(-1, 0, 0);
}

void Lattice::reset() {
    points_ = rest_;
    offsets_.assign(rest_.size(), dvec3(0.0));
    updateCells(-1, 0, 0);
}

namespace {

// (s, t, u) or (r, theta, z) of x; Infinity for a point too far from a small lattice.
dvec3 localOf(const Lattice::Frame& frame, const dvec3& origin, LatticeKind kind, const dvec3& x) {
    const dvec3 l = solveFrame(frame, x - origin);
    if (kind == LatticeKind::Box) return l;
    const double r = std::hypot(l.x, l.y);
    double th = r > 0.0 ? std::atan2(l.y, l.x) / kTwoPi : 0.0;
    if (th < 0.0) th += 1.0;
    if (th >= 1.0) th -= 1.0;
    return {r, th, l.z};
}

}  // namespace

glm::dvec3 Lattice::localCoordinates(const glm::dvec3& x) const {
    const dvec3 l = localOf(frame_, o_.origin, o_.kind, x);
    if (!detail::finite(l))
        fail("Lattice.localCoordinates: x is too far from the lattice for its local coordinates to be finite (got (",
             x.x, ", ", x.y, ", ", x.z, "))");
    return l;
}

bool Lattice::contains(const glm::dvec3& x) const {
    const dvec3 l = localOf(frame_, o_.origin, o_.kind, x);  // Infinity / NaN: outside
    for (int a = 0; a < 3; ++a) {
        if (axes_[a].periodic) continue;
        if (!(l[a] >= -kMargin && l[a] <= 1.0 + kMargin)) return false;
    }
    return true;
}

namespace {

// sum_i sum_j sum_k ns[i] nt[j] nu[k] P[first + (i, j, k)], contracted k first.
inline dvec3 contract(const dvec3* P, int cm, int cn, const AxisEval* e, const int* deg, const int* counts,
                      const bool* periodic, const double* const* w) {
    dvec3 acc(0.0);
    for (int a = 0; a <= deg[0]; ++a) {
        const int i = e[0].first + a;
        dvec3 ri(0.0);
        for (int b = 0; b <= deg[1]; ++b) {
            int j = e[1].first + b;
            if (periodic[1]) j = ((j % counts[1]) + counts[1]) % counts[1];
            const dvec3* row = P + (static_cast<std::size_t>(i) * cm + j) * cn + e[2].first;
            dvec3 q(0.0);
            for (int c = 0; c <= deg[2]; ++c) q += w[2][c] * row[c];
            ri += w[1][b] * q;
        }
        acc += w[0][a] * ri;
    }
    return acc;
}

// The cylinder's dF/dtheta: sum_i sum_j sum_k ns[i] nt'[j] nu[k] (D[i, j, k] - D[i, first j, k]).
// The basis derivatives along theta sum to zero, so subtracting one offset per (i, k) leaves
// the value unchanged; on the axis (i = 0, where the control points of a ring coincide at
// rest and usually move together) the differences are exactly zero, so the term stays zero
// there instead of carrying round-off that the 1 / r of the theta gradient would magnify.
inline dvec3 thetaDerivative(const dvec3* P, int cm, int cn, const AxisEval* e, const int* deg, int around) {
    dvec3 acc(0.0);
    for (int a = 0; a <= deg[0]; ++a) {
        const int i = e[0].first + a;
        dvec3 ri(0.0);
        const int j0 = ((e[1].first % around) + around) % around;
        const dvec3* ref = P + (static_cast<std::size_t>(i) * cm + j0) * cn + e[2].first;
        for (int b = 0; b <= deg[1]; ++b) {
            const int j = (((e[1].first + b) % around) + around) % around;
            const dvec3* row = P + (static_cast<std::size_t>(i) * cm + j) * cn + e[2].first;
            dvec3 q(0.0);
            for (int c = 0; c <= deg[2]; ++c) q += e[2].n[c] * (row[c] - ref[c]);
            ri += e[1].dn[b] * q;
        }
        acc += e[0].n[a] * ri;
    }
    return acc;
}

}  // namespace

glm::dvec3 Lattice::deform(const glm::dvec3& x) const {
    dvec3 out;
    deform(&x.x, &out.x, 1);
    return out;
}

glm::dmat3 Lattice::jacobian(const glm::dvec3& x) const {
    if (!detail::finite(x)) fail("Lattice.jacobian: x must have finite coordinates");
    const bool cyl = o_.kind == LatticeKind::Cylinder;
    const dvec3 lin = solveFrame(frame_, x - o_.origin);
    const dvec3 l = localOf(frame_, o_.origin, o_.kind, x);
    if (o_.outside == OutsidePoints::Keep && !contains(x)) return glm::dmat3(1.0);
    if (!detail::finite(l) || !detail::finite(lin))
        fail("Lattice.jacobian: x is too far from the lattice for its local coordinates to be finite");
    const int deg[3] = {axes_[0].degree, axes_[1].degree, axes_[2].degree};
    const int counts[3] = {axes_[0].count, axes_[1].count, axes_[2].count};
    const bool periodic[3] = {false, cyl, false};
    AxisEval e[3];
    for (int a = 0; a < 3; ++a) evalAxis(axes_[a], l[a], e[a], true);
    // Displacement form for both kinds, F(x) = x + D(x): the rest lattice reproduces x exactly
    // (linear precision, extrapolated too), so J = I + sum_a dD/dl_a (x) grad l_a. Far outside
    // an extrapolating lattice the basis derivatives are huge with alternating signs; summed
    // over the absolute control points they cancel catastrophically, over the offsets only
    // what was moved contributes (at rest J is I exactly).
    const dvec3* P = offsets_.data();
    dvec3 dl[3];  // dD/d(local coordinate a)
    for (int a = 0; a < 3; ++a) {
        const double* w[3] = {e[0].n, e[1].n, e[2].n};
        w[a] = e[a].dn;
        dl[a] = cyl && a == 1 ? thetaDerivative(P, counts[1], counts[2], e, deg, counts[1])
                              : contract(P, counts[1], counts[2], e, deg, counts, periodic, w);
    }
    const auto finiteResult = [](const glm::dmat3& J) {
        for (int k = 0; k < 3; ++k)
            if (!detail::finite(J[k])) fail("Lattice.jacobian: the derivative at x leaves the double range");
        return J;
    };
    if (!cyl) {
        glm::dmat3 J(1.0);
        for (int a = 0; a < 3; ++a) J += glm::outerProduct(dl[a], rows_[a]);
        return finiteResult(J);
    }
    // Cylinder, x + D(r, theta, z): grad r = cos rows0 + sin rows1, grad theta = (cos rows1 -
    // sin rows0) / (2 pi r). The cosine and sine are lin / r (bounded, no r^2 to underflow),
    // and dD/dtheta is divided by 2 pi r before it multiplies anything: it vanishes like r on
    // the axis when the axis control points agree, so the quotient stays finite even for a
    // denormal r. When they were moved apart the deformation tears at the axis and its
    // derivative grows like 1 / r; past the double range that is a refusal, not Infinity.
    glm::dmat3 J(1.0);
    J += glm::outerProduct(dl[2], rows_[2]);
    const double r = l.x;
    if (r > 0.0) {
        const double c = lin.x / r, s = lin.y / r;
        J += glm::outerProduct(dl[0], c * rows_[0] + s * rows_[1]);
        const dvec3 rate = dl[1] / (kTwoPi * r);
        const glm::dmat3 theta = glm::outerProduct(rate, c * rows_[1] - s * rows_[0]);
        for (int k = 0; k < 3; ++k)
            if (!detail::finite(rate) || !detail::finite(theta[k]))
                fail("Lattice.jacobian: x is ", r, " (in lattice units) from the cylinder's axis, where the "
                     "deformation's derivative is unbounded: the control points on the axis were moved apart");
        J += theta;
    } else {
        J += glm::outerProduct(dl[0], rows_[0]);  // one-sided along theta = 0
    }
    return finiteResult(J);
}

Lattice Lattice::transformed(const glm::dmat4& m) const {
    const char* fn = "Lattice.transformed";
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r])) fail(fn, ": matrix must be finite (entry ", r * 4 + c, " is ", m[c][r], ")");
    if (m[0][3] != 0.0 || m[1][3] != 0.0 || m[2][3] != 0.0 || m[3][3] != 1.0)
        fail(fn, ": matrix must be affine (last row 0 0 0 1, got ", m[0][3], " ", m[1][3], " ", m[2][3], " ", m[3][3], ")");
    const glm::dmat3 L(m);
    const double det = glm::determinant(L);
    const double scale = glm::length(L[0]) * glm::length(L[1]) * glm::length(L[2]);
    if (!(std::fabs(det) > 1e-12 * scale))
        fail(fn, ": matrix must have an invertible linear part (determinant ", det, ")");
    LatticeOptions o = o_;
    o.origin = dvec3(m * glm::dvec4(o_.origin, 1.0));
    o.s = L * o_.s;
    o.t = L * o_.t;
    o.u = L * o_.u;
    detail::requireCoordinates(o.origin, fn, "the transformed origin");
    for (const dvec3* axis : {&o.s, &o.t, &o.u}) detail::requireCoordinates(*axis, fn, "the transformed axes");
    Lattice out(o);
    std::vector<dvec3> pts(points_.size());
    for (std::size_t i = 0; i < pts.size(); ++i) pts[i] = dvec3(m * glm::dvec4(points_[i], 1.0));
    ffd_detail::requireControlPoints(pts, fn, "the transformed control points");
    out.setControlPoints(pts);
    return out;
}

Lattice Lattice::deformedBy(const Lattice& parent) const {
    Lattice out = *this;
    std::vector<dvec3> pts(points_.size());
    parent.deform(&points_[0].x, &pts[0].x, points_.size());
    ffd_detail::requireControlPoints(pts, "Lattice.deformedBy", "the deformed control points");
    out.setControlPoints(pts);
    return out;
}

}  // namespace inbetween
