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
// Joins between lattices are in ffd_join.cpp, lattices used together (sequence, hierarchy,
// key frames) in ffd_compose.cpp.
#include "inbetween/ffd.hpp"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "check.hpp"

namespace inbetween {

namespace {

using glm::dvec3;
using detail::fail;

constexpr int kMaxDegree = 20;
constexpr int kMaxDivisions = 64;
constexpr double kMargin = 1e-12;
constexpr double kTwoPi = 6.283185307179586476925286766559;

// One axis's basis at a coordinate: the degree + 1 non-zero values (and derivatives with
// respect to the coordinate), for control points first .. first + degree (periodic: mod count).
struct AxisEval {
    int first = 0;
    double n[kMaxDegree + 1];
    double dn[kMaxDegree + 1];
};

// floor(x * spans) clamped to [0, spans - 1]: the span (or cell) a local coordinate falls in.
// Clamped before the conversion to int, since a point far outside a small lattice gives a
// product beyond int's range (NaN gives 0).
inline int spanIndex(double x, int spans) {
    const double s = std::floor(x * spans);
    if (!(s >= 1.0)) return 0;
    return s >= spans - 1 ? spans - 1 : static_cast<int>(s);
}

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
    const double volume = glm::dot(o.s, glm::cross(o.t, o.u));
    const double scale = glm::length(o.s) * glm::length(o.t) * glm::length(o.u);
    if (!(std::fabs(volume) > 1e-12 * scale) || !(scale > 0.0) || !std::isfinite(volume))
        fail(fn, ": s, t, u must span a volume (s . (t x u) = ", volume, ", |s||t||u| = ", scale, ")");
    // EQ 67-69: the three denominators are the same triple product.
    rows_[0] = glm::cross(o.t, o.u) / volume;
    rows_[1] = glm::cross(o.u, o.s) / volume;
    rows_[2] = glm::cross(o.s, o.t) / volume;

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
    if (!detail::finite(p)) fail("Lattice.setControlPoint: p must have finite coordinates");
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
    detail::requireFinitePoints(points, "Lattice.setControlPoints", "points");
    points_ = points;
    for (std::size_t i = 0; i < points_.size(); ++i) offsets_[i] = points_[i] - rest_[i];
    updateCells(-1, 0, 0);
}

void Lattice::reset() {
    points_ = rest_;
    offsets_.assign(rest_.size(), dvec3(0.0));
    updateCells(-1, 0, 0);
}

glm::dvec3 Lattice::localCoordinates(const glm::dvec3& x) const {
    const dvec3 d = x - o_.origin;
    const dvec3 l(glm::dot(rows_[0], d), glm::dot(rows_[1], d), glm::dot(rows_[2], d));
    if (o_.kind == LatticeKind::Box) return l;
    const double r = std::hypot(l.x, l.y);
    double th = r > 0.0 ? std::atan2(l.y, l.x) / kTwoPi : 0.0;
    if (th < 0.0) th += 1.0;
    if (th >= 1.0) th -= 1.0;
    return {r, th, l.z};
}

bool Lattice::contains(const glm::dvec3& x) const {
    const dvec3 l = localCoordinates(x);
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

}  // namespace

glm::dvec3 Lattice::deform(const glm::dvec3& x) const {
    dvec3 out;
    deform(&x.x, &out.x, 1);
    return out;
}

namespace {

// The non-zero basis values at x from the per-span polynomials (Horner in the offset from
// the span's start); returns the first control index (periodic: not yet wrapped). D > 0 fixes
// the degree at compile time (the common cubic lattice unrolls), D = 0 reads it from the axis.
template <int D>
inline int weights(const Lattice::Axis& a, double x, double* w) {
    const int d = D > 0 ? D : a.degree;
    int sp = 0, first;
    double tau;
    if (a.periodic) {
        const double y = x * a.count + 0.5 * (d + 1);
        const double fl = std::floor(y);
        first = static_cast<int>(fl) - d;
        tau = y - fl;
    } else {
        sp = spanIndex(x, a.spans);
        tau = x - a.knots[d + sp];
        first = sp;
    }
    const double* c = a.coef.data() + static_cast<std::size_t>(sp) * (d + 1) * (d + 1);
    for (int r = 0; r <= d; ++r) {
        const double* cr = c + r * (d + 1);
        double v = cr[d];
        for (int p = d - 1; p >= 0; --p) v = v * tau + cr[p];
        w[r] = v;
    }
    return first;
}

// Points in -> out through a box (D > 0: every axis of degree D) or, with periodic theta, a
// cylinder (displacement form). Contracts k first, then j, then i.
template <int D>
std::size_t deformKernel(const Lattice::Axis* ax, const dvec3* P, const dvec3* rows, const dvec3& p0, bool keep,
                  bool cyl, const double* in, double* out, std::size_t n) {
    constexpr int kW = (D > 0 ? D : kMaxDegree) + 1;
    const int d0 = D > 0 ? D : ax[0].degree, d1 = D > 0 ? D : ax[1].degree, d2 = D > 0 ? D : ax[2].degree;
    const int cm = ax[1].count, cn = ax[2].count;
    const dvec3 r0 = rows[0], r1 = rows[1], r2 = rows[2];
    double w0[kW], w1[kW], w2[kW];
    std::size_t bad = 0;  // 1 + the first point whose local coordinates are not finite
    for (std::size_t p = 0; p < n; ++p) {
        const dvec3 x(in[3 * p], in[3 * p + 1], in[3 * p + 2]);
        const dvec3 dx = x - p0;
        double l0 = glm::dot(r0, dx), l1 = glm::dot(r1, dx), l2 = glm::dot(r2, dx);
        if (cyl) {
            const double r = std::sqrt(l0 * l0 + l1 * l1);  // not hypot: slow in glibc, and l is O(1) inside
            double th = r > 0.0 ? std::atan2(l1, l0) / kTwoPi : 0.0;
            if (th < 0.0) th += 1.0;
            l0 = r;
            l1 = th;
        }
        bool inside = std::isfinite(l0) && std::isfinite(l1) && std::isfinite(l2);
        if (!inside && bad == 0) bad = p + 1;
        if (keep && !(l0 >= -kMargin && l0 <= 1.0 + kMargin && l2 >= -kMargin && l2 <= 1.0 + kMargin &&
                      (cyl || (l1 >= -kMargin && l1 <= 1.0 + kMargin))))
            inside = false;
        dvec3 y = x;
        if (inside) {
            const int f0 = weights<D>(ax[0], l0, w0);
            const int f1 = weights<D>(ax[1], l1, w1);
            const int f2 = weights<D>(ax[2], l2, w2);
            dvec3 acc(0.0);
            for (int a = 0; a <= d0; ++a) {
                dvec3 ri(0.0);
                for (int b = 0; b <= d1; ++b) {
                    int j = f1 + b;
                    if (cyl) j = ((j % cm) + cm) % cm;
                    const dvec3* row = P + (static_cast<std::size_t>(f0 + a) * cm + j) * cn + f2;
                    dvec3 q = w2[0] * row[0];
                    for (int c = 1; c <= d2; ++c) q += w2[c] * row[c];
                    ri += w1[b] * q;
                }
                acc += w0[a] * ri;
            }
            y = cyl ? x + acc : acc;
        }
        out[3 * p] = y.x;
        out[3 * p + 1] = y.y;
        out[3 * p + 2] = y.z;
    }
    return bad;
}

// The power-form kernel (box, degree D on every axis): locate the cell, then Horner in tau2,
// in tau1 and in tau0. Fixed trip counts over contiguous numbers, so the compiler vectorizes
// them.
template <int D>
#if defined(__GNUC__)
__attribute__((always_inline)) inline
#endif
std::size_t powerKernel(const Lattice::Axis* ax, const double* cells, const dvec3* rows, const dvec3& p0, bool keep,
                 const double* in, double* out, std::size_t n) {
    constexpr int N = D + 1, B = N * N * N * 3;
    const int sp0 = ax[0].spans, sp1 = ax[1].spans, sp2 = ax[2].spans;
    const double* k0 = ax[0].knots.data() + D;
    const double* k1 = ax[1].knots.data() + D;
    const double* k2 = ax[2].knots.data() + D;
    const dvec3 r0 = rows[0], r1 = rows[1], r2 = rows[2];
    std::size_t bad = 0;
    for (std::size_t p = 0; p < n; ++p) {
        const double x = in[3 * p], y = in[3 * p + 1], z = in[3 * p + 2];
        const double dx = x - p0.x, dy = y - p0.y, dz = z - p0.z;
        const double l0 = r0.x * dx + r0.y * dy + r0.z * dz;
        const double l1 = r1.x * dx + r1.y * dy + r1.z * dz;
        const double l2 = r2.x * dx + r2.y * dy + r2.z * dz;
        const bool finite = std::isfinite(l0) && std::isfinite(l1) && std::isfinite(l2);
        const bool inside = l0 >= -kMargin && l0 <= 1.0 + kMargin && l1 >= -kMargin && l1 <= 1.0 + kMargin &&
                            l2 >= -kMargin && l2 <= 1.0 + kMargin;
        if (!finite && bad == 0) bad = p + 1;
        if (!finite || (keep && !inside)) {
            out[3 * p] = x;
            out[3 * p + 1] = y;
            out[3 * p + 2] = z;
            continue;
        }
        const int c0 = spanIndex(l0, sp0), c1 = spanIndex(l1, sp1), c2 = spanIndex(l2, sp2);
        const double t0 = l0 - k0[c0], t1 = l1 - k1[c1], t2 = l2 - k2[c2];
        const double* C = cells + ((static_cast<std::size_t>(c0) * sp1 + c1) * sp2 + c2) * B;
        if constexpr (D == 3) {
            // Estrin's scheme, a + b t + (c + d t) t^2, on every axis: the same multiply-adds as
            // Horner but a dependency chain of 2 levels per axis instead of 3, so the core
            // overlaps more of each point's work (the loop was latency-bound). j runs over the
            // 12 contiguous (tau0 power, xyz) coefficients of each (tau2, tau1) power pair.
            const double t0s = t0 * t0, t1s = t1 * t1, t2s = t2 * t2;
            constexpr int R = 48, Q = 12;  // strides of the tau2 and tau1 powers
            double g[12];
            for (int j = 0; j < 12; ++j) {
                const double* a = C + j;
                const double h0 = (a[0] + a[R] * t2) + (a[2 * R] + a[3 * R] * t2) * t2s;
                const double h1 = (a[Q] + a[R + Q] * t2) + (a[2 * R + Q] + a[3 * R + Q] * t2) * t2s;
                const double h2 = (a[2 * Q] + a[R + 2 * Q] * t2) + (a[2 * R + 2 * Q] + a[3 * R + 2 * Q] * t2) * t2s;
                const double h3 = (a[3 * Q] + a[R + 3 * Q] * t2) + (a[2 * R + 3 * Q] + a[3 * R + 3 * Q] * t2) * t2s;
                g[j] = (h0 + h1 * t1) + (h2 + h3 * t1) * t1s;
            }
            for (int e = 0; e < 3; ++e) out[3 * p + e] = (g[e] + g[3 + e] * t0) + (g[6 + e] + g[9 + e] * t0) * t0s;
            continue;
        }
        // Horner in tau2 for one power of tau1 at a time (n x 3 numbers), folded at once into
        // the Horner in tau1: the working set stays in registers.
        constexpr int NN3 = N * N * 3, N3 = N * 3;
        double g[N3];
        for (int e = 0; e < N3; ++e) g[e] = C[D * NN3 + D * N3 + e];
        for (int r = D - 1; r >= 0; --r)
            for (int e = 0; e < N3; ++e) g[e] = g[e] * t2 + C[r * NN3 + D * N3 + e];
        for (int q = D - 1; q >= 0; --q) {
            double hq[N3];
            for (int e = 0; e < N3; ++e) hq[e] = C[D * NN3 + q * N3 + e];
            for (int r = D - 1; r >= 0; --r)
                for (int e = 0; e < N3; ++e) hq[e] = hq[e] * t2 + C[r * NN3 + q * N3 + e];
            for (int e = 0; e < N3; ++e) g[e] = g[e] * t1 + hq[e];
        }
        double v[3] = {g[D * 3], g[D * 3 + 1], g[D * 3 + 2]};
        for (int q = D - 1; q >= 0; --q)
            for (int e = 0; e < 3; ++e) v[e] = v[e] * t0 + g[q * 3 + e];
        out[3 * p] = v[0];
        out[3 * p + 1] = v[1];
        out[3 * p + 2] = v[2];
    }
    return bad;
}

// The tricubic kernel, compiled three times on x86-64 Linux with GCC: AVX-512 (x86-64-v4),
// AVX2 + FMA (x86-64-v3) and the SSE2 baseline, the copy picked once at load time for the CPU
// (an ifunc). 1M points here: 16 ms (v4), 24 ms (v3), 35 ms (baseline). Elsewhere, and in
// WASM (SIMD128: two doubles, no fused multiply-add), one baseline copy.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
__attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#endif
std::size_t powerKernel3(const Lattice::Axis* ax, const double* cells, const dvec3* rows, const dvec3& p0,
                         bool keep, const double* in, double* out, std::size_t n) {
    return powerKernel<3>(ax, cells, rows, p0, keep, in, out, n);
}

}  // namespace

void Lattice::deform(const double* in, double* out, std::size_t n) const {
    const bool keep = o_.outside == OutsidePoints::Keep;
    std::size_t bad = 0;
    if (fastDegree_ == 3) bad = powerKernel3(axes_.data(), cells_.data(), rows_, o_.origin, keep, in, out, n);
    else if (fastDegree_ == 2) bad = powerKernel<2>(axes_.data(), cells_.data(), rows_, o_.origin, keep, in, out, n);
    else if (fastDegree_ == 1) bad = powerKernel<1>(axes_.data(), cells_.data(), rows_, o_.origin, keep, in, out, n);
    else {
        const bool cyl = o_.kind == LatticeKind::Cylinder;
        const dvec3* P = cyl ? offsets_.data() : points_.data();
        const int d = axes_[0].degree;
        const bool same = !cyl && axes_[1].degree == d && axes_[2].degree == d;
        if (same && d == 3) bad = deformKernel<3>(axes_.data(), P, rows_, o_.origin, keep, false, in, out, n);
        else if (same && d == 2) bad = deformKernel<2>(axes_.data(), P, rows_, o_.origin, keep, false, in, out, n);
        else if (same && d == 1) bad = deformKernel<1>(axes_.data(), P, rows_, o_.origin, keep, false, in, out, n);
        else bad = deformKernel<0>(axes_.data(), P, rows_, o_.origin, keep, cyl, in, out, n);
    }
    // Checked in the same pass (no second sweep over the input); out is then unspecified.
    if (bad) fail("Lattice.deform: vertices[", bad - 1, "] must be finite (got a NaN, infinite or overflowing coordinate)");
}

std::vector<glm::dvec3> Lattice::deform(const std::vector<glm::dvec3>& points) const {
    detail::requireFinitePoints(points, "Lattice.deform", "points");
    std::vector<dvec3> out(points.size());
    if (!points.empty()) deform(&points[0].x, &out[0].x, points.size());
    return out;
}

glm::dmat3 Lattice::jacobian(const glm::dvec3& x) const {
    if (!detail::finite(x)) fail("Lattice.jacobian: x must have finite coordinates");
    const bool cyl = o_.kind == LatticeKind::Cylinder;
    const dvec3 d = x - o_.origin;
    const dvec3 lin(glm::dot(rows_[0], d), glm::dot(rows_[1], d), glm::dot(rows_[2], d));
    const dvec3 l = localCoordinates(x);
    if (o_.outside == OutsidePoints::Keep && !contains(x)) return glm::dmat3(1.0);
    const int deg[3] = {axes_[0].degree, axes_[1].degree, axes_[2].degree};
    const int counts[3] = {axes_[0].count, axes_[1].count, axes_[2].count};
    const bool periodic[3] = {false, cyl, false};
    AxisEval e[3];
    for (int a = 0; a < 3; ++a) evalAxis(axes_[a], l[a], e[a], true);
    const dvec3* P = cyl ? offsets_.data() : points_.data();
    dvec3 dl[3];  // dF/d(local coordinate a)
    for (int a = 0; a < 3; ++a) {
        const double* w[3] = {e[0].n, e[1].n, e[2].n};
        w[a] = e[a].dn;
        dl[a] = contract(P, counts[1], counts[2], e, deg, counts, periodic, w);
    }
    // Gradients of the local coordinates with respect to x.
    dvec3 g[3] = {rows_[0], rows_[1], rows_[2]};
    if (cyl) {
        const double r = l.x;
        if (r > 0.0) {
            g[0] = (lin.x * rows_[0] + lin.y * rows_[1]) / r;
            g[1] = (lin.x * rows_[1] - lin.y * rows_[0]) / (r * r * kTwoPi);
        } else {
            g[0] = rows_[0];  // one-sided along theta = 0
            g[1] = dvec3(0.0);
        }
    }
    glm::dmat3 J = cyl ? glm::dmat3(1.0) : glm::dmat3(0.0);
    for (int a = 0; a < 3; ++a) J += glm::outerProduct(dl[a], g[a]);
    return J;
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
    Lattice out(o);
    std::vector<dvec3> pts(points_.size());
    for (std::size_t i = 0; i < pts.size(); ++i) pts[i] = dvec3(m * glm::dvec4(points_[i], 1.0));
    out.setControlPoints(pts);
    return out;
}

Lattice Lattice::deformedBy(const Lattice& parent) const {
    Lattice out = *this;
    std::vector<dvec3> pts(points_.size());
    parent.deform(&points_[0].x, &pts[0].x, points_.size());
    out.setControlPoints(pts);
    return out;
}

}  // namespace inbetween
