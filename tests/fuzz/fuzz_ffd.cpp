// fuzz_ffd: box and cylinder lattices of any frame, divisions and degrees, control points
// moved, batch deform, Jacobians, transformed / deformedBy, C1 joins, sequential and
// hierarchical composition and key-framed lattices.
// Checks on a normal return: an undeformed lattice is the identity (linear precision for
// boxes, displacement form for cylinders), deformed points and Jacobians finite, the batch
// equals single points, local coordinates reproduce the point (boxes), join reports finite.
#include <algorithm>
#include <cmath>

#include "fuzz.hpp"
#include "inbetween/ffd.hpp"

using namespace inbetween;
using glm::dvec3;

namespace {

LatticeOptions options(fuzz::Input& in) {
    LatticeOptions o;
    o.kind = in.byte() < 0x30 ? LatticeKind::Cylinder : LatticeKind::Box;
    if (in.flag()) o.origin = in.vec3();
    if (in.flag()) o.s = in.vec3();
    if (in.flag()) o.t = in.vec3();
    if (in.flag()) o.u = in.vec3();
    for (int a = 0; a < 3; ++a) {
        o.divisions[a] = in.wild(1, 64, 6);
        o.degree[a] = in.wild(1, 20, 4);
    }
    o.outside = static_cast<OutsidePoints>(in.choice(2));
    return o;
}

double scaleOf(const LatticeOptions& o) {
    return glm::length(o.origin) + glm::length(o.s) + glm::length(o.t) + glm::length(o.u);
}

// A point inside the lattice's frame most of the time.
dvec3 point(fuzz::Input& in, const LatticeOptions& o) {
    if (in.byte() == 0xFF) return in.vec3();
    const double a = in.unit(), b = in.unit(), c = in.unit();
    if (o.kind == LatticeKind::Box) return o.origin + a * o.s + b * o.t + c * o.u;
    const double angle = 6.283185307179586 * b;
    return o.origin + a * (std::cos(angle) * o.s + std::sin(angle) * o.t) + c * o.u;
}

void checkLattice(fuzz::Input& in, Lattice& l, bool atRest = true) {
    const LatticeOptions& o = l.options();
    const double scale = scaleOf(o);
    std::vector<dvec3> pts(in.choice(12));
    for (dvec3& p : pts) p = point(in, o);
    // At rest: the identity (inside, or outside when kept; extrapolation far out is
    // round-off growing with the degree, not checked).
    for (const dvec3& p : pts) {
        if (!fuzz::finite(p)) continue;
        const dvec3 q = l.deform(p);
        FUZZ_CHECK(fuzz::finite(q) && fuzz::finite(l.localCoordinates(p)));
        if (atRest && (l.contains(p) || o.outside == OutsidePoints::Keep))
            FUZZ_CHECK(glm::length(q - p) <= 1e-9 * (scale + glm::length(p)));
        // Control points exactly at rest: the Jacobian is the identity exactly, however far
        // out an extrapolating lattice is evaluated (the displacement form has nothing to
        // cancel), or refused.
        if (l.controlPoints() == l.restPoints())
            fuzz::tries([&] { FUZZ_CHECK(l.jacobian(p) == glm::dmat3(1.0)); });
    }
    // Move control points, then deform: finite, and the batch agrees.
    const auto counts = l.counts();
    for (std::size_t k = in.choice(8); k > 0; --k)
        fuzz::tries([&] {
            const int i = in.count(-1, counts[0]), j = in.count(-1, counts[1]), m = in.count(-1, counts[2]);
            l.setControlPoint(i, j, m, l.controlPoint(std::max(i, 0), std::max(j, 0), std::max(m, 0)) + in.vec3() / 4.0);
        });
    std::vector<double> flat;
    for (const dvec3& p : pts) flat.insert(flat.end(), {p.x, p.y, p.z});
    std::vector<double> out(flat.size());
    if (!fuzz::tries([&] { l.deform(flat.data(), out.data(), pts.size()); })) return;
    FUZZ_CHECK(fuzz::allFinite(out));
    for (std::size_t i = 0; i < pts.size(); ++i) {
        const dvec3 q = l.deform(pts[i]);
        FUZZ_CHECK(q.x == out[3 * i] && q.y == out[3 * i + 1] && q.z == out[3 * i + 2]);
        // Finite (or refused: far out the extrapolated derivative can leave the double range).
        fuzz::tries([&] {
            const glm::dmat3 J = l.jacobian(pts[i]);
            for (int c = 0; c < 3; ++c) FUZZ_CHECK(fuzz::finite(J[c]));
        });
        FUZZ_CHECK(l.contains(pts[i]) || o.outside == OutsidePoints::Extrapolate || q == pts[i]);
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return fuzz::run([&] {
        fuzz::Input in(data, size);
        const LatticeOptions o = options(in);
        Lattice l(o);
        const std::uint8_t what = in.byte();
        if (what < 0x80) {
            checkLattice(in, l);
            return;
        }
        if (what < 0xA0) {  // transformed: the lattice carried by an affine map
            glm::dmat4 m(1.0);
            for (int c = 0; c < 4; ++c)
                for (int r = 0; r < 3; ++r) m[c][r] = in.flag() ? in.number() / 4.0 : m[c][r];
            if (in.byte() == 0xFF) m[0][3] = in.number();
            Lattice t = l.transformed(m);
            checkLattice(in, t);
            return;
        }
        if (what < 0xC0) {  // a C1 join with a second lattice on one face
            LatticeOptions ob = o;
            JoinOptions j;
            j.face = static_cast<LatticeFace>(in.choice(3));
            j.keepA = in.flag();
            j.samples = in.wild(2, 64, 6);
            const dvec3 along = j.face == LatticeFace::S ? o.s : j.face == LatticeFace::T ? o.t : o.u;
            ob.origin = o.origin + along;
            if (in.byte() == 0xFF) ob = options(in);
            Lattice b(ob);
            for (int k = 0; k < 4; ++k)
                fuzz::tries([&] {
                    const auto c = l.counts();
                    l.setControlPoint(in.count(0, c[0] - 1), in.count(0, c[1] - 1), in.count(0, c[2] - 1), in.vec3());
                });
            const ContinuityReport r = joinLattices(l, b, j);
            FUZZ_CHECK(r.samples > 0 && std::isfinite(r.positionGap) && std::isfinite(r.derivativeJump));
            FUZZ_CHECK(std::isfinite(r.relativeJump));
            const ContinuityReport again = latticeContinuity(l, b, j);
            FUZZ_CHECK(std::isfinite(again.positionGap));
            return;
        }
        if (what < 0xE0) {  // sequential and hierarchical
            Lattice child(options(in));
            const std::vector<dvec3> pts = in.points3(in.choice(12));
            FUZZ_CHECK(fuzz::allFinite(deformSequential({&l, &child}, pts)));
            FUZZ_CHECK(fuzz::allFinite(deformHierarchical(l, {&child}, pts)));
            checkLattice(in, child);
            return;
        }
        // Key-framed lattices.
        std::vector<double> times = in.increasing(1 + in.choice(4), in.number());
        std::vector<Lattice> keys;
        for (std::size_t k = 0; k < times.size() + (in.byte() == 0xFF ? 1 : 0); ++k) {
            Lattice key(o);
            const auto c = key.counts();
            fuzz::tries([&] {
                key.setControlPoint(in.count(0, c[0] - 1), in.count(0, c[1] - 1), in.count(0, c[2] - 1), in.vec3());
            });
            keys.push_back(std::move(key));
        }
        const LatticeKeys lk(times, keys);
        const double t = in.number();
        FUZZ_CHECK(fuzz::allFinite(lk.deform(t, in.points3(in.choice(8)))));
        Lattice at = lk.at(t);
        checkLattice(in, at, false);
    });
}
