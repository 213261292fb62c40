// SPDX-License-Identifier: MIT
// Free-form deformation: identity reproduction for every degree, EQ 72 against an
// independent Bernstein sum, B-spline lattices against the recursive Cox-de Boor
// definition, affine maps, points outside, Jacobians against finite differences, C1 joins
// measured on both sides, cylinders, sequential / hierarchical / key-framed FFDs, bad input.
#include <catch2/catch.hpp>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "inbetween/errors.hpp"
#include "inbetween/ffd.hpp"

using namespace inbetween;
using glm::dvec3;

namespace {

double dist(const dvec3& a, const dvec3& b) { return glm::length(a - b); }

struct Rng {
    std::uint32_t a = 12345;
    double next() {  // mulberry32
        a += 0x6D2B79F5u;
        std::uint32_t t = a;
        t = (t ^ (t >> 15)) * (t | 1u);
        t = (t + (t ^ (t >> 7)) * (t | 61u)) ^ t;
        return static_cast<double>(t ^ (t >> 14)) / 4294967296.0;
    }
    double in(double lo, double hi) { return lo + (hi - lo) * next(); }
    dvec3 vec(double lo, double hi) { return {in(lo, hi), in(lo, hi), in(lo, hi)}; }
};

LatticeOptions skewBox(int l, int m, int n, int dl, int dm, int dn) {
    LatticeOptions o;
    o.origin = {-1.0, 0.5, 2.0};
    o.s = {2.0, 0.3, -0.1};
    o.t = {0.4, 1.5, 0.2};
    o.u = {-0.3, 0.1, 1.2};
    o.divisions = {l, m, n};
    o.degree = {dl, dm, dn};
    return o;
}

dvec3 inBox(const LatticeOptions& o, double s, double t, double u) { return o.origin + s * o.s + t * o.t + u * o.u; }

double binom(int n, int k) {
    double r = 1.0;
    for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
    return r;
}

// The textbook recursive definition (independent of the library's triangle).
double coxDeBoor(const std::vector<double>& U, int i, int d, double x) {
    if (d == 0) {
        const bool last = U[i + 1] == U.back() && x == U.back() && U[i] < U[i + 1];
        return (U[i] <= x && x < U[i + 1]) || last ? 1.0 : 0.0;
    }
    double v = 0.0;
    if (U[i + d] > U[i]) v += (x - U[i]) / (U[i + d] - U[i]) * coxDeBoor(U, i, d - 1, x);
    if (U[i + d + 1] > U[i + 1]) v += (U[i + d + 1] - x) / (U[i + d + 1] - U[i + 1]) * coxDeBoor(U, i + 1, d - 1, x);
    return v;
}

std::vector<double> clampedKnots(int count, int d) {
    const int spans = count - d;
    std::vector<double> U(count + d + 1, 0.0);
    for (int i = 0; i < spans - 1; ++i) U[d + 1 + i] = double(i + 1) / spans;
    for (int i = count; i < count + d + 1; ++i) U[i] = 1.0;
    return U;
}

void randomize(Lattice& L, Rng& rng, double amount) {
    std::vector<dvec3> p = L.controlPoints();
    for (auto& q : p) q += rng.vec(-amount, amount);
    L.setControlPoints(p);
}

glm::dmat3 finiteJacobian(const Lattice& L, const dvec3& x, double h) {
    glm::dmat3 J;
    for (int c = 0; c < 3; ++c) {
        dvec3 e(0.0);
        e[c] = h;
        J[c] = (L.deform(x + e) - L.deform(x - e)) / (2 * h);
    }
    return J;
}

double maxAbs(const glm::dmat3& m) {
    double v = 0;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) v = std::max(v, std::fabs(m[c][r]));
    return v;
}

void requireThrows(const std::function<void()>& f, const std::string& text) {
    try {
        f();
        FAIL("no exception, expected: " << text);
    } catch (const InvalidArgument& e) {
        INFO(e.what());
        CHECK(std::string(e.what()).find(text) != std::string::npos);
    }
}

}  // namespace

TEST_CASE("ffd: the undeformed lattice reproduces every point for every degree", "[ffd]") {
    Rng rng;
    for (int div = 1; div <= 7; ++div)
        for (int deg = 1; deg <= div; ++deg) {
            // Mixed: this degree on s, the classic Bernstein (degree = divisions) on t, linear on u.
            const LatticeOptions o = skewBox(div, div + 1, 2, deg, div + 1, 1);
            const Lattice L(o);
            double worst = 0;
            for (int p = 0; p < 200; ++p) {
                const dvec3 x = inBox(o, rng.next(), rng.next(), rng.next());
                worst = std::max(worst, dist(L.deform(x), x));
            }
            INFO("divisions " << div << " degree " << deg);
            CHECK(worst <= 1e-12);
        }
    LatticeOptions c;
    c.kind = LatticeKind::Cylinder;
    c.divisions = {3, 8, 2};
    c.degree = {2, 3, 2};
    const Lattice C(c);
    for (int p = 0; p < 200; ++p) {
        const dvec3 x = rng.vec(-0.7, 0.7) * dvec3(1, 1, 0) + dvec3(0, 0, rng.next());
        CHECK(dist(C.deform(x), x) <= 1e-12);
    }
}

TEST_CASE("ffd: local coordinates are EQ 67-69 for non-orthogonal axes", "[ffd]") {
    const LatticeOptions o = skewBox(3, 3, 3, 3, 3, 3);
    const Lattice L(o);
    Rng rng;
    for (int p = 0; p < 50; ++p) {
        const dvec3 stu = rng.vec(-0.5, 1.5);
        const dvec3 l = L.localCoordinates(inBox(o, stu.x, stu.y, stu.z));  // EQ 70 then EQ 67-69
        CHECK(dist(l, stu) <= 1e-13);
        CHECK(L.contains(inBox(o, stu.x, stu.y, stu.z)) ==
              (stu.x >= 0 && stu.x <= 1 && stu.y >= 0 && stu.y <= 1 && stu.z >= 0 && stu.z <= 1));
    }
    // EQ 71: the rest points of a Bernstein lattice.
    CHECK(dist(L.controlPoint(1, 2, 3), inBox(o, 1.0 / 3, 2.0 / 3, 1.0)) <= 1e-14);
}

TEST_CASE("ffd: degree = divisions is EQ 72, an independent Bernstein sum", "[ffd]") {
    Rng rng;
    const LatticeOptions o = skewBox(2, 3, 4, 2, 3, 4);
    Lattice L(o);
    randomize(L, rng, 0.4);
    const auto cnt = L.counts();
    for (int p = 0; p < 40; ++p) {
        const double s = rng.next(), t = rng.next(), u = rng.next();
        dvec3 ref(0.0);
        for (int i = 0; i < cnt[0]; ++i)
            for (int j = 0; j < cnt[1]; ++j)
                for (int k = 0; k < cnt[2]; ++k) {
                    const double b = binom(2, i) * std::pow(1 - s, 2 - i) * std::pow(s, i) * binom(3, j) *
                                     std::pow(1 - t, 3 - j) * std::pow(t, j) * binom(4, k) *
                                     std::pow(1 - u, 4 - k) * std::pow(u, k);
                    ref += b * L.controlPoint(i, j, k);
                }
        CHECK(dist(L.deform(inBox(o, s, t, u)), ref) <= 1e-12);
    }
}

TEST_CASE("ffd: degree < divisions is a clamped B-spline lattice (recursive Cox-de Boor)", "[ffd]") {
    Rng rng;
    const LatticeOptions o = skewBox(5, 4, 6, 2, 3, 1);
    Lattice L(o);
    randomize(L, rng, 0.3);
    const auto cnt = L.counts();
    const auto U0 = clampedKnots(cnt[0], 2), U1 = clampedKnots(cnt[1], 3), U2 = clampedKnots(cnt[2], 1);
    for (int p = 0; p < 30; ++p) {
        const double s = rng.next(), t = rng.next(), u = p == 0 ? 1.0 : rng.next();
        dvec3 ref(0.0);
        for (int i = 0; i < cnt[0]; ++i)
            for (int j = 0; j < cnt[1]; ++j)
                for (int k = 0; k < cnt[2]; ++k)
                    ref += coxDeBoor(U0, i, 2, s) * coxDeBoor(U1, j, 3, t) * coxDeBoor(U2, k, 1, u) *
                           L.controlPoint(i, j, k);
        CHECK(dist(L.deform(inBox(o, s, t, u)), ref) <= 1e-12);
    }
    // Local support: moving a middle control point leaves far points alone.
    Lattice M(o);
    M.setControlPoint(0, 0, 0, M.controlPoint(0, 0, 0) + dvec3(1, 1, 1));
    const dvec3 far = inBox(o, 0.9, 0.9, 0.9);
    CHECK(dist(M.deform(far), far) <= 1e-14);
}

TEST_CASE("ffd: the cubic / quadratic / linear fast path (power form per cell) matches Cox-de Boor", "[ffd]") {
    Rng rng;
    for (int deg = 1; deg <= 3; ++deg) {
        const LatticeOptions o = skewBox(deg + 3, deg + 1, deg + 2, deg, deg, deg);
        Lattice L(o), M(o);
        randomize(L, rng, 0.3);
        // The same points set one at a time (each refreshes only the cells it touches).
        const auto cnt = M.counts();
        for (int i = 0; i < cnt[0]; ++i)
            for (int j = 0; j < cnt[1]; ++j)
                for (int k = 0; k < cnt[2]; ++k) M.setControlPoint(i, j, k, L.controlPoint(i, j, k));
        const auto U0 = clampedKnots(cnt[0], deg), U1 = clampedKnots(cnt[1], deg), U2 = clampedKnots(cnt[2], deg);
        for (int p = 0; p < 30; ++p) {
            const double s = rng.next(), t = rng.next(), u = rng.next();
            dvec3 ref(0.0);
            for (int i = 0; i < cnt[0]; ++i)
                for (int j = 0; j < cnt[1]; ++j)
                    for (int k = 0; k < cnt[2]; ++k)
                        ref += coxDeBoor(U0, i, deg, s) * coxDeBoor(U1, j, deg, t) * coxDeBoor(U2, k, deg, u) *
                               L.controlPoint(i, j, k);
            INFO("degree " << deg);
            CHECK(dist(L.deform(inBox(o, s, t, u)), ref) <= 1e-12);
            CHECK(dist(M.deform(inBox(o, s, t, u)), ref) <= 1e-12);
        }
    }
}

TEST_CASE("ffd: a lattice moved by an affine map moves points by that map", "[ffd]") {
    Rng rng;
    glm::dmat4 A(1.0);
    A = glm::translate(A, dvec3(0.3, -1.2, 2.0));
    A = glm::rotate(A, 0.7, glm::normalize(dvec3(1, 2, -1)));
    A[0][1] += 0.4;  // a shear: not rigid
    A[2][2] *= 1.7;
    auto map = [&](const dvec3& p) { return dvec3(A * glm::dvec4(p, 1.0)); };
    for (int deg = 1; deg <= 4; ++deg) {
        LatticeOptions o = skewBox(4, 4, 4, deg, deg, 4);
        o.outside = OutsidePoints::Extrapolate;
        Lattice L(o);
        std::vector<dvec3> p = L.controlPoints();
        for (auto& q : p) q = map(q);
        L.setControlPoints(p);
        const Lattice T = Lattice(o).transformed(A);  // the tool moved with the map: identity
        for (int k = 0; k < 50; ++k) {
            const dvec3 inside = inBox(o, rng.next(), rng.next(), rng.next());
            const dvec3 outside = inBox(o, rng.in(1.2, 2.0), rng.in(-1.0, 0.0), rng.next());
            CHECK(dist(L.deform(inside), map(inside)) <= 1e-12);
            CHECK(dist(L.deform(outside), map(outside)) <= 1e-11);  // polynomial extension of an affine map
            const dvec3 moved = map(inside);
            CHECK(dist(T.deform(moved), moved) <= 1e-12);
        }
    }
}

TEST_CASE("ffd: points outside are left alone with Keep, extrapolated with Extrapolate", "[ffd]") {
    LatticeOptions o = skewBox(3, 3, 3, 3, 3, 3);
    Lattice keep(o);
    keep.setControlPoint(3, 3, 3, keep.controlPoint(3, 3, 3) + dvec3(0.5, 0, 0));
    const dvec3 out = inBox(o, 1.3, 0.5, 0.5);
    CHECK(keep.deform(out) == out);
    CHECK(keep.jacobian(out) == glm::dmat3(1.0));
    o.outside = OutsidePoints::Extrapolate;
    Lattice ex(o);
    ex.setControlPoint(3, 3, 3, ex.controlPoint(3, 3, 3) + dvec3(0.5, 0, 0));
    // The extension is the same cubic: compare with the Bernstein sum at s = 1.3.
    const double s = 1.3, t = 0.5, u = 0.5;
    dvec3 ref(0.0);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            for (int k = 0; k < 4; ++k)
                ref += binom(3, i) * std::pow(1 - s, 3 - i) * std::pow(s, i) * binom(3, j) * std::pow(1 - t, 3 - j) *
                       std::pow(t, j) * binom(3, k) * std::pow(1 - u, 3 - k) * std::pow(u, k) * ex.controlPoint(i, j, k);
    CHECK(dist(ex.deform(out), ref) <= 1e-12);
    // A point on the face (round-off either side) is inside.
    CHECK(keep.contains(inBox(o, 1.0, 0.2, 0.7)));
}

TEST_CASE("ffd: the Jacobian matches finite differences (box and cylinder)", "[ffd]") {
    Rng rng;
    Lattice L(skewBox(4, 3, 3, 2, 3, 2));
    randomize(L, rng, 0.3);
    LatticeOptions c;
    c.kind = LatticeKind::Cylinder;
    c.divisions = {2, 6, 3};
    c.degree = {2, 3, 3};
    Lattice C(c);
    randomize(C, rng, 0.2);
    for (int p = 0; p < 20; ++p) {
        const dvec3 x = inBox(L.options(), rng.in(0.05, 0.95), rng.in(0.05, 0.95), rng.in(0.05, 0.95));
        const glm::dmat3 J = L.jacobian(x), F = finiteJacobian(L, x, 1e-5);
        CHECK(maxAbs(J - F) <= 1e-7 * std::max(1.0, maxAbs(F)));
        const double r = rng.in(0.1, 0.9), th = rng.in(0, 6.28);
        const dvec3 y(r * std::cos(th), r * std::sin(th), rng.in(0.05, 0.95));
        const glm::dmat3 JC = C.jacobian(y), FC = finiteJacobian(C, y, 1e-5);
        CHECK(maxAbs(JC - FC) <= 1e-6 * std::max(1.0, maxAbs(FC)));
    }
}

TEST_CASE("ffd: C1 between adjacent lattices, measured by derivatives on both sides", "[ffd]") {
    Rng rng;
    for (int variant = 0; variant < 3; ++variant) {
        const int face = variant;  // s, t, u
        LatticeOptions oa = skewBox(3, 3, 3, 3, 3, 3), ob = oa;
        dvec3* axA[3] = {&oa.s, &oa.t, &oa.u};
        dvec3* axB[3] = {&ob.s, &ob.t, &ob.u};
        ob.origin = oa.origin + *axA[face];
        *axB[face] = 0.6 * *axA[face];  // b is thinner along the face axis
        ob.divisions[face] = 4;
        ob.degree[face] = variant == 1 ? 2 : 4;  // a B-spline b on one of them
        Lattice a(oa), b(ob);
        randomize(a, rng, 0.25);
        randomize(b, rng, 0.25);
        JoinOptions jo;
        jo.face = static_cast<LatticeFace>(face);
        jo.keepA = variant == 2;
        const ContinuityReport before = latticeContinuity(a, b, jo);
        CHECK(before.continuity == -1);
        const std::vector<dvec3> aBefore = a.controlPoints();
        const ContinuityReport r = joinLattices(a, b, jo);
        INFO("face " << face << " gap " << r.positionGap << " jump " << r.relativeJump);
        CHECK(r.continuity == 1);
        CHECK(r.samples == 81);
        if (jo.keepA) CHECK(a.controlPoints() == aBefore);
        // Independently: one-sided finite differences from each side at points on the face.
        for (int p = 0; p < 10; ++p) {
            const double v1 = rng.next(), v2 = rng.next();
            dvec3 x = ob.origin + v1 * *axB[(face + 1) % 3] + v2 * *axB[(face + 2) % 3];
            const dvec3 n = *axA[face] / glm::length(*axA[face]);
            const double h = 1e-6;
            const dvec3 da = (a.deform(x) - a.deform(x - h * n)) / h;   // from a's side
            const dvec3 db = (b.deform(x + h * n) - b.deform(x)) / h;   // from b's side
            CHECK(dist(a.deform(x), b.deform(x)) <= 1e-12);
            CHECK(dist(da, db) <= 1e-4 * std::max(1.0, glm::length(da)));
        }
    }
    // Misaligned lattices are refused.
    Lattice a(skewBox(3, 3, 3, 3, 3, 3));
    LatticeOptions ob = skewBox(3, 3, 3, 3, 3, 3);
    Lattice far(ob);
    requireThrows([&] { joinLattices(a, far); }, "joinLattices: b's origin must be a's origin + a.s");
    ob.origin = a.options().origin + a.options().s;
    ob.t = ob.t * 2.0;
    Lattice wrongT(ob);
    requireThrows([&] { latticeContinuity(a, wrongT); }, "latticeContinuity: a.t and b.t must be equal");
}

TEST_CASE("ffd: cylindrical lattices (Fig. 96)", "[ffd]") {
    LatticeOptions c;
    c.kind = LatticeKind::Cylinder;
    c.origin = {1, 2, 3};
    c.s = {2, 0, 0};
    c.t = {0, 0, -2};
    c.u = {0, 3, 0};
    c.divisions = {2, 8, 3};
    c.degree = {2, 3, 3};
    Lattice C(c);
    CHECK(C.counts() == std::array<int, 3>{3, 8, 4});
    // Rest points: ring i at radius i/2, control point j at angle j/8 turn.
    const dvec3 p = C.controlPoint(2, 2, 0);
    CHECK(dist(p, c.origin + c.t) <= 1e-14);
    const dvec3 l = C.localCoordinates(c.origin + 0.5 * c.s * std::cos(1.0) + 0.5 * c.t * std::sin(1.0) + 0.25 * c.u);
    CHECK(dist(l, dvec3(0.5, 1.0 / (2 * M_PI), 0.25)) <= 1e-14);
    // A translation of every control point translates every inside point exactly.
    std::vector<dvec3> pts = C.controlPoints();
    for (auto& q : pts) q += dvec3(0.3, -0.2, 0.1);
    C.setControlPoints(pts);
    Rng rng;
    for (int k = 0; k < 50; ++k) {
        const double r = rng.in(0, 0.99), th = rng.in(0, 2 * M_PI);
        const dvec3 x = c.origin + r * std::cos(th) * c.s + r * std::sin(th) * c.t + rng.next() * c.u;
        CHECK(dist(C.deform(x), x + dvec3(0.3, -0.2, 0.1)) <= 1e-12);
    }
    // Periodic in theta: continuous across theta = 0 after an edit next to it.
    C.reset();
    C.setControlPoint(2, 0, 1, C.controlPoint(2, 0, 1) + dvec3(0.5, 0.5, 0.5));
    const double e = 1e-9;
    const dvec3 below = c.origin + 0.8 * std::cos(-e) * c.s + 0.8 * std::sin(-e) * c.t + 0.4 * c.u;
    const dvec3 above = c.origin + 0.8 * std::cos(e) * c.s + 0.8 * std::sin(e) * c.t + 0.4 * c.u;
    CHECK(dist(C.deform(below), C.deform(above)) <= 1e-8);
    CHECK(dist(C.deform(above), above) > 0.01);  // the edit shows
    // Points outside (r > 1) are kept.
    const dvec3 outside = c.origin + 1.5 * c.s + 0.5 * c.u;
    CHECK(C.deform(outside) == outside);
}

TEST_CASE("ffd: sequential and hierarchical FFDs (Figs. 97-98)", "[ffd]") {
    Rng rng;
    Lattice a(skewBox(3, 3, 3, 3, 3, 3)), b(skewBox(2, 2, 2, 2, 2, 2));
    randomize(a, rng, 0.2);
    randomize(b, rng, 0.2);
    std::vector<dvec3> pts;
    for (int k = 0; k < 30; ++k) pts.push_back(inBox(a.options(), rng.next(), rng.next(), rng.next()));
    const auto seq = deformSequential({&a, &b}, pts);
    for (std::size_t k = 0; k < pts.size(); ++k) CHECK(dist(seq[k], b.deform(a.deform(pts[k]))) <= 1e-15);

    // A child inside an affine parent: the carried child is parent(child(x)) exactly.
    Lattice parent(skewBox(3, 3, 3, 3, 3, 3));
    const glm::dmat4 A = glm::rotate(glm::translate(glm::dmat4(1.0), dvec3(0.5, 0, 0)), 0.4, dvec3(0, 0, 1));
    std::vector<dvec3> pp = parent.controlPoints();
    for (auto& q : pp) q = dvec3(A * glm::dvec4(q, 1.0));
    parent.setControlPoints(pp);
    LatticeOptions co = skewBox(2, 2, 2, 2, 2, 2);
    co.origin = inBox(parent.options(), 0.3, 0.3, 0.3);
    co.s *= 0.4;
    co.t *= 0.4;
    co.u *= 0.4;
    Lattice child(co);
    child.setControlPoint(1, 1, 1, child.controlPoint(1, 1, 1) + dvec3(0.1, 0.2, -0.1));
    const auto h = deformHierarchical(parent, {&child}, pts);
    int insideChild = 0;
    for (std::size_t k = 0; k < pts.size(); ++k) {
        const bool in = child.contains(pts[k]);
        insideChild += in;
        const dvec3 expect = in ? parent.deform(child.deform(pts[k])) : parent.deform(pts[k]);
        CHECK(dist(h[k], expect) <= 1e-12);
    }
    const dvec3 centre = inBox(co, 0.5, 0.5, 0.5);
    CHECK(dist(deformHierarchical(parent, {&child}, {centre})[0], parent.deform(child.deform(centre))) <= 1e-12);
    CHECK(dist(child.deformedBy(parent).deform(centre), parent.deform(child.deform(centre))) <= 1e-12);
}

TEST_CASE("ffd: animated FFDs: a moving tool, an object passing through, key-framed lattices", "[ffd]") {
    Rng rng;
    const LatticeOptions o = skewBox(3, 3, 3, 3, 3, 3);
    Lattice L(o);
    randomize(L, rng, 0.2);
    // Figs. 99-100: the tool translated by d deforms x as L(x - d) + d.
    const dvec3 d(0.2, -0.1, 0.3);
    const Lattice moved = L.transformed(glm::translate(glm::dmat4(1.0), d));
    for (int k = 0; k < 20; ++k) {
        const dvec3 x = inBox(o, rng.next(), rng.next(), rng.next()) + d;
        CHECK(dist(moved.deform(x), L.deform(x - d) + d) <= 1e-12);
    }
    // Key frames: the keys at their times, C1 in time, clamped outside.
    Lattice k0(o), k1(o), k2(o);
    randomize(k1, rng, 0.3);
    randomize(k2, rng, 0.3);
    const LatticeKeys keys({0.0, 1.0, 3.0}, {k0, k1, k2});
    CHECK(keys.at(1.0).controlPoints() == k1.controlPoints());
    CHECK(keys.at(-5.0).controlPoints() == k0.controlPoints());
    CHECK(keys.at(3.0).controlPoints() == k2.controlPoints());
    const double h = 1e-6;
    const dvec3 x = inBox(o, 0.4, 0.5, 0.6);
    const dvec3 vl = (keys.deform(1.0, {x})[0] - keys.deform(1.0 - h, {x})[0]) / h;
    const dvec3 vr = (keys.deform(1.0 + h, {x})[0] - keys.deform(1.0, {x})[0]) / h;
    CHECK(dist(vl, vr) <= 1e-4);
    // Catmull-Rom tangent at the middle key: (P2 - P0) / (t2 - t0) for each control point.
    const dvec3 v = (keys.at(1.0 + h).controlPoint(1, 2, 1) - keys.at(1.0 - h).controlPoint(1, 2, 1)) / (2 * h);
    CHECK(dist(v, (k2.controlPoint(1, 2, 1) - k0.controlPoint(1, 2, 1)) / 3.0) <= 1e-6);
    // Two keys: linear.
    const LatticeKeys two({0.0, 2.0}, {k0, k1});
    CHECK(dist(two.at(0.5).controlPoint(2, 1, 0),
               0.75 * k0.controlPoint(2, 1, 0) + 0.25 * k1.controlPoint(2, 1, 0)) <= 1e-14);
}

TEST_CASE("ffd: bad input throws with messages", "[ffd]") {
    LatticeOptions o;
    o.u = o.s + o.t;  // zero volume
    requireThrows([&] { Lattice{o}; }, "lattice: s, t, u must span a volume");
    o = LatticeOptions{};
    o.t = dvec3(0.0);
    requireThrows([&] { Lattice{o}; }, "lattice: s, t, u must span a volume");
    o = LatticeOptions{};
    o.degree = {3, 0, 3};
    requireThrows([&] { Lattice{o}; }, "lattice: degree[1] must be >= 1 (got 0)");
    o.degree = {4, 3, 3};
    requireThrows([&] { Lattice{o}; }, "lattice: degree[0] must be <= divisions (3) (got 4)");
    o = LatticeOptions{};
    o.divisions = {0, 3, 3};
    requireThrows([&] { Lattice{o}; }, "lattice: divisions[0] must be an integer in [1, 64] (got 0)");
    o = LatticeOptions{};
    o.origin.x = NAN;
    requireThrows([&] { Lattice{o}; }, "lattice: origin must have finite coordinates");
    o = LatticeOptions{};
    o.kind = LatticeKind::Cylinder;
    o.divisions = {2, 3, 2};
    o.degree = {2, 3, 2};
    requireThrows([&] { Lattice{o}; }, "lattice: degree[1] must be <= the control points around - 1 (2) (got 3)");
    Lattice L{LatticeOptions{}};
    requireThrows([&] { L.setControlPoint(0, 4, 0, dvec3(0.0)); }, "Lattice.setControlPoint: j must be in [0, 3] (got 4)");
    requireThrows([&] { L.setControlPoint(0, 0, 0, dvec3(NAN)); }, "Lattice.setControlPoint: p must have finite");
    requireThrows([&] { L.setControlPoints({dvec3(0.0)}); }, "Lattice.setControlPoints: points must hold 64");
    glm::dmat4 proj(1.0);
    proj[2][3] = 1.0;
    requireThrows([&] { L.transformed(proj); }, "Lattice.transformed: matrix must be affine");
    requireThrows([&] { L.transformed(glm::dmat4(0.0)); }, "Lattice.transformed: matrix must be affine");
    glm::dmat4 flat(1.0);
    flat[2][2] = 0.0;
    requireThrows([&] { L.transformed(flat); }, "Lattice.transformed: matrix must have an invertible linear part");
    requireThrows([&] { L.deform(std::vector<dvec3>{dvec3(NAN)}); }, "Lattice.deform: points[0] has a NaN");
    {  // the batch form checks in its single pass, every kernel
        const double bad[6] = {0.5, 0.5, 0.5, 0.5, INFINITY, 0.5};
        double out[6];
        requireThrows([&] { L.deform(bad, out, 2); }, "Lattice.deform: vertices[1] must be finite");
        LatticeOptions mixed;
        mixed.degree = {3, 2, 1};
        requireThrows([&] { Lattice(mixed).deform(bad, out, 2); }, "Lattice.deform: vertices[1] must be finite");
    }
    requireThrows([&] { LatticeKeys({0.0}, {L}); }, "latticeKeys: lattices needs at least 2 keys (got 1)");
    requireThrows([&] { LatticeKeys({0.0, 0.0}, {L, L}); }, "latticeKeys: times must be strictly increasing");
    LatticeOptions other;
    other.divisions = {2, 3, 3};
    other.degree = {2, 3, 3};
    requireThrows([&] { LatticeKeys({0.0, 1.0}, {L, Lattice(other)}); }, "latticeKeys: lattices[1] must have the kind");
    JoinOptions jo;
    jo.samples = 1;
    requireThrows([&] { latticeContinuity(L, L, jo); }, "latticeContinuity: samples must be in [2, 64] (got 1)");
}
